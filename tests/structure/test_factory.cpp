// makeStructureModel(): models, defaults, integrators and the errors on invalid [structure] keys.

#include "StructureTestSupport.hpp"
#include "common/Config.hpp"
#include "common/Error.hpp"
#include "structure/HingedValveModel.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace fsi::structure::test {
namespace {

using common::Config;

std::unique_ptr<StructureModel> build(const std::string& structure) {
  return makeStructureModel(Config::fromString("[structure]\n" + structure + "\n"));
}

const HingedValveModel& hinged(const StructureModel& model) {
  const auto* h = dynamic_cast<const HingedValveModel*>(&model);
  EXPECT_NE(h, nullptr);
  return *h;
}

/// The message of the fsi::Error thrown by build(structure), or "" when none is thrown.
std::string errorOf(const std::string& structure) {
  try {
    build(structure);
  } catch (const fsi::Error& e) {
    return e.what();
  }
  return "";
}

TEST(Factory, BileafletDefaultsAreStJudeHp27) {
  const auto model = build("");
  EXPECT_EQ(model->bodyNames(), (std::vector<std::string>{"left", "right"}));
  EXPECT_EQ(model->inertias(), (std::vector<double>{9.51e-9, 9.51e-9}));
  for (const auto& s : model->state()) {
    EXPECT_DOUBLE_EQ(s.theta, 24.0 * degree);
    EXPECT_EQ(s.omega, 0.0);
    EXPECT_EQ(s.stop, StopSide::Closed);
  }
  const auto& h = hinged(*model);
  for (const auto& b : h.bodies()) {
    EXPECT_DOUBLE_EQ(b.closedAngle, 24.0 * degree);
    EXPECT_DOUBLE_EQ(b.openAngle, 84.0 * degree);
    EXPECT_EQ(b.spring, 0.0);
    EXPECT_EQ(b.damping, 0.0);
    EXPECT_EQ(b.restitution, 0.0);
  }
  EXPECT_EQ(h.integrator().name().rfind("newmark(beta=0.25, gamma=0.5", 0), 0u);
}

TEST(Factory, TiltingDiscHasOneEccentricDisc) {
  const auto model = build("model = \"tilting_disc\"\nintegrator = \"cvode\"\nmethod = \"adams\"");
  EXPECT_EQ(model->bodyNames(), (std::vector<std::string>{"disc"}));
  // 25 mm x 0.8 mm pyrolytic-carbon disc (2000 kg/m^3), pivot 3 mm off centre.
  const double m = 2000.0 * 3.14159265358979 * 0.0125 * 0.0125 * 0.8e-3;
  const double inertia = m * (0.0125 * 0.0125 / 4 + 0.8e-3 * 0.8e-3 / 12) + m * 3e-3 * 3e-3;
  EXPECT_NEAR(model->inertias()[0], inertia, 1e-3 * inertia);
  const auto& h = hinged(*model);
  EXPECT_EQ(h.bodies()[0].closedAngle, 0.0);
  EXPECT_DOUBLE_EQ(h.bodies()[0].openAngle, 70.0 * degree);
  EXPECT_EQ(model->state()[0].stop, StopSide::Closed);
  EXPECT_NE(h.integrator().name().find("cvode(adams"), std::string::npos);
}

TEST(Factory, KeysAndPerBodyOverrides) {
  const auto model = build("integrator = \"newmark\"\nbeta = 0.3025\ngamma = 0.6\ninertia = 1e-8\n"
                           "closed_deg = 20\nopen_deg = 80\ninitial_deg = 40\ninitial_omega = 1.5\n"
                           "spring = 1e-5\nrest_deg = 30\ndamping = 1e-8\nrestitution = 0.3\n"
                           "min_rebound_omega = 0.5\n"
                           "[structure.right]\ninitial_deg = 80\ninitial_omega = 0\ninertia = 2e-8\n");
  const auto& h = hinged(*model);
  const HingeBody& left = h.bodies()[0];
  const HingeBody& right = h.bodies()[1];
  EXPECT_EQ(left.inertia, 1e-8);
  EXPECT_EQ(right.inertia, 2e-8);
  EXPECT_DOUBLE_EQ(left.closedAngle, 20.0 * degree);
  EXPECT_DOUBLE_EQ(right.openAngle, 80.0 * degree);
  EXPECT_DOUBLE_EQ(left.restAngle, 30.0 * degree);
  EXPECT_EQ(left.spring, 1e-5);
  EXPECT_EQ(left.damping, 1e-8);
  EXPECT_EQ(right.restitution, 0.3);
  EXPECT_EQ(right.minReboundOmega, 0.5);
  const auto s = model->state();
  EXPECT_DOUBLE_EQ(s[0].theta, 40.0 * degree);
  EXPECT_EQ(s[0].omega, 1.5);
  EXPECT_EQ(s[0].stop, StopSide::None);
  EXPECT_EQ(s[1].stop, StopSide::Open);
  EXPECT_EQ(h.integrator().name(), "newmark(beta=0.3025, gamma=0.6)");
}

TEST(Factory, UnknownNamesListTheValidOnes) {
  const std::string model = errorOf("model = \"trileaflet\"");
  EXPECT_NE(model.find("[structure] model"), std::string::npos) << model;
  EXPECT_NE(model.find("\"bileaflet\", \"tilting_disc\""), std::string::npos) << model;
  const std::string integrator = errorOf("integrator = \"euler\"");
  EXPECT_NE(integrator.find("[structure] integrator"), std::string::npos) << integrator;
  EXPECT_NE(integrator.find("\"newmark\", \"generalized_alpha\", \"cvode\""), std::string::npos) << integrator;
  const std::string method = errorOf("integrator = \"cvode\"\nmethod = \"rk4\"");
  EXPECT_NE(method.find("[structure] method"), std::string::npos) << method;
  EXPECT_NE(method.find("\"bdf\", \"adams\""), std::string::npos) << method;
}

TEST(Factory, InvalidValuesNameTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"inertia = 0", "[structure] inertia"},
      {"inertia = -1e-9", "[structure] inertia"},
      {"closed_deg = 84\nopen_deg = 24", "[structure] open_deg"},
      {"closed_deg = 30\nopen_deg = 30", "[structure] open_deg"},
      {"initial_deg = 90", "[structure] initial_deg"},
      {"initial_deg = 24\ninitial_omega = -1", "[structure] initial_omega"},
      {"restitution = -0.1", "[structure] restitution"},
      {"restitution = 1", "[structure] restitution"},
      {"spring = -1", "[structure] spring"},
      {"damping = -1", "[structure] damping"},
      {"min_rebound_omega = 0", "[structure] min_rebound_omega"},
      {"beta = 0.1", "[structure] beta"},
      {"gamma = 0.4", "[structure] gamma"},
      {"integrator = \"cvode\"\nrtol = 0", "[structure] rtol"},
      {"integrator = \"cvode\"\natol = -1", "[structure] atol"},
      {"inertia = \"heavy\"", "[structure] inertia"},
      {"[structure.left]\ninertia = 0", "[structure.left] inertia"},
  };
  for (const auto& [text, key] : cases) {
    const std::string message = errorOf(text);
    EXPECT_NE(message.find(key), std::string::npos) << text << " -> \"" << message << "\"";
    EXPECT_NE(message.find("accepted"), std::string::npos) << text << " -> \"" << message << "\"";
  }
}

// Keys that are not read (friction is not modelled) are left to Config::rejectUnknown(), which
// names them. Both integrators' keys are always read, so switching `integrator` alone is valid.
TEST(Factory, UnreadKeysAreReportedAsUnknown) {
  const Config friction = Config::fromString("[structure]\nfriction = 1e-6\n");
  makeStructureModel(friction);
  try {
    friction.rejectUnknown({"structure"});
    FAIL() << "friction accepted";
  } catch (const fsi::Error& e) {
    EXPECT_NE(std::string(e.what()).find("friction"), std::string::npos) << e.what();
  }
  const Config beta = Config::fromString("[structure]\nintegrator = \"cvode\"\nbeta = 0.25\n");
  makeStructureModel(beta);
  EXPECT_NO_THROW(beta.rejectUnknown({"structure"}));
  const Config fine = Config::fromString("[structure]\nintegrator = \"cvode\"\nrtol = 1e-9\n[structure.left]\n"
                                         "inertia = 1e-8\n");
  makeStructureModel(fine);
  EXPECT_NO_THROW(fine.rejectUnknown({"structure"}));
}

TEST(Factory, StopNames) {
  EXPECT_STREQ(stopName(StopSide::None), "none");
  EXPECT_STREQ(stopName(StopSide::Closed), "closed");
  EXPECT_STREQ(stopName(StopSide::Open), "open");
}

} // namespace
} // namespace fsi::structure::test
