// Mesh motion on the hinged-plate slab (cases/fsi_hinged_plate): the same angles give the same
// mesh, slabs stay slabs, the cells at the plate turn rigidly, and the smoothing keeps every cell
// valid over the plate's range; the choice of the default method by its measured quality.
#include "FvTestMeshes.hpp"

#include "common/Error.hpp"
#include "fluid/fv/MeshLoader.hpp"
#include "fluid/fv/motion/MeshMotion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

using namespace fsi::fluid::fv;

namespace {

constexpr double degree = std::numbers::pi / 180.0;

struct Quality {
  int inverted = -1;
  double minVolumeRatio = 0.0; ///< smallest V / V_reference
  double maxNonOrthogonality = 0.0;
  double maxSkewness = 0.0;
  double bodyCellChange = 0.0; ///< largest |V / V_reference - 1| of the cells on the plate
};

class PlateMotion : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    mesh_ = new Mesh(loadMesh(test::makePlateMesh(test::scratchDir("plate_motion"), {{"angle_deg", 30.0}})));
  }
  static void TearDownTestSuite() { delete mesh_; }

  static BodySpec plate() {
    BodySpec b;
    b.name = "plate";
    b.patch = "plate";
    b.axis.direction = Vec3(0, 0, -1);
    b.meshAngle = 30.0 * degree;
    return b;
  }
  /// The slab's planes slide; the walls' nodes closer than `wallsSlideWithin` [m] to the plate too.
  static std::vector<PatchMotion> patchMotion(const Mesh& m, double wallsSlideWithin = 0.0) {
    std::vector<PatchMotion> pm(m.patches().size());
    for (std::size_t i = 0; i < pm.size(); ++i) {
      const std::string& n = m.patches()[i].name;
      if (n == "front" || n == "back") pm[i].constraint = NodeConstraint::Slide;
      if (n == "walls" && wallsSlideWithin > 0.0) {
        pm[i].constraint = NodeConstraint::Slide;
        pm[i].slideWithin = wallsSlideWithin;
      }
      if (n == "plate") {
        pm[i].constraint = NodeConstraint::Body;
        pm[i].body = 0;
      }
    }
    return pm;
  }
  static std::unique_ptr<MeshMotion> motion(const std::string& blend, double exponent, double wallsSlideWithin = 0.0) {
    MotionSpec spec;
    spec.method = "smoothing";
    spec.blend = blend;
    spec.diffusivityExponent = exponent;
    return makeMeshMotion(spec, *mesh_, {plate()}, patchMotion(*mesh_, wallsSlideWithin));
  }
  static Quality quality(const MeshMotion& motion, double angleDeg) {
    Mesh m = *mesh_;
    m.setPoints(motion.points({angleDeg * degree}));
    Quality q;
    q.inverted = m.findInvertedCell();
    q.minVolumeRatio = 1e300;
    for (int c = 0; c < m.nCells(); ++c) q.minVolumeRatio = std::min(q.minVolumeRatio, m.cellVolumes()[c] / mesh_->cellVolumes()[c]);
    q.maxNonOrthogonality = m.quality().maxNonOrthogonality;
    q.maxSkewness = m.quality().maxSkewness;
    const Patch& pa = m.patches()[m.findPatch("plate")];
    for (int f = pa.start; f < pa.end(); ++f) {
      const int c = m.owner()[f];
      q.bodyCellChange = std::max(q.bodyCellChange, std::abs(m.cellVolumes()[c] / mesh_->cellVolumes()[c] - 1.0));
    }
    return q;
  }
  static Mesh* mesh_;
};

Mesh* PlateMotion::mesh_ = nullptr;

} // namespace

TEST_F(PlateMotion, SameAnglesGiveTheSameMeshAndSlabsStaySlabs) {
  const auto m = motion("rotation", 2.0);
  const std::vector<Vec3> at45 = m->points({45.0 * degree});
  m->points({60.0 * degree});
  EXPECT_EQ(m->points({45.0 * degree}), at45);
  EXPECT_EQ(m->points({30.0 * degree}), mesh_->points()); // the mesh angle gives the reference mesh
  double offPlane = 0.0;
  for (std::size_t i = 0; i < at45.size(); ++i) offPlane = std::max(offPlane, std::abs(at45[i].z() - mesh_->points()[i].z()));
  EXPECT_LT(offPlane, 1e-18);
}

// Measured on this mesh (11k prisms, the plate at 30 deg, its tip 2.7 mm from the wall), plate at
// 15 / 60 / 80 deg: the default, rotation blend with exponent 2, keeps every cell valid (V / V0 >=
// 0.24 / 0.51 / 0.18, non-orthogonality <= 74 / 75 / 83 deg) and the cells on the plate rigid to
// 1.3 / 2.7 / 4.5 % of their volume. The displacement blend with exponent 2 has better global
// figures (0.27 / 0.62 / 0.32, 68 / 65 / 73 deg) but deforms the cells on the plate by 14 / 34 /
// 68 %, where the wall loads are taken; exponent 1 inverts cells at 80 deg (displacement) or lets
// the plate's cells change by 11 / 21 / 35 % (rotation); a uniform diffusivity inverts cells at
// every angle.
TEST_F(PlateMotion, DefaultSmoothingKeepsCellsValidOverTheRange) {
  for (const auto& [blend, exponent] : std::vector<std::pair<std::string, double>>{
           {"rotation", 2.0}, {"rotation", 1.0}, {"displacement", 2.0}, {"displacement", 1.0}, {"displacement", 0.0}}) {
    const auto m = motion(blend, exponent);
    for (double a : {15.0, 60.0, 80.0}) {
      const Quality q = quality(*m, a);
      std::printf("%-12s exponent %.0f, plate at %2.0f deg: %s, min V/V0 %.3f, max non-orthogonality %.1f deg, max "
                  "skewness %.2f, cells on the plate change volume by %.1e\n",
                  blend.c_str(), exponent, a, q.inverted >= 0 ? "INVERTED" : "valid", q.minVolumeRatio,
                  q.maxNonOrthogonality, q.maxSkewness, q.bodyCellChange);
    }
  }
  const MotionSpec defaults;
  const auto m = motion(defaults.blend, defaults.diffusivityExponent);
  for (double a : {15.0, 40.0, 60.0, 80.0}) {
    const Quality q = quality(*m, a);
    EXPECT_LT(q.inverted, 0) << a;
    EXPECT_GT(q.minVolumeRatio, a <= 60.0 ? 0.2 : 0.15) << a;
    EXPECT_LT(q.maxNonOrthogonality, a <= 60.0 ? 76.0 : 85.0) << a;
    EXPECT_LT(q.bodyCellChange, 0.05) << a; // the cells at the plate turn (nearly) rigidly
  }
}

TEST_F(PlateMotion, AnAxisThatLeavesTheSlabIsRefused) {
  MotionSpec spec;
  spec.method = "smoothing";
  BodySpec b = plate();
  b.axis.direction = Vec3(0, 1, 1).normalized();
  try {
    makeMeshMotion(spec, *mesh_, {b}, patchMotion(*mesh_));
    FAIL() << "no error";
  } catch (const fsi::Error& e) {
    EXPECT_NE(std::string(e.what()).find("[fluid.bodies.plate] axis_direction"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not normal to the plane of patch"), std::string::npos) << e.what();
  }
}

// Walls whose nodes slide near the plate (mesh_slides_within 6 mm; the tip is 3.1 mm from the top
// wall at 30 deg): the wall nodes stay on the walls and in the slab's planes, those 6 mm or more
// from the plate do not move, the near ones follow the plate along the wall (0.27 / 0.53 / 0.87 mm
// at 15 / 60 / 80 deg), and the cells are no worse than with the walls' nodes held (min V/V0
// 0.268 / 0.508 / 0.183 against 0.239 / 0.509 / 0.183).
TEST_F(PlateMotion, SlidingWallNodesStayOnTheWall) {
  const double within = 6e-3;
  const auto sliding = motion("rotation", 2.0, within);
  const auto held = motion("rotation", 2.0);
  std::vector<Vec3> plateNodes;
  const Patch& plate = mesh_->patches()[mesh_->findPatch("plate")];
  for (int f = plate.start; f < plate.end(); ++f)
    for (int v : mesh_->faceNodes()[f]) plateNodes.push_back(mesh_->points()[v]);
  const auto distanceToPlate = [&](const Vec3& x) {
    double d = 1e300;
    for (const Vec3& p : plateNodes) d = std::min(d, (p - x).norm());
    return d;
  };
  const Patch& walls = mesh_->patches()[mesh_->findPatch("walls")];
  for (double a : {15.0, 60.0, 80.0}) {
    const std::vector<Vec3> moved = sliding->points({a * degree});
    double offWall = 0.0, farMoved = 0.0, nearMoved = 0.0;
    for (int f = walls.start; f < walls.end(); ++f)
      for (int v : mesh_->faceNodes()[f]) {
        const Vec3& x = mesh_->points()[v];
        const Vec3 d = moved[v] - x;
        offWall = std::max({offWall, std::abs(d.y()), std::abs(d.z())});
        double& worst = distanceToPlate(x) < within ? nearMoved : farMoved;
        worst = std::max(worst, d.norm());
      }
    EXPECT_LT(offWall, 1e-18) << a;
    EXPECT_EQ(farMoved, 0.0) << a;
    EXPECT_GT(nearMoved, 1e-4) << a; // the plate's tip moves by several mm
    const Quality s = quality(*sliding, a), h = quality(*held, a);
    std::printf("plate at %2.0f deg: walls sliding within 6 mm: min V/V0 %.3f, max non-orthogonality %.1f deg, nodes "
                "moved along the wall up to %.2f mm; held: %.3f, %.1f deg\n",
                a, s.minVolumeRatio, s.maxNonOrthogonality, 1e3 * nearMoved, h.minVolumeRatio, h.maxNonOrthogonality);
    EXPECT_LT(s.inverted, 0) << a;
    EXPECT_GE(s.minVolumeRatio, h.minVolumeRatio - 0.02) << a;
    EXPECT_LE(s.maxNonOrthogonality, h.maxNonOrthogonality + 1.0) << a;
    EXPECT_LT(s.bodyCellChange, 0.05) << a;
  }
  EXPECT_EQ(sliding->points({45.0 * degree}), sliding->points({45.0 * degree}));
}
