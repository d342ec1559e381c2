// A liver-like solid organ for examples/liver_ligament.yaml, in millimetres: the union of two
// flattened ellipsoids, a large right lobe (150 x 120 x 80 mm) and a smaller left lobe
// overlapping it, 195 mm wide in all. The mesh is finer (12 mm) on top of the right lobe, under
// the ligament, and coarser (24 mm) elsewhere: the tissue shares the nodes it covers, whatever
// their density. Regenerate with scripts/mesh_liver.sh.
SetFactory("OpenCASCADE");

Sphere(1) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {75, 60, 40}} { Volume{1}; }          // right lobe, top at z = 40
Sphere(2) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {50, 35, 20}} { Volume{2}; }
Translate {70, 10, 8} { Volume{2}; }                      // left lobe, to x = 120
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };

// Element size: 12 mm within 30 mm of the top of the right lobe (x = 20, z = 38), under the
// ligament, growing to 24 mm at 70 mm from it.
Field[1] = Ball;
Field[1].XCenter = 20;
Field[1].YCenter = 0;
Field[1].ZCenter = 38;
Field[1].Radius = 30;
Field[1].Thickness = 40;
Field[1].VIn = 12;
Field[1].VOut = 24;
Background Field = 1;
Mesh.CharacteristicLengthFromPoints = 0;
Mesh.CharacteristicLengthFromCurvature = 0;
Mesh.CharacteristicLengthExtendFromBoundary = 0;

Physical Volume("liver") = {3};
Mesh.MshFileVersion = 2.2;
Mesh.Optimize = 1;
