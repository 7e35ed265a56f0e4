// A coupled run (in-process link) checkpointed at a window and continued by new objects built
// from the same case gives the uninterrupted run's history.csv bit for bit: weak coupling
// (constant and ramped w), strong coupling with IQN-ILS (reused windows) and Aitken.
#include "common/Config.hpp"
#include "common/CsvWriter.hpp"
#include "common/app/RunOutput.hpp"
#include "common/checkpoint/CheckpointStore.hpp"
#include "coupler/CouplingRun.hpp"
#include "coupler/CouplingScheme.hpp"
#include "coupler/CouplingSettings.hpp"
#include "coupler/local/LocalSolverLink.hpp"
#include "fluid/FluidModel.hpp"
#include "structure/StructureModel.hpp"
#include "tests/support/ScratchFolder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

using namespace fsi;

namespace {

std::filesystem::path caseDir() {
  const auto dir = test::scratchFolder("fsi_coupler_checkpoint", false);
  std::ofstream(dir / "dp.csv") << "0,0\n0.01,300\n0.1,600\n";
  return dir;
}

/// A run of `toml` into `out`; `interval` windows between checkpoints; resumed from the newest
/// checkpoint in `out` when `resume`. Every object is new, as in new processes.
void runInto(const std::string& toml, const std::filesystem::path& out, bool resume) {
  const auto config = common::Config::fromString(toml, caseDir() / "case.toml");
  auto structure = structure::makeStructureModel(config);
  auto fluid = fluid::makeFluidModel(config, {});
  coupler::LocalSolverLink link(*structure, *fluid);
  auto scheme = coupler::makeCouplingScheme(config, link);
  const auto settings = coupler::readCouplingSettings(config);
  const auto run = common::readRunSettings(config, out);
  std::filesystem::create_directories(out);
  coupler::CouplingRunOptions options;
  options.inertias = structure->inertias();
  std::optional<common::CheckpointPart> part;
  if (resume) {
    const auto found = common::CheckpointStore(out / "checkpoint").latest();
    ASSERT_TRUE(found.has_value());
    link.restore(found->folder, found->manifest.window);
    part = common::readCheckpointPart(found->folder, "coupler", found->manifest.window);
    std::map<std::filesystem::path, std::uint64_t> sizes;
    for (const auto& [f, bytes] : part->outputs) sizes[out / f] = bytes;
    common::continueCsvFiles(sizes);
    options.resumed = &*part;
  }
  coupler::runCoupling(run, *scheme, link, options);
  common::continueCsvFiles({});
}

/// history.csv without the wall_time column (the last one).
std::string historyWithoutWallTime(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

void checkResumeIsBitIdentical(const std::string& name, const std::string& coupling) {
  const std::string base = "[time]\ndt = 2e-5\nend = 0.006\n[fluid]\nmodel = \"lumped\"\nwaveform = \"dp.csv\"\n"
                           "[structure]\nmodel = \"bileaflet\"\n[coupling]\n" + coupling;
  const auto root = caseDir() / name;
  std::filesystem::remove_all(root);
  runInto(base, root / "full", false);
  // 120 of 300 windows, a checkpoint every 50: the newest is of window 99; the 20 rows after it
  // are dropped by the resume
  auto cut = base;
  cut.replace(cut.find("end = 0.006"), 11, "end = 0.0024");
  runInto(cut + "[checkpoint]\ninterval = 50\n", root / "cut", false);
  ASSERT_EQ(common::CheckpointStore(root / "cut" / "checkpoint").latest()->manifest.window, 99u);
  runInto(base, root / "cut", true);
  const std::string a = historyWithoutWallTime(root / "full" / "history.csv");
  const std::string b = historyWithoutWallTime(root / "cut" / "history.csv");
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 301);
  EXPECT_EQ(a, b) << name;
}

} // namespace

TEST(CouplingCheckpoint, WeakCouplingResumesBitForBit) { checkResumeIsBitIdentical("weak", "scheme = \"weak\"\n"); }

TEST(CouplingCheckpoint, WeakCouplingWithRampedRelaxationResumesBitForBit) {
  checkResumeIsBitIdentical("ramp", "scheme = \"weak\"\nw_rule = \"ramp\"\nw_max = 0.3\nramp_start = 0.001\n"
                                    "ramp_time = 0.003\n");
}

TEST(CouplingCheckpoint, StrongCouplingWithIqnIlsResumesBitForBit) {
  checkResumeIsBitIdentical("iqn", "scheme = \"strong\"\nacceleration = \"iqn-ils\"\nreuse = 8\n");
}

TEST(CouplingCheckpoint, StrongCouplingWithAitkenResumesBitForBit) {
  checkResumeIsBitIdentical("aitken", "scheme = \"strong\"\nacceleration = \"aitken\"\n");
}

TEST(CouplingCheckpoint, HugeFluidMomentStopsTheRun) {
  // Δp = 1e308 Pa: the moment is finite, but M/I is far above alpha_limit
  const auto dir = caseDir();
  std::ofstream(dir / "huge.csv") << "0,0\n0.001,1e308\n";
  const auto config = common::Config::fromString(
      "[time]\ndt = 2e-5\nend = 0.002\n[fluid]\nmodel = \"lumped\"\nwaveform = \"huge.csv\"\n[coupling]\nw = 1\n",
      dir / "case.toml");
  auto structure = structure::makeStructureModel(config);
  auto fluid = fluid::makeFluidModel(config, {});
  coupler::LocalSolverLink link(*structure, *fluid);
  auto scheme = coupler::makeCouplingScheme(config, link);
  coupler::CouplingRunOptions options;
  options.inertias = structure->inertias();
  try {
    coupler::runCoupling(common::readRunSettings(config, dir / "huge"), *scheme, link, options);
    FAIL() << "the run went on";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("above [coupling] alpha_limit"), std::string::npos) << e.what();
  }
}

TEST(CouplingCheckpoint, WallIntervalAndKeep) {
  // wall_interval = 1 ns: a checkpoint after every window but the last; keep = 3 of them
  const auto config = common::Config::fromString(
      "[time]\ndt = 2e-5\nend = 2e-4\n[fluid]\nmodel = \"prescribed\"\nmoment = 1e-5\n"
      "[checkpoint]\nwall_interval = 1e-9\nkeep = 3\n",
      caseDir() / "case.toml");
  auto structure = structure::makeStructureModel(config);
  auto fluid = fluid::makeFluidModel(config, {});
  coupler::LocalSolverLink link(*structure, *fluid);
  auto scheme = coupler::makeCouplingScheme(config, link);
  const auto out = caseDir() / "wall";
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  const auto summary = coupler::runCoupling(common::readRunSettings(config, out), *scheme, link, {});
  EXPECT_EQ(summary.checkpoints, 9);
  std::vector<std::string> kept;
  for (const auto& e : std::filesystem::directory_iterator(out / "checkpoint")) kept.push_back(e.path().filename());
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(kept, (std::vector<std::string>{"window-000000006", "window-000000007", "window-000000008"}));
}
