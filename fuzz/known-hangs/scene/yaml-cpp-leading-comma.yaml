# Thd rz_tet,
,