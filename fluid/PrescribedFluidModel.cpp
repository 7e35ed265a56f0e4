#include "fluid/PrescribedFluidModel.hpp"

namespace fsi::fluid {

FluidResult PrescribedFluidModel::advance(double, double, const std::vector<transport::BodyKinematics>& bodies) {
  FluidResult r;
  for (const auto& b : bodies) {
    transport::BodyLoads l;
    l.body = b.body;
    l.momentPressure = moment_;
    r.loads.push_back(l);
  }
  return r;
}

} // namespace fsi::fluid
