// Tetrahedral pipe, radius 0.5 m, length 1 m along x, mesh size R/6.
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 1, 0, 0, 0.5};
Mesh.MeshSizeMin = 0.0833;
Mesh.MeshSizeMax = 0.0833;
e = 1e-6;
Physical Surface("inlet") = Surface In BoundingBox{-e, -1, -1, e, 1, 1};
Physical Surface("outlet") = Surface In BoundingBox{1 - e, -1, -1, 1 + e, 1, 1};
Physical Surface("wall") = {1}; // lateral surface of the OpenCASCADE cylinder
Physical Volume("fluid") = {1};
