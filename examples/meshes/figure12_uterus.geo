// Figure 12: a uterus-like hollow organ, an inverted pear (mm). The profile radius r(s) along the
// axis s (cervix tip s = 0, fundus s = 75) is revolved about the axis, flattened to 0.7 in the
// antero-posterior direction, then laid horizontally (anteverted) along +x over the bladder:
// cervix tip at x = -50, fundus at x = 25, axis at z = 52.5. Mesh: scripts/mesh_figure12.sh.
SetFactory("OpenCASCADE");
h = 14;  // target edge length (mm)
Point(1) = {0, 0, 0, h};
Point(2) = {8, 0, 1.5, h};
Point(3) = {11, 0, 8, h};
Point(4) = {12.5, 0, 20, h};
Point(5) = {17, 0, 34, h};
Point(6) = {23, 0, 48, h};
Point(7) = {25, 0, 58, h};
Point(8) = {21, 0, 68, h};
Point(9) = {11, 0, 74, h};
Point(10) = {0, 0, 75, h};
Spline(1) = {1:10};
Extrude {{0, 0, 1}, {0, 0, 0}, 2 * Pi} { Curve{1}; }
Dilate {{0, 0, 0}, {0.7, 1, 1}} { Surface{:}; }
Rotate {{0, 1, 0}, {0, 0, 0}, Pi / 2} { Surface{:}; }
Translate {-50, 0, 52.5} { Surface{:}; }
Mesh.CharacteristicLengthMax = h;
Mesh.CharacteristicLengthMin = 0.5 * h;
Mesh.Algorithm = 6;
