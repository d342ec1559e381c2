m
#
&a,