#include "fluid/fv/MeshLoader.hpp"

#include "common/Error.hpp"
#include "fluid/fv/MeshInput.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sstream>
#include <string>
#include <vector>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace fsi::fluid::fv {

namespace {

std::filesystem::path meshTool() {
  if (const char* env = std::getenv("FSI_MESH_TOOL"); env && *env) return env;
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path("fsi-mesh") : self.parent_path() / "fsi-mesh";
}

/// Runs `fsi-mesh [options] [--set name=value]... file [out]`; returns its output; throws
/// fsi::Error with its message when it fails.
std::string runMeshTool(const std::vector<std::string>& options, const std::filesystem::path& file,
                        const std::filesystem::path& out, const GeometryParameters& parameters) {
  const auto tool = meshTool();
  FSI_CHECK(std::filesystem::is_regular_file(tool), "mesh converter ", tool.string(),
            " not found (build the fsi-mesh target, or set FSI_MESH_TOOL)");
  int err[2];
  FSI_CHECK(pipe2(err, O_CLOEXEC) == 0, "cannot start ", tool.string(), ": ", std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, err[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, err[0]);
  posix_spawn_file_actions_addclose(&actions, err[1]);
  std::vector<std::string> args{tool.string()};
  args.insert(args.end(), options.begin(), options.end());
  for (const auto& [name, value] : parameters) {
    std::ostringstream v;
    v.precision(17);
    v << name << '=' << value;
    args.push_back("--set");
    args.push_back(v.str());
  }
  args.push_back(file.string());
  if (!out.empty()) args.push_back(out.string());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string& toolStr = args.front();
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, toolStr.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(err[1]);
  if (rc != 0) {
    ::close(err[0]);
    FSI_CHECK(false, "cannot start ", toolStr, ": ", std::strerror(rc));
  }
  std::string text;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(err[0], buf, sizeof buf);
    if (n > 0) text.append(buf, static_cast<std::size_t>(n));
    else if (n == 0 || errno != EINTR) break;
  }
  ::close(err[0]);
  int status = 0;
  pid_t waited = 0;
  while ((waited = waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
  }
  FSI_CHECK(waited == pid, "cannot wait for ", toolStr, ": ", std::strerror(errno));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return text;
  if (WIFSIGNALED(status))
    text = common::concat("the converter ", toolStr, " crashed (signal ", WTERMSIG(status), ", ", strsignal(WTERMSIG(status)),
                          ") reading ", file.string(), ": gmsh's reader fails on some malformed files; check the file",
                          text.empty() ? std::string() : " (its last output: " + text.substr(text.size() > 300 ? text.size() - 300 : 0) + ")");
  else if (text.empty())
    text = common::concat("fsi-mesh failed with status ", WEXITSTATUS(status));
  throw fsi::Error(text);
}

/// A temporary file name that is removed with the object.
class TemporaryFile {
public:
  TemporaryFile() {
    std::string pattern = (std::filesystem::temp_directory_path() / "fsi-mesh-XXXXXX").string();
    const int fd = mkstemp(pattern.data());
    FSI_CHECK(fd >= 0, "cannot create a temporary file in ", std::filesystem::temp_directory_path().string(), ": ",
              std::strerror(errno));
    ::close(fd);
    path_ = pattern;
  }
  ~TemporaryFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
};

/// `what`, prefixed with the file's name unless it names it already (every message names the file once).
std::string named(const std::filesystem::path& file, const std::string& what) {
  return what.find(file.string()) == std::string::npos ? file.string() + ": " + what : what;
}

void checkMeshFile(const std::filesystem::path& file, const GeometryParameters& parameters) {
  FSI_CHECK(std::filesystem::is_regular_file(file), "mesh file ", file.string(), " does not exist");
  FSI_CHECK(parameters.empty() || file.extension() == ".geo", file.string(),
            ": geometry parameters apply to .geo scripts only");
}

} // namespace

Mesh loadMesh(const std::filesystem::path& file, const GeometryParameters& parameters) {
  checkMeshFile(file, parameters);
  MeshInput input;
  try {
    if (file.extension() == ".fsimesh") {
      input = readMeshInput(file);
    } else {
      const TemporaryFile out;
      runMeshTool({}, file, out.path(), parameters);
      input = readMeshInput(out.path());
    }
  } catch (const fsi::Error& e) {
    throw fsi::Error(named(file, e.what()));
  }
  try {
    return buildMesh(std::move(input));
  } catch (const fsi::Error& e) {
    throw fsi::Error(named(file, e.what()));
  }
}

std::vector<std::string> meshPatchNames(const std::filesystem::path& file, const GeometryParameters& parameters) {
  checkMeshFile(file, parameters);
  try {
    if (file.extension() == ".fsimesh") return readMeshInput(file).patchNames;
    std::istringstream lines(runMeshTool({"--patches"}, file, {}, parameters));
    std::vector<std::string> names;
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("patch ", 0) == 0) names.push_back(line.substr(6));
    FSI_CHECK(!names.empty(), "the mesh tool's --patches listed no patch");
    return names;
  } catch (const fsi::Error& e) {
    throw fsi::Error(named(file, e.what()));
  }
}

} // namespace fsi::fluid::fv
