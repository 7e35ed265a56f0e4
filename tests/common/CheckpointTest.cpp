// Checkpoint building blocks: checksums, the binary encoding, atomic files, part files, the
// checkpoint folders (complete, incomplete, damaged) and CSV files continued after a resume.
#include "common/CsvWriter.hpp"
#include "common/Error.hpp"
#include "common/checkpoint/AtomicFile.hpp"
#include "common/checkpoint/ByteReader.hpp"
#include "common/checkpoint/ByteWriter.hpp"
#include "common/checkpoint/CheckpointPart.hpp"
#include "common/checkpoint/CheckpointStore.hpp"
#include "common/checkpoint/Crc32.hpp"
#include "tests/support/ScratchFolder.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

using namespace fsi::common;

namespace {

std::filesystem::path scratch(const std::string& name) {
  return fsi::test::scratchFolder("fsi_checkpoint_" + name);
}

template <class F> std::string errorOf(F&& f) {
  try {
    f();
  } catch (const fsi::Error& e) {
    return e.what();
  }
  return "";
}

std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

TEST(Checkpoint, ChecksumsOfTheStandardCheckString) {
  EXPECT_EQ(crc32(std::string_view("123456789")), 0xCBF43926u);   // CRC-32/ISO-HDLC check value
  EXPECT_EQ(crc32c(std::string_view("123456789")), 0xE3069283u);  // CRC-32C check value
  EXPECT_EQ(crcText(0x0000abcdu), "0000abcd");
}

TEST(Checkpoint, ValuesRoundTripBitForBit) {
  ByteWriter w;
  const double nan = std::bit_cast<double>(std::uint64_t{0x7ff8dead0000beefull});
  w.section("s");
  w.u8(200);
  w.boolean(true);
  w.u32(0xdeadbeefu);
  w.u64(0x0123456789abcdefull);
  w.i64(-5);
  w.f64(-0.0);
  w.f64(nan);
  w.f64(0.1 + 0.2);
  w.text("left");
  w.reals(std::vector<double>{1.0, std::numeric_limits<double>::denorm_min(), -1e308});
  const std::string bytes = w.take();
  ByteReader r(bytes, "test");
  r.section("s");
  EXPECT_EQ(r.u8(), 200);
  EXPECT_TRUE(r.boolean());
  EXPECT_EQ(r.u32(), 0xdeadbeefu);
  EXPECT_EQ(r.u64(), 0x0123456789abcdefull);
  EXPECT_EQ(r.i64(), -5);
  EXPECT_TRUE(std::signbit(r.f64()));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(r.f64()), 0x7ff8dead0000beefull);
  EXPECT_EQ(r.f64(), 0.1 + 0.2);
  EXPECT_EQ(r.text(), "left");
  EXPECT_EQ(r.reals(3), (std::vector<double>{1.0, std::numeric_limits<double>::denorm_min(), -1e308}));
  r.expectEnd();
}

TEST(Checkpoint, DamagedStreamsGiveErrorsNotCrashes) {
  ByteWriter w;
  w.section("fields");
  w.reals(std::vector<double>(10, 1.0));
  const std::string bytes = w.bytes();
  // truncated anywhere: an error naming the input and the offset
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const std::string cut = bytes.substr(0, n);
    const std::string e = errorOf([&] {
      ByteReader r(cut, "part.ckpt");
      r.section("fields");
      r.reals(10);
    });
    EXPECT_NE(e.find("part.ckpt, byte"), std::string::npos) << n << ": " << e;
  }
  // a count far beyond the data is refused before any allocation
  ByteWriter huge;
  huge.u64(std::uint64_t{1} << 60);
  const std::string h = huge.bytes();
  EXPECT_NE(errorOf([&] { ByteReader(h, "x").reals(); }).find("above the limit"), std::string::npos);
  EXPECT_NE(errorOf([&] { ByteReader(h, "x").text(); }).find("above the limit"), std::string::npos);
  // another section
  const std::string e = errorOf([&] { ByteReader(bytes, "x").section("mesh"); });
  EXPECT_NE(e.find("expected the section \"mesh\", found \"fields\""), std::string::npos) << e;
  // a boolean that is not 0 or 1, data left over
  const std::string two(1, '\2');
  EXPECT_NE(errorOf([&] { ByteReader(two, "x").boolean(); }).find("0 or 1"), std::string::npos);
  EXPECT_NE(errorOf([&] { ByteReader(two, "x").expectEnd(); }).find("left over"), std::string::npos);
}

TEST(Checkpoint, AtomicWriteReplacesTheFileWhole) {
  const auto dir = scratch("atomic");
  writeFileAtomically(dir / "a.bin", "first");
  EXPECT_EQ(slurp(dir / "a.bin"), "first");
  bool called = false;
  writeFileAtomically(dir / "a.bin", "second version", [&] {
    called = true;
    EXPECT_EQ(slurp(dir / "a.bin"), "first"); // halfway through, the old file is still whole
  });
  EXPECT_TRUE(called);
  EXPECT_EQ(slurp(dir / "a.bin"), "second version");
  for (const auto& e : std::filesystem::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "a.bin");
  EXPECT_NE(errorOf([&] { writeFileAtomically(dir / "missing" / "a.bin", "x"); }).find("cannot create"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, PartFileRoundTripAndDamageDetection) {
  const auto dir = scratch("part");
  CheckpointPart part{"fluid", 41, 0.00084, {{"history.csv", 1234}, {"forces.csv", 99}}, std::string("\0state\xff", 7)};
  const CheckpointFile f = writeCheckpointPart(dir, part);
  EXPECT_EQ(f.name, "fluid.ckpt");
  EXPECT_EQ(f.bytes, std::filesystem::file_size(dir / "fluid.ckpt"));
  EXPECT_EQ(f.crc, crc32(slurp(dir / "fluid.ckpt")));
  const CheckpointPart back = readCheckpointPart(dir, "fluid", 41);
  EXPECT_EQ(back.process, "fluid");
  EXPECT_EQ(back.window, 41u);
  EXPECT_EQ(back.time, 0.00084);
  EXPECT_EQ(back.outputs, part.outputs);
  EXPECT_EQ(back.payload, part.payload);
  EXPECT_NE(errorOf([&] { readCheckpointPart(dir, "fluid", 42); }).find("holds window 41"), std::string::npos);
  EXPECT_NE(errorOf([&] { readCheckpointPart(dir, "structure", 41); }).find("structure.ckpt: missing"), std::string::npos);
  // every single flipped byte and every truncation is caught
  const std::string bytes = slurp(dir / "fluid.ckpt");
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string bad = bytes;
    bad[i] = static_cast<char>(bad[i] ^ 0x10);
    EXPECT_FALSE(errorOf([&] { decodeCheckpointPart(bad, "x"); }).empty()) << "byte " << i;
    EXPECT_FALSE(errorOf([&] { decodeCheckpointPart(bytes.substr(0, i), "x"); }).empty()) << "length " << i;
  }
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, LatestSkipsIncompleteAndDamagedCheckpoints) {
  const auto dir = scratch("store");
  const CheckpointStore store(dir / "checkpoint");
  EXPECT_FALSE(store.latest().has_value());
  auto complete = [&](std::uint32_t w) {
    store.prepare(w);
    const auto f = writeCheckpointPart(store.folderOf(w), {"coupler", w, w * 0.1, {}, "state"});
    store.commit(w, w * 0.1, {f});
  };
  complete(9);
  complete(19);
  // window 29: the parts are there, the manifest is not (a crash before the coupler completed it)
  store.prepare(29);
  writeCheckpointPart(store.folderOf(29), {"coupler", 29, 2.9, {}, "state"});
  std::vector<std::string> skipped;
  auto found = store.latest(&skipped);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->manifest.window, 19u);
  EXPECT_EQ(found->manifest.time, 19 * 0.1); // exactly, through the manifest's text
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_NE(skipped[0].find("incomplete"), std::string::npos) << skipped[0];
  // window 19 damaged after it was written: its CRC no longer matches, 9 is used
  { std::ofstream(store.folderOf(19) / "coupler.ckpt", std::ios::binary | std::ios::in | std::ios::out) << "X"; }
  skipped.clear();
  found = store.latest(&skipped);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->manifest.window, 9u);
  ASSERT_EQ(skipped.size(), 2u);
  EXPECT_NE(skipped[1].find("CRC-32"), std::string::npos) << skipped[1];
  // a manifest that does not parse
  { std::ofstream(store.folderOf(9) / CheckpointStore::manifestName) << "format = = 1"; }
  EXPECT_FALSE(store.latest().has_value());
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, PruneKeepsTheNewestCompleteOnes) {
  const auto dir = scratch("prune");
  const CheckpointStore store(dir / "checkpoint");
  for (std::uint32_t w : {1u, 2u, 3u, 4u}) {
    store.prepare(w);
    store.commit(w, w, {writeCheckpointPart(store.folderOf(w), {"coupler", w, double(w), {}, ""})});
  }
  store.prepare(5); // being written
  store.prune(2);
  EXPECT_FALSE(std::filesystem::exists(store.folderOf(1)));
  EXPECT_FALSE(std::filesystem::exists(store.folderOf(2)));
  EXPECT_TRUE(std::filesystem::exists(store.folderOf(3)));
  EXPECT_TRUE(std::filesystem::exists(store.folderOf(4)));
  EXPECT_TRUE(std::filesystem::exists(store.folderOf(5)));
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, ManifestRefusesBadEntries) {
  EXPECT_NE(errorOf([] { CheckpointStore::parseManifest("format = 2\nwindow = 1\ntime = 0.1\n", "m"); }).find("format 2"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              CheckpointStore::parseManifest("format = 1\nwindow = 1\ntime = 0.1\n[files.\"../x\"]\nbytes = 1\ncrc32 = \"00000000\"\n", "m");
            }).find("bad file name"),
            std::string::npos);
  const CheckpointManifest m{7, 0.5, {{"a.ckpt", 10, 0xabcdef01u}}};
  const auto back = CheckpointStore::parseManifest(CheckpointStore::manifestText(m), "m");
  EXPECT_EQ(back.window, 7u);
  EXPECT_EQ(back.files.at(0).crc, 0xabcdef01u);
}

TEST(Checkpoint, CsvFilesContinueAtTheRecordedSize) {
  const auto dir = scratch("csv");
  std::uint64_t atCheckpoint = 0;
  {
    CsvWriter csv(dir / "h.csv", {"t", "x"});
    csv.row({1, 2});
    atCheckpoint = csv.bytes();
    EXPECT_EQ(openCsvFiles().at(dir / "h.csv"), atCheckpoint);
    csv.row({3, 4}); // written after the checkpoint: dropped by the resume
  }
  EXPECT_FALSE(openCsvFiles().count(dir / "h.csv"));
  continueCsvFiles({{dir / "h.csv", atCheckpoint}});
  {
    CsvWriter csv(dir / "h.csv", {"t", "x"});
    csv.row({5, 6});
  }
  EXPECT_EQ(slurp(dir / "h.csv"), "t,x\n1,2\n5,6\n");
  // another header, or fewer bytes than recorded: refused
  EXPECT_NE(errorOf([&] { CsvWriter(dir / "h.csv", {"t", "y"}); }).find("header differs"), std::string::npos);
  continueCsvFiles({{dir / "h.csv", 1000}});
  EXPECT_NE(errorOf([&] { CsvWriter(dir / "h.csv", {"t", "x"}); }).find("fewer than the 1000"), std::string::npos);
  continueCsvFiles({});
  std::filesystem::remove_all(dir);
}
