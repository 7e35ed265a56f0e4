// A thin flat plate hinged at its upstream edge in a plane channel: a 2-D slab one prism layer
// thick (width = 0), or a 3-D duct of depth `span` in tetrahedra with a plate of width `width`
// across its middle (width > 0). The plate's angle `angle_deg` is measured from the y axis toward
// +x (0: across the channel, 90: along the flow); the hinge axis is the z axis through
// (hinge_x, hinge_y). Lengths in metres; set the parameters with gmsh -setnumber name value.
SetFactory("OpenCASCADE");
DefineConstant[
  angle_deg = {30, Name "angle_deg"},       // plate angle in the mesh [deg]
  chord = {8e-3, Name "chord"},             // plate chord [m]
  thickness = {0.4e-3, Name "thickness"},   // plate thickness [m]
  hinge_x = {0, Name "hinge_x"},            // hinge position [m]
  hinge_y = {0, Name "hinge_y"},
  upstream = {20e-3, Name "upstream"},      // channel length upstream of the hinge [m]
  downstream = {50e-3, Name "downstream"},  // channel length downstream of the hinge [m]
  height = {20e-3, Name "height"},          // channel height, centred on y = 0 [m]
  span = {1e-3, Name "span"},               // slab thickness, or duct depth in 3-D [m]
  width = {0, Name "width"},                // plate width in 3-D (0: 2-D slab) [m]
  h_plate = {0.25e-3, Name "h_plate"},      // cell size at the plate [m]
  h_far = {1.5e-3, Name "h_far"},           // cell size far from it [m]
  h_tip = {0, Name "h_tip"},                // cell size at the plate's tip, for a narrow gap there (0: h_plate) [m]
  grow = {8, Name "grow"},                  // h_far is reached grow * chord / 8 from the plate
  tip_zone = {0, Name "tip_zone"}           // h_tip grows to h_far over this distance (0: 20 h_plate) [m]
];
If (width <= 0)
  Rectangle(1) = {-upstream, -height / 2, 0, upstream + downstream, height};
  Rectangle(2) = {0, -thickness / 2, 0, chord, thickness};
  Rotate {{0, 0, 1}, {0, 0, 0}, Pi / 2 - angle_deg * Pi / 180} { Surface{2}; }
  Translate {hinge_x, hinge_y, 0} { Surface{2}; }
  BooleanDifference(3) = { Surface{1}; Delete; }{ Surface{2}; Delete; };
Else
  Box(1) = {-upstream, -height / 2, 0, upstream + downstream, height, span};
  Box(2) = {0, -thickness / 2, (span - width) / 2, chord, thickness, width};
  Rotate {{0, 0, 1}, {0, 0, 0}, Pi / 2 - angle_deg * Pi / 180} { Volume{2}; }
  Translate {hinge_x, hinge_y, 0} { Volume{2}; }
  BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
EndIf
// sizes: h_plate at the plate, growing to h_far over grow * chord / 8
Field[1] = Distance;
If (width <= 0)
  Field[1].CurvesList = {Abs(Boundary{ Surface{3}; })};
Else
  r = chord + thickness;
  e = 1e-3 * thickness;
  plate_faces[] = Surface In BoundingBox{hinge_x - r, hinge_y - r, (span - width) / 2 - e,
                                          hinge_x + r, hinge_y + r, (span + width) / 2 + e};
  Field[1].SurfacesList = {plate_faces[]};
EndIf
Field[1].NumPointsPerCurve = 200;
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = h_plate;
Field[2].SizeMax = h_far;
Field[2].DistMin = thickness;
Field[2].DistMax = grow * chord / 8;
// h_tip around the tip, growing to h_far over tip_zone
If (h_tip <= 0)
  h_tip = h_plate;
EndIf
If (tip_zone <= 0)
  tip_zone = 20 * h_plate;
EndIf
tip_x = hinge_x + chord * Sin(angle_deg * Pi / 180);
tip_y = hinge_y + chord * Cos(angle_deg * Pi / 180);
Field[3] = MathEval;
Field[3].F = Sprintf("Sqrt((x - %.17g)^2 + (y - %.17g)^2)", tip_x, tip_y);
Field[4] = Threshold;
Field[4].InField = 3;
Field[4].SizeMin = h_tip;
Field[4].SizeMax = h_far;
Field[4].DistMin = thickness;
Field[4].DistMax = thickness + tip_zone;
Field[5] = Min;
Field[5].FieldsList = {2, 4};
Background Field = 5;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.OptimizeThreshold = 0.5; // tetrahedra of a lower quality are optimised (gmsh's default 0.3)
If (width <= 0)
  Extrude {0, 0, span} { Surface{3}; Layers{1}; Recombine; }
EndIf
// 3-D: gmsh's default Delaunay mesher, which makes the same mesh from the same numbers (HXT does not)
e = 1e-3 * thickness;
Physical Surface("inlet") = Surface In BoundingBox{-upstream - e, -height / 2 - e, -e, -upstream + e, height / 2 + e, span + e};
Physical Surface("outlet") = Surface In BoundingBox{downstream - e, -height / 2 - e, -e, downstream + e, height / 2 + e, span + e};
Physical Surface("walls") = Surface In BoundingBox{-upstream - e, -height / 2 - e, -e, downstream + e, -height / 2 + e, span + e};
Physical Surface("walls") += Surface In BoundingBox{-upstream - e, height / 2 - e, -e, downstream + e, height / 2 + e, span + e};
Physical Surface("back") = Surface In BoundingBox{-upstream - e, -height / 2 - e, -e, downstream + e, height / 2 + e, e};
Physical Surface("front") = Surface In BoundingBox{-upstream - e, -height / 2 - e, span - e, downstream + e, height / 2 + e, span + e};
r = chord + thickness;
Physical Surface("plate") = Surface In BoundingBox{hinge_x - r, hinge_y - r, -e, hinge_x + r, hinge_y + r, span + e};
Physical Volume("fluid") = Volume{:};
