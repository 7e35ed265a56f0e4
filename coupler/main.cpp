/// \file main.cpp
/// fsi-coupler: drives the time windows of a coupled run over DDS.

#include "common/Log.hpp"
#include "common/app/ProcessOptions.hpp"
#include "common/app/RunOutput.hpp"
#include "coupler/CouplingRun.hpp"
#include "coupler/CouplingSettings.hpp"
#include "coupler/DdsSolverLink.hpp"

using namespace fsi;

namespace {

int couplerMain(int argc, char** argv) {
  const auto [options, config, run] = common::loadProcessCase(argc, argv, "fsi-coupler", false);
  const auto settings = coupler::readCouplingSettings(config);
  config.rejectUnknown(common::runSectionsAnd("coupling"));

  coupler::DdsSolverLink link(options.runId, options.heartbeat);
  try {
    auto scheme = coupler::makeCouplingScheme(config, link);
    const auto summary = coupler::runCoupling(run, *scheme, link, settings.failOnMaxIterations);
    common::logInfo("run finished: ", summary.windows, " windows, ", summary.iterations, " fluid solves, ",
                    summary.wallTime, " s wall");
  } catch (const std::exception& e) {
    const auto reported = common::logFailure(e);
    link.reportFailure(e.what());
    throw reported;
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) { return common::runMain("fsi-coupler", couplerMain, argc, argv); }
