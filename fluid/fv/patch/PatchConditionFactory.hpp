#pragma once
/// \file PatchConditionFactory.hpp
/// Builds the condition object of a configured patch.

#include "fluid/fv/patch/PatchCondition.hpp"

#include <memory>

namespace fsi::fluid::fv {

/// The condition of `spec` (the valid type names are those of patchTypeName()).
/// `density` [kg/m^3] is the fluid's (for a total pressure).
std::unique_ptr<PatchCondition> makePatchCondition(const PatchSpec& spec, double density);

} // namespace fsi::fluid::fv
