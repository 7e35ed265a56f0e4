// The fv model's checkpoint: after BDF2 steps, a model built anew from the same case and
// restored from the checkpoint continues bit for bit (loads, flow rate, pressure drop, and the
// fields' rows in forces.csv), also with a Windkessel outlet whose state it carries; a checkpoint
// of another mesh is refused.
#include "FvTestMeshes.hpp"

#include "common/Config.hpp"
#include "common/Error.hpp"
#include "common/checkpoint/ByteReader.hpp"
#include "common/checkpoint/ByteWriter.hpp"
#include "fluid/fv/FvFluidModel.hpp"

#include <gtest/gtest.h>

using namespace fsi::fluid;
using fsi::common::Config;

namespace {

/// The channel; `outlet` the keys of its outlet patch.
std::string channelCase(const std::string& outlet = "pressure = 0.0\n") {
  return "[fluid]\nmodel = \"fv\"\nmesh = \"mesh.msh\"\ndensity = 1.0\nviscosity = 0.01\n"
         "flow_rate_patch = \"left\"\nupstream_patch = \"left\"\ndownstream_patch = \"right\"\n"
         "[fluid.patches.left]\ntype = \"velocity_inlet\"\nspeed = 1.0\n"
         "[fluid.patches.right]\ntype = \"pressure_outlet\"\n" + outlet +
         "[fluid.patches.bottom]\ntype = \"wall\"\n[fluid.patches.top]\ntype = \"symmetry\"\n"
         "[fluid.patches.back]\ntype = \"empty\"\n[fluid.patches.front]\ntype = \"empty\"\n"
         "[fluid.bodies.plate]\npatch = \"bottom\"\naxis_point = [0.5, 0.0, 0.0]\naxis_direction = [0.0, 0.0, 1.0]\n"
         "[fluid.motion]\nmethod = \"none\"\n";
}

const std::vector<fsi::transport::BodyKinematics> plate{{"plate", 0.0, 0.0, 0.0, false}};

/// One coupled window: save, a first try, restore, the real solve, accept (as the coupler does).
FluidResult window(FluidModel& m, int k, double dt) {
  m.saveState();
  m.advance(k * dt, dt, plate);
  m.restoreState();
  const FluidResult r = m.advance(k * dt, dt, plate);
  m.accept((k + 1) * dt);
  return r;
}

/// Windows of the case from the start, and again from a checkpoint written halfway: the same
/// results bit for bit. Returns the checkpoint.
std::string expectRestoredModelContinues(const Config& config) {
  const double dt = 0.05;
  const int windows = 8, at = 4;
  auto reference = makeFvFluidModel(config, {});
  std::vector<FluidResult> expected;
  for (int k = 0; k < windows; ++k) expected.push_back(window(*reference, k, dt));

  auto first = makeFvFluidModel(config, {});
  for (int k = 0; k < at; ++k) window(*first, k, dt);
  fsi::common::ByteWriter out;
  first->writeCheckpoint(out);
  std::string bytes = out.take();
  first.reset();
  // 40 cells, 10x4 + 11x4 + 10x5 ... faces: u, uOld, p per cell, four face arrays
  EXPECT_GT(bytes.size(), 7u * 40 * 8);

  auto second = makeFvFluidModel(config, {});
  fsi::common::ByteReader in(bytes, "fluid.ckpt");
  second->readCheckpoint(in);
  in.expectEnd();
  for (int k = at; k < windows; ++k) {
    const FluidResult r = window(*second, k, dt);
    EXPECT_EQ(r.loads.size(), 1u);
    if (r.loads.size() != 1u) break;
    EXPECT_EQ(r.loads[0].momentPressure, expected[k].loads[0].momentPressure) << "window " << k;
    EXPECT_EQ(r.loads[0].momentViscous, expected[k].loads[0].momentViscous) << "window " << k;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(r.loads[0].force[c], expected[k].loads[0].force[c]) << "window " << k;
    EXPECT_EQ(r.flowRate, expected[k].flowRate) << "window " << k;
    EXPECT_EQ(r.pressureDrop, expected[k].pressureDrop) << "window " << k;
  }
  EXPECT_NE(expected[windows - 1].loads[0].momentViscous, expected[at].loads[0].momentViscous); // the flow develops
  EXPECT_EQ(second->bodyNames(), std::vector<std::string>{"plate"});
  return bytes;
}

} // namespace

TEST(FvCheckpoint, RestoredModelContinuesBitForBit) {
  const auto dir = fsi::fluid::fv::test::scratchDir("fv_checkpoint");
  fsi::fluid::fv::test::makeBoxMesh(dir / "mesh.msh", fsi::fluid::fv::test::BoxCells::Hexahedra, 10, 4, 1, 2.0, 0.5, 0.1);
  std::string bytes;
  for (const std::string outlet : {"pressure = 0.0\n", "[fluid.patches.right.windkessel]\nproximal_resistance = 20.0\n"
                                                        "compliance = 0.002\ndistal_resistance = 200.0\n"}) {
    const std::string written = expectRestoredModelContinues(Config::fromString(channelCase(outlet), dir / "case.toml"));
    if (bytes.empty()) bytes = written;
  }

  // the same case on a finer mesh cannot take this state
  fsi::fluid::fv::test::makeBoxMesh(dir / "mesh.msh", fsi::fluid::fv::test::BoxCells::Hexahedra, 12, 4, 1, 2.0, 0.5, 0.1);
  auto finer = makeFvFluidModel(Config::fromString(channelCase(), dir / "case.toml"), {});
  fsi::common::ByteReader again(bytes, "fluid.ckpt");
  try {
    finer->readCheckpoint(again);
    FAIL() << "a state of another mesh was restored";
  } catch (const fsi::Error& e) {
    EXPECT_NE(std::string(e.what()).find("written for a mesh of 40 cells"), std::string::npos) << e.what();
  }
}
