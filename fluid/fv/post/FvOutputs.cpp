#include "fluid/fv/post/FvOutputs.hpp"

#include "common/Log.hpp"
#include "fluid/fv/FvSolver.hpp"
#include "fluid/fv/VtkWriter.hpp"
#include "fluid/fv/post/Loads.hpp"
#include "fluid/fv/post/PatchMeans.hpp"
#include "fluid/fv/remesh/Remesher.hpp"

#include <numbers>

namespace fsi::fluid::fv {

namespace {
bool isEmpty(const FvSolver& s, int patch) { return s.condition(patch).type() == PatchType::Empty; }
} // namespace

FvOutputs::FvOutputs(const std::filesystem::path& dir, const FvOutputSettings& settings, const FvSolver& solver)
    : settings_(settings), forcePatches_(settings.forcePatches), dir_(dir) {
  const Mesh& mesh = solver.mesh();
  if (forcePatches_.empty())
    for (std::size_t p = 0; p < mesh.patches().size(); ++p)
      if (solver.condition(static_cast<int>(p)).type() == PatchType::Wall) forcePatches_.push_back(mesh.patches()[p].name);
  probes_.emplace(settings_.probes, solver);
  probedMesh_ = &solver.mesh();
  std::filesystem::create_directories(dir);
  std::vector<std::string> cols{"time"};
  auto add = [&](const std::string& pre) {
    for (const char* part : {"Fp", "Fv", "Mp", "Mv"})
      for (const char* c : {"x", "y", "z"}) cols.push_back(pre + "_" + part + c);
  };
  for (const auto& p : forcePatches_) add(p);
  for (const auto& b : solver.settings().bodies) {
    cols.push_back(b.name + "_Maxis_p");
    cols.push_back(b.name + "_Maxis_v");
  }
  forces_ = std::make_unique<common::CsvWriter>(dir / "forces.csv", cols);
  std::vector<std::string> pc{"time"};
  for (const auto& pr : settings_.probes)
    for (const char* c : {"_ux", "_uy", "_uz", "_p"}) pc.push_back(pr.name + c);
  probeFile_ = std::make_unique<common::CsvWriter>(dir / "probes.csv", pc);
  std::vector<std::string> fc{"time"};
  for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
    if (isEmpty(solver, static_cast<int>(p))) continue;
    fc.push_back(mesh.patches()[p].name + "_flow");
    fc.push_back(mesh.patches()[p].name + "_pmean");
  }
  for (const char* c : {"courant", "courant_x", "courant_y", "courant_z"}) fc.push_back(c);
  flow_ = std::make_unique<common::CsvWriter>(dir / "flow.csv", fc);
  vtk_ = std::make_unique<VtkWriter>(dir / "vtk", "fluid");
  if (!settings_.pressureDifferences.empty()) {
    differences_.emplace(settings_.pressureDifferences, solver);
    std::vector<std::string> dc{"time"};
    for (const auto& d : settings_.pressureDifferences) dc.push_back(d.body + "_" + d.name + "_dp");
    differenceFile_ = std::make_unique<common::CsvWriter>(dir / "pressure_difference.csv", dc);
  }
}

FvOutputs::~FvOutputs() = default;

void FvOutputs::writeRows(double t, const FvSolver& solver, const StepReport& last) {
  std::vector<double> row{t};
  auto push = [&](const Vec3& v) { row.insert(row.end(), {v.x(), v.y(), v.z()}); };
  for (const auto& p : forcePatches_) {
    const auto l = patchLoads(solver, p, settings_.momentPoint, Vec3::UnitZ());
    push(l.forcePressure);
    push(l.forceViscous);
    push(l.momentPressure);
    push(l.momentViscous);
  }
  for (const auto& b : solver.settings().bodies) {
    const auto l = patchLoads(solver, b.patch, b.axis.point, b.axis.direction);
    row.push_back(l.axisMomentPressure);
    row.push_back(l.axisMomentViscous);
  }
  forces_->row(row);
  if (&solver.mesh() != probedMesh_) { // a new mesh: located from scratch
    probes_.emplace(settings_.probes, solver);
    probedMesh_ = &solver.mesh();
  } else if (solver.meshFlux().size() > 0) {
    probes_->locate(solver);
  }
  std::vector<double> prow{t};
  for (const auto& v : probes_->sample(solver))
    prow.insert(prow.end(), {v.velocity.x(), v.velocity.y(), v.velocity.z(), v.pressure});
  probeFile_->row(prow);
  std::vector<double> frow{t};
  const Mesh& mesh = solver.mesh();
  for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
    if (isEmpty(solver, static_cast<int>(p))) continue;
    frow.push_back(patchFlowRate(solver, mesh.patches()[p].name));
    frow.push_back(patchMeanPressure(solver, mesh.patches()[p].name));
  }
  frow.insert(frow.end(), {last.courant, last.courantAt.x(), last.courantAt.y(), last.courantAt.z()});
  flow_->row(frow);
  if (differences_) {
    std::vector<double> drow{t};
    for (double dp : differences_->sample(solver)) drow.push_back(dp);
    differenceFile_->row(drow);
  }
}

void FvOutputs::writeVtk(double t, const FvSolver& solver) {
  vtk_->write(solver.mesh(), t, solver.velocity(), solver.pressure());
}

void FvOutputs::writeVtkAtAngles(double t, const FvSolver& solver, const std::vector<double>& before) {
  const auto& now = solver.bodies();
  const double tolerance = 1e-9; // [rad]: a stop at the angle counts as reaching it
  for (double a : settings_.vtkAngles)
    for (std::size_t b = 0; b < now.size() && b < before.size(); ++b)
      if ((before[b] < a - tolerance && now[b].angle >= a - tolerance) ||
          (before[b] > a + tolerance && now[b].angle <= a + tolerance)) {
        common::logInfo("fv: VTK snapshot ", vtk_->count(), " at t = ", t, " s: body ", solver.settings().bodies[b].name,
                        " passed ", a * 180.0 / std::numbers::pi, " deg");
        writeVtk(t, solver);
        return;
      }
}

void FvOutputs::writeRemesh(const RemeshRecord& r, const FvSolver& solver) {
  if (!remesh_) {
    std::vector<std::string> cols{"time"};
    for (const auto& b : solver.settings().bodies) cols.push_back(b.name + "_deg");
    for (const char* c : {"cells_before", "cells_after", "min_volume_ratio_before", "max_non_orthogonality_before",
                          "max_skewness_before", "max_non_orthogonality_after", "max_skewness_after",
                          "divergence_before", "divergence_after", "mesh_seconds", "transfer_seconds",
                          "projection_seconds"})
      cols.emplace_back(c);
    remesh_ = std::make_unique<common::CsvWriter>(dir_ / "remesh.csv", cols);
  }
  std::vector<double> row{r.time};
  for (double a : r.angles) row.push_back(a * 180.0 / std::numbers::pi);
  const MeshQuality& made = solver.mesh().quality();
  row.insert(row.end(), {static_cast<double>(r.cellsBefore), static_cast<double>(r.cellsAfter), r.before.minVolumeRatio,
                         r.before.maxNonOrthogonality, r.before.maxSkewness, made.maxNonOrthogonality, made.maxSkewness,
                         r.report.divergenceBefore, r.report.divergenceAfter, r.meshSeconds, r.transferSeconds,
                         r.projectionSeconds});
  remesh_->row(row);
}

} // namespace fsi::fluid::fv
