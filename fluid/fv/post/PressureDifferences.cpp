#include "fluid/fv/post/PressureDifferences.hpp"

#include "common/Error.hpp"
#include "fluid/fv/FvSolver.hpp"

#include <cmath>
#include <limits>

namespace fsi::fluid::fv {

namespace {

/// Index of the body named `name` in the solver's settings (-1: none).
int bodyIndex(const FvSolver& solver, const std::string& name) {
  const auto& bodies = solver.settings().bodies;
  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (bodies[b].name == name) return static_cast<int>(b);
  return -1;
}

} // namespace

PressureDifferences::PressureDifferences(std::vector<PressureDifferenceSpec> specs, const FvSolver& solver)
    : specs_(std::move(specs)) {
  for (const auto& spec : specs_) {
    const std::string where = "[fluid.bodies." + spec.body + ".pressure_difference." + spec.name + "]";
    FSI_CHECK(bodyIndex(solver, spec.body) >= 0, where, ": no body '", spec.body, "'");
    const Sides s = evaluate(spec, solver);
    FSI_CHECK(s.nOuter > 0 && s.nInner > 0, where, ": the patch '",
              solver.settings().bodies[bodyIndex(solver, spec.body)].patch, "' has ", s.nOuter,
              " faces on the outer side and ", s.nInner, " on the inner side within radius ", spec.radius,
              " m of the point (", pointText(spec.point),
              "); accepted: a point on the body's surface with faces of both sides within the radius ",
              "(outer_normal: the outer surface's normal, pointing into the fluid)");
  }
}

PressureDifferences::Sides PressureDifferences::evaluate(const PressureDifferenceSpec& spec,
                                                         const FvSolver& solver) const {
  const int b = bodyIndex(solver, spec.body);
  const BodySpec& body = solver.settings().bodies[b];
  // from the angle the point is given at, not the present mesh's (a remesh makes it anew)
  const Eigen::Matrix3d turn = body.axis.rotation(solver.bodies()[b].angle - spec.meshAngle);
  const Vec3 point = body.axis.point + turn * (spec.point - body.axis.point);
  const Vec3 normal = turn * spec.outerNormal;
  const Mesh& mesh = solver.mesh();
  const Patch& patch = mesh.patches()[solver.patchIndex(body.patch)];
  const int nInternal = mesh.nInternalFaces();
  Sides s;
  double aOuter = 0.0, aInner = 0.0;
  for (int f = patch.start; f < patch.end(); ++f) {
    const Vec3 d = mesh.faceCentres()[f] - point;
    if ((d - d.dot(normal) * normal).norm() > spec.radius) continue;
    const double area = mesh.faceAreaMag(f);
    // the face's area vector points out of the fluid, into the body
    const double cosine = -mesh.faceAreas()[f].dot(normal) / area;
    const double p = solver.boundaryPressure()[f - nInternal];
    if (cosine > 0.5) {
      s.outer += p * area;
      aOuter += area;
      ++s.nOuter;
    } else if (cosine < -0.5) {
      s.inner += p * area;
      aInner += area;
      ++s.nInner;
    }
  }
  if (aOuter > 0) s.outer /= aOuter;
  if (aInner > 0) s.inner /= aInner;
  return s;
}

std::vector<double> PressureDifferences::sample(const FvSolver& solver) const {
  std::vector<double> dp;
  for (const auto& spec : specs_) {
    const Sides s = evaluate(spec, solver);
    dp.push_back(s.nOuter > 0 && s.nInner > 0 ? s.outer - s.inner : std::numeric_limits<double>::quiet_NaN());
  }
  return dp;
}

} // namespace fsi::fluid::fv
