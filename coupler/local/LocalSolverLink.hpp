#pragma once
/// \file LocalSolverLink.hpp
/// SolverLink that calls a structure model and a fluid model in the same process
/// (tests, and quick studies without DDS).

#include "coupler/SolverLink.hpp"
#include "fluid/FluidModel.hpp"
#include "structure/StructureModel.hpp"

namespace fsi::coupler {

/// Runs both models in-process with the same save/restore/accept protocol as the processes.
class LocalSolverLink final : public SolverLink {
public:
  /// Both models are borrowed and must outlive the link.
  /// The fluid gets the structure's stops as its bodies' angle limits.
  LocalSolverLink(structure::StructureModel& structure, fluid::FluidModel& fluid);
  transport::Kinematics solveStructure(const Step& step, const std::vector<transport::BodyLoads>& loads) override;
  transport::Loads solveFluid(const Step& step, const std::vector<transport::BodyKinematics>& kinematics) override;
  void accept(const Step& step) override;
  void stop(const Step&) override { fluid_.finish(); }
  /// Writes the structure's and the fluid's parts into `folder`.
  std::vector<common::CheckpointFile> checkpoint(const Step& step, const std::filesystem::path& folder) override;
  /// Restores both models from the parts in the checkpoint `folder` of `window`.
  void restore(const std::filesystem::path& folder, std::uint32_t window);
  /// Number of structure and fluid solves so far.
  long structureSolves() const { return structureSolves_; }
  /// Number of fluid solves so far.
  long fluidSolves() const { return fluidSolves_; }

private:
  structure::StructureModel& structure_;
  fluid::FluidModel& fluid_;
  long structureSolves_ = 0;
  long fluidSolves_ = 0;
};

} // namespace fsi::coupler
