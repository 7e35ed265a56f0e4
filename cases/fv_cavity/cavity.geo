// Lid-driven cavity: unit square, 40 x 40 hexahedra, one cell thick (2-D slab).
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 1, 1};
Transfinite Curve{:} = 41;
Transfinite Surface{1};
Recombine Surface{1};
out[] = Extrude {0, 0, 0.1} { Surface{1}; Layers{1}; Recombine; };
e = 1e-6;
Physical Surface("lid") = Surface In BoundingBox{-e, 1 - e, -e, 1 + e, 1 + e, 0.1 + e};
Physical Surface("walls") = Surface In BoundingBox{-e, -e, -e, e, 1 + e, 0.1 + e};
Physical Surface("walls") += Surface In BoundingBox{1 - e, -e, -e, 1 + e, 1 + e, 0.1 + e};
Physical Surface("walls") += Surface In BoundingBox{-e, -e, -e, 1 + e, e, 0.1 + e};
Physical Surface("sides") = Surface In BoundingBox{-e, -e, -e, 1 + e, 1 + e, e};
Physical Surface("sides") += Surface In BoundingBox{-e, -e, 0.1 - e, 1 + e, 1 + e, 0.1 + e};
Physical Volume("fluid") = {out[1]};
