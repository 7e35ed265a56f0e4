// HingedValveModel checkpoints: a model restored from a checkpoint in a new process (here, a new
// model built from the same case) continues bit for bit, with both integrators, through impacts.

#include "common/Config.hpp"
#include "common/Error.hpp"
#include "common/checkpoint/ByteReader.hpp"
#include "common/checkpoint/ByteWriter.hpp"
#include "structure/StructureModel.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fsi::structure {
namespace {

std::unique_ptr<StructureModel> build(const std::string& integrator) {
  return makeStructureModel(common::Config::fromString("[structure]\nintegrator = \"" + integrator +
                                                       "\"\nrestitution = 0.3\n"));
}

/// Moment of window k: opening, then closing, so both stops are hit and left.
double moment(int k) { return 1e-4 * std::sin(2 * M_PI * k / 600.0); }

std::vector<BodyState> window(StructureModel& m, int k, double dt, std::vector<StopEvent>* events = nullptr) {
  m.saveState();
  m.advance(k * dt, dt, {moment(k + 1), 0.8 * moment(k + 1)});
  m.accept();
  for (const auto& e : m.takeEvents())
    if (events) events->push_back(e);
  return m.state();
}

void expectSame(const std::vector<BodyState>& a, const std::vector<BodyState>& b, int k) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].theta, b[i].theta) << "window " << k << " body " << i;
    EXPECT_EQ(a[i].omega, b[i].omega) << "window " << k << " body " << i;
    EXPECT_EQ(a[i].alpha, b[i].alpha) << "window " << k << " body " << i;
    EXPECT_EQ(a[i].stop, b[i].stop) << "window " << k << " body " << i;
  }
}

class StructureCheckpoint : public ::testing::TestWithParam<const char*> {};

TEST_P(StructureCheckpoint, RestoredModelContinuesBitForBit) {
  const double dt = 1e-4;
  const int windows = 900, at = 437;
  auto reference = build(GetParam());
  std::vector<std::vector<BodyState>> expected;
  std::vector<StopEvent> expectedEvents, events;
  for (int k = 0; k < windows; ++k) expected.push_back(window(*reference, k, dt, k >= at ? &expectedEvents : nullptr));

  auto first = build(GetParam());
  for (int k = 0; k < at; ++k) window(*first, k, dt);
  common::ByteWriter out;
  first->writeCheckpoint(out);
  const std::string bytes = out.take();
  first.reset();

  auto second = build(GetParam());
  common::ByteReader in(bytes, "structure.ckpt");
  second->readCheckpoint(in);
  in.expectEnd();
  for (int k = at; k < windows; ++k) expectSame(window(*second, k, dt, &events), expected[k], k);
  // the continued part has impacts on both stops, at the same instants
  EXPECT_GE(expectedEvents.size(), 4u);
  ASSERT_EQ(events.size(), expectedEvents.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].time, expectedEvents[i].time);
    EXPECT_EQ(events[i].impactVelocity, expectedEvents[i].impactVelocity);
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, StructureCheckpoint, ::testing::Values("newmark", "generalized_alpha", "cvode"));

TEST(StructureCheckpoint, AnotherValveIsRefused) {
  auto bileaflet = build("newmark");
  common::ByteWriter out;
  bileaflet->writeCheckpoint(out);
  auto disc = makeStructureModel(common::Config::fromString("[structure]\nmodel = \"tilting_disc\"\n"));
  common::ByteReader in(out.bytes(), "structure.ckpt");
  try {
    disc->readCheckpoint(in);
    FAIL() << "a bileaflet state was restored into a tilting disc";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("number of bodies"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace fsi::structure
