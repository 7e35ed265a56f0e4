#include "common/Config.hpp"
#include "common/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sys/stat.h>

using fsi::common::Config;
using fsi::common::Range;

namespace {

/// Runs `f` and returns the fsi::Error message it throws ("" when it does not throw).
template <class F> std::string errorOf(F&& f) {
  try {
    f();
  } catch (const fsi::Error& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(Config, TypedLookupsWithDefaults) {
  const auto c = Config::fromString("[time]\ndt = 2e-5\nend = 1\n[coupling]\nscheme = \"weak\"\nmax = 4\n");
  EXPECT_DOUBLE_EQ(c.real("time.dt", std::nullopt, Range::positive()), 2e-5);
  EXPECT_DOUBLE_EQ(c.real("time.end", std::nullopt), 1.0); // an integer is accepted as a real
  EXPECT_EQ(c.text("coupling.scheme", std::nullopt, {"weak", "strong"}), "weak");
  EXPECT_EQ(c.integer("coupling.max", std::nullopt), 4);
  EXPECT_DOUBLE_EQ(c.real("coupling.w", 0.01), 0.01);
  EXPECT_NE(c.resolvedToml().find("w = 0.01"), std::string::npos);
}

TEST(Config, WrongTypeNamesFileKeyAndAccepted) {
  const auto c = Config::fromString("[time]\ndt = \"fast\"\n", "/cases/x/case.toml");
  const std::string e = errorOf([&] { c.real("time.dt", std::nullopt, Range::positive(), "s"); });
  EXPECT_NE(e.find("/cases/x/case.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("[time] dt"), std::string::npos) << e;
  EXPECT_NE(e.find("is a string"), std::string::npos) << e;
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;
}

TEST(Config, OutOfRangeAndUnknownChoice) {
  const auto c = Config::fromString("[time]\ndt = -1e-5\n[coupling]\nscheme = \"tight\"\n");
  const std::string e1 = errorOf([&] { c.real("time.dt", std::nullopt, Range::positive(), "s"); });
  EXPECT_NE(e1.find("out of range"), std::string::npos) << e1;
  const std::string e2 = errorOf([&] { c.text("coupling.scheme", "weak", {"weak", "strong"}); });
  EXPECT_NE(e2.find("\"weak\", \"strong\""), std::string::npos) << e2;
}

TEST(Config, UnknownKeyListsAcceptedKeys) {
  const auto c = Config::fromString("[time]\ndt = 1e-5\nedn = 1\n[bogus]\nx = 1\n");
  c.real("time.dt", std::nullopt);
  c.real("time.end", 1.0);
  const std::string e = errorOf([&] { c.rejectUnknown({"time"}); });
  EXPECT_NE(e.find("[time] edn"), std::string::npos) << e;
  EXPECT_NE(e.find("dt, end"), std::string::npos) << e;
  const std::string all = errorOf([&] { c.rejectUnknown(); });
  EXPECT_FALSE(all.empty());
  EXPECT_TRUE(errorOf([&] {
                Config::fromString("[time]\ndt = 1\n").rejectUnknown({"fluid"});
              }).empty());
}

TEST(Config, OverridesAndMissingFiles) {
  const auto dir = std::filesystem::temp_directory_path() / "fsi_config_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "case.toml") << "[time]\ndt = 1e-5\n[fluid]\nwaveform = \"none.csv\"\n";
  }
  const auto c = Config::load(dir / "case.toml", {"time.dt=2e-5", "coupling.scheme=strong"});
  EXPECT_DOUBLE_EQ(c.real("time.dt", std::nullopt), 2e-5);
  EXPECT_EQ(c.text("coupling.scheme", std::nullopt), "strong"); // bare word taken as a string
  const std::string e = errorOf([&] { c.existingFile("fluid.waveform"); });
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;
  EXPECT_NE(e.find("[fluid] waveform"), std::string::npos) << e;
  EXPECT_NE(errorOf([&] { Config::load(dir / "missing.toml"); }).find("no such case file"), std::string::npos);
  EXPECT_NE(errorOf([&] { Config::load(dir / "case.toml", {"dt"}); }).find("section.key=value"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Config, SyntaxErrorGivesLine) {
  const auto dir = std::filesystem::temp_directory_path() / "fsi_config_syntax";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "case.toml") << "[time]\ndt = = 3\n"; }
  const std::string e = errorOf([&] { Config::load(dir / "case.toml"); });
  EXPECT_NE(e.find("case.toml:2"), std::string::npos) << e;
  std::filesystem::remove_all(dir);
}

TEST(Config, OverrideRefusesControlCharactersAndOutOfRangeNumbers) {
  const auto dir = std::filesystem::temp_directory_path() / "fsi_config_override";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "case.toml") << "[time]\ndt = 1e-5\nend = 1\n"; }
  const std::string nl = errorOf([&] { Config::load(dir / "case.toml", {"time.dt=1e-5\nend=1"}); });
  EXPECT_NE(nl.find("holds a newline"), std::string::npos) << nl;
  EXPECT_NE(errorOf([&] { Config::load(dir / "case.toml", {"time.dt=1e-5\tx"}); }).find("a tab"), std::string::npos);
  const std::string big = errorOf([&] { Config::load(dir / "case.toml", {"time.dt=1e400"}); });
  EXPECT_NE(big.find("1e400 is not a valid number"), std::string::npos) << big;
  EXPECT_EQ(big.find("is a string"), std::string::npos) << big;
  EXPECT_NE(errorOf([&] { Config::load(dir / "case.toml", {"time.dt=1.2.3"}); }).find("not a valid number"),
            std::string::npos);
  // bare words are still strings
  EXPECT_EQ(Config::load(dir / "case.toml", {"coupling.scheme=strong"}).text("coupling.scheme", std::nullopt), "strong");
  std::filesystem::remove_all(dir);
}

TEST(Config, FolderAndFifoAreNamedAsSuch) {
  const auto dir = std::filesystem::temp_directory_path() / "fsi_config_kinds";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "folder.toml");
  ASSERT_EQ(::mkfifo((dir / "pipe.toml").c_str(), 0600), 0);
  const std::string folder = errorOf([&] { Config::load(dir / "folder.toml"); });
  EXPECT_NE(folder.find("is a folder"), std::string::npos) << folder;
  const std::string fifo = errorOf([&] { Config::load(dir / "pipe.toml"); });
  EXPECT_NE(fifo.find("FIFO"), std::string::npos) << fifo;
  EXPECT_NE(errorOf([&] { Config::load(dir / "none.toml"); }).find("no such case file"), std::string::npos);
  // the same for a file named by a key
  const auto c = Config::fromString("[fluid]\na = \"pipe.toml\"\nb = \"folder.toml\"\n", dir / "case.toml");
  EXPECT_NE(errorOf([&] { c.existingFile("fluid.a"); }).find("FIFO"), std::string::npos);
  EXPECT_NE(errorOf([&] { c.existingFile("fluid.b"); }).find("a folder"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Config, DifferenceFromARecordedConfiguration) {
  const auto dir = std::filesystem::temp_directory_path() / "fsi_config_diff";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "dp.csv") << "0,0\n"; }
  auto read = [&](const std::string& text) {
    auto c = Config::fromString(text, dir / "case.toml");
    c.real("time.dt", std::nullopt);
    c.real("time.end", std::nullopt);
    c.real("coupling.w", 0.01);
    c.reals("fluid.point", std::vector<double>{0.1, 0.2, 0.3});
    c.existingFile("fluid.waveform");
    return c;
  };
  const auto a = read("[time]\ndt = 2e-5\nend = 0.06\n[fluid]\nwaveform = \"dp.csv\"\n");
  const std::string recorded = a.resolvedToml();
  EXPECT_FALSE(read("[time]\ndt = 2e-5\nend = 0.1\n[fluid]\nwaveform = \"dp.csv\"\n")
                   .differenceFrom(recorded, {"time.end"})
                   .has_value());
  const auto d = read("[time]\ndt = 2e-5\nend = 0.06\n[coupling]\nw = 0.02\n[fluid]\nwaveform = \"dp.csv\"\n")
                     .differenceFrom(recorded, {"time.end"});
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(*d, "[coupling] w = 0.02 now, 0.01 recorded");
  // one unit in the last place is a difference: the comparison is exact
  char dt[40];
  std::snprintf(dt, sizeof dt, "%.17g", std::nextafter(2e-5, 1.0));
  const auto e = read(std::string("[time]\ndt = ") + dt + "\nend = 0.06\n[fluid]\nwaveform = \"dp.csv\"\n")
                     .differenceFrom(recorded, {"time.end"});
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->find("[time] dt"), std::string::npos) << *e;
  // every difference, in key order; the first is differenceFrom's
  const auto all = read("[time]\ndt = 2e-5\nend = 0.07\n[coupling]\nw = 0.02\n[fluid]\nwaveform = \"dp.csv\"\n"
                        "point = [0.1, 0.2, 0.4]\n")
                       .differencesFrom(recorded, {});
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0], "[coupling] w = 0.02 now, 0.01 recorded");
  EXPECT_NE(all[1].find("[fluid] point = [0.1, 0.2, 0.4] now, [0.1, 0.2, 0.3] recorded"), std::string::npos) << all[1];
  EXPECT_NE(all[2].find("[time] end = 0.07 now, 0.06 recorded"), std::string::npos) << all[2];
  EXPECT_TRUE(a.differencesFrom(recorded, {}).empty());
  EXPECT_EQ(a.inputFiles().at("fluid.waveform"), (dir / "dp.csv").lexically_normal());
  std::filesystem::remove_all(dir);
}

TEST(Config, NonAsciiTextOnlyInCommentsAndOneLineStrings) {
  // accepted: comments, and the string of key = "..." (toml++ 3.3 reaches undefined behaviour
  // testing such characters for whitespace anywhere else)
  const auto ok = Config::fromString("# Δp in Pa\n[fluid]\nname = \"Müller\" # ü\nx = 2 # 24°\ny = 'é'\n");
  EXPECT_EQ(ok.text("fluid.name", std::nullopt), "Müller");
  EXPECT_EQ(ok.text("fluid.y", std::nullopt), "é");
  for (const char* bad : {"[fluid]\nx = [1, \"é\"]\n", "[fluid]\nx = 0[''''\xef\xba\xbf''\n", "[fluid]\nΔ = 1\n",
                          "[fluid]\nx = \"\"\"é\"\"\"\n", "[fluid]\nx = 'a' # é\ny = 1 é\n"}) {
    const std::string e = errorOf([&] { Config::fromString(bad); });
    EXPECT_NE(e.find("not ASCII"), std::string::npos) << bad << ": " << e;
  }
}
