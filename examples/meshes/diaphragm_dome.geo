// A diaphragm-like dome for examples/liver_ligament.yaml, in millimetres: the cap of a sphere of
// radius 160 mm centred at (20, 0, -90), apex at z = 70 over the liver's right lobe, cut by a
// vertical cylinder of radius 113 mm (the rim, at z = 23, is fixed in the scene). Triangles of
// 28 mm, 16 mm within 40 mm of the apex where the ligament holds it (coarse: a shell triangle's
// Hessian costs about 0.3 ms, by nested automatic differentiation). Regenerate with
// scripts/mesh_liver.sh.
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
Field[1].VIn = 16;
Field[1].VOut = 28;
Background Field = 1;
Mesh.CharacteristicLengthFromPoints = 0;
Mesh.CharacteristicLengthFromCurvature = 0;
Mesh.CharacteristicLengthExtendFromBoundary = 0;

Physical Surface("diaphragm") = {dome[]};
Mesh.MshFileVersion = 2.2;
