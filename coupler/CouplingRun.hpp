#pragma once
/// \file CouplingRun.hpp
/// The window loop of a coupled run: every window through the scheme, accepted in both
/// solvers, written to history.csv, progress logged.

#include "common/app/RunOutput.hpp"
#include "coupler/CouplingScheme.hpp"
#include "coupler/SolverLink.hpp"

namespace fsi::coupler {

/// Totals of a finished run.
struct RunSummary {
  std::uint32_t windows = 0;   ///< windows accepted
  long iterations = 0;         ///< fluid solves in all windows
  double wallTime = 0.0;       ///< wall time of the loop [s]
};

/// Runs windows 0 .. run.windows()−1 and stops the solvers; history.csv goes to run.outputDir.
/// `link` and `scheme` are borrowed. Throws fsi::Error when a window fails, and, when
/// `stopOnNonConvergence`, after writing the row of a window that did not converge.
RunSummary runCoupling(const common::RunSettings& run, CouplingScheme& scheme, SolverLink& link,
                       bool stopOnNonConvergence);

} // namespace fsi::coupler
