// The liver of bench/scenes/liver_fine_interactive.yaml, in millimetres: the solid of
// examples/meshes/liver_organ.geo (two flattened ellipsoids, 195 mm wide) with elements about
// 0.63 times the size (7.6 mm on top of the right lobe, under the ligament, growing to 15.2 mm),
// so about four times as many tetrahedra (2,756 against 787). Regenerate with
// scripts/mesh_liver.sh --fine.
SetFactory("OpenCASCADE");

Sphere(1) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {75, 60, 40}} { Volume{1}; }          // right lobe, top at z = 40
Sphere(2) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {50, 35, 20}} { Volume{2}; }
Translate {70, 10, 8} { Volume{2}; }                      // left lobe, to x = 120
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };

// Element size: 7.6 mm within 30 mm of the top of the right lobe (x = 20, z = 38), under the
// ligament, growing to 15.2 mm at 70 mm from it.
Field[1] = Ball;
Field[1].XCenter = 20;
Field[1].YCenter = 0;
Field[1].ZCenter = 38;
Field[1].Radius = 30;
Field[1].Thickness = 40;
Field[1].VIn = 7.6;
Field[1].VOut = 15.2;
Background Field = 1;
Mesh.CharacteristicLengthFromPoints = 0;
Mesh.CharacteristicLengthFromCurvature = 0;
Mesh.CharacteristicLengthExtendFromBoundary = 0;

Physical Volume("liver") = {3};
Mesh.MshFileVersion = 2.2;
Mesh.Optimize = 1;
