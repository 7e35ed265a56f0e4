#include "coupler/CouplingRun.hpp"

#include "common/Error.hpp"
#include "common/Log.hpp"
#include "coupler/History.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

namespace fsi::coupler {

RunSummary runCoupling(const common::RunSettings& run, CouplingScheme& scheme, SolverLink& link,
                       bool stopOnNonConvergence) {
  using Clock = std::chrono::steady_clock;
  History history(run.outputDir / "history.csv");
  RunSummary summary;
  const auto start = Clock::now();
  auto lastLog = start;
  const std::uint32_t n = run.windows();
  for (std::uint32_t w = 0; w < n; ++w) {
    const auto t0 = Clock::now();
    const double t = w * run.dt;
    const WindowResult r = scheme.runWindow(w, t, run.dt);
    link.accept(Step{w, static_cast<std::uint32_t>(r.iterations), t, run.dt, transport::Action::Accept});
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    history.add(t + run.dt, w, r, wall);
    if (!r.converged) {
      const std::string text = common::concat("window ", w, " (t = ", t, " s) did not converge in ", r.iterations,
                                              " iterations; relative residual ", r.residual);
      FSI_CHECK(!stopOnNonConvergence, text,
                " ([coupling] on_max_iterations = \"fail\"; raise max_iterations or set it to \"continue\")");
      common::logWarning(text, "; going on as [coupling] on_max_iterations = \"continue\"");
    }
    summary.iterations += r.iterations;
    summary.windows = w + 1;
    if (Clock::now() - lastLog > std::chrono::seconds(2) || w + 1 == n) {
      lastLog = Clock::now();
      std::ostringstream line;
      line << "window " << w + 1 << "/" << n << " t = " << t + run.dt << " s";
      for (const auto& k : r.kinematics) line << " theta_" << k.body << " = " << k.theta * 180.0 / M_PI << " deg";
      line << " iterations " << r.iterations << " residual " << r.residual;
      common::logInfo(line.str());
    }
  }
  link.stop(Step{n, 0, n * run.dt, 0.0, transport::Action::Stop});
  summary.wallTime = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

} // namespace fsi::coupler
