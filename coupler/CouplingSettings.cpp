#include "coupler/CouplingSettings.hpp"

#include "common/Config.hpp"
#include "common/Error.hpp"

#include <algorithm>

namespace fsi::coupler {

using common::Range;

double WeakRelaxation::at(double t) const {
  if (rule == "constant" || t <= rampStart) return w;
  const double s = std::min(1.0, (t - rampStart) / rampTime);
  return w + s * (wMax - w);
}

CouplingSettings readCouplingSettings(const common::Config& c) {
  CouplingSettings s;
  s.scheme = c.text("coupling.scheme", s.scheme, {"weak", "strong"});
  auto& r = s.relaxation;
  r.w = c.real("coupling.w", r.w, Range::leftOpen(0.0, 1.0));
  r.rule = c.text("coupling.w_rule", r.rule, {"constant", "ramp"});
  r.wMax = c.real("coupling.w_max", r.wMax, Range::leftOpen(0.0, 1.0));
  r.rampStart = c.real("coupling.ramp_start", r.rampStart, Range::nonNegative(), "s");
  r.rampTime = c.real("coupling.ramp_time", r.rampTime, Range::positive(), "s");
  auto& a = s.acceleration;
  a.name = c.text("coupling.acceleration", a.name, {"constant", "aitken", "iqn-ils"});
  a.relaxation = c.real("coupling.relaxation", a.relaxation, Range::leftOpen(0.0, 1.0));
  a.reuseWindows = static_cast<int>(c.integer("coupling.reuse", a.reuseWindows, Range::closed(0, 100)));
  a.filter = c.real("coupling.filter", a.filter, Range::closed(0.0, 1.0));
  a.maxColumns = static_cast<int>(c.integer("coupling.max_columns", a.maxColumns, Range::closed(1, 1000)));
  s.maxIterations = static_cast<int>(c.integer("coupling.max_iterations", s.maxIterations, Range::closed(1, 10000)));
  s.failOnMaxIterations = c.text("coupling.on_max_iterations", "fail", {"fail", "continue"}) == "fail";
  s.absTheta = c.real("coupling.abs_tolerance_theta", s.absTheta, Range::nonNegative(), "rad");
  s.absOmega = c.real("coupling.abs_tolerance_omega", s.absOmega, Range::nonNegative(), "rad/s");
  s.absMoment = c.real("coupling.abs_tolerance_moment", s.absMoment, Range::nonNegative(), "N m");
  s.relTolerance = c.real("coupling.rel_tolerance", s.relTolerance, Range::nonNegative());
  FSI_CHECK(s.absTheta > 0 || s.relTolerance > 0, c.where("coupling.rel_tolerance"),
            ": with every limit 0 no window can converge; accepted: rel_tolerance > 0 or absolute limits > 0");
  s.extrapolation = static_cast<int>(c.integer("coupling.extrapolation", s.extrapolation, Range::closed(0, 1)));
  s.alphaLimit = c.real("coupling.alpha_limit", s.alphaLimit, Range::positive(), "rad/s^2");
  return s;
}

} // namespace fsi::coupler
