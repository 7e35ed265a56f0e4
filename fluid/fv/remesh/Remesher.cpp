#include "fluid/fv/remesh/Remesher.hpp"

#include "common/Error.hpp"
#include "common/Log.hpp"
#include "common/LongOperation.hpp"
#include "fluid/fv/remesh/FieldTransfer.hpp"

#include <algorithm>
#include <chrono>
#include <numbers>

namespace fsi::fluid::fv {

namespace {
constexpr double deg = 180.0 / std::numbers::pi;
double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}
std::string describe(const std::vector<BodySpec>& bodies, const std::vector<double>& angles) {
  std::string s;
  for (std::size_t b = 0; b < bodies.size(); ++b)
    s += common::concat(b ? ", " : "", bodies[b].name, " ", angles[b] * deg, " deg");
  return s;
}
std::string describe(const MotionQuality& q) {
  const Vec3& x = q.worstAt;
  return common::concat(q.invertedCell >= 0 ? "an inverted cell, " : "", "min V/V0 ", q.minVolumeRatio, " (near (",
                        pointText(x), "))"
                        ", max non-orthogonality ", q.maxNonOrthogonality, " deg, max skewness ", q.maxSkewness);
}
} // namespace

Remesher::Remesher(RemeshSpec spec, std::string script, GeometryParameters parameters, std::vector<BodySpec> bodies,
                   MeshMaker make)
    : spec_(spec), script_(std::move(script)), parameters_(std::move(parameters)), bodies_(std::move(bodies)),
      make_(std::move(make)) {
  for (const BodySpec& b : bodies_)
    FSI_CHECK(!b.angleParameter.empty(), "[fluid.bodies.", b.name, "] angle_parameter is needed to remesh");
}

void Remesher::setAngleLimits(std::vector<std::pair<double, double>> limits) {
  FSI_CHECK(limits.size() == bodies_.size(), "fv: angle limits for ", limits.size(), " bodies, the remesher has ",
            bodies_.size());
  limits_ = std::move(limits);
}

std::vector<double> Remesher::limited(std::vector<double> angles) const {
  if (!limits_.empty())
    for (std::size_t b = 0; b < angles.size(); ++b) angles[b] = std::clamp(angles[b], limits_[b].first, limits_[b].second);
  return angles;
}

GeometryParameters Remesher::parametersAt(const std::vector<double>& angles) const {
  GeometryParameters p = parameters_;
  const std::vector<double> made = limited(angles);
  for (std::size_t b = 0; b < bodies_.size(); ++b) p[bodies_[b].angleParameter] = made[b] * deg;
  return p;
}

RemeshRecord Remesher::remesh(FvSolver& solver, double dt) {
  const common::LongOperation remeshing("remeshing"); // the coupler does not count it against the answer deadline
  RemeshRecord r;
  r.time = solver.time();
  for (const BodyState& b : solver.bodies()) r.angles.push_back(b.angle);
  r.angles = limited(r.angles); // the angles the mesh is made at
  r.cellsBefore = solver.mesh().nCells();
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<Mesh> mesh;
  try {
    mesh = make_(parametersAt(r.angles));
  } catch (const fsi::Error& e) {
    throw fsi::Error(common::concat("fv: remeshing from ", script_, " at t = ", r.time, " s with ",
                                    describe(bodies_, r.angles), " failed: ", e.what()));
  }
  const auto t1 = std::chrono::steady_clock::now();
  MeshFields fields;
  {
    const FieldTransfer transfer(solver.mesh(), *mesh);
    fields.u = transfer.vector(solver.velocity(), solver.velocityGradient());
    fields.p = transfer.scalar(solver.pressure(), solver.extrapolationGradient());
  }
  const auto t2 = std::chrono::steady_clock::now();
  r.cellsAfter = mesh->nCells();
  r.report = solver.replaceMesh(std::move(mesh), fields, dt, r.angles);
  const auto t3 = std::chrono::steady_clock::now();
  r.meshSeconds = seconds(t0, t1);
  r.transferSeconds = seconds(t1, t2);
  r.projectionSeconds = seconds(t2, t3);
  return r;
}

MotionQuality Remesher::move(FvSolver& solver, const std::vector<BodyState>& next, double dt,
                             const RemeshedHook& remeshed) {
  const MotionQuality q = solver.moveBodies(next, &spec_);
  if (q.accepted) return q;
  RemeshRecord r = remesh(solver, dt);
  r.before = q;
  if (remeshed) remeshed(r);
  r.after = solver.moveBodies(next, &spec_);
  common::logInfo("fv: remesh ", records_.size() + 1, " at t = ", r.time, " s with ", describe(bodies_, r.angles), ": ",
                  r.cellsBefore, " -> ", r.cellsAfter, " cells; the next motion on the old mesh: ", describe(r.before),
                  "; on the new mesh: ", describe(r.after), "; ", r.meshSeconds, " s meshing, ", r.transferSeconds,
                  " s transfer, ", r.projectionSeconds, " s set-up and projection (divergence ",
                  r.report.divergenceBefore, " -> ", r.report.divergenceAfter, ")");
  records_.push_back(r);
  if (!r.after.accepted)
    throw MotionRejected(common::concat(
        "fv: the mesh made anew from ", script_, " with ", describe(bodies_, r.angles), " at t = ", r.time,
        " s is still beyond the [fluid.remesh] limits after the next motion (", describe(r.after),
        "; limits: min_volume_ratio ", spec_.minVolumeRatio, ", max_non_orthogonality ", spec_.maxNonOrthogonality,
        " deg, max_skewness ", spec_.maxSkewness,
        "): refine the geometry script's mesh near the bodies, shorten the step, or relax the limits"));
  return r.after;
}

} // namespace fsi::fluid::fv
