#include "fluid/fv/patch/WindkesselCondition.hpp"

#include "common/Error.hpp"

#include <cmath>
#include <limits>

namespace fsi::fluid::fv {

WindkesselCondition::WindkesselCondition(const PatchSpec& spec, double density)
    : outlet_(spec, density), w_(*spec.windkessel), capacitor_(w_.initialPressure),
      time_(std::numeric_limits<double>::quiet_NaN()) {}

double WindkesselCondition::capacitorAfter(double dt) const {
  const double rc = w_.distalResistance * w_.compliance;
  return (capacitor_ + dt / w_.compliance * (outflow_ + w_.distalPressure / w_.distalResistance)) / (1.0 + dt / rc);
}

double WindkesselCondition::pressure(double t) const {
  const double dt = std::isnan(time_) ? 0.0 : t - time_;
  return (dt > 0.0 ? capacitorAfter(dt) : capacitor_) + w_.proximalResistance * outflow_;
}

void WindkesselCondition::endStep(double outflow, double t, double dt) {
  capacitor_ = capacitorAfter(dt);
  outflow_ = outflow;
  time_ = t;
}

void WindkesselCondition::setState(const std::vector<double>& state) {
  FSI_CHECK(state.size() == 3 && std::isfinite(state[0]) && std::isfinite(state[1]),
            "Windkessel outlet: a saved state of ", state.size(), " values, expected 3 finite (P_c, Q, time)");
  capacitor_ = state[0];
  outflow_ = state[1];
  time_ = state[2];
}

} // namespace fsi::fluid::fv
