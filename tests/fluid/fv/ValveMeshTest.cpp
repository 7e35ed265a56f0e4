// The parametric valve geometries of the case folders (cases/sjm27_2d, cases/sjm27_3d,
// cases/tilting_disc_2d), meshed at the coarse level through fsi-mesh at both stops and one angle
// between: patches, a valid mesh (the Mesh constructor rejects inverted cells and faces in no
// patch), cells across the closed gaps, cell counts, and leaflet areas against the geometry.

#include "FvTestMeshes.hpp"

#include "fluid/fv/Mesh.hpp"
#include "fluid/fv/MeshInput.hpp"
#include "fluid/fv/motion/MeshMotion.hpp"
#include "common/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <set>
#include <string>
#include <vector>

using namespace fsi::fluid::fv;

namespace {

const double degree = M_PI / 180.0;

/// Runs fsi-mesh on a case geometry with the given --set options; returns the mesh it wrote.
Mesh meshCase(const std::string& geo, const std::vector<std::string>& settings, const std::string& tag,
              double& seconds) {
  const auto dir = test::scratchDir("valve_mesh");
  const auto out = dir / (tag + ".fsimesh");
  std::string command = std::string(FSI_MESH_TOOL);
  for (const auto& s : settings) command += " --set " + s;
  command += " " + (std::filesystem::path(FSI_FV_CASES_DIR) / geo).string() + " " + out.string() + " > " +
             (dir / (tag + ".log")).string() + " 2>&1";
  const auto start = std::chrono::steady_clock::now();
  const int rc = std::system(command.c_str());
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(rc, 0) << command;
  return buildMesh(readMeshInput(out));
}

/// Nodes of the faces of a patch.
std::set<int> patchNodes(const Mesh& m, const std::string& name) {
  const int p = m.findPatch(name);
  EXPECT_GE(p, 0) << "no patch " << name;
  std::set<int> nodes;
  if (p < 0) return nodes;
  for (int f = m.patches()[p].start; f < m.patches()[p].end(); ++f)
    for (int n : m.faceNodes()[f]) nodes.insert(n);
  return nodes;
}

/// Area of a patch [m^2].
double patchArea(const Mesh& m, const std::string& name) {
  const int p = m.findPatch(name);
  double area = 0.0;
  if (p >= 0)
    for (int f = m.patches()[p].start; f < m.patches()[p].end(); ++f) area += m.faceAreaMag(f);
  return area;
}

/// Faces of patch a that face patch b across a gap narrower than `width` (the nearest node of b
/// lies within `width`, less than 60 deg off the face normal), and how many of their cells also
/// touch b: there the gap is crossed by a single cell. `planar`: distances in the x-y plane (the
/// side faces of a one-cell slab span its thickness).
struct GapCrossing {
  int faces = 0;  ///< faces of a facing b across the gap
  int single = 0; ///< of those, faces whose cell touches b
};
GapCrossing cellsSpanningGap(const Mesh& m, const std::string& a, const std::string& b, double width,
                             bool planar) {
  GapCrossing result;
  const int pa = m.findPatch(a);
  const std::set<int> nb = patchNodes(m, b);
  EXPECT_GE(pa, 0) << "no patch " << a;
  if (pa < 0) return result;
  for (int f = m.patches()[pa].start; f < m.patches()[pa].end(); ++f) {
    const Vec3 plane = planar ? Vec3(1, 1, 0) : Vec3(1, 1, 1);
    const Vec3 c = m.faceCentres()[f].cwiseProduct(plane);
    const Vec3 inward = -m.faceAreas()[f].cwiseProduct(plane).normalized(); // into the fluid
    double best = width;
    Vec3 across = Vec3::Zero();
    for (int n : nb) {
      const Vec3 d = m.points()[n].cwiseProduct(plane) - c;
      if (d.norm() < best) best = d.norm(), across = d;
    }
    if (best >= width || across.normalized().dot(inward) < 0.5) continue;
    ++result.faces;
    bool touches = false;
    for (int n : m.cellNodes()[m.owner()[f]]) touches = touches || nb.count(n) > 0;
    result.single += touches;
  }
  return result;
}

/// Expects faces of a facing b across the gap and none of them crossed by a single cell.
void expectResolvedGap(const Mesh& m, const std::string& a, const std::string& b, double width,
                       bool planar = true) {
  const GapCrossing g = cellsSpanningGap(m, a, b, width, planar);
  EXPECT_GT(g.faces, 0) << a << " has no face facing " << b << " closer than " << width << " m";
  EXPECT_EQ(g.single, 0) << g.single << " of the " << g.faces << " faces of " << a << " facing " << b
                         << " have a single cell across";
}

/// Smallest distance between a node of patch a and a node of patch b [m].
double nodeDistance(const Mesh& m, const std::string& a, const std::string& b) {
  const std::set<int> na = patchNodes(m, a), nb = patchNodes(m, b);
  double best = std::numeric_limits<double>::max();
  for (int i : na)
    for (int j : nb) best = std::min(best, (m.points()[i] - m.points()[j]).norm());
  return best;
}

void expectPatches(const Mesh& m, std::vector<std::string> expected) {
  std::vector<std::string> names;
  for (const auto& p : m.patches()) {
    names.push_back(p.name);
    EXPECT_GT(p.size, 0) << p.name;
  }
  std::sort(names.begin(), names.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(names, expected);
}

void report(const Mesh& m, const std::string& what, double seconds) {
  const auto& q = m.quality();
  std::printf("%s: %d cells, %.2f s, max non-orthogonality %.1f deg (mean %.1f), max skewness %.2f, "
              "min volume %.3g m^3\n",
              what.c_str(), m.nCells(), seconds, q.maxNonOrthogonality, m.meanNonOrthogonality(), q.maxSkewness,
              q.minVolume);
}

// Defaults of cases/sjm27_2d/valve2d.geo (README.md): housing 23.5 mm, gap 0.07 mm, clearance
// 0.15 mm, leaflet thickness 0.95 mm, closed at 24 deg, slab 1 mm.
constexpr double kGap = 0.07e-3, kClearance = 0.15e-3, kRadius = 11.75e-3, kThickness = 0.95e-3, kSlab = 1e-3;

} // namespace

TEST(FvValveMesh, Bileaflet2DAtStopsAndBetween) {
  // leaflet section: two faces of the chord (R - clearance - g/2) / cos 24 deg and two ends cut
  // parallel to the axis, t / cos 24 deg long; its patch is that perimeter times the slab
  const double cs = std::cos(24 * degree);
  const double leafletArea = (2 * (kRadius - kClearance - kGap / 2) / cs + 2 * kThickness / cs) * kSlab;
  for (const double angle : {24.0, 54.0, 84.0}) {
    const std::string a = std::to_string(angle);
    double seconds = 0.0;
    const Mesh m = meshCase("sjm27_2d/valve2d.geo",
                            {"mesh_level=0", "angle_left_deg=" + a, "angle_right_deg=" + a},
                            "sjm27_2d_" + std::to_string(int(angle)), seconds);
    report(m, "sjm27_2d coarse at " + a + " deg", seconds);
    expectPatches(m, {"back", "front", "inlet", "leaflet_left", "leaflet_right", "outlet", "walls"});
    EXPECT_GT(m.nCells(), 4000);   // measured 4967 (84 deg) to 7395 (24 deg)
    EXPECT_LT(m.nCells(), 10000);
    EXPECT_GT(m.quality().minVolume, 0.0);
    EXPECT_LT(m.quality().maxNonOrthogonality, 60.0);
    EXPECT_LT(seconds, 20.0);  // about 1 s on an idle machine
    EXPECT_NEAR(patchArea(m, "leaflet_left"), leafletArea, 1e-9 * leafletArea);
    EXPECT_NEAR(patchArea(m, "leaflet_right"), leafletArea, 1e-9 * leafletArea);
    if (angle == 24.0) {
      // closed: the central edges face each other across the 0.07 mm slot, the rims the housing
      // across the clearance; at least two cells across both
      const double d = nodeDistance(m, "leaflet_left", "leaflet_right");
      EXPECT_GE(d, kGap * (1 - 1e-6));
      EXPECT_LT(d, 1.25 * kGap);
      expectResolvedGap(m, "leaflet_left", "leaflet_right", 1.5 * kGap);
      expectResolvedGap(m, "leaflet_right", "leaflet_left", 1.5 * kGap);
      expectResolvedGap(m, "leaflet_left", "walls", 1.5 * kClearance);
      expectResolvedGap(m, "leaflet_right", "walls", 1.5 * kClearance);
    } else {
      EXPECT_GT(nodeDistance(m, "leaflet_left", "leaflet_right"), 0.5e-3);
    }
  }
}

TEST(FvValveMesh, Bileaflet2DAsymmetricAngles) {
  // one leaflet at the closed stop, the other just off it: the gap is wider than 0.07 mm but
  // still resolved
  double seconds = 0.0;
  const Mesh m = meshCase("sjm27_2d/valve2d.geo", {"mesh_level=0", "angle_left_deg=24", "angle_right_deg=26"},
                          "sjm27_2d_24_26", seconds);
  report(m, "sjm27_2d coarse at 24/26 deg", seconds);
  EXPECT_GT(nodeDistance(m, "leaflet_left", "leaflet_right"), kGap);
  expectResolvedGap(m, "leaflet_left", "leaflet_right", 3 * kGap);
  expectResolvedGap(m, "leaflet_right", "leaflet_left", 3 * kGap);
}

TEST(FvValveMesh, TiltingDisc2DAtStopsAndBetween) {
  // disc section: 25 mm x 0.8 mm rectangle; closed in the orifice plane, 0.1 mm from the housing
  const double discArea = 2 * (25e-3 + 0.8e-3) * kSlab;
  for (const double angle : {0.0, 35.0, 70.0}) {
    const std::string a = std::to_string(angle);
    double seconds = 0.0;
    const Mesh m = meshCase("tilting_disc_2d/disc2d.geo", {"mesh_level=0", "angle_disc_deg=" + a},
                            "disc2d_" + std::to_string(int(angle)), seconds);
    report(m, "tilting_disc_2d coarse at " + a + " deg", seconds);
    expectPatches(m, {"back", "disc", "front", "inlet", "outlet", "walls"});
    EXPECT_GT(m.nCells(), 3800);   // measured 4732 (35 deg) to 5923 (0 deg)
    EXPECT_LT(m.nCells(), 8000);
    EXPECT_LT(m.quality().maxNonOrthogonality, 60.0);
    EXPECT_LT(seconds, 20.0);  // about 1 s on an idle machine
    EXPECT_NEAR(patchArea(m, "disc"), discArea, 1e-9 * discArea);
    if (angle == 0.0) {
      const double d = nodeDistance(m, "disc", "walls");
      EXPECT_GE(d, 0.1e-3 * (1 - 1e-6));
      EXPECT_LT(d, 1.25 * 0.1e-3);
      expectResolvedGap(m, "disc", "walls", 1.5 * 0.1e-3);
    }
  }
}

TEST(FvValveMesh, Bileaflet3DAtStopsAndBetween) {
  double closedVolume = 0.0, closedArea = 0.0;
  for (const double angle : {24.0, 25.5, 54.0, 84.0}) {
    const std::string a = std::to_string(angle);
    double seconds = 0.0;
    const Mesh m = meshCase("sjm27_3d/valve3d.geo", {"mesh_level=0", "angle_left_deg=" + a, "angle_right_deg=" + a},
                            "sjm27_3d_" + std::to_string(int(10 * angle)), seconds);
    report(m, "sjm27_3d coarse at " + a + " deg", seconds);
    expectPatches(m, {"inlet", "leaflet_left", "leaflet_right", "outlet", "walls"});
    EXPECT_GT(m.nCells(), 55000);  // measured 70k (54 deg) to 85844 (24 deg); 25.5 deg: 67k
    EXPECT_LT(m.nCells(), 110000);
    EXPECT_GT(m.quality().minVolume, 0.0);
    EXPECT_LT(m.quality().maxNonOrthogonality, 78.0); // measured 71.7 to 75.5 deg
    EXPECT_LT(seconds, 90.0);  // 5-6 s on an idle machine
    int prisms = 0;
    for (auto s : m.cellShapes()) prisms += s == CellShape::Prism;
    EXPECT_GT(prisms, 1500) << "the ducts are extruded prism layers"; // measured 2169 to 2341
    // the leaflets are the same solids at every angle, inside the housing at every angle: the
    // fluid volume and the leaflet areas do not change (beyond the faceting of curved faces)
    const double left = patchArea(m, "leaflet_left"), right = patchArea(m, "leaflet_right");
    std::printf("  leaflet areas %.6g / %.6g m^2, leaflet to wall %.4g / %.4g m, single cells across the slot %d\n", left,
                right, nodeDistance(m, "leaflet_left", "walls"), nodeDistance(m, "leaflet_right", "walls"),
                cellsSpanningGap(m, "leaflet_left", "leaflet_right", 1.5 * kGap, false).single);
    EXPECT_NEAR(left, right, 2e-3 * left);
    if (angle == 24.0) {
      closedVolume = m.quality().totalVolume;
      closedArea = left;
      // closed: the 0.07 mm slot between the central edges is a block with two cells across
      EXPECT_NEAR(nodeDistance(m, "leaflet_left", "leaflet_right"), kGap, 1e-3 * kGap);
      expectResolvedGap(m, "leaflet_left", "leaflet_right", 1.5 * kGap, false);
      expectResolvedGap(m, "leaflet_right", "leaflet_left", 1.5 * kGap, false);
    } else {
      EXPECT_NEAR(m.quality().totalVolume, closedVolume, 1e-3 * closedVolume);
      EXPECT_NEAR(left, closedArea, 2e-3 * closedArea);
      if (angle == 25.5) {
        // near the closed stop the slot (0.09 mm downstream, 0.14 mm upstream) is still a block
        // of two cells across
        const double gap = nodeDistance(m, "leaflet_left", "leaflet_right");
        EXPECT_GT(gap, kGap);
        expectResolvedGap(m, "leaflet_left", "leaflet_right", 1.5 * gap, false);
        expectResolvedGap(m, "leaflet_right", "leaflet_left", 1.5 * gap, false);
      } else {
        EXPECT_GT(nodeDistance(m, "leaflet_left", "leaflet_right"), 0.5e-3);
      }
    }
  }
}

namespace {

struct MovedQuality {
  double minVolumeRatio = 1e300, maxNonOrthogonality = 0.0;
  bool inverted = false;
};

MovedQuality movedQuality(const Mesh& reference, const std::vector<Vec3>& points) {
  Mesh m = reference;
  m.setPoints(points);
  MovedQuality q;
  q.inverted = m.findInvertedCell() >= 0;
  for (int c = 0; c < m.nCells(); ++c)
    q.minVolumeRatio = std::min(q.minVolumeRatio, m.cellVolumes()[c] / reference.cellVolumes()[c]);
  q.maxNonOrthogonality = m.quality().maxNonOrthogonality;
  return q;
}

} // namespace

// The housing's nodes near the leaflets slide on it (mesh_slides_within 3 mm about the valve's
// axis): every wall node keeps its distance to the axis to round-off, those 3 mm or more from the
// leaflets stay, the near ones move, and the cells are no worse than with the walls held
// (measured, leaflets 40 -> 43 / 46 deg: min V/V0 0.696 / 0.357 against 0.581 / 0.160 held, max
// non-orthogonality 71.3 / 78.6 deg against 72.5 / 77.7).
TEST(FvValveMesh, HousingNodesSlideOnTheHousing) {
  double seconds = 0.0;
  const Mesh m = meshCase("sjm27_3d/valve3d.geo", {"mesh_level=0", "angle_left_deg=40", "angle_right_deg=40"},
                          "sjm27_3d_slide", seconds);
  std::vector<BodySpec> bodies(2);
  const auto setBody = [&](int b, const std::string& name, const HingeAxis& axis) {
    bodies[b].name = name;
    bodies[b].patch = "leaflet_" + name;
    bodies[b].axis = axis;
    bodies[b].meshAngle = 40.0 * degree;
  };
  setBody(0, "left", {Vec3(0, -2e-3, 0), Vec3::UnitZ()});
  setBody(1, "right", {Vec3(0, 2e-3, 0), -Vec3::UnitZ()});
  const double within = 3e-3;
  std::vector<PatchMotion> held(m.patches().size());
  for (int b = 0; b < 2; ++b) {
    PatchMotion& pm = held[m.findPatch(bodies[b].patch)];
    pm.constraint = NodeConstraint::Body;
    pm.body = b;
  }
  std::vector<PatchMotion> sliding = held;
  sliding[m.findPatch("walls")] = {NodeConstraint::Slide, -1, within, HingeAxis{Vec3::Zero(), Vec3::UnitX()}};
  MotionSpec spec;
  spec.method = "smoothing";
  const auto slide = makeMeshMotion(spec, m, bodies, sliding);
  const auto hold = makeMeshMotion(spec, m, bodies, held);
  std::set<int> leafletNodes = patchNodes(m, "leaflet_left");
  for (int v : patchNodes(m, "leaflet_right")) leafletNodes.insert(v);
  const auto distanceToLeaflets = [&](const Vec3& x) {
    double d = 1e300;
    for (int v : leafletNodes) d = std::min(d, (m.points()[v] - x).norm());
    return d;
  };
  const auto radius = [](const Vec3& x) { return std::hypot(x.y(), x.z()); };
  for (const double a : {43.0, 46.0}) {
    const std::vector<Vec3> moved = slide->points({a * degree, a * degree});
    double offSurface = 0.0, farMoved = 0.0, nearMoved = 0.0;
    for (int v : patchNodes(m, "walls")) {
      const Vec3& x = m.points()[v];
      offSurface = std::max(offSurface, std::abs(radius(moved[v]) - radius(x)));
      double& worst = distanceToLeaflets(x) < within ? nearMoved : farMoved;
      worst = std::max(worst, (moved[v] - x).norm());
    }
    const MovedQuality s = movedQuality(m, moved), h = movedQuality(m, hold->points({a * degree, a * degree}));
    std::printf("leaflets 40 -> %.0f deg: housing sliding within 3 mm: min V/V0 %.3f, max non-orthogonality %.1f deg, "
                "wall nodes moved up to %.3f mm, off the housing %.2g m; held: %.3f, %.1f deg\n",
                a, s.minVolumeRatio, s.maxNonOrthogonality, 1e3 * nearMoved, offSurface, h.minVolumeRatio,
                h.maxNonOrthogonality);
    EXPECT_LT(offSurface, 1e-15) << a;
    EXPECT_EQ(farMoved, 0.0) << a;
    EXPECT_GT(nearMoved, 1e-5) << a;
    EXPECT_FALSE(s.inverted) << a;
    EXPECT_GE(s.minVolumeRatio, h.minVolumeRatio) << a;
    EXPECT_LE(s.maxNonOrthogonality, h.maxNonOrthogonality + 1.5) << a;
  }
  // a wall that is not a surface of revolution about the axis given is refused, naming the patch
  sliding[m.findPatch("walls")].revolution = HingeAxis{Vec3::Zero(), Vec3::UnitY()};
  try {
    makeMeshMotion(spec, m, bodies, sliding);
    FAIL() << "no error";
  } catch (const fsi::Error& e) {
    EXPECT_NE(std::string(e.what()).find("[fluid.patches.walls] mesh_slide_axis: the wall is not a surface of revolution"),
              std::string::npos)
        << e.what();
  }
}
