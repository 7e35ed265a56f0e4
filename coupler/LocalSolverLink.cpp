#include "coupler/LocalSolverLink.hpp"

#include "common/Error.hpp"

namespace fsi::coupler {

transport::Kinematics LocalSolverLink::solveStructure(const Step& step, const std::vector<transport::BodyLoads>& loads) {
  if (step.action == transport::Action::Advance) structure_.saveState();
  else structure_.restoreState();
  const auto& names = structure_.bodyNames();
  std::vector<double> moments(names.size(), 0.0);
  for (std::size_t i = 0; i < names.size() && !loads.empty(); ++i) {
    FSI_CHECK(i < loads.size() && loads[i].body == names[i], "loads do not match body ", names[i]);
    moments[i] = loads[i].moment();
  }
  structure_.advance(step.t, step.dt, moments);
  ++structureSolves_;
  transport::Kinematics k;
  const auto state = structure_.state();
  for (std::size_t i = 0; i < names.size(); ++i)
    k.bodies.push_back({names[i], state[i].theta, state[i].omega, state[i].alpha,
                        state[i].stop != structure::StopSide::None});
  return k;
}

transport::Loads LocalSolverLink::solveFluid(const Step& step, const std::vector<transport::BodyKinematics>& kinematics) {
  if (step.action == transport::Action::Advance) fluid_.saveState();
  else fluid_.restoreState();
  const auto r = fluid_.advance(step.t, step.dt, kinematics);
  ++fluidSolves_;
  transport::Loads l;
  l.bodies = r.loads;
  l.flowRate = r.flowRate;
  l.pressureDrop = r.pressureDrop;
  return l;
}

void LocalSolverLink::accept(const Step& step) {
  structure_.accept();
  fluid_.accept(step.t + step.dt);
}

} // namespace fsi::coupler
