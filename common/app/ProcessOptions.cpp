#include "common/app/ProcessOptions.hpp"

#include "common/Error.hpp"
#include "common/Log.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace fsi::common {

std::filesystem::path caseFileOf(const std::filesystem::path& arg) {
  if (std::filesystem::is_directory(arg)) return arg / "case.toml";
  return arg;
}

ProcessOptions parseProcessOptions(int argc, char** argv, const std::string& program, bool allowStandalone) {
  ProcessOptions o;
  auto usage = [&] {
    std::cout << "usage: " << program << " --case CASE [--run-id ID] [--out DIR] [--set section.key=value]...\n"
              << "       [--heartbeat-timeout SECONDS]" << (allowStandalone ? " [--standalone]" : "") << "\n";
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      FSI_CHECK(i + 1 < argc, program, ": option ", a, " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      usage();
      std::exit(0);
    } else if (a == "--case") {
      o.caseFile = caseFileOf(value());
    } else if (a == "--set") {
      o.overrides.push_back(value());
    } else if (a == "--run-id") {
      o.runId = value();
    } else if (a == "--out") {
      o.outputDir = value();
    } else if (a == "--heartbeat-timeout") {
      const std::string v = value();
      char* end = nullptr;
      const double s = std::strtod(v.c_str(), &end);
      FSI_CHECK(*end == '\0' && s > 0, program, ": --heartbeat-timeout ", v, ": a positive number of seconds is accepted");
      o.heartbeat.timeout = std::chrono::milliseconds(static_cast<long>(s * 1000));
      o.heartbeat.period = std::min(std::chrono::milliseconds(200), o.heartbeat.timeout / 5);
    } else if (a == "--standalone" && allowStandalone) {
      o.standalone = true;
    } else {
      usage();
      throw Error(concat(program, ": unknown option ", a));
    }
  }
  FSI_CHECK(!o.caseFile.empty(), program, ": --case is required");
  FSI_CHECK(o.standalone || !o.runId.empty(), program, ": --run-id is required (scripts/run chooses one)");
  return o;
}

ProcessCase loadProcessCase(int argc, char** argv, const std::string& program, bool allowStandalone) {
  ProcessOptions options = parseProcessOptions(argc, argv, program, allowStandalone);
  Config config = Config::load(options.caseFile, options.overrides);
  RunSettings run = readRunSettings(config, options.outputDir);
  std::filesystem::create_directories(run.outputDir);
  return ProcessCase{std::move(options), std::move(config), std::move(run)};
}

ReportedError logFailure(const std::exception& error) {
  logError(error.what());
  return ReportedError(error.what());
}

int runMain(const std::string& program, int (*body)(int, char**), int argc, char** argv) {
  setLogName(program);
  try {
    return body(argc, argv);
  } catch (const ReportedError&) {
    return 1;
  } catch (const std::exception& e) {
    logError(e.what());
    return 1;
  }
}

} // namespace fsi::common
