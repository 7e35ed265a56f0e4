#include "common/app/RunOutput.hpp"

#include "common/Error.hpp"

#include <cmath>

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
  std::filesystem::path p = outOverride.empty() ? std::filesystem::path(dir) : outOverride;
  if (p.is_relative()) p = (outOverride.empty() ? config.caseDir() / p : std::filesystem::absolute(p));
  s.outputDir = p.lexically_normal();
  return s;
}

} // namespace fsi::common
