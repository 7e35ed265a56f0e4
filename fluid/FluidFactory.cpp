#include "common/Config.hpp"
#include "common/Error.hpp"
#include "fluid/FluidModel.hpp"
#include "fluid/LumpedFluidModel.hpp"
#include "fluid/PrescribedFluidModel.hpp"
#include "fluid/fv/FvFluidModel.hpp"
#include "fluid/fv/FvSettings.hpp"

namespace fsi::fluid {

using common::Range;

namespace {

std::unique_ptr<FluidModel> makeLumped(const common::Config& c) {
  LumpedParameters p;
  p.density = c.real("fluid.density", p.density, Range::positive(), "kg/m^3");
  p.leafletArea = c.real("fluid.leaflet_area", p.leafletArea, Range::positive(), "m^2");
  p.leverArm = c.real("fluid.lever_arm", p.leverArm, Range::positive(), "m");
  p.addedInertia = c.real("fluid.added_inertia", p.addedInertia, Range::nonNegative(), "kg m^2");
  p.damping = c.real("fluid.damping", p.damping, Range::nonNegative(), "N m s/rad");
  p.drag = c.real("fluid.drag", p.drag, Range::nonNegative(), "N m s^2/rad^2");
  p.orificeArea = c.real("fluid.orifice_area", p.orificeArea, Range::positive(), "m^2");
  p.dischargeCoefficient = c.real("fluid.discharge_coefficient", p.dischargeCoefficient, Range::leftOpen(0, 1));
  const auto waveform = c.existingFile("fluid.waveform");
  try {
    return std::make_unique<LumpedFluidModel>(p, common::TimeTable::read(waveform));
  } catch (const Error& e) {
    throw Error(common::concat(c.where("fluid.waveform"), ": ", e.what()));
  }
}

} // namespace

std::unique_ptr<FluidModel> makeFluidModel(const common::Config& config, const std::filesystem::path& outputDir) {
  const std::string model = config.text("fluid.model", std::nullopt, {"fv", "lumped", "prescribed"});
  if (model == "prescribed")
    return std::make_unique<PrescribedFluidModel>(config.real("fluid.moment", std::nullopt, {}, "N m"));
  if (model == "lumped") return makeLumped(config);
  return makeFvFluidModel(config, outputDir);
}

std::vector<std::string> checkFluidCase(const common::Config& config) {
  const std::string model = config.text("fluid.model", std::nullopt, {"fv", "lumped", "prescribed"});
  if (model == "fv") return checkFvCase(config);
  return makeFluidModel(config, {})->bodyNames(); // the 0-D models are built at once
}

std::vector<std::string> numericsKeys() { return fv::numericsKeys(); }

} // namespace fsi::fluid
