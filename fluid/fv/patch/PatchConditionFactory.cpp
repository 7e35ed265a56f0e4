#include "fluid/fv/patch/PatchConditionFactory.hpp"

#include "fluid/fv/patch/EmptyCondition.hpp"
#include "fluid/fv/patch/PressureCondition.hpp"
#include "fluid/fv/patch/SymmetryCondition.hpp"
#include "fluid/fv/patch/VelocityInletCondition.hpp"
#include "fluid/fv/patch/WallCondition.hpp"
#include "fluid/fv/patch/WindkesselCondition.hpp"

namespace fsi::fluid::fv {

std::unique_ptr<PatchCondition> makePatchCondition(const PatchSpec& spec, double density) {
  switch (spec.type) {
  case PatchType::Wall: return std::make_unique<WallCondition>(spec.wallVelocity, spec.meshSlideWithin, spec.meshSlideAxis);
  case PatchType::VelocityInlet: return std::make_unique<VelocityInletCondition>(spec);
  case PatchType::PressureInlet:
  case PatchType::PressureOutlet:
    if (spec.windkessel) return std::make_unique<WindkesselCondition>(spec, density);
    return std::make_unique<PressureCondition>(spec, density);
  case PatchType::Symmetry: return std::make_unique<SymmetryCondition>();
  case PatchType::Empty: return std::make_unique<EmptyCondition>();
  }
  return nullptr;
}

} // namespace fsi::fluid::fv
