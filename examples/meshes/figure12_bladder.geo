// Figure 12: a bladder-like hollow organ, a flattened sphere (mm): semi-axes 40 (x), 35 (y) and
// 25 (z) about the origin, under the uterus (figure12_uterus.geo): a half ellipse in the x-z
// plane revolved about z, then scaled along y. Mesh: scripts/mesh_figure12.sh.
SetFactory("OpenCASCADE");
h = 16;  // target edge length (mm)
n = 12;  // profile points
Point(1) = {0, 0, -25, h};
For k In {1:n - 1}
  t = -Pi / 2 + k * Pi / n;
  Point(k + 1) = {40 * Cos(t), 0, 25 * Sin(t), h};
EndFor
Point(n + 1) = {0, 0, 25, h};
Spline(1) = {1:n + 1};
Extrude {{0, 0, 1}, {0, 0, 0}, 2 * Pi} { Curve{1}; }
Dilate {{0, 0, 0}, {1, 35 / 40, 1}} { Surface{:}; }
Mesh.CharacteristicLengthMax = h;
Mesh.CharacteristicLengthMin = 0.5 * h;
Mesh.Algorithm = 6;
