#pragma once
/// \file FvOutputs.hpp
/// The files a finite-volume run writes: forces.csv, probes.csv, flow.csv,
/// pressure_difference.csv and VTK snapshots.

#include "fluid/fv/FvSettings.hpp"
#include "fluid/fv/post/PressureDifferences.hpp"
#include "fluid/fv/post/Probes.hpp"

#include "common/CsvWriter.hpp"

#include <filesystem>
#include <memory>
#include <optional>

namespace fsi::fluid::fv {

class FvSolver;
struct StepReport;
class VtkWriter;
struct RemeshRecord;

/// Writes the run's output files in a folder.
class FvOutputs {
public:
  /// Opens the files in `dir` (created) for the solver's patches, bodies and probes (located:
  /// fsi::Error for a probe outside the mesh).
  FvOutputs(const std::filesystem::path& dir, const FvOutputSettings& settings, const FvSolver& solver);
  ~FvOutputs();
  /// Writes a row of forces.csv, probes.csv, flow.csv and pressure_difference.csv at time t [s];
  /// `last`: the report of the last step (its largest Courant number and that cell's centre).
  void writeRows(double t, const FvSolver& solver, const StepReport& last);
  /// Writes a VTK snapshot at time t [s].
  void writeVtk(double t, const FvSolver& solver);
  /// Writes a VTK snapshot at time t [s] when a body passed one of `[fluid.output] vtk_angles_deg`
  /// between the angles `before` and the solver's present ones [rad].
  void writeVtkAtAngles(double t, const FvSolver& solver, const std::vector<double>& before);
  /// Writes a row of remesh.csv for a remesh of the solver's mesh (done just before).
  void writeRemesh(const RemeshRecord& record, const FvSolver& solver);
  /// The VTK series written so far (null without VTK output).
  VtkWriter* vtk() const { return vtk_.get(); }

private:
  FvOutputSettings settings_;
  std::vector<std::string> forcePatches_;
  std::optional<Probes> probes_;
  const Mesh* probedMesh_ = nullptr; ///< the mesh the probes were located in
  std::filesystem::path dir_;
  std::optional<PressureDifferences> differences_;
  std::unique_ptr<common::CsvWriter> forces_, probeFile_, flow_, remesh_, differenceFile_;
  std::unique_ptr<VtkWriter> vtk_;
};

} // namespace fsi::fluid::fv
