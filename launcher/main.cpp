/// \file main.cpp
/// fsi-run: checks a case, starts fsi-structure, fsi-fluid and fsi-coupler on it, shows the
/// progress, and takes the run down cleanly when any process fails or stops answering.

#include "common/Config.hpp"
#include "common/Log.hpp"
#include "common/app/ProcessOptions.hpp"
#include "common/app/RunOutput.hpp"
#include "coupler/CouplingSettings.hpp"
#include "fluid/FluidModel.hpp"
#include "launcher/ProcessGroup.hpp"
#include "structure/StructureModel.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <thread>
#include <unistd.h>

using namespace fsi;

namespace {

std::atomic<int> interrupted{0};
void onSignal(int s) { interrupted = s; }

struct LauncherOptions {
  std::filesystem::path caseFile;
  std::vector<std::string> overrides;
  std::filesystem::path outputDir;
  double heartbeatTimeout = 3.0;
  bool checkOnly = false;
};

void usage() {
  std::cout << "usage: fsi-run CASE [--out DIR] [--set section.key=value]... [--heartbeat-timeout SECONDS] [--check]\n"
               "  CASE      a case folder holding case.toml, or a .toml file\n"
               "  --out     output folder (default: [output] dir of the case, relative to the case folder)\n"
               "  --set     override any key of the case, e.g. --set coupling.scheme=strong\n"
               "  --check   check the case and exit without starting a run\n";
}

LauncherOptions parse(int argc, char** argv) {
  LauncherOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      FSI_CHECK(i + 1 < argc, "fsi-run: option ", a, " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      usage();
      std::exit(0);
    } else if (a == "--out") o.outputDir = std::filesystem::absolute(value());
    else if (a == "--set") o.overrides.push_back(value());
    else if (a == "--check") o.checkOnly = true;
    else if (a == "--heartbeat-timeout") {
      const std::string v = value();
      char* end = nullptr;
      o.heartbeatTimeout = std::strtod(v.c_str(), &end);
      FSI_CHECK(*end == '\0' && o.heartbeatTimeout > 0, "fsi-run: --heartbeat-timeout ", v,
                ": a positive number of seconds is accepted");
    } else if (!a.empty() && a[0] == '-') {
      usage();
      throw Error("fsi-run: unknown option " + a);
    } else {
      FSI_CHECK(o.caseFile.empty(), "fsi-run: more than one case given (", o.caseFile.string(), ", ", a, ")");
      o.caseFile = common::caseFileOf(a);
    }
  }
  FSI_CHECK(!o.caseFile.empty(), "fsi-run: no case given (try fsi-run cases/lumped_bileaflet)");
  return o;
}

std::string makeRunId() {
  char host[64] = {};
  gethostname(host, sizeof host - 1);
  std::random_device rd;
  std::ostringstream id;
  id << host << "-" << getpid() << "-" << std::hex << rd();
  return id.str();
}

/// First line and last complete line of a text file ("" when missing); reads only the file's tail.
std::pair<std::string, std::string> firstAndLastLine(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string first;
  if (!std::getline(in, first)) return {};
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(static_cast<std::streamoff>(first.size()) + 1, size - 8192);
  if (from >= size) return {first, ""};
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  in.seekg(from);
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  const auto end = tail.rfind('\n');
  if (end == std::string::npos) return {first, ""};
  tail.resize(end); // drop a row still being written (no newline yet)
  const auto begin = tail.rfind('\n');
  const bool tailStartsARow = from == static_cast<std::streamoff>(first.size()) + 1;
  if (begin == std::string::npos && !tailStartsARow) return {first, ""}; // the row began before the tail
  return {first, tail.substr(begin == std::string::npos ? 0 : begin + 1)};
}

/// Last error line of a process log, for the launcher's summary.
std::string lastError(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find(" error: ") != std::string::npos) last = line.substr(line.find(" error: ") + 8);
  return last;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::string f;
  std::istringstream in(s);
  while (std::getline(in, f, ',')) out.push_back(f);
  return out;
}

/// Progress line from the last row of history.csv.
std::string progress(const std::filesystem::path& history, double end, double wall) {
  const auto [header, last] = firstAndLastLine(history);
  if (last.empty()) return "starting";
  try {
  const auto names = split(header), values = split(last);
  std::ostringstream out;
  out.precision(4);
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) {
    const std::string& n = names[i];
    if (n == "time") out << "t " << std::stod(values[i]) * 1e3 << "/" << end * 1e3 << " ms";
    else if (n == "window") out << "  window " << values[i];
    else if (n == "iterations") out << "  it " << values[i];
    else if (n.rfind("theta_", 0) == 0) out << "  " << n.substr(6) << " " << std::stod(values[i]) * 180 / M_PI << " deg";
    else if (n == "wall_time") out << "  " << std::stod(values[i]) * 1e3 << " ms/window";
  }
  out << "  (" << wall << " s)";
  return out.str();
  } catch (const std::exception&) {
    return "running";
  }
}

int launch(int argc, char** argv) {
  const LauncherOptions o = parse(argc, argv);
  // Check everything before anything starts or is written.
  const auto config = common::Config::load(o.caseFile, o.overrides);
  const auto run = common::readRunSettings(config, o.outputDir);
  const auto structure = structure::makeStructureModel(config);
  const auto fluid = fluid::makeFluidModel(config, {});
  coupler::readCouplingSettings(config);
  config.rejectUnknown();
  if (o.checkOnly) {
    std::cout << config.file().string() << ": the case is valid (" << run.windows() << " windows)\n";
    return 0;
  }

  std::filesystem::create_directories(run.outputDir);
  const auto resolved = run.outputDir / "case.resolved.toml";
  {
    std::ofstream out(resolved);
    out << "# Configuration used by this run: " << config.file().string() << " with every default filled in.\n"
        << config.resolvedToml() << "\n";
    FSI_CHECK(out.good(), resolved.string(), ": cannot write");
  }
  for (const char* f : {"history.csv", "events.csv"}) std::filesystem::remove(run.outputDir / f);

  std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe").parent_path();
  const std::string runId = makeRunId();
  const std::string timeout = common::concat(o.heartbeatTimeout);
  launcher::ProcessGroup group;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  for (const char* name : {"fsi-structure", "fsi-fluid", "fsi-coupler"}) {
    const auto log = run.outputDir / (std::string(name).substr(4) + ".log");
    std::filesystem::remove(log);
    group.start(name, {(self / name).string(), "--case", resolved.string(), "--run-id", runId, "--out",
                       run.outputDir.string(), "--heartbeat-timeout", timeout},
                log);
  }
  common::logInfo("run ", runId, ": ", config.file().string(), " -> ", run.outputDir.string());

  const bool tty = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  auto lastShown = start - std::chrono::hours(1);
  std::optional<std::size_t> firstFailure;
  auto failedAt = std::chrono::steady_clock::time_point::max(); // when the first process failed
  const auto grace = std::chrono::milliseconds(static_cast<long>(o.heartbeatTimeout * 1000) + 2000);
  bool interruptedSent = false;
  while (!group.allEnded()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (std::size_t i : group.poll()) {
      const auto& e = group.exit(i);
      if (!e.ok() && !firstFailure) {
        firstFailure = i;
        failedAt = std::chrono::steady_clock::now();
      }
      if (!e.ok()) common::logError(group.name(i), " ", e.describe());
    }
    if (interrupted && !interruptedSent) {
      if (tty) std::fputc('\n', stderr);
      common::logError("interrupted: stopping all processes");
      group.signalAll(SIGTERM);
      interruptedSent = true;
    }
    if (failedAt != std::chrono::steady_clock::time_point::max() && std::chrono::steady_clock::now() - failedAt > grace) {
      common::logError("processes still running ", std::chrono::duration<double>(grace).count(),
                       " s after the failure: terminating them");
      group.signalAll(SIGKILL);
      failedAt = std::chrono::steady_clock::time_point::max();
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - lastShown > (tty ? std::chrono::milliseconds(250) : std::chrono::milliseconds(5000))) {
      lastShown = now;
      const std::string line = progress(run.outputDir / "history.csv", run.end,
                                        std::chrono::duration<double>(now - start).count());
      if (tty) std::fprintf(stderr, "\r\033[K%s", line.c_str());
      else std::fprintf(stderr, "%s\n", line.c_str());
    }
  }
  if (tty) std::fputc('\n', stderr);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (interrupted) {
    common::logError("run interrupted; outputs so far are in ", run.outputDir.string());
    return 130;
  }
  if (firstFailure) {
    const std::size_t i = *firstFailure;
    const auto log = run.outputDir / (group.name(i).substr(4) + ".log");
    const std::string reason = lastError(log);
    std::ostringstream others;
    for (std::size_t j = 0; j < group.size(); ++j)
      if (j != i) others << " " << group.name(j) << ": " << group.exit(j).describe() << ";";
    common::logError("run failed: ", group.name(i), " ", group.exit(i).describe(),
                     reason.empty() ? "" : " (" + reason + ")", ";", others.str(), " logs in ",
                     run.outputDir.string());
    return 1;
  }
  // All three exited 0: the coupler only does so after the last window.
  const std::string last = firstAndLastLine(run.outputDir / "history.csv").second;
  FSI_CHECK(!last.empty() && std::stod(split(last).front()) >= run.end - 0.5 * run.dt,
            "run ended without reaching [time] end = ", run.end, " s (see the logs in ", run.outputDir.string(), ")");
  common::logInfo("run finished in ", wall, " s: ", progress(run.outputDir / "history.csv", run.end, wall));
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  common::setLogName("fsi-run");
  try {
    return launch(argc, argv);
  } catch (const std::exception& e) {
    common::logError(e.what());
    return 2;
  }
}
