#include "common/Config.hpp"
#include "common/Error.hpp"
#include "fluid/FluidModel.hpp"
#include "fluid/LumpedFluidModel.hpp"
#include "fluid/PrescribedFluidModel.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsi;

TEST(LumpedFluidModel, MomentFromPressureAddedInertiaAndDrag) {
  fluid::LumpedParameters p;
  p.leafletArea = 2e-4;
  p.leverArm = 4e-3;
  p.addedInertia = 3e-8;
  p.damping = 1e-7;
  p.drag = 2e-8;
  fluid::LumpedFluidModel m(p, common::TimeTable({0.0, 1.0}, {0.0, 1000.0}));
  const double theta = 0.5, omega = 10.0, alpha = 2000.0;
  const auto r = m.advance(0.1, 0.1, {{"left", theta, omega, alpha, false}});
  ASSERT_EQ(r.loads.size(), 1u);
  EXPECT_NEAR(r.pressureDrop, 200.0, 1e-12); // table at t + dt = 0.2 s
  EXPECT_NEAR(r.loads[0].momentPressure, 200.0 * 2e-4 * 4e-3 * std::cos(theta) - 3e-8 * alpha, 1e-18);
  EXPECT_NEAR(r.loads[0].momentViscous, -1e-7 * omega - 2e-8 * omega * omega, 1e-18);
}

TEST(LumpedFluidModel, FlowRateMatchesTheStudysSteadyPoint) {
  // The study: 542 Pa at 213 ml/s with the valve fully open (84 degrees); the default
  // discharge coefficient is calibrated on this point.
  fluid::LumpedParameters p;
  fluid::LumpedFluidModel m(p, common::TimeTable({0.0}, {542.0}));
  const double open = 84.0 * M_PI / 180.0;
  const auto r = m.advance(0.0, 1e-3, {{"left", open, 0, 0, true}, {"right", open, 0, 0, true}});
  EXPECT_NEAR(r.flowRate, 213e-6, 0.02 * 213e-6);
}

TEST(FluidFactory, RejectsUnknownModelAndMissingWaveform) {
  try {
    fluid::makeFluidModel(common::Config::fromString("[fluid]\nmodel = \"spectral\"\n"), {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("\"fv\", \"lumped\", \"prescribed\""), std::string::npos) << e.what();
  }
  try {
    fluid::makeFluidModel(common::Config::fromString("[fluid]\nmodel = \"lumped\"\nwaveform = \"nope.csv\"\n"), {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("[fluid] waveform"), std::string::npos) << e.what();
  }
  const auto prescribed = fluid::makeFluidModel(common::Config::fromString("[fluid]\nmodel = \"prescribed\"\nmoment = 2e-5\n"), {});
  const auto r = prescribed->advance(0, 1e-3, {{"a", 0, 0, 0, false}, {"b", 1, 0, 0, false}});
  ASSERT_EQ(r.loads.size(), 2u);
  EXPECT_EQ(r.loads[1].moment(), 2e-5);
}
