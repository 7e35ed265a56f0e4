#include "fluid/fv/FvFluidModel.hpp"

#include "common/Config.hpp"
#include "common/Error.hpp"
#include "common/Log.hpp"
#include "common/ProcessPhase.hpp"
#include "fluid/fv/FvCheckpoint.hpp"
#include "fluid/fv/FvSettings.hpp"
#include "fluid/fv/FvSolver.hpp"
#include "fluid/fv/MeshLoader.hpp"
#include "fluid/fv/post/FvOutputs.hpp"
#include "fluid/fv/post/Loads.hpp"
#include "fluid/fv/post/PatchMeans.hpp"
#include "fluid/fv/post/PressureDifferences.hpp"
#include "fluid/fv/remesh/Remesher.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <malloc.h>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <string>

namespace fsi::fluid {

namespace {

using fv::FvSolver;
using fv::Vec3;

/// "current / peak" resident memory of the process in MiB (Linux; empty elsewhere).
std::string memoryUse() {
  std::ifstream in("/proc/self/status");
  std::string line, rss, hwm;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) rss = line.substr(6);
    if (line.rfind("VmHWM:", 0) == 0) hwm = line.substr(6);
  }
  auto mib = [](const std::string& kb) { return kb.empty() ? std::string("?") : std::to_string(std::stol(kb) / 1024); };
  return mib(rss) + " MiB resident (peak " + mib(hwm) + " MiB)";
}

/// The numbers the mesh is made with at start-up: a geometry script with the bodies' angles as
/// parameters is meshed at their mesh angles.
fv::GeometryParameters startParameters(const fv::FvSettings& settings, const fv::FvOutputSettings& output) {
  fv::GeometryParameters parameters = output.meshParameters;
  if (output.mesh.extension() == ".geo")
    for (const auto& b : settings.bodies)
      if (!b.angleParameter.empty()) parameters[b.angleParameter] = b.meshAngle * 180.0 / std::numbers::pi;
  return parameters;
}

/// FluidModel implementation on top of fv::FvSolver.
class FvFluidModel final : public FluidModel {
public:
  FvFluidModel(const common::Config& config, const std::filesystem::path& outputDir) {
    fv::FvSettings settings;
    fv::readFvSettings(config, settings, output_);
    auto mesh = std::make_unique<fv::Mesh>(fv::loadMesh(output_.mesh, startParameters(settings, output_)));
    fv::checkAgainstMesh(settings, output_, *mesh);
    const auto& q = mesh->quality();
    common::logInfo("fv: mesh ", output_.mesh.filename().string(), ": ", mesh->nCells(), " cells, ", mesh->nFaces(),
                    " faces, ", mesh->patches().size(), " patches; max non-orthogonality ", q.maxNonOrthogonality,
                    " deg, max skewness ", q.maxSkewness, ", min volume ", q.minVolume, " m^3");
    common::logInfo("fv: memory after reading the mesh: ", memoryUse());
    if (output_.remesh.enabled) {
      const auto file = output_.mesh;
      remesher_ = std::make_unique<fv::Remesher>(
          output_.remesh, file.string(), output_.meshParameters, settings.bodies, [file](const fv::GeometryParameters& p) {
            return std::make_unique<fv::Mesh>(fv::loadMesh(file, p));
          });
    }
    solver_ = std::make_unique<FvSolver>(std::move(mesh), std::move(settings));
    malloc_trim(0); // set-up temporaries (AMG products, gradient stencils) back to the system
    common::logInfo("fv: memory after setting up the solver: ", memoryUse());
    if (!outputDir.empty())
      outputs_ = std::make_unique<fv::FvOutputs>(outputDir, output_, *solver_);
    else { // a probe outside the mesh, or a pressure-difference point off its body, is refused all the same
      fv::Probes(output_.probes, *solver_);
      fv::PressureDifferences(output_.pressureDifferences, *solver_);
    }
    // the saved state is taken at the first saveState (the coupler saves before every advance;
    // a stand-alone run never does, and keeps no copy of the fields)
  }

  void saveState() override {
    saved_ = solver_->saveState();
    remeshed_.reset();
  }
  void restoreState() override {
    if (!saved_) saved_ = solver_->saveState(); // nothing saved yet: the current state is the saved one
    solver_->restoreState(*saved_);
    // a window that remeshed starts its repeats from the new mesh: the remesh is decided once
    // per window (with the first iterate's kinematics) and is the same for every repeat
    if (remeshed_) solver_->restoreState(*remeshed_);
  }

  FluidResult advance(double t, double dt, const std::vector<transport::BodyKinematics>& bodies) override {
    if (std::abs(solver_->time() - t) > 1e-9 * std::max(1.0, std::abs(t))) solver_->setTime(t);
    const auto& specs = solver_->settings().bodies;
    std::vector<const fv::BodySpec*> bodySpec;
    for (const auto& k : bodies) {
      const fv::BodySpec* spec = nullptr;
      for (const auto& b : specs)
        if (b.name == k.body) spec = &b;
      FSI_CHECK(spec, "fluid model has no body '", k.body, "' ([fluid.bodies.", k.body, "] missing)");
      bodySpec.push_back(spec);
    }
    // after a window in which a body reached or left a stop its velocity has jumped: the BDF2
    // derivative over that jump would overshoot (a stopped leaflet pulled off its stop), so the
    // window after it takes a first-order step (the same for every iterate of the window)
    if (stopChanged_) solver_->restartTimeScheme();
    windowStart_.clear();
    for (const auto& b : solver_->bodies()) windowStart_.push_back(b.angle);
    FluidResult r;
    if (!specs.empty()) {
      try {
        moveBodies(bodyStates(bodies), dt);
      } catch (const fv::MotionRejected& e) {
        if (!saved_) throw; // a stand-alone run cannot try other kinematics
        common::logWarning("fv: the kinematics of the step to t = ", t + dt, " s are refused: ", e.what());
        return refusedResult(bodies, e.what());
      }
    }
    last_ = solver_->step(dt);
    lastKinematics_ = bodies;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const fv::BodySpec& spec = *bodySpec[i];
      const fv::PatchLoads l = fv::patchLoads(*solver_, spec.patch, spec.axis.point, spec.axis.direction);
      transport::BodyLoads bl;
      bl.body = bodies[i].body;
      bl.momentPressure = l.axisMomentPressure;
      bl.momentViscous = l.axisMomentViscous;
      const Vec3 f = l.force();
      bl.force = {f.x(), f.y(), f.z()};
      r.loads.push_back(bl);
    }
    r.flowRate = output_.flowRatePatch.empty() ? 0.0 : -fv::patchFlowRate(*solver_, output_.flowRatePatch);
    if (!output_.upstreamPatch.empty())
      r.pressureDrop = fv::patchMeanPressure(*solver_, output_.upstreamPatch) -
                       fv::patchMeanPressure(*solver_, output_.downstreamPatch);
    return r;
  }

  void accept(double t) override {
    ++accepted_;
    stopChanged_ = false;
    for (const auto& k : lastKinematics_) {
      const auto it = atStop_.find(k.body);
      stopChanged_ = stopChanged_ || (it != atStop_.end() && it->second != k.atStop);
      atStop_[k.body] = k.atStop;
    }
    if (!outputs_) return;
    if (accepted_ % output_.forcesInterval == 0) outputs_->writeRows(t, *solver_, last_);
    const bool atInterval = output_.vtkInterval > 0 && accepted_ % output_.vtkInterval == 0;
    if (atInterval) outputs_->writeVtk(t, *solver_);
    else outputs_->writeVtkAtAngles(t, *solver_, windowStart_);
  }

  void finish() override {
    if (outputs_ && (output_.vtkInterval == 0 || accepted_ % output_.vtkInterval != 0))
      outputs_->writeVtk(solver_->time(), *solver_);
  }

  void setAngleLimits(const std::map<std::string, std::pair<double, double>>& limits) override {
    if (!remesher_) return;
    std::vector<std::pair<double, double>> perBody;
    for (const auto& b : solver_->settings().bodies) {
      const auto it = limits.find(b.name);
      constexpr double any = std::numeric_limits<double>::infinity();
      perBody.push_back(it != limits.end() ? it->second : std::pair{-any, any});
    }
    remesher_->setAngleLimits(std::move(perBody));
  }

  std::vector<std::string> bodyNames() const override {
    std::vector<std::string> names;
    for (const auto& b : solver_->settings().bodies) names.push_back(b.name);
    return names;
  }

  void writeCheckpoint(common::ByteWriter& out) const override {
    fv::writeModelCheckpoint(out, solver_->saveState(), solver_->mesh(), {accepted_, atStop_, stopChanged_},
                             outputs_ ? outputs_->vtk() : nullptr);
  }

  void readCheckpoint(common::ByteReader& in) override {
    // the mesh in use, or after a remesh the one made anew at the angles it was made at
    const fv::MeshAt meshAt = [&](const std::vector<double>& angles) {
      FvSolver::State s = solver_->saveState();
      FSI_CHECK(angles.size() == s.meshAngles.size(), in.name(), ": mesh angles of ", angles.size(),
                " bodies, the case has ", s.meshAngles.size());
      if (angles == s.meshAngles) return s;
      FSI_CHECK(remesher_, in.name(), ": written on a mesh made anew at other angles, but [fluid.remesh] is off");
      FvSolver::State made;
      made.mesh = remesher_->meshAt(angles);
      made.reference = std::make_shared<const std::vector<Vec3>>(made.mesh->points());
      made.meshAngles = angles;
      common::logInfo("fv: mesh made anew for the checkpoint at the angles it was made at: ", made.mesh->nCells(),
                      " cells");
      return made;
    };
    fv::FvModelState model;
    solver_->restoreCheckpoint(fv::readModelCheckpoint(in, meshAt, model, outputs_ ? outputs_->vtk() : nullptr));
    accepted_ = model.accepted;
    atStop_ = model.atStop;
    stopChanged_ = model.stopChanged;
    saved_.reset();
    remeshed_.reset();
  }

  const fv::StepReport& lastReport() const { return last_; }
  /// Remeshes so far.
  const std::vector<fv::RemeshRecord>& remeshes() const {
    static const std::vector<fv::RemeshRecord> none;
    return remesher_ ? remesher_->records() : none;
  }
  const FvSolver& solver() const { return *solver_; }

private:
  /// Moves the bodies, remeshing first where the motion needs it (once per window).
  void moveBodies(const std::vector<fv::BodyState>& states, double dt) {
    if (!remesher_ || remeshed_) {
      solver_->moveBodies(states);
      return;
    }
    remesher_->move(*solver_, states, dt, [&](const fv::RemeshRecord& r) {
      if (outputs_) outputs_->writeRemesh(r, *solver_);
      if (saved_) remeshed_ = solver_->saveState(); // where the window's repeats start
    });
  }

  /// The state of every fluid body from the kinematics given (a body without any stays as it is).
  std::vector<fv::BodyState> bodyStates(const std::vector<transport::BodyKinematics>& bodies) const {
    std::vector<fv::BodyState> states = solver_->bodies();
    const auto& specs = solver_->settings().bodies;
    for (std::size_t b = 0; b < specs.size(); ++b) {
      bool given = false;
      for (const auto& k : bodies)
        if (k.body == specs[b].name) {
          states[b] = {k.theta, k.omega};
          given = true;
        }
      FSI_CHECK(given || specs.empty() || solver_->settings().motion.method == "none", "fluid body '",
                specs[b].name, "' ([fluid.bodies.", specs[b].name,
                "]) gets no kinematics: the structure has no body of that name");
    }
    return states;
  }

  fv::FvOutputSettings output_;
  std::unique_ptr<FvSolver> solver_;
  std::unique_ptr<fv::FvOutputs> outputs_;
  std::unique_ptr<fv::Remesher> remesher_;
  std::optional<FvSolver::State> saved_;    ///< the window's start
  std::optional<FvSolver::State> remeshed_; ///< the window's start on the mesh made anew in it
  fv::StepReport last_;
  long accepted_ = 0;
  std::vector<transport::BodyKinematics> lastKinematics_; ///< of the last advance
  std::vector<double> windowStart_;                       ///< the bodies' angles at the last advance's start [rad]
  std::map<std::string, bool> atStop_;                    ///< each body's stop state at the last accepted window's end
  bool stopChanged_ = false;                              ///< a stop was reached or left in the last accepted window
};

} // namespace

std::unique_ptr<FluidModel> makeFvFluidModel(const common::Config& config, const std::filesystem::path& outputDir) {
  config.text("fluid.model", "fv", {"fv"});
  return std::make_unique<FvFluidModel>(config, outputDir);
}

std::vector<std::string> checkFvCase(const common::Config& config) {
  config.text("fluid.model", "fv", {"fv"});
  fv::FvSettings settings;
  fv::FvOutputSettings output;
  fv::readFvSettings(config, settings, output);
  const auto names = fv::meshPatchNames(output.mesh, startParameters(settings, output));
  try {
    fv::checkAgainstPatches(settings, output, names);
  } catch (const Error& e) {
    throw Error(common::concat(config.file().string(), ": ", e.what()));
  }
  std::vector<std::string> bodies;
  for (const auto& b : settings.bodies) bodies.push_back(b.name);
  return bodies;
}

int runFvStandalone(const common::Config& config, const std::filesystem::path& outputDir, const BodyStops& stops) {
  const double dt = config.real("time.dt", std::nullopt, common::Range::positive(), "s");
  const double end = config.real("time.end", std::nullopt, common::Range::positive(), "s");
  {
    fv::FvSettings settings;
    fv::FvOutputSettings output;
    fv::readFvSettings(config, settings, output);
    constexpr double deg = 180.0 / 3.14159265358979323846;
    for (const auto& b : settings.bodies) {
      const auto it = stops.find(b.name);
      if (it == stops.end()) continue;
      const auto [lo, hi] = b.prescribed.range();
      const auto [closed, open] = it->second;
      const double tol = 1e-9 * (open - closed);
      FSI_CHECK(lo >= closed - tol && hi <= open + tol, config.where("fluid.bodies." + b.name), ": the prescribed angle runs from ",
                lo * deg, " to ", hi * deg, " deg, outside the stops of the structure's body '", b.name, "' (",
                closed * deg, " to ", open * deg, " deg)");
    }
  }
  auto model = makeFvFluidModel(config, outputDir);
  model->setAngleLimits(stops);
  auto* fvModel = dynamic_cast<FvFluidModel*>(model.get());
  common::setupComplete(); // failures from here on are of the run (exit 1), not of the input (exit 2)
  const long nSteps = std::lround(end / dt);
  FSI_CHECK(nSteps >= 1, "[time] end = ", end, " s is shorter than one step of ", dt, " s");
  const auto& specs = fvModel->solver().settings().bodies;
  const auto start = std::chrono::steady_clock::now();
  double t = 0.0;
  for (long i = 0; i < nSteps; ++i) {
    const double t1 = (i + 1) * dt;
    std::vector<transport::BodyKinematics> bodies; // the prescribed motion at the end of the step
    for (const auto& b : specs)
      bodies.push_back({b.name, b.prescribed.angle(t1), b.prescribed.rate(t1), b.prescribed.acceleration(t1), false});
    model->advance(t, dt, bodies); // stand-alone: no restore, so no saveState per step
    t = t1;
    model->accept(t);
    const auto& rep = fvModel->lastReport();
    if ((i + 1) % 50 == 0 || i + 1 == nSteps || i < 3)
      common::logInfo("fv: step ", i + 1, "/", nSteps, " t = ", t, " s, Courant ", rep.courant, " at (",
                      fv::pointText(rep.courantAt), ")",
                      ", continuity ", rep.continuityError, ", pressure residual ", rep.pressure.finalResidual, " (", rep.pressure.iterations,
                      " iterations), momentum ", rep.momentum.iterations, " iterations");
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  model->finish(); // final VTK output, not part of the timing
  common::logInfo("fv: ", nSteps, " steps in ", secs, " s (", secs / nSteps, " s/step); memory ", memoryUse());
  const fv::FvTimings& tm = fvModel->solver().timings();
  if (tm.motion + tm.geometry > 0.0)
    common::logInfo("fv: per step ", tm.motion / nSteps, " s mesh motion, ", tm.geometry / nSteps,
                    " s moved-mesh geometry, ", tm.flow / nSteps, " s flow (", 100.0 * (tm.motion + tm.geometry) / secs,
                    " % of the time in moving the mesh); pressure solver set up ", fvModel->solver().pressureSetups(),
                    " times");
  if (!fvModel->remeshes().empty()) {
    double mesh = 0.0, transfer = 0.0, setUp = 0.0;
    for (const auto& r : fvModel->remeshes()) {
      mesh += r.meshSeconds;
      transfer += r.transferSeconds;
      setUp += r.projectionSeconds;
    }
    common::logInfo("fv: ", fvModel->remeshes().size(), " remeshes: ", mesh, " s meshing (", 100.0 * mesh / secs,
                    " %), ", transfer, " s transfer (", 100.0 * transfer / secs, " %), ", setUp,
                    " s set-up and projection (", 100.0 * setUp / secs, " %)");
  }
  return 0;
}

} // namespace fsi::fluid
