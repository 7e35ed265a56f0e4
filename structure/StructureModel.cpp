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

} // namespace fsi::structure
