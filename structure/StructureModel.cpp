#include "structure/StructureModel.hpp"

namespace fsi::structure {

const char* stopName(StopSide side) {
  switch (side) {
  case StopSide::Closed: return "closed";
  case StopSide::Open: return "open";
  case StopSide::None: break;
  }
  return "none";
}

std::map<std::string, std::pair<double, double>> stopsByBody(const StructureModel& model) {
  std::map<std::string, std::pair<double, double>> stops;
  const auto s = model.stops();
  for (std::size_t b = 0; b < model.bodyNames().size(); ++b) stops[model.bodyNames()[b]] = s[b];
  return stops;
}

} // namespace fsi::structure
