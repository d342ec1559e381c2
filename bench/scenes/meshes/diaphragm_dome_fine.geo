// The diaphragm of bench/scenes/liver_fine_interactive.yaml, in millimetres: the dome of
// examples/meshes/diaphragm_dome.geo (a spherical cap of radius 160 mm, apex at z = 70, rim at
// z = 23) with triangles half the size (8 mm within 40 mm of the apex, 14 mm elsewhere), so about
// four times as many (853 against 226). Regenerate with scripts/mesh_liver.sh --fine.
SetFactory("OpenCASCADE");

Sphere(1) = {20, 0, -90, 160};
sphere[] = Boundary{ Volume{1}; };
Delete { Volume{1}; }
Cylinder(2) = {20, 0, 0, 0, 0, 100, 113};
dome[] = BooleanIntersection{ Surface{sphere[]}; Delete; }{ Volume{2}; Delete; };

Field[1] = Ball;
Field[1].XCenter = 20;
Field[1].YCenter = 0;
Field[1].ZCenter = 70;
Field[1].Radius = 40;
Field[1].Thickness = 40;
Field[1].VIn = 8;
Field[1].VOut = 14;
Background Field = 1;
Mesh.CharacteristicLengthFromPoints = 0;
Mesh.CharacteristicLengthFromCurvature = 0;
Mesh.CharacteristicLengthExtendFromBoundary = 0;

Physical Surface("diaphragm") = {dome[]};
Mesh.MshFileVersion = 2.2;
