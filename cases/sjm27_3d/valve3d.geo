// 27 mm St. Jude Medical Hemodynamic Plus bileaflet valve in the aortic position: the study's
// 3-D model. Housing, two flat leaflets on their hinge axes (the hinges are represented by the
// stops only), ventricular and aortic ducts, sinuses of Valsalva as a surface of revolution.
// Frame and parameters as ../sjm27_2d/valve2d.geo (x valve axis, flow +x; hinge axes parallel to
// z at (x, y) = (0, +-hinge_offset)); defaults and sources: README.md. Tetrahedra from 5 mm
// upstream of the housing to the sinotubular junction, prisms (extruded layers) in the ducts;
// with the leaflets at or near the closed stop the slot between them (0.07 mm when closed) is a
// structured block of tetrahedra with gap_cells cells across.
SetFactory("OpenCASCADE");
DefineConstant[
  angle_left_deg = {24, Name "angle_left_deg"},
  angle_right_deg = {24, Name "angle_right_deg"},
  angle_closed_deg = {24, Name "angle_closed_deg"},
  angle_open_deg = {84, Name "angle_open_deg"},
  housing_diameter = {23.5e-3, Name "housing_diameter"},
  housing_thickness = {1.75e-3, Name "housing_thickness"},
  housing_height = {7.0e-3, Name "housing_height"},
  hinge_axial = {1.5e-3, Name "hinge_axial"},
  hinge_offset = {2.0e-3, Name "hinge_offset"},
  leaflet_thickness = {0.95e-3, Name "leaflet_thickness"},
  leaflet_gap = {0.07e-3, Name "leaflet_gap"},
  leaflet_clearance = {0.15e-3, Name "leaflet_clearance"},
  leaflet_end_clearance = {0.12e-3, Name "leaflet_end_clearance"}, // flat ends inside the open corners' span [m]
  leaflet_chord = {0, Name "leaflet_chord"},
  ventricular_length = {10e-3, Name "ventricular_length"},
  sinus_diameter_ratio = {1.41, Name "sinus_diameter_ratio"},
  sinus_height_ratio = {1.69, Name "sinus_height_ratio"},
  aorta_diameter_ratio = {1.25, Name "aorta_diameter_ratio"},
  aortic_length = {20e-3, Name "aortic_length"},
  mesh_level = {1, Name "mesh_level"},               // 0 coarse (tests), 1 reference, 2 fine
  mesh_size_far = {1.3e-3, Name "mesh_size_far"},    // reference sizes, halved per level
  mesh_size_duct = {2.0e-3, Name "mesh_size_duct"},
  mesh_size_leaflet = {0.35e-3, Name "mesh_size_leaflet"},
  mesh_size_edge = {0.18e-3, Name "mesh_size_edge"}, // central edges and rims
  gap_cells = {2, Name "gap_cells"},                 // cells across the slot between the leaflets
  slot_aspect = {3, Name "slot_aspect"},             // slot block cells: length / width
  slot_block_width = {0.2e-3, Name "slot_block_width"} // the slot is a block while narrower [m]
];
If (mesh_level != 0 && mesh_level != 1 && mesh_level != 2)
  Error("valve3d.geo: mesh_level = %g; accepted: 0 (coarse), 1 (reference), 2 (fine)", mesh_level);
  Abort;
EndIf
angles[] = {angle_left_deg, angle_right_deg};
For k In {0 : 1}
  If (angles[k] < angle_closed_deg - 1e-9 || angles[k] > angle_open_deg + 1e-9)
    Error("valve3d.geo: leaflet angle %g deg outside the stops [%g, %g]", angles[k], angle_closed_deg, angle_open_deg);
    Abort;
  EndIf
EndFor
f = 2^(1 - mesh_level);
hFar = mesh_size_far * f; hDuct = mesh_size_duct * f; hLeaf = mesh_size_leaflet * f; hEdge = mesh_size_edge * f;
R = housing_diameter / 2;
Rd = R + housing_thickness;
Rs = sinus_diameter_ratio * Rd;
Ra = aorta_diameter_ratio * Rd;
Hs = sinus_height_ratio * Rd;
t = leaflet_thickness;
g = leaflet_gap;
yh = hinge_offset;
thc = angle_closed_deg * Pi / 180;
tho = angle_open_deg * Pi / 180;
If (leaflet_chord > 0)
  clearance = R - g / 2 - leaflet_chord * Cos(thc);
Else
  clearance = leaflet_clearance;
EndIf
If (clearance < 0.02e-3)
  Error("valve3d.geo: the leaflet chord leaves %g m between the closed leaflet and the housing (at least 2e-5 m needed)", clearance);
  Abort;
EndIf
Rc = R - clearance;
xhs = -hinge_axial;
xhe = housing_height - hinge_axial;
xin = xhs - ventricular_length;
x1 = xhs - 5e-3;                                  // ventricular duct | valve region
xstj = xhe + Hs;                                  // valve region | aortic duct
xout = xstj + aortic_length;
big = 4 * Rs;

// Valve region: the profile r(x) from x1 to the sinotubular junction revolved about the x axis
// (sinus profile of ../sjm27_2d/duct2d.geo).
ns = 12;
p = newp;
Point(p) = {x1, 0, 0}; Point(p + 1) = {x1, Rd, 0}; Point(p + 2) = {xhs, Rd, 0}; Point(p + 3) = {xhs, R, 0};
Point(p + 4) = {xhe, R, 0}; Point(p + 5) = {xhe, Rd, 0};
top[] = {p + 5};
For i In {1 : ns - 1}
  u = i / ns;
  r = Rd + (Ra - Rd) * (3 * u^2 - 2 * u^3) + (Rs - (Rd + Ra) / 2) * Sin(Pi * u)^2;
  q = newp; Point(q) = {xhe + u * Hs, r, 0}; top[] += q;
EndFor
q = newp; Point(q) = {xstj, Ra, 0}; top[] += q;
q = newp; Point(q) = {xstj, 0, 0}; pAxis = q;
c = newc;
Line(c) = {p, p + 1}; Line(c + 1) = {p + 1, p + 2}; Line(c + 2) = {p + 2, p + 3}; Line(c + 3) = {p + 3, p + 4};
Line(c + 4) = {p + 4, p + 5}; Spline(c + 5) = {top[]}; Line(c + 6) = {top[ns], pAxis}; Line(c + 7) = {pAxis, p};
Curve Loop(1) = {c : c + 7};
Plane Surface(1) = {1};
rev[] = Extrude {{1, 0, 0}, {0, 0, 0}, 2 * Pi} { Surface{1}; };
domain = rev[1];

// Leaflets. The right one (y > 0) is built at the closed stop: the plate of thickness t on the
// hinge axis (0, yh), cut at y = g/2 (the central edge) and fitted to the cylinder of radius
// R - clearance both closed and open (the rim, and the corners by the central edge that would
// touch the housing on opening); the left one is its mirror image. Then each is turned to its
// angle: opening turns the right leaflet about -z, the left about +z.
sMin = (g / 2 - yh - t) / Cos(thc); sMax = (Rc - yh + t) / Cos(thc);
Box(10) = {-t / 2, yh + sMin, -big, t, sMax - sMin, 2 * big};
Rotate {{0, 0, 1}, {0, yh, 0}, -thc} { Volume{10}; }
Box(11) = {-big, g / 2, -big, 2 * big, big, 2 * big};
Cylinder(12) = {-big, 0, 0, 2 * big, 0, 0, Rc};
Cylinder(13) = {-big, 0, 0, 2 * big, 0, 0, Rc};
Rotate {{0, 0, 1}, {0, yh, 0}, tho - thc} { Volume{13}; }
BooleanIntersection(14) = { Volume{10}; Delete; }{ Volume{11}; Delete; };
BooleanIntersection(15) = { Volume{14}; Delete; }{ Volume{12}; Delete; };
BooleanIntersection(17) = { Volume{15}; Delete; }{ Volume{13}; Delete; };
// flat ends |z| <= zEnd: the central faces end on them, short of the open-stop cut
snc = Sin(thc); csc = Cos(thc);
yo = yh + (g / 2 - yh - t / 2 * snc) / csc * Cos(tho) + t / 2 * Sin(tho);  // largest |y| of the central face when open
zEnd = Sqrt(Rc^2 - yo^2) - leaflet_end_clearance;
Box(18) = {-big, -big, -zEnd, 2 * big, 2 * big, 2 * zEnd};
BooleanIntersection(16) = { Volume{17}; Delete; }{ Volume{18}; Delete; };
leafL[] = Symmetry {0, 1, 0, 0} { Duplicata { Volume{16}; } };
Rotate {{0, 0, 1}, {0, -yh, 0}, angle_left_deg * Pi / 180 - thc} { Volume{leafL[0]}; }
Rotate {{0, 0, 1}, {0, yh, 0}, -(angle_right_deg * Pi / 180 - thc)} { Volume{16}; }
fluid[] = BooleanDifference { Volume{domain}; Delete; }{ Volume{leafL[0], 16}; Delete; };
If (#fluid[] != 1)
  Error("valve3d.geo: the fluid region around the leaflets is not one volume (%g pieces)", #fluid[]);
  Abort;
EndIf

// The slot between the central faces: its cross-section is the quadrilateral of their corners
// (parallel to z, so the slot is that quadrilateral extruded over |z| <= zEnd). While it is
// narrower than gap_cells edge cells and slot_block_width, and both its openings narrower than
// 2.5 slot_block_width (the leaflets at or near the closed stop), it is a structured block of tetrahedra with gap_cells cells across and cells slot_aspect
// times as long along it; while it is only narrower than gap_cells edge cells, the cells on the
// central faces are (its width) / gap_cells, growing away from them.
sn = Sin(thc); cs = Cos(thc);
sc0 = (g / 2 - yh - t / 2 * sn) / cs; sc1 = (g / 2 - yh + t / 2 * sn) / cs;
cx[] = {}; cy[] = {};
For side In {0 : 1}
  th = (side == 0 ? angle_left_deg : angle_right_deg) * Pi / 180;
  sgn = 2 * side - 1;
  For k In {0 : 1}
    sk = (k == 0 ? sc0 : sc1); nk = (k == 0 ? -t / 2 : t / 2);
    cx[2 * side + k] = sk * Sin(th) + nk * Cos(th);
    cy[2 * side + k] = sgn * (yh + sk * Cos(th) - nk * Sin(th));
  EndFor
EndFor
// Lower bound of the gap: the y distance between the two central faces' corners; the slot's
// width at its openings: the distances between their upstream and their downstream corners.
gapNow = (cy[2] < cy[3] ? cy[2] : cy[3]) - (cy[0] > cy[1] ? cy[0] : cy[1]);
wIn = Sqrt((cx[2] - cx[0])^2 + (cy[2] - cy[0])^2); wOut = Sqrt((cx[3] - cx[1])^2 + (cy[3] - cy[1])^2);
closedBoth = (Fabs(angle_left_deg - angle_closed_deg) < 1e-9 && Fabs(angle_right_deg - angle_closed_deg) < 1e-9);
slotBlock = closedBoth || (gapNow < gap_cells * hEdge && gapNow < slot_block_width &&
                           (wIn > wOut ? wIn : wOut) < 2.5 * slot_block_width);
zSlot = zEnd;                                      // the block runs between the flat ends
e = 2e-6;
If (slotBlock)
  // corners: left upstream, left downstream, right downstream, right upstream
  hSlot = slot_aspect * (wIn + wOut) / 2 / gap_cells;
  hSlot = hSlot < hEdge ? hSlot : hEdge;
  q0 = newp;
  Point(q0) = {cx[0], cy[0], -zSlot}; Point(q0 + 1) = {cx[1], cy[1], -zSlot};
  Point(q0 + 2) = {cx[3], cy[3], -zSlot}; Point(q0 + 3) = {cx[2], cy[2], -zSlot};
  l0 = newc;
  Line(l0) = {q0, q0 + 1}; Line(l0 + 1) = {q0 + 1, q0 + 2}; Line(l0 + 2) = {q0 + 2, q0 + 3}; Line(l0 + 3) = {q0 + 3, q0};
  ll = newll; Curve Loop(ll) = {l0 : l0 + 3};
  sq = news; Plane Surface(sq) = {ll};
  blk[] = Extrude {0, 0, 2 * zSlot} { Surface{sq}; };
  parts[] = BooleanFragments { Volume{fluid[0]}; Delete; }{ Volume{blk[1]}; Delete; };
  slab = -1; fluid[] = {};
  For k In {0 : #parts[] - 1}
    bb[] = BoundingBox Volume{parts[k]};
    If (bb[4] - bb[1] < R / 2)
      slab = parts[k];
    Else
      fluid[] += parts[k];
    EndIf
  EndFor
  If (slab < 0 || #fluid[] != 1)
    Error("valve3d.geo: the slot between the leaflets could not be made a block (%g pieces)", #parts[]);
    Abort;
  EndIf
  nGap = gap_cells + 1;
  nDepth = Ceil(t / cs / hSlot) + 1;
  nSpan = Ceil(2 * zSlot / hSlot) + 1;
  // curves: across the slot (they reach both sides of y = 0), along z, or along a central face
  slabCurves[] = Boundary { Surface{ Boundary { Volume{slab}; } }; };
  For k In {0 : #slabCurves[] - 1}
    cb[] = BoundingBox Curve{Abs(slabCurves[k])};
    If (cb[1] < 0 && cb[4] > 0)
      Transfinite Curve{Abs(slabCurves[k])} = nGap;
    ElseIf (cb[5] - cb[2] > zSlot)
      Transfinite Curve{Abs(slabCurves[k])} = nSpan;
    Else
      Transfinite Curve{Abs(slabCurves[k])} = nDepth;
    EndIf
  EndFor
  // the tetrahedra of a transfinite volume follow fixed diagonals: the faces' triangles must
  // match them (gmsh does not check; fsi-mesh finds the faces left unmatched): the leaflet faces
  // (one side of y = 0) and the downstream opening "Left", the upstream opening and the ends "Right"
  xMid = (cx[0] + cx[1] + cx[2] + cx[3]) / 4;
  sfs[] = Boundary { Volume{slab}; };
  For k In {0 : #sfs[] - 1}
    fb[] = BoundingBox Surface{Abs(sfs[k])};
    If (fb[1] > 0 || fb[4] < 0 || (fb[5] - fb[2] > zSlot && fb[0] + fb[3] > 2 * xMid))
      Transfinite Surface{Abs(sfs[k])} Left;
    Else
      Transfinite Surface{Abs(sfs[k])} Right;
    EndIf
  EndFor
  Transfinite Volume{slab};
EndIf

// Ducts: prisms extruded from the valve region's end discs.
discIn[] = Surface In BoundingBox{x1 - e, -Rd - e, -Rd - e, x1 + e, Rd + e, Rd + e};
discOut[] = Surface In BoundingBox{xstj - e, -Ra - e, -Ra - e, xstj + e, Ra + e, Ra + e};
vent[] = Extrude {xin - x1, 0, 0} { Surface{discIn[0]}; Layers{Ceil((x1 - xin) / hDuct)}; Recombine; };
aorta[] = Extrude {xout - xstj, 0, 0} { Surface{discOut[0]}; Layers{Ceil((xout - xstj) / hDuct)}; Recombine; };

// Sizes: hEdge on the central edges and rims, hLeaf on the leaflet faces, growing to hFar
// (and to hDuct at the duct discs).
// Boundary faces: the walls are surfaces of revolution about the x axis (their bounding boxes
// reach both sides of it); every other face belongs to the leaflet on its side of y = 0.
vols[] = Volume{:};
bnd[] = CombinedBoundary { Volume{vols[]}; };
walls[] = {}; surfL[] = {}; surfR[] = {};
For k In {0 : #bnd[] - 1}
  sb[] = BoundingBox Surface{Abs(bnd[k])};
  If (sb[1] < -R / 2 && sb[4] > R / 2)
    walls[] += Abs(bnd[k]);
  ElseIf (sb[1] + sb[4] < 0)
    surfL[] += Abs(bnd[k]);
  Else
    surfR[] += Abs(bnd[k]);
  EndIf
EndFor
leafCurves[] = Abs(Boundary { Surface{surfL[], surfR[]}; });
grow = 0.3;                                       // size growth per unit distance
Field[1] = Distance; Field[1].SurfacesList = {surfL[], surfR[]}; Field[1].NumPointsPerCurve = 100;
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = hLeaf; Field[2].SizeMax = hFar;
Field[2].DistMin = hLeaf; Field[2].DistMax = hLeaf + (hFar - hLeaf) / grow;
Field[3] = Distance; Field[3].CurvesList = {leafCurves[]}; Field[3].NumPointsPerCurve = 400;
Field[4] = Threshold; Field[4].InField = 3; Field[4].SizeMin = hEdge; Field[4].SizeMax = hLeaf;
Field[4].StopAtDistMax = 1; Field[4].DistMin = hEdge; Field[4].DistMax = hEdge + (hLeaf - hEdge) / grow;
Field[5] = Box; Field[5].VIn = hDuct; Field[5].VOut = 1e22;
Field[5].XMin = xin - 1; Field[5].XMax = x1 + hDuct; Field[5].YMin = -1; Field[5].YMax = 1; Field[5].ZMin = -1; Field[5].ZMax = 1;
Field[6] = Box; Field[6].VIn = hDuct; Field[6].VOut = 1e22;
Field[6].XMin = xstj - hDuct; Field[6].XMax = xout + 1; Field[6].YMin = -1; Field[6].YMax = 1; Field[6].ZMin = -1; Field[6].ZMax = 1;
fields[] = {2, 4, 5, 6};
If (!slotBlock && gapNow < gap_cells * hEdge)
  hGap = gapNow / gap_cells;
  central[] = {};
  For side In {0 : 1}
    cxa = cx[2 * side]; cxb = cx[2 * side + 1]; cya = cy[2 * side]; cyb = cy[2 * side + 1];
    central[] += Surface In BoundingBox{(cxa < cxb ? cxa : cxb) - e, (cya < cyb ? cya : cyb) - e, -zEnd - e,
                                        (cxa > cxb ? cxa : cxb) + e, (cya > cyb ? cya : cyb) + e, zEnd + e};
  EndFor
  If (#central[] != 2)
    Error("valve3d.geo: central faces of the leaflets not found (%g)", #central[]);
    Abort;
  EndIf
  Field[10] = Distance; Field[10].SurfacesList = {central[]}; Field[10].NumPointsPerCurve = 100;
  Field[11] = Threshold; Field[11].InField = 10; Field[11].SizeMin = hGap; Field[11].SizeMax = hEdge;
  Field[11].StopAtDistMax = 1; Field[11].DistMin = gapNow; Field[11].DistMax = gapNow + (hEdge - hGap) / grow;
  fields[] += 11;
EndIf
Field[7] = Min; Field[7].FieldsList = {fields[]};
Background Field = 7;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;
Mesh.Algorithm3D = 1;                             // Delaunay
Mesh.Optimize = 1;

inlet[] = Surface In BoundingBox{xin - e, -Rd - e, -Rd - e, xin + e, Rd + e, Rd + e};
outlet[] = Surface In BoundingBox{xout - e, -Ra - e, -Ra - e, xout + e, Ra + e, Ra + e};
walls[] -= {inlet[], outlet[]};
Physical Surface("inlet") = {inlet[]};
Physical Surface("outlet") = {outlet[]};
Physical Surface("walls") = {walls[]};
Physical Surface("leaflet_left") = {surfL[]};
Physical Surface("leaflet_right") = {surfR[]};
Physical Volume("fluid") = {vols[]};
Printf("valve3d: clearance %g m, angles %g / %g deg, slot block %g, gap %g m, sizes far %g duct %g leaflet %g edge %g m",
       clearance, angle_left_deg, angle_right_deg, slotBlock, gapNow, hFar, hDuct, hLeaf, hEdge);
