/// \file CheckpointFuzzer.cpp
/// Fuzz harness: a checkpoint part file, decoded, and its payload read by the models a resumed
/// run restores (structure, lumped fluid, weak and strong coupling with IQN-ILS), whatever the
/// checksum says (the first byte picks the model; the rest is the part file, checksum included,
/// or, with bit 7 of the first byte set, a bare payload).

#include "FuzzSupport.hpp"

#include "common/Config.hpp"
#include "common/checkpoint/ByteReader.hpp"
#include "common/checkpoint/CheckpointPart.hpp"
#include "coupler/CouplingScheme.hpp"
#include "coupler/local/LocalSolverLink.hpp"
#include "fluid/FluidModel.hpp"
#include "structure/StructureModel.hpp"

using namespace fsi;

namespace {
struct Models {
  common::Config config = common::Config::fromString(
      "[fluid]\nmodel = \"lumped\"\nwaveform = \"pressure.csv\"\n[coupling]\nscheme = \"strong\"\n",
      fuzz::scratch() / "case.toml");
  common::Config weakConfig = common::Config::fromString(
      "[fluid]\nmodel = \"lumped\"\nwaveform = \"pressure.csv\"\n", fuzz::scratch() / "case.toml");
  std::unique_ptr<structure::StructureModel> structure = structure::makeStructureModel(config);
  std::unique_ptr<fluid::FluidModel> fluid = fluid::makeFluidModel(config, {});
  coupler::LocalSolverLink link{*structure, *fluid};
  std::unique_ptr<coupler::CouplingScheme> strong = coupler::makeCouplingScheme(config, link);
  std::unique_ptr<coupler::CouplingScheme> weak = coupler::makeCouplingScheme(weakConfig, link);
};
Models* models = nullptr;
} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::ofstream(fuzz::scratch() / "pressure.csv") << "0,0\n0.1,500\n";
  models = new Models;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int which = data[0] & 3;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  fuzz::expectCleanOutcome([&] {
    std::string payload = bytes;
    if (!(data[0] & 0x80)) payload = common::decodeCheckpointPart(bytes, "part.ckpt").payload;
    common::ByteReader in(payload, "payload");
    switch (which) {
    case 0: models->structure->readCheckpoint(in); break;
    case 1: models->fluid->readCheckpoint(in); break;
    default:
      in.section("coupler-run"); // as the coupler reads its part
      in.u32();
      in.i64();
      (which == 2 ? models->weak : models->strong)->readCheckpoint(in);
      break;
    }
  });
  return 0;
}
