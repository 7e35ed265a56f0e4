/// \file StructureFactory.cpp
/// Builds a StructureModel from the `[structure]` section of a case configuration.

#include "common/Config.hpp"
#include "common/Error.hpp"
#include "common/Log.hpp"
#include "structure/CvodeIntegrator.hpp"
#include "structure/HingedValveModel.hpp"
#include "structure/NewmarkIntegrator.hpp"
#include "structure/StructureModel.hpp"

#include <numbers>
#include <string>
#include <vector>

namespace fsi::structure {

namespace {

using common::Config;
using common::Range;

constexpr double degree = std::numbers::pi / 180.0; // [rad/deg]

/// The per-body settings of the configuration, in its units (angles in degrees).
struct BodyKeys {
  double inertia = 0.0;            // [kg m^2]
  double closedDeg = 0.0;          // [deg]
  double openDeg = 0.0;            // [deg]
  double initialDeg = 0.0;         // [deg]
  double initialOmega = 0.0;       // [rad/s]
  double spring = 0.0;             // [N m/rad]
  double restDeg = 0.0;            // [deg]
  double damping = 0.0;            // [N m s/rad]
  double restitution = 0.0;        // [-]
  double minReboundOmega = 1e-2;   // [rad/s]
  bool initialGiven = false;       // initial_deg set explicitly
  bool restGiven = false;          // rest_deg set explicitly
};

/// Reads the body keys of `section`; `defaults` gives the value of every key not set there.
/// initial_deg and rest_deg default to the section's closed_deg unless `defaults` had them set.
BodyKeys readBodyKeys(const Config& config, const std::string& section, const BodyKeys& defaults) {
  const auto key = [&](const char* name) { return section + "." + name; };
  BodyKeys k;
  k.inertia = config.real(key("inertia"), defaults.inertia, Range::positive(), "kg m^2");
  k.closedDeg = config.real(key("closed_deg"), defaults.closedDeg, Range::closed(-180.0, 180.0), "deg");
  k.openDeg = config.real(key("open_deg"), defaults.openDeg, Range{k.closedDeg, 180.0, true, false}, "deg");
  k.initialGiven = defaults.initialGiven || config.has(key("initial_deg"));
  k.initialDeg = config.real(key("initial_deg"), defaults.initialGiven ? defaults.initialDeg : k.closedDeg,
                             Range::closed(k.closedDeg, k.openDeg), "deg");
  k.initialOmega = config.real(key("initial_omega"), defaults.initialOmega, Range{}, "rad/s");
  const bool intoClosed = k.initialDeg == k.closedDeg && k.initialOmega < 0.0;
  const bool intoOpen = k.initialDeg == k.openDeg && k.initialOmega > 0.0;
  FSI_CHECK(!intoClosed && !intoOpen,
            config.where(key("initial_omega")), " = ", k.initialOmega,
            " rad/s points into the stop the body starts at (initial_deg = ", k.initialDeg,
            "): accepted values are those moving away from it, or 0");
  k.spring = config.real(key("spring"), defaults.spring, Range::nonNegative(), "N m/rad");
  k.restGiven = defaults.restGiven || config.has(key("rest_deg"));
  k.restDeg = config.real(key("rest_deg"), defaults.restGiven ? defaults.restDeg : k.closedDeg,
                          Range::closed(-180.0, 180.0), "deg");
  k.damping = config.real(key("damping"), defaults.damping, Range::nonNegative(), "N m s/rad");
  k.restitution = config.real(key("restitution"), defaults.restitution, Range{0.0, 1.0, false, true}, "");
  k.minReboundOmega = config.real(key("min_rebound_omega"), defaults.minReboundOmega, Range::positive(), "rad/s");
  return k;
}

HingeBody toBody(const std::string& name, const BodyKeys& k) {
  HingeBody b;
  b.name = name;
  b.inertia = k.inertia;
  b.closedAngle = k.closedDeg * degree;
  b.openAngle = k.openDeg * degree;
  b.spring = k.spring;
  b.restAngle = k.restDeg * degree;
  b.damping = k.damping;
  b.restitution = k.restitution;
  b.minReboundOmega = k.minReboundOmega;
  return b;
}

std::unique_ptr<TimeIntegrator> makeIntegrator(const Config& config, const std::string& which) {
  // Every integrator's keys are read whatever the choice, so switching `integrator` alone is valid.
  const double gamma = config.real("structure.gamma", 0.5, Range::closed(0.5, 1.0), "");
  const double beta = config.real("structure.beta", (gamma + 0.5) * (gamma + 0.5) / 4.0,
                                  Range::closed(0.5 * gamma, 1.0), "");
  CvodeOptions options;
  options.method = config.text("structure.method", "bdf", {"bdf", "adams"}) == "bdf" ? CvodeMethod::Bdf
                                                                                      : CvodeMethod::Adams;
  options.relTol = config.real("structure.rtol", 1e-8, Range{0.0, 1e-2, true, false}, "");
  options.absTol = config.real("structure.atol", 1e-10, Range::positive(), "rad, rad/s");
  options.maxSteps = config.integer("structure.max_steps", 100000, Range{1.0, 1e9, false, false});
  const double rhoInfinity = config.real("structure.rho_infinity", 0.5, Range::closed(0.0, 1.0), "");
  if (which == "newmark") return std::make_unique<NewmarkIntegrator>(beta, gamma);
  if (which == "generalized_alpha")
    return std::make_unique<NewmarkIntegrator>(NewmarkIntegrator::generalizedAlpha(rhoInfinity));
  return std::make_unique<CvodeIntegrator>(options);
}

} // namespace

std::vector<std::string> bodyNamesOf(const Config& config) {
  const std::string model = config.text("structure.model", "bileaflet", {"bileaflet", "tilting_disc", "hinged_plate"});
  if (model == "bileaflet") return {"left", "right"};
  if (model == "hinged_plate") return {"plate"};
  return {"disc"};
}

std::unique_ptr<StructureModel> makeStructureModel(const Config& config) {
  const std::string model = config.text("structure.model", "bileaflet", {"bileaflet", "tilting_disc", "hinged_plate"});
  const std::string integrator =
      config.text("structure.integrator", "newmark", {"newmark", "generalized_alpha", "cvode"});

  BodyKeys defaults;
  const std::vector<std::string> names = bodyNamesOf(config);
  if (model == "bileaflet") {
    // St. Jude Medical Hemodynamic Plus 27 mm: pyrolytic-carbon leaflet (2000 kg/m^3), inertia
    // computed with ABAQUS, rotation limited between 24 deg (closed) and 84 deg (open).
    defaults.inertia = 9.51e-9;
    defaults.closedDeg = 24.0;
    defaults.openDeg = 84.0;
  } else if (model == "hinged_plate") {
    // One plate on a hinge, no valve behind it: its inertia and stops are the case's.
    for (const char* key : {"inertia", "closed_deg", "open_deg"})
      FSI_CHECK(config.has(std::string("structure.") + key) || config.has(std::string("structure.plate.") + key),
                config.where(std::string("structure.") + key), " is required for model \"hinged_plate\" (no default)");
    defaults.inertia = 1.0;
    defaults.closedDeg = -180.0;
    defaults.openDeg = 180.0;
  } else {
    // Monoleaflet tilting disc: pyrolytic-carbon disc (2000 kg/m^3) of 25 mm diameter and 0.8 mm
    // thickness, m = 7.854e-4 kg, pivoting about a chord-parallel axis 3 mm off its centre
    // (minor orifice ~35 % of the area): I = m (R^2/4 + h^2/12) + m d^2 = 3.072e-8 + 7.069e-9
    // = 3.779e-8 kg m^2. Closed in the orifice plane (0 deg), open at 70 deg.
    defaults.inertia = 3.779e-8;
    defaults.closedDeg = 0.0;
    defaults.openDeg = 70.0;
  }

  const BodyKeys shared = readBodyKeys(config, "structure", defaults);
  std::vector<HingeBody> bodies;
  std::vector<double> angles, omegas;
  for (const auto& name : names) {
    const std::string section = "structure." + name;
    const BodyKeys k = config.has(section) ? readBodyKeys(config, section, shared) : shared;
    bodies.push_back(toBody(name, k));
    angles.push_back(k.initialDeg * degree);
    omegas.push_back(k.initialOmega);
  }
  auto result =
      std::make_unique<HingedValveModel>(std::move(bodies), angles, omegas, makeIntegrator(config, integrator));
  const auto& first = result->bodies().front();
  common::logInfo("structure: ", model, " valve, ", names.size(), " bod", names.size() == 1 ? "y" : "ies",
                  " (I = ", first.inertia, " kg m^2, stops ", first.closedAngle / degree, "..",
                  first.openAngle / degree, " deg), integrator ", result->integrator().name());
  return result;
}

} // namespace fsi::structure
