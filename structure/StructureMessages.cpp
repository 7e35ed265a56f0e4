#include "structure/StructureMessages.hpp"

#include "common/Error.hpp"

namespace fsi::structure {

transport::Kinematics kinematicsMessage(const StructureModel& model) {
  transport::Kinematics k;
  const auto state = model.state();
  const auto& names = model.bodyNames();
  for (std::size_t i = 0; i < state.size(); ++i)
    k.bodies.push_back({names[i], state[i].theta, state[i].omega, state[i].alpha, state[i].stop != StopSide::None});
  return k;
}

std::vector<double> momentsFromLoads(const StructureModel& model, const std::vector<transport::BodyLoads>& loads) {
  const auto& names = model.bodyNames();
  std::vector<double> m(names.size(), 0.0);
  if (loads.empty()) return m;
  FSI_CHECK(loads.size() == names.size(), "fsi-structure: received loads for ", loads.size(), " bodies, the model has ",
            names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    bool found = false;
    for (const auto& l : loads)
      if (l.body == names[i]) {
        m[i] = l.moment();
        found = true;
      }
    FSI_CHECK(found, "fsi-structure: no load received for body \"", names[i], "\"");
  }
  return m;
}

} // namespace fsi::structure
