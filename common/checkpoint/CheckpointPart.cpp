#include "common/checkpoint/CheckpointPart.hpp"

#include "common/Error.hpp"
#include "common/FaultInjection.hpp"
#include "common/checkpoint/AtomicFile.hpp"
#include "common/checkpoint/ByteReader.hpp"
#include "common/checkpoint/ByteWriter.hpp"
#include "common/checkpoint/Crc32.hpp"

#include <cstring>

namespace fsi::common {

namespace {
constexpr char magic[8] = {'F', 'S', 'I', 'C', 'K', 'P', 'T', '\n'};
constexpr std::uint32_t formatVersion = 2; // 2: the strong scheme keeps the last accepted kinematics
} // namespace

CheckpointFile writeCheckpointPart(const std::filesystem::path& folder, const CheckpointPart& part) {
  ByteWriter w;
  w.raw(magic, sizeof magic);
  w.u32(formatVersion);
  w.text(part.process);
  w.u32(part.window);
  w.f64(part.time);
  w.u64(part.outputs.size());
  for (const auto& [file, bytes] : part.outputs) {
    w.text(file);
    w.u64(bytes);
  }
  w.text(part.payload);
  w.u32(crc32c(w.bytes()));
  const std::string name = partFileName(part.process);
  std::function<void()> halfway;
  if (faultRequested(part.process, "pause-checkpoint", part.window))
    halfway = [&] { blockForever("stopped halfway through writing " + (folder / name).string()); };
  writeFileAtomically(folder / name, w.bytes(), halfway);
  return CheckpointFile{name, w.size(), crc32(w.bytes())};
}

CheckpointPart decodeCheckpointPart(const std::string& bytes, const std::string& name) {
  FSI_CHECK(bytes.size() >= sizeof magic + 4 && std::memcmp(bytes.data(), magic, sizeof magic) == 0, name,
            ": not a checkpoint file (no FSICKPT header)");
  const std::string_view body(bytes.data(), bytes.size() - 4);
  ByteReader tail(std::string_view(bytes).substr(bytes.size() - 4), name);
  const std::uint32_t stored = tail.u32();
  FSI_CHECK(stored == crc32c(body), name, ": checksum mismatch (stored ", crcText(stored), ", computed ",
            crcText(crc32c(body)), "): the file is damaged or was not completely written");
  ByteReader r(body, name);
  r.raw(sizeof magic);
  const std::uint32_t version = r.u32();
  FSI_CHECK(version == formatVersion, name, ": checkpoint format ", version, ", this program reads format ",
            formatVersion);
  CheckpointPart part;
  part.process = r.text(64);
  part.window = r.u32();
  part.time = r.f64();
  const std::size_t outputs = r.count(1000, "number of outputs");
  for (std::size_t i = 0; i < outputs; ++i) {
    std::string file = r.text(4096);
    part.outputs[file] = r.u64();
  }
  part.payload = r.text(r.left());
  r.expectEnd();
  return part;
}

CheckpointPart readCheckpointPart(const std::filesystem::path& folder, const std::string& process,
                                  std::uint32_t window) {
  const auto file = folder / partFileName(process);
  CheckpointPart part = decodeCheckpointPart(readWholeFile(file, maxPartBytes), file.string());
  FSI_CHECK(part.process == process, file.string(), ": holds the state of ", part.process, ", not of ", process);
  FSI_CHECK(part.window == window, file.string(), ": holds window ", part.window, ", the checkpoint is of window ",
            window);
  return part;
}

} // namespace fsi::common
