#include "fluid/fv/post/Probes.hpp"

#include "common/Error.hpp"
#include "fluid/fv/FvSolver.hpp"

#include <algorithm>
#include <cmath>

namespace fsi::fluid::fv {

namespace {
/// Largest outward distance of x from the planes of cell c's faces, relative to the cell size,
/// and the face that gives it.
std::pair<double, int> outside(const Mesh& m, int c, const Vec3& x) {
  const double size = std::cbrt(m.cellVolumes()[c]);
  double worst = -1e300;
  int face = -1;
  for (int f : m.cellFaces()[c]) {
    const double sign = m.owner()[f] == c ? 1.0 : -1.0;
    const double d = sign * m.faceAreas()[f].dot(x - m.faceCentres()[f]) / m.faceAreaMag(f) / size;
    if (d > worst) {
      worst = d;
      face = f;
    }
  }
  return {worst, face};
}
constexpr double tolerance = 1e-9; // relative to the cell size
} // namespace

int findContainingCell(const Mesh& m, const Vec3& x, int start, int maxSteps, bool exhaustive) {
  // walk across the face the point is farthest outside of; a non-convex domain can stop the
  // walk at its boundary, then every cell is tried
  int c = std::clamp(start, 0, m.nCells() - 1);
  if (maxSteps <= 0) maxSteps = 4 * static_cast<int>(std::cbrt(m.nCells())) + 100;
  for (int stepsLeft = maxSteps; stepsLeft > 0; --stepsLeft) {
    const auto [d, f] = outside(m, c, x);
    if (d <= tolerance) return c;
    if (f >= m.nInternalFaces()) break;
    c = m.owner()[f] == c ? m.neighbour()[f] : m.owner()[f];
  }
  if (!exhaustive) return -1;
  for (int k = 0; k < m.nCells(); ++k)
    if (outside(m, k, x).first <= tolerance) return k;
  return -1;
}

Probes::Probes(std::vector<ProbeSpec> specs, const FvSolver& solver) : specs_(std::move(specs)) {
  const Mesh& m = solver.mesh();
  // start each walk from the cell whose centre is nearest
  for (const ProbeSpec& p : specs_) {
    int best = 0;
    double bestD = (m.cellCentres()[0] - p.point).squaredNorm();
    for (int c = 1; c < m.nCells(); ++c) {
      const double d = (m.cellCentres()[c] - p.point).squaredNorm();
      if (d < bestD) {
        bestD = d;
        best = c;
      }
    }
    cells_.push_back(best);
  }
  locate(solver);
}

void Probes::locate(const FvSolver& solver) {
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const int c = findContainingCell(solver.mesh(), specs_[i].point, cells_[i]);
    const Vec3& x = specs_[i].point;
    FSI_CHECK(c >= 0, "[fluid.probes.", specs_[i].name, "] point = [", pointText(x),
              "] lies outside the mesh");
    cells_[i] = c;
  }
}

std::vector<ProbeValue> Probes::sample(const FvSolver& solver) const {
  const auto gradU = solver.velocityGradient();
  const GradField gradP = solver.extrapolationGradient();
  const Mesh& m = solver.mesh();
  std::vector<ProbeValue> out(specs_.size());
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const int c = cells_[i];
    const Vec3 dx = specs_[i].point - m.cellCentres()[c];
    out[i].cell = c;
    out[i].pressure = solver.pressure()[c] + gradP.row(c).dot(dx.transpose());
    for (int k = 0; k < 3; ++k) out[i].velocity[k] = solver.velocity()(c, k) + gradU[k].row(c).dot(dx.transpose());
  }
  return out;
}

} // namespace fsi::fluid::fv
