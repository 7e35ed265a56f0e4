#include "fluid/fv/SliverPeeling.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fsi::fluid::fv {
namespace {

/// A square pyramid of three tetrahedra: two below the diagonal p1-p3 of the top square and one,
/// the sliver, between it and the top faces, whose diagonal p0-p2 is raised by `ridge`. Top faces
/// on patch `topPatch`, the sides on patch 0.
MeshInput pyramid(double ridge, int topPatch) {
  MeshInput in;
  in.points = {Vec3(0, 0, ridge), Vec3(1, 0, 0), Vec3(1, 1, ridge), Vec3(0, 1, 0), Vec3(0.5, 0.5, -1)};
  in.shapes.assign(3, CellShape::Tetrahedron);
  in.cellNodes = {{0, 2, 1, 3}, {0, 3, 1, 4}, {1, 3, 2, 4}}; // positive volumes
  in.cellZones.assign(3, 0);
  in.zoneNames = {"fluid"};
  in.boundaryFaces = {{0, 1, 2}, {0, 2, 3}, {0, 1, 4}, {0, 3, 4}, {1, 2, 4}, {2, 3, 4}};
  in.boundaryPatch = {topPatch, 1, 0, 0, 0, 0};
  in.patchNames = {"sides", "top", "other"};
  return in;
}

double volume(const Mesh& m) {
  double v = 0.0;
  for (double c : m.cellVolumes()) v += c;
  return v;
}

TEST(SliverPeeling, RemovesATetrahedronLyingFlatOnThePatch) {
  MeshInput in = pyramid(0.01, 1);
  const double before = volume(buildMesh(pyramid(0.01, 1)));
  const PeelReport r = peelBoundarySlivers(in);
  EXPECT_EQ(r.cells, 1);
  EXPECT_NEAR(r.volume, 0.01 / 3.0, 1e-15); // base diagonals 1.414 apart in plan, height 0.01
  EXPECT_NEAR(r.firstAt.x(), 0.5, 1e-15);
  EXPECT_NEAR(r.firstAt.z(), 0.005, 1e-15);
  const Mesh m = buildMesh(in);
  EXPECT_EQ(m.nCells(), 2);
  EXPECT_NEAR(volume(m), before - r.volume, 1e-15);
  const Patch& top = m.patches()[m.findPatch("top")];
  EXPECT_EQ(top.size, 2); // the sliver's inner faces
  double area = 0.0;
  for (int f = top.start; f < top.end(); ++f) {
    area += m.faceAreaMag(f);
    EXPECT_GT(m.faceAreas()[f].z(), 0.0); // outward, up
  }
  EXPECT_NEAR(area, std::sqrt(1.0 + 2.0 * 0.01 * 0.01), 1e-12); // the faces under the ridge
}

TEST(SliverPeeling, KeepsCellsAtAnEdgeOrOnTwoPatches) {
  MeshInput steep = pyramid(0.3, 1); // faces at 2 x 23 deg: 134 deg inside, a cell at a ridge
  EXPECT_EQ(peelBoundarySlivers(steep).cells, 0);
  EXPECT_EQ(steep.cellNodes.size(), 3);
  MeshInput two = pyramid(0.01, 2); // flat, but its faces on two patches
  EXPECT_EQ(peelBoundarySlivers(two).cells, 0);
  EXPECT_EQ(buildMesh(std::move(two)).nCells(), 3);
  MeshInput looser = pyramid(0.3, 1);
  EXPECT_EQ(peelBoundarySlivers(looser, 120.0).cells, 1);
}

} // namespace
} // namespace fsi::fluid::fv
