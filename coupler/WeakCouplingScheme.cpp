#include "coupler/WeakCouplingScheme.hpp"

#include "coupler/CouplingData.hpp"
#include "coupler/SolverLink.hpp"
#include "common/checkpoint/ByteReader.hpp"
#include "common/checkpoint/ByteWriter.hpp"

namespace fsi::coupler {

WindowResult WeakCouplingScheme::runWindow(std::uint32_t window, double t, double dt) {
  const Step step{window, 0, t, dt, transport::Action::Advance};
  const auto [kinematics, loads] = link_.solveStructureThenFluid(step, relaxed_);
  checkDivergence(kinematics.bodies, settings_.alphaLimit, window, t);
  checkTaken(loads, window, t);

  WindowResult result;
  result.kinematics = kinematics.bodies;
  result.loads = loads;
  result.iterations = 1;
  const Eigen::VectorXd computed = momentsOf(loads.bodies);
  const Eigen::VectorXd applied = momentsOf(blend(relaxed_, loads.bodies, 0.0));
  const double size = computed.lpNorm<Eigen::Infinity>();
  const double change = (computed - applied).lpNorm<Eigen::Infinity>();
  result.residual = size > 0.0 ? change / size : change;
  relaxed_ = blend(relaxed_, loads.bodies, settings_.relaxation.at(t + dt));
  return result;
}

void WeakCouplingScheme::writeCheckpoint(common::ByteWriter& out) const {
  out.section("weak");
  writeLoads(out, relaxed_);
}

void WeakCouplingScheme::readCheckpoint(common::ByteReader& in) {
  in.section("weak");
  relaxed_ = readLoads(in);
}

} // namespace fsi::coupler
