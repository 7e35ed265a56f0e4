#include "common/Config.hpp"
#include "coupler/CouplingScheme.hpp"
#include "coupler/StrongCouplingScheme.hpp"
#include "coupler/WeakCouplingScheme.hpp"

namespace fsi::coupler {

std::unique_ptr<CouplingScheme> makeCouplingScheme(const common::Config& config, SolverLink& link) {
  const CouplingSettings settings = readCouplingSettings(config);
  if (settings.scheme == "weak") return std::make_unique<WeakCouplingScheme>(link, settings);
  return std::make_unique<StrongCouplingScheme>(link, settings);
}

} // namespace fsi::coupler
