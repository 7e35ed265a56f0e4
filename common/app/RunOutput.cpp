#include "common/app/RunOutput.hpp"

#include "common/Error.hpp"

#include <cmath>
#include <cstdlib>

namespace fsi::common {

std::uint32_t RunSettings::windows() const {
  return static_cast<std::uint32_t>(std::ceil(end / dt - 1e-9));
}

RunSettings readRunSettings(const Config& config, const std::filesystem::path& outOverride) {
  RunSettings s;
  s.dt = config.real("time.dt", std::nullopt, Range::positive(), "s");
  s.end = config.real("time.end", std::nullopt, Range::positive(), "s");
  FSI_CHECK(s.end >= s.dt, config.where("time.end"), " = ", s.end, " is shorter than [time] dt = ", s.dt,
            ": accepted values are >= dt");
  FSI_CHECK(s.end / s.dt <= 1e8, config.where("time.end"), ": more than 1e8 windows of dt = ", s.dt,
            " s; accepted values give at most 1e8 windows");
  const std::string dir = config.text("output.dir", "output");
  FSI_CHECK(!dir.empty() || !outOverride.empty(), config.where("output.dir"),
            " = \"\" would write into the case folder; accepted: a folder name such as \"output\" "
            "(relative to the case folder) or an absolute path");
  std::filesystem::path p = outOverride.empty() ? std::filesystem::path(dir) : outOverride;
  if (p.is_relative()) p = (outOverride.empty() ? config.caseDir() / p : std::filesystem::absolute(p));
  s.outputDir = p.lexically_normal();
  if (s.outputDir.has_filename() == false) s.outputDir = s.outputDir.parent_path(); // drop a trailing '/'
  auto& c = s.checkpoint;
  c.interval = config.integer("checkpoint.interval", 0, Range::closed(0, 1e9));
  c.wallInterval = config.real("checkpoint.wall_interval", 0.0, Range::closed(0.0, 1e7), "s");
  c.keep = config.integer("checkpoint.keep", 2, Range::closed(1, 1000));
  auto& w = s.watchdog;
  w.timeout = config.real("watchdog.timeout", 0.0, Range::closed(0.0, 86400.0), "s");
  w.factor = config.real("watchdog.factor", 20.0, Range::closed(1.0, 1e6));
  w.minTimeout = config.real("watchdog.min_timeout", 30.0, Range{0.0, 86400.0, true, false}, "s");
  w.longOperationTimeout =
      config.real("watchdog.long_operation_timeout", 3600.0, Range::leftOpen(0.0, 864000.0), "s");
  return s;
}

double parseSeconds(const std::string& option, const std::string& text, double min, double max) {
  char* end = nullptr;
  const double s = std::strtod(text.c_str(), &end);
  FSI_CHECK(!text.empty() && *end == '\0' && std::isfinite(s) && s >= min && s <= max, option, " ", text,
            ": accepted: a number of seconds from ", min, " to ", max);
  return s;
}

} // namespace fsi::common
