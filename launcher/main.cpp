/// \file main.cpp
/// fsi-run: checks a case, starts fsi-structure, fsi-fluid and fsi-coupler on it, shows the
/// progress, and takes the run down cleanly when any process fails or stops answering.

#include "common/Config.hpp"
#include "common/Log.hpp"
#include "common/app/ProcessOptions.hpp"
#include "common/app/RunCheckpoint.hpp"
#include "common/app/RunOutput.hpp"
#include "common/checkpoint/AtomicFile.hpp"
#include "common/checkpoint/CheckpointStore.hpp"
#include "launcher/TimeLeft.hpp"
#include "common/transport/Participant.hpp"
#include "coupler/CouplingSettings.hpp"
#include "fluid/FluidModel.hpp"
#include "launcher/OutputLock.hpp"
#include "launcher/ProcessGroup.hpp"
#include "structure/StructureModel.hpp"

#include <algorithm>
#include <iomanip>
#include <atomic>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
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
  std::filesystem::path resumeDir;   // --resume OUTDIR
  std::filesystem::path securityDir; // --security DIR (made by scripts/dds-security)
  std::string runId;                 // --run-id (default: host-pid-random)
  double heartbeatTimeout = 3.0;
  bool checkOnly = false;
  bool secure = false;               // --secure: new DDS Security material in OUT/security
};

void usage() {
  std::cout << "usage: fsi-run CASE [--out DIR | --resume DIR] [--set section.key=value]... [--heartbeat-timeout SECONDS]\n"
               "               [--secure | --security DIR] [--run-id ID] [--check]\n"
               "  CASE        a case folder holding case.toml, or a .toml file\n"
               "  --out       output folder (default: [output] dir of the case, relative to the case folder)\n"
               "  --resume    continue the run whose output folder is DIR from its last complete checkpoint\n"
               "  --set       override any key of the case, e.g. --set coupling.scheme=strong\n"
               "  --secure    DDS Security: a new authority, identities and permissions in OUT/security\n"
               "  --security  DDS Security with the material scripts/dds-security made in DIR\n"
               "  --run-id    the run's identifier (letters, digits, '.', '_', '-')\n"
               "  --check     check the case and exit without starting a run\n";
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
    else if (a == "--resume") o.resumeDir = std::filesystem::absolute(value());
    else if (a == "--set") o.overrides.push_back(value());
    else if (a == "--check") o.checkOnly = true;
    else if (a == "--secure") o.secure = true;
    else if (a == "--security") o.securityDir = std::filesystem::absolute(value());
    else if (a == "--run-id") {
      o.runId = value();
      FSI_CHECK(!o.runId.empty() && o.runId.size() <= 100 &&
                    std::all_of(o.runId.begin(), o.runId.end(),
                                [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'; }),
                "fsi-run: --run-id ", o.runId, ": accepted: 1 to 100 letters, digits, '.', '_' or '-'");
    } else if (a == "--heartbeat-timeout") {
      o.heartbeatTimeout = common::parseSeconds("fsi-run: --heartbeat-timeout", value(), common::minHeartbeatTimeout,
                                                common::maxHeartbeatTimeout);
    } else if (!a.empty() && a[0] == '-') {
      usage();
      throw Error("fsi-run: unknown option " + a);
    } else {
      FSI_CHECK(o.caseFile.empty(), "fsi-run: more than one case given (", o.caseFile.string(), ", ", a, ")");
      o.caseFile = common::caseFileOf(a);
    }
  }
  FSI_CHECK(!o.caseFile.empty(), "fsi-run: no case given (try fsi-run cases/lumped_bileaflet)");
  FSI_CHECK(o.resumeDir.empty() || o.outputDir.empty(), "fsi-run: --resume DIR continues the run in DIR: give --out or --resume, not both");
  FSI_CHECK(!o.secure || o.securityDir.empty(), "fsi-run: give --secure (new material) or --security DIR, not both");
  if (!o.resumeDir.empty()) o.outputDir = o.resumeDir;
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

/// Rows of a CSV file without its header (0 when it does not exist).
long dataRows(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  long lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return std::max(0L, lines - 1);
}


/// "12 s", "3.5 min" or "1.2 h".
std::string duration(double seconds) {
  std::ostringstream out;
  if (seconds < 90) out << std::fixed << std::setprecision(0) << seconds << " s";
  else if (seconds < 5400) out << std::fixed << std::setprecision(1) << seconds / 60 << " min";
  else out << std::fixed << std::setprecision(1) << seconds / 3600 << " h";
  return out.str();
}

/// Progress line from the last row of history.csv, with the time left (when `left` is given)
/// and the number of remeshes so far (rows of remesh.csv next to it, when there are any).
std::string progress(const std::filesystem::path& history, double end, double wall, launcher::TimeLeft* left = nullptr) {
  const auto [header, last] = firstAndLastLine(history);
  if (last.empty()) return "starting";
  try {
  const auto names = split(header), values = split(last);
  std::ostringstream out;
  out.precision(4);
  double t = -1.0;
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) {
    const std::string& n = names[i];
    if (n == "time") t = std::stod(values[i]);
    if (n == "time") out << "t " << std::stod(values[i]) * 1e3 << "/" << end * 1e3 << " ms";
    else if (n == "window") out << "  window " << values[i];
    else if (n == "iterations") out << "  it " << values[i];
    else if (n.rfind("theta_", 0) == 0) out << "  " << n.substr(6) << " " << std::stod(values[i]) * 180 / M_PI << " deg";
    else if (n == "wall_time") out << "  " << std::stod(values[i]) * 1e3 << " ms/window";
  }
  if (const long remeshes = dataRows(history.parent_path() / "remesh.csv"); remeshes > 0)
    out << "  " << remeshes << (remeshes == 1 ? " remesh" : " remeshes");
  out << "  (" << wall << " s";
  if (const double rest = left && t >= 0 ? left->at(t, wall, end) : -1.0; rest >= 0) out << ", ~" << duration(rest) << " left";
  out << ")";
  return out.str();
  } catch (const std::exception&) {
    return "running";
  }
}

/// Sorted copy of a list of names, shown as [a, b].
std::string nameList(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return "[" + s + "]";
}

/// The structure and the fluid must know the same bodies (a fluid that serves any body, such as
/// the lumped model, fits every structure).
void checkBodies(const common::Config& config, const structure::StructureModel& s, std::vector<std::string> fluidBodies) {
  auto structureBodies = s.bodyNames();
  const std::string model = config.text("fluid.model", std::nullopt);
  if (model == "fv" && fluidBodies.empty())
    throw Error(common::concat(
        config.file().string(), ": the fv fluid model has no [fluid.bodies.<name>] sections, so it computes no load "
        "for the structure's bodies ", nameList(structureBodies), ": a coupled run needs one section per body (patch, "
        "axis_point, axis_direction); a case without bodies runs stand-alone: fsi-fluid --case ",
        config.file().string(), " --standalone"));
  if (fluidBodies.empty()) return;
  std::sort(fluidBodies.begin(), fluidBodies.end());
  std::sort(structureBodies.begin(), structureBodies.end());
  FSI_CHECK(fluidBodies == structureBodies, config.file().string(), ": the fluid computes loads on the bodies ",
            nameList(fluidBodies), " ([fluid.bodies.<name>]), the structure (",
            config.text("structure.model", std::nullopt), ") has the bodies ", nameList(structureBodies),
            ": a coupled run needs the same bodies in both");
}

/// True when `path` lies inside `folder` (or is it).
bool inside(const std::filesystem::path& path, const std::filesystem::path& folder) {
  std::error_code ec;
  const auto p = std::filesystem::weakly_canonical(path, ec), f = std::filesystem::weakly_canonical(folder, ec);
  const auto rel = p.lexically_relative(f);
  return !rel.empty() && rel.native().rfind("..", 0) != 0;
}

/// No file of the case may lie in the output folder, which may not be the case folder either:
/// the run writes and removes files there.
void checkInputsOutside(const common::Config& config, const std::filesystem::path& out, bool outGiven) {
  std::error_code ec;
  const bool same = out == config.caseDir() ||
                    (std::filesystem::exists(out, ec) && std::filesystem::equivalent(out, config.caseDir(), ec));
  FSI_CHECK(!same, outGiven ? std::string("fsi-run: --out") : config.where("output.dir"), ": ", out.string(),
            " is the case folder; accepted: a folder of its own (such as ", (config.caseDir() / "output").string(),
            "), so that no file of the case is overwritten");
  FSI_CHECK(!inside(config.file(), out), "the output folder ", out.string(), " holds the case file ",
            config.file().string(), ": choose an output folder that holds no file of the case");
  for (const auto& [key, path] : config.inputFiles())
    FSI_CHECK(!inside(path, out), "the output folder ", out.string(), " holds ", path.string(), ", an input of the case (",
              config.where(key), "): choose an output folder that holds no file of the case");
}

/// Runs scripts/dds-security DIR; throws fsi::Error with its output when it fails.
void makeSecurityMaterial(const std::filesystem::path& dir) {
  const std::string command = common::concat("'", FSI_SECURITY_SCRIPT, "' '", dir.string(), "' 2>&1");
  std::FILE* pipe = ::popen(command.c_str(), "r");
  FSI_CHECK(pipe, "cannot run ", FSI_SECURITY_SCRIPT);
  std::string text;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) text += buf;
  const int status = ::pclose(pipe);
  FSI_CHECK(status == 0, FSI_SECURITY_SCRIPT, " failed: ", text);
}

/// The checkpoint a resumed run starts from, after checking that it belongs to this case.
common::FoundCheckpoint checkpointToResume(const common::Config& config, const common::RunSettings& run) {
  std::vector<std::string> skipped;
  const auto found = common::CheckpointStore(run.outputDir / "checkpoint").latest(&skipped);
  for (const auto& why : skipped) common::logWarning("skipping a checkpoint: ", why);
  FSI_CHECK(found, run.outputDir.string(), ": no complete checkpoint to resume from",
            skipped.empty() ? " (run with [checkpoint] interval or wall_interval set to write some)" : "");
  const auto& folder = found->folder;
  const auto recordedCase = folder / "case.resolved.toml";
  FSI_CHECK(std::filesystem::exists(recordedCase), folder.string(),
            ": the checkpoint does not record its case (case.resolved.toml); it cannot be checked against ",
            config.file().string());
  std::vector<std::string> neutral = common::physicsNeutralKeys();
  for (const auto& [key, path] : config.inputFiles()) neutral.push_back(key); // compared by content below
  std::vector<std::string> ignore = neutral;
  std::string numerics;
  for (const auto& key : fluid::numericsKeys()) {
    ignore.push_back(key);
    numerics += (numerics.empty() ? "" : ", ") + key;
  }
  const std::string recorded = common::readWholeFile(recordedCase, 1 << 24);
  const auto difference = config.differenceFrom(recorded, ignore);
  FSI_CHECK(!difference, "cannot resume from ", folder.string(), ": the case ", config.file().string(),
            " is not the checkpointed run's: ", *difference,
            " (a resumed run may change only [time] end, [output], [checkpoint], [watchdog], [fluid.output]"
            " and the fluid's numerics: ", numerics, ")");
  for (const auto& changed : config.differencesFrom(recorded, neutral))
    common::logWarning("resuming with changed numerics: ", changed, " (the results differ from the checkpointed run's)");
  const auto recordedInputs = folder / "case.inputs.toml";
  if (std::filesystem::exists(recordedInputs)) {
    const auto changed = common::inputsDifference(config, common::readWholeFile(recordedInputs, 1 << 24));
    FSI_CHECK(!changed, "cannot resume from ", folder.string(), ": ", *changed);
  }
  FSI_CHECK(found->manifest.window + 1 < run.windows(), "cannot resume from ", folder.string(), ": it is of window ",
            found->manifest.window, " (t = ", found->manifest.time, " s), the run ends after window ",
            run.windows() - 1, " ([time] end = ", run.end, " s): nothing is left to run");
  return *found;
}

/// The case and its run settings, checked: keys, ranges, files, bodies, output folder.
struct CheckedCase {
  common::Config config;
  common::RunSettings run;
};

/// Checks everything before anything starts or is written; throws fsi::Error on bad input.
CheckedCase checkCase(const LauncherOptions& o) {
  CheckedCase c{common::Config::load(o.caseFile, o.overrides), {}};
  const common::Config& config = c.config;
  c.run = common::readRunSettings(config, o.outputDir);
  const auto structure = structure::makeStructureModel(config);
  auto fluidBodies = fluid::checkFluidCase(config); // the fluid model is built (and meshed) by fsi-fluid alone
  coupler::readCouplingSettings(config);
  config.rejectUnknown();
  checkBodies(config, *structure, std::move(fluidBodies));
  checkInputsOutside(config, c.run.outputDir, !o.outputDir.empty());
  if (!o.securityDir.empty())
    for (const char* name : {"fsi-structure", "fsi-fluid", "fsi-coupler"})
      FSI_CHECK(std::filesystem::is_regular_file(o.securityDir / (std::string(name) + ".xml")), "fsi-run: --security ",
                o.securityDir.string(), ": no ", name, ".xml (make the folder with scripts/dds-security)");
  return c;
}

/// Writes case.resolved.toml (returned: the processes read it) and case.inputs.toml; a new run
/// removes the history of an earlier one.
std::filesystem::path writeRunRecords(const common::Config& config, const common::RunSettings& run, bool resuming) {
  const auto resolved = run.outputDir / "case.resolved.toml";
  {
    std::ofstream out(resolved);
    out << "# Configuration used by this run: " << config.file().string() << " with every default filled in.\n"
        << config.resolvedToml() << "\n";
    FSI_CHECK(out.good(), resolved.string(), ": cannot write");
  }
  {
    std::ofstream out(run.outputDir / "case.inputs.toml");
    out << common::inputsRecord(config);
    FSI_CHECK(out.good(), (run.outputDir / "case.inputs.toml").string(), ": cannot write");
  }
  if (!resuming)
    for (const char* f : {"history.csv", "events.csv"}) std::filesystem::remove(run.outputDir / f);
  return resolved;
}

/// The DDS Security folder of the run: --security's, a new one in the output folder with
/// --secure, or none (empty).
std::filesystem::path securityFolder(const LauncherOptions& o, const common::RunSettings& run) {
  if (!o.secure) return o.securityDir;
  const auto dir = run.outputDir / "security";
  std::filesystem::remove_all(dir);
  makeSecurityMaterial(dir);
  return dir;
}

/// The log of process `name` ("fsi-fluid" -> fluid.log) in the output folder.
std::filesystem::path processLog(const common::RunSettings& run, const std::string& name) {
  return run.outputDir / (name.substr(4) + ".log");
}

/// What the three processes are started with.
struct ProcessInputs {
  std::filesystem::path resolvedCase;
  std::string runId;
  std::optional<common::FoundCheckpoint> from; ///< the checkpoint of a resumed run
  std::filesystem::path securityDir;           ///< empty: no DDS Security
};

/// Starts fsi-structure, fsi-fluid and fsi-coupler in `group`, each with its log in the output folder.
void startProcesses(launcher::ProcessGroup& group, const LauncherOptions& o, const common::RunSettings& run,
                    const ProcessInputs& in) {
  const char* userUri = std::getenv("CYCLONEDDS_URI");
  const std::string baseUri = userUri && *userUri ? userUri : "file://" + transport::loopbackConfigPath();
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe").parent_path();
  const std::string timeout = common::concat(o.heartbeatTimeout);
  for (const char* name : {"fsi-structure", "fsi-fluid", "fsi-coupler"}) {
    const auto log = processLog(run, name);
    std::vector<std::string> args{(self / name).string(), "--case", in.resolvedCase.string(), "--run-id", in.runId,
                                  "--out", run.outputDir.string(), "--heartbeat-timeout", timeout};
    if (in.from) {
      args.insert(args.end(), {"--resume", in.from->folder.string()});
      std::ofstream(log, std::ios::app) << "---- resumed from " << in.from->folder.string() << " (window "
                                        << in.from->manifest.window << ") ----\n";
    } else {
      std::filesystem::remove(log);
    }
    std::vector<std::string> env;
    if (!in.securityDir.empty()) {
      const auto securityConfig = in.securityDir / (std::string(name) + ".xml");
      env.push_back("CYCLONEDDS_URI=" + baseUri + ",file://" + securityConfig.string());
    }
    group.start(name, args, log, env);
  }
}

/// How the supervised processes ended.
struct Supervision {
  std::optional<std::size_t> firstFailure; ///< the process that failed first
  double wall = 0.0;                       ///< seconds from the start to the last exit
};

/// Shows the progress until every process has ended; on the first failure (or an interrupt)
/// stops the others, killing them after a grace time.
Supervision supervise(launcher::ProcessGroup& group, const LauncherOptions& o, const common::RunSettings& run) {
  const bool tty = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  auto lastShown = start - std::chrono::hours(1);
  launcher::TimeLeft timeLeft; // from the rows this launcher sees (a resumed run starts later)
  Supervision s;
  auto failedAt = std::chrono::steady_clock::time_point::max(); // when the first process failed
  const auto grace = std::chrono::milliseconds(static_cast<long>(o.heartbeatTimeout * 1000) + 2000);
  bool interruptedSent = false;
  while (!group.allEnded()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (std::size_t i : group.poll()) {
      const auto& e = group.exit(i);
      if (!e.ok() && !s.firstFailure) {
        s.firstFailure = i;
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
                                        std::chrono::duration<double>(now - start).count(), &timeLeft);
      if (tty) std::fprintf(stderr, "\r\033[K%s", line.c_str());
      else std::fprintf(stderr, "%s\n", line.c_str());
    }
  }
  if (tty) std::fputc('\n', stderr);
  s.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

/// The run's exit status, logged with the reason: 130 interrupted, 1 a process failed, 0 the
/// run reached its end time.
int outcome(const launcher::ProcessGroup& group, const Supervision& s, const common::RunSettings& run) {
  if (interrupted) {
    common::logError("run interrupted; outputs so far are in ", run.outputDir.string());
    return 130;
  }
  if (s.firstFailure) {
    const std::size_t i = *s.firstFailure;
    const auto log = processLog(run, group.name(i));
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
  common::logInfo("run finished in ", s.wall, " s: ", progress(run.outputDir / "history.csv", run.end, s.wall));
  return 0;
}

int launch(int argc, char** argv) {
  const LauncherOptions o = parse(argc, argv);
  const CheckedCase checked = checkCase(o);
  const common::Config& config = checked.config;
  const common::RunSettings& run = checked.run;
  if (o.checkOnly) {
    std::cout << config.file().string() << ": the case is valid (" << run.windows() << " windows)\n";
    return 0;
  }
  const bool resuming = !o.resumeDir.empty();
  FSI_CHECK(!resuming || std::filesystem::is_directory(run.outputDir), "fsi-run: --resume ", run.outputDir.string(),
            ": no such output folder");

  std::filesystem::create_directories(run.outputDir);
  ProcessInputs in;
  in.runId = o.runId.empty() ? makeRunId() : o.runId;
  char host[64] = {};
  gethostname(host, sizeof host - 1);
  const launcher::OutputLock lock(run.outputDir, common::concat("fsi-run pid ", getpid(), " on ", host, ", run ",
                                                                in.runId, ", case ", config.file().string()));
  if (resuming) in.from = checkpointToResume(config, run);
  in.resolvedCase = writeRunRecords(config, run, resuming);
  in.securityDir = securityFolder(o, run);

  launcher::ProcessGroup group;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  startProcesses(group, o, run, in);
  common::logInfo("run ", in.runId, ": ", config.file().string(), " -> ", run.outputDir.string(),
                  in.from ? common::concat(", resumed from window ", in.from->manifest.window, " (t = ",
                                           in.from->manifest.time, " s)")
                          : std::string(),
                  in.securityDir.empty() ? "" : ", DDS Security with " + in.securityDir.string());
  return outcome(group, supervise(group, o, run), run);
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
