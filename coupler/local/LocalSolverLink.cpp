#include "coupler/local/LocalSolverLink.hpp"

#include "common/app/RunCheckpoint.hpp"
#include "common/checkpoint/ByteReader.hpp"
#include "common/checkpoint/ByteWriter.hpp"
#include "structure/StructureMessages.hpp"

namespace fsi::coupler {

LocalSolverLink::LocalSolverLink(structure::StructureModel& structure, fluid::FluidModel& fluid)
    : structure_(structure), fluid_(fluid) {
  fluid_.setAngleLimits(structure::stopsByBody(structure));
}

transport::Kinematics LocalSolverLink::solveStructure(const Step& step, const std::vector<transport::BodyLoads>& loads) {
  common::startSolve(structure_, step.action);
  structure_.advance(step.t, step.dt, structure::momentsFromLoads(structure_, loads));
  ++structureSolves_;
  return structure::kinematicsMessage(structure_);
}

transport::Loads LocalSolverLink::solveFluid(const Step& step, const std::vector<transport::BodyKinematics>& kinematics) {
  common::startSolve(fluid_, step.action);
  ++fluidSolves_;
  return fluid::loadsMessage(fluid_.advance(step.t, step.dt, kinematics));
}

void LocalSolverLink::accept(const Step& step) {
  structure_.accept();
  fluid_.accept(step.t + step.dt);
}

std::vector<common::CheckpointFile> LocalSolverLink::checkpoint(const Step& step, const std::filesystem::path& folder) {
  common::ByteWriter s, f;
  structure_.writeCheckpoint(s);
  fluid_.writeCheckpoint(f);
  return {common::writeCheckpointPart(folder, {"structure", step.window, step.t, {}, s.take()}),
          common::writeCheckpointPart(folder, {"fluid", step.window, step.t, {}, f.take()})};
}

void LocalSolverLink::restore(const std::filesystem::path& folder, std::uint32_t window) {
  const auto s = common::readCheckpointPart(folder, "structure", window);
  const auto f = common::readCheckpointPart(folder, "fluid", window);
  common::ByteReader rs(s.payload, "structure.ckpt"), rf(f.payload, "fluid.ckpt");
  structure_.readCheckpoint(rs);
  fluid_.readCheckpoint(rf);
  rs.expectEnd();
  rf.expectEnd();
}

} // namespace fsi::coupler
