#include "common/Config.hpp"
#include "common/Error.hpp"
#include "common/app/RunOutput.hpp"
#include "coupler/CouplingRun.hpp"
#include "coupler/CouplingScheme.hpp"
#include "coupler/CouplingSettings.hpp"
#include "coupler/local/LocalSolverLink.hpp"
#include "fluid/FluidModel.hpp"
#include "structure/StructureModel.hpp"
#include "tests/support/ScratchFolder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>

using namespace fsi;

namespace {

constexpr double kInertia = 9.51e-9;       // SJM HP 27 leaflet [kg m^2]
constexpr double kAddedInertia = 4.0e-8;   // lumped fluid's added inertia [kg m^2]
const double kClosed = 24.0 * M_PI / 180.0, kOpen = 84.0 * M_PI / 180.0;

/// A lumped bileaflet case with a ramped pressure waveform, written to a temporary folder.
std::filesystem::path lumpedCase() {
  const auto dir = test::scratchFolder("fsi_coupling_test", false);
  std::ofstream(dir / "dp.csv") << "0,0\n0.01,300\n0.1,600\n";
  return dir;
}

struct Trajectory {
  std::vector<double> theta, omega, alpha;
  std::vector<int> iterations;
  double meanIterations() const {
    double s = 0;
    for (int i : iterations) s += i;
    return s / static_cast<double>(iterations.size());
  }
};

/// Decides whether the fluid refuses a solve: (window start t [s], kinematics, solves so far).
using Refusal = std::function<bool(double, const std::vector<transport::BodyKinematics>&, int)>;

/// A fluid that refuses the kinematics `refuse` picks, as a mesh that cannot follow a motion
/// does, and otherwise is the model it wraps. A refused answer's moments are NaN, so that a
/// scheme that took them would fail; `resent` counts refused kinematics sent again unchanged
/// (those within round-off of the last ones taken, which a real fluid would take, aside). With
/// `overshoot` > 0 a picked solve is answered instead, with the wrapped model's moments times it.
class RefusingFluid final : public fluid::FluidModel {
public:
  RefusingFluid(std::unique_ptr<fluid::FluidModel> inner, Refusal refuse, double overshoot = 0.0)
      : inner_(std::move(inner)), refuse_(std::move(refuse)), overshoot_(overshoot) {}
  fluid::FluidResult advance(double t, double dt, const std::vector<transport::BodyKinematics>& bodies) override {
    if (!lastRefused_.empty() && distance(bodies, lastRefused_) == 0.0) ++resent;
    lastRefused_.clear();
    const bool picked = refuse_(t, bodies, solves_++);
    if (picked && overshoot_ > 0.0) {
      ++refused;
      fluid::FluidResult r = inner_->advance(t, dt, bodies);
      for (auto& l : r.loads) {
        l.momentPressure *= overshoot_;
        l.momentViscous *= overshoot_;
      }
      return r;
    }
    if (picked) {
      ++refused;
      // kinematics within round-off of the last taken would be taken by a fluid that refuses motions
      if (lastTaken_.empty() || distance(bodies, lastTaken_) > 1e-10) lastRefused_ = bodies;
      fluid::FluidResult r;
      r.rejected = "the motion would invert a cell";
      const double nan = std::numeric_limits<double>::quiet_NaN();
      for (const auto& b : bodies) r.loads.push_back(transport::BodyLoads{b.body, nan, nan, {0.0, 0.0, 0.0}});
      return r;
    }
    lastTaken_ = bodies;
    return inner_->advance(t, dt, bodies);
  }
  void saveState() override { inner_->saveState(); }
  void restoreState() override { inner_->restoreState(); }
  void accept(double t) override { inner_->accept(t); }
  void writeCheckpoint(common::ByteWriter& out) const override { inner_->writeCheckpoint(out); }
  void readCheckpoint(common::ByteReader& in) override { inner_->readCheckpoint(in); }
  int refused = 0; ///< solves refused so far
  int resent = 0;  ///< refused kinematics sent again unchanged

private:
  std::unique_ptr<fluid::FluidModel> inner_;
  Refusal refuse_;
  double overshoot_;
  int solves_ = 0;
  std::vector<transport::BodyKinematics> lastRefused_, lastTaken_;
  /// Largest difference of θ [rad] and ω [rad/s] between two sets of kinematics.
  static double distance(const std::vector<transport::BodyKinematics>& a, const std::vector<transport::BodyKinematics>& b) {
    double d = 0.0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
      d = std::max({d, std::abs(a[i].theta - b[i].theta), std::abs(a[i].omega - b[i].omega)});
    return d;
  }
};

/// Runs `windows` windows of a case in-process (no DDS) and returns the left leaflet's trajectory;
/// with `refuse`, the fluid refuses the kinematics it picks and `refused` counts them.
Trajectory runCase(const std::string& toml, int windows, double dt, const Refusal& refuse = {},
                   int* refused = nullptr, int* resent = nullptr, double overshoot = 0.0) {
  const auto config = common::Config::fromString(toml, lumpedCase() / "case.toml");
  auto structure = structure::makeStructureModel(config);
  std::unique_ptr<fluid::FluidModel> fluid = fluid::makeFluidModel(config, {});
  RefusingFluid* refusing = nullptr;
  if (refuse) {
    auto r = std::make_unique<RefusingFluid>(std::move(fluid), refuse, overshoot);
    refusing = r.get();
    fluid = std::move(r);
  }
  coupler::LocalSolverLink link(*structure, *fluid);
  auto scheme = coupler::makeCouplingScheme(config, link);
  config.rejectUnknown({"structure", "fluid", "coupling"});
  Trajectory t;
  for (int w = 0; w < windows; ++w) {
    const auto r = scheme->runWindow(static_cast<std::uint32_t>(w), w * dt, dt);
    link.accept({static_cast<std::uint32_t>(w), 0, w * dt, dt, transport::Action::Accept});
    t.theta.push_back(r.kinematics.at(0).theta);
    t.omega.push_back(r.kinematics.at(0).omega);
    t.alpha.push_back(r.kinematics.at(0).alpha);
    t.iterations.push_back(r.iterations);
  }
  if (refused) *refused = refusing ? refusing->refused : 0;
  if (resent) *resent = refusing ? refusing->resent : 0;
  return t;
}

std::string lumped(const std::string& coupling, const std::string& extra = "") {
  return std::string("[fluid]\nmodel = \"lumped\"\nwaveform = \"dp.csv\"\nadded_inertia = 4.0e-8") +
         "\n[structure]\nmodel = \"bileaflet\"\n" + extra + "\n[coupling]\n" + coupling + "\n";
}

} // namespace

TEST(CouplingScheme, PrescribedMomentGivesTheClosedFormWithStrongCoupling) {
  const double M = 1e-4, dt = 1e-4; // opens in sqrt(2 I 60° / M) = 14.11 ms
  const auto t = runCase("[fluid]\nmodel = \"prescribed\"\nmoment = 1e-4\n[coupling]\nscheme = \"strong\"\n", 200, dt);
  for (std::size_t n = 0; n < t.theta.size(); ++n) {
    const double time = (n + 1) * dt;
    EXPECT_NEAR(t.theta[n], std::min(kClosed + M * time * time / (2 * kInertia), kOpen), 1e-10) << "window " << n;
  }
  EXPECT_EQ(t.omega.back(), 0.0); // resting on the open stop
}

TEST(CouplingScheme, PrescribedMomentArrivesOneWindowLateWithWeakCoupling) {
  const double M = 1e-5, dt = 1e-4;
  const auto t =
      runCase("[fluid]\nmodel = \"prescribed\"\nmoment = 1e-5\n[coupling]\nscheme = \"weak\"\nw = 1.0\n", 60, dt);
  EXPECT_NEAR(t.theta[0], kClosed, 1e-15); // no moment is known in the first window
  // Exact motion under the delayed load (0, then a ramp over window 1, then M):
  // θ = θ0 + M (t − 1.5 dt)² / 2I + M dt² / 24I; average-acceleration Newmark adds exactly
  // (M/I) dt²/12 in the ramp window (it integrates a linear α as if constant-average) and is exact after.
  for (std::size_t n = 2; n < t.theta.size(); ++n) {
    const double time = (n + 1) * dt;
    const double expected = kClosed + M * std::pow(time - 1.5 * dt, 2) / (2 * kInertia) +
                            M * dt * dt / (24 * kInertia) + M * dt * dt / (12 * kInertia);
    EXPECT_NEAR(t.theta[n], expected, 1e-12) << "window " << n;
  }
}

TEST(CouplingScheme, StrongCouplingConvergesToOneTrajectoryWithEveryAcceleration) {
  const int windows = 400;
  const double dt = 2e-5;
  const std::string tight = "rel_tolerance = 1e-10\nabs_tolerance_theta = 1e-13\nabs_tolerance_omega = 1e-10\n"
                            "max_iterations = 200\n";
  // A cautious constant factor (the safe value depends on the added-mass ratio, unknown a priori).
  const auto constant = runCase(lumped("scheme = \"strong\"\nacceleration = \"constant\"\nrelaxation = 0.05\n" + tight), windows, dt);
  const auto aitken = runCase(lumped("scheme = \"strong\"\nacceleration = \"aitken\"\n" + tight), windows, dt);
  const auto iqn = runCase(lumped("scheme = \"strong\"\nacceleration = \"iqn-ils\"\n" + tight), windows, dt);
  double dA = 0, dI = 0;
  for (int n = 0; n < windows; ++n) {
    dA = std::max(dA, std::abs(aitken.theta[n] - constant.theta[n]));
    dI = std::max(dI, std::abs(iqn.theta[n] - constant.theta[n]));
  }
  EXPECT_LT(dA, 1e-9);
  EXPECT_LT(dI, 1e-9);
  EXPECT_GT(constant.theta.back(), kClosed + 0.01); // the leaflet moved
  // Constant relaxation with w = 0.05 contracts by |1 - 0.05 (1 + I_a/I)| = 0.74 per iteration.
  std::printf("mean iterations per window: constant %.2f, aitken %.2f, iqn-ils %.2f\n", constant.meanIterations(),
              aitken.meanIterations(), iqn.meanIterations());
  EXPECT_GT(constant.meanIterations(), 12.0);
  EXPECT_LT(aitken.meanIterations(), 0.4 * constant.meanIterations());
  EXPECT_LT(iqn.meanIterations(), 0.3 * constant.meanIterations());
}

TEST(CouplingScheme, ThePredictorDoesNotChangeTheConvergedResult) {
  const std::string base = "scheme = \"strong\"\nacceleration = \"iqn-ils\"\nrel_tolerance = 1e-10\n"
                           "abs_tolerance_theta = 1e-13\nabs_tolerance_omega = 1e-10\n";
  const auto linear = runCase(lumped(base + "extrapolation = 1\n"), 300, 2e-5);
  const auto none = runCase(lumped(base + "extrapolation = 0\n"), 300, 2e-5);
  for (std::size_t n = 0; n < linear.theta.size(); ++n) EXPECT_NEAR(linear.theta[n], none.theta[n], 1e-10);
  EXPECT_LE(linear.meanIterations(), none.meanIterations());
}

TEST(CouplingScheme, WeakCouplingStabilityMatchesTheAddedMassAnalysis) {
  // Free leaflet (mid-way between the stops): the error of α evolves by the factor
  // λ = 1 − w (1 + I_a / I) per window, so weak coupling is stable for w < 2 / (1 + I_a / I).
  const double ratio = kAddedInertia / kInertia;
  const double wCritical = 2.0 / (1.0 + ratio);
  const std::string mid = "initial_deg = 54\n";
  auto diverges = [&](double w) {
    try {
      runCase(lumped("scheme = \"weak\"\nw = " + std::to_string(w) + "\n", mid), 400, 2e-5);
      return false;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("coupling diverged"), std::string::npos) << e.what();
      return true;
    }
  };
  EXPECT_TRUE(diverges(1.0));
  EXPECT_TRUE(diverges(1.15 * wCritical));
  EXPECT_FALSE(diverges(0.85 * wCritical));
  EXPECT_FALSE(diverges(0.01));
  // The measured growth factor of the α oscillation with w = 1 is −I_a/I.
  const auto t = [&] {
    try {
      return runCase(lumped("scheme = \"weak\"\nw = 1.0\nalpha_limit = 1e30\n", mid), 12, 2e-5);
    } catch (const Error&) {
      return Trajectory{};
    }
  }();
  ASSERT_EQ(t.alpha.size(), 12u);
  const double factor = (t.alpha[11] - t.alpha[10]) / (t.alpha[10] - t.alpha[9]);
  EXPECT_NEAR(factor, -ratio, 0.02 * ratio);
}

TEST(CouplingScheme, MaxIterationsFailsOrGoesOnAsConfiguredWithTheRowWritten) {
  const std::string slow = "scheme = \"strong\"\nacceleration = \"constant\"\nrelaxation = 0.05\nmax_iterations = 3\n";
  for (const char* mode : {"fail", "continue"}) {
    const auto dir = lumpedCase() / mode;
    std::filesystem::create_directories(dir);
    const auto config = common::Config::fromString(
        lumped(slow + "on_max_iterations = \"" + mode + "\"\n") + "[time]\ndt = 2e-5\nend = 1e-4\n", lumpedCase() / "case.toml");
    auto structure = structure::makeStructureModel(config);
    auto fluid = fluid::makeFluidModel(config, {});
    coupler::LocalSolverLink link(*structure, *fluid);
    auto scheme = coupler::makeCouplingScheme(config, link);
    const auto settings = coupler::readCouplingSettings(config);
    auto run = common::readRunSettings(config, dir);
    bool failed = false;
    try {
      coupler::CouplingRunOptions options;
      options.stopOnNonConvergence = settings.failOnMaxIterations;
      const auto summary = coupler::runCoupling(run, *scheme, link, options);
      EXPECT_EQ(summary.windows, 5u);
      EXPECT_EQ(summary.iterations, 15);
    } catch (const Error& e) {
      failed = true;
      EXPECT_NE(std::string(e.what()).find("did not converge in 3 iterations"), std::string::npos) << e.what();
    }
    EXPECT_EQ(failed, std::string(mode) == "fail");
    // The window that did not converge is in history.csv with its iterations and residual.
    std::ifstream in(dir / "history.csv");
    std::string header, row;
    std::getline(in, header);
    ASSERT_TRUE(static_cast<bool>(std::getline(in, row)));
    EXPECT_EQ(row.substr(row.find(',') + 1, 4), "0,3,");
    EXPECT_NE(row.find(",0,"), std::string::npos); // converged = 0
  }
}

TEST(CouplingScheme, RampedRelaxationFollowsTheStrongSolutionMoreClosely) {
  coupler::WeakRelaxation ramp;
  ramp.rule = "ramp";
  ramp.w = 0.01;
  ramp.wMax = 0.3;
  ramp.rampStart = 0.002;
  ramp.rampTime = 0.004;
  EXPECT_DOUBLE_EQ(ramp.at(0.001), 0.01);
  EXPECT_DOUBLE_EQ(ramp.at(0.004), 0.01 + 0.5 * 0.29);
  EXPECT_DOUBLE_EQ(ramp.at(0.05), 0.3);

  // 0.3 stays below the stability limit 2 / (1 + I_a/I) = 0.38, so the ramp is safe, and it
  // cuts the lag that w = 0.01 (time constant dt / w = 2 ms) adds.
  const int windows = 1500;
  const double dt = 2e-5;
  const auto strong = runCase(lumped("scheme = \"strong\"\n"), windows, dt);
  const auto constant = runCase(lumped("scheme = \"weak\"\nw = 0.01\n"), windows, dt);
  const auto ramped = runCase(lumped("scheme = \"weak\"\nw = 0.01\nw_rule = \"ramp\"\nw_max = 0.3\n"
                                     "ramp_start = 0.002\nramp_time = 0.004\n"),
                              windows, dt);
  double lagConstant = 0, lagRamped = 0;
  for (int n = 0; n < windows; ++n) {
    lagConstant = std::max(lagConstant, std::abs(constant.theta[n] - strong.theta[n]));
    lagRamped = std::max(lagRamped, std::abs(ramped.theta[n] - strong.theta[n]));
  }
  std::printf("largest angle difference from strong coupling: w = 0.01 %.3e rad, ramp %.3e rad\n", lagConstant,
              lagRamped);
  EXPECT_LT(lagRamped, 0.5 * lagConstant); // measured: 2.34e-2 rad vs 7.2e-3 rad
}

TEST(CouplingScheme, AStrongIterateBeyondAlphaLimitDoesNotStopAConvergingWindow) {
  const int windows = 100;
  const double dt = 2e-5;
  const std::string iqn = lumped("scheme = \"strong\"\nacceleration = \"iqn-ils\"\nrel_tolerance = 1e-10\n"
                                 "abs_tolerance_theta = 1e-13\nabs_tolerance_omega = 1e-10\nmax_iterations = 200\n"
                                 "alpha_limit = 1e6\n");
  const auto free = runCase(iqn, windows, dt);
  double largest = 0.0;
  for (double a : free.alpha) largest = std::max(largest, std::abs(a));
  ASSERT_LT(largest, 1e6);
  // the second solve of every fifth window answered with the moment times 1e6: that iterate's
  // structure answer is far beyond alpha_limit, the converged windows are not
  int overshot = 0;
  double lastT = -1.0;
  int solveInWindow = 0;
  const auto t = runCase(
      iqn, windows, dt,
      [&](double t, const auto&, int) {
        solveInWindow = t > lastT ? 0 : solveInWindow + 1;
        lastT = std::max(lastT, t);
        return static_cast<int>(std::lround(t / dt)) % 5 == 1 && solveInWindow == 1;
      },
      &overshot, nullptr, 1e6);
  double d = 0.0;
  for (int n = 0; n < windows; ++n) d = std::max(d, std::abs(t.theta[n] - free.theta[n]));
  EXPECT_GE(overshot, windows / 5 - 2); // (a window converged by its first solve has no second one)
  EXPECT_LT(d, 1e-9);
  std::printf("%d iterates answered with 1e6 times the moment: max |dθ| %.2e, %.2f iterations per window (%.2f without); "
              "largest converged |α| %.3g rad/s^2\n", overshot, d, t.meanIterations(), free.meanIterations(), largest);
  // a window that ends beyond the limit still stops the run
  try {
    runCase(lumped("scheme = \"strong\"\nacceleration = \"iqn-ils\"\nalpha_limit = 1.0\n"), 3, dt);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("coupling diverged"), std::string::npos) << e.what();
  }
}

TEST(CouplingScheme, StrongCouplingStepsBackWhenTheFluidRefusesAnIterate) {
  const int windows = 300;
  const double dt = 2e-5;
  const std::string iqn = lumped("scheme = \"strong\"\nacceleration = \"iqn-ils\"\nrel_tolerance = 1e-10\n"
                                 "abs_tolerance_theta = 1e-13\nabs_tolerance_omega = 1e-10\nmax_iterations = 200\n");
  const auto free = runCase(iqn, windows, dt);
  // every third solve after the first window refused: first iterates (the structure's prediction)
  // and accelerated ones alike
  int refused = 0, resent = 0;
  const auto refusing = runCase(
      iqn, windows, dt, [](double t, const auto&, int solve) { return t > 0.0 && solve % 3 == 2; }, &refused, &resent);
  double d = 0.0;
  for (int n = 0; n < windows; ++n) d = std::max(d, std::abs(refusing.theta[n] - free.theta[n]));
  EXPECT_LT(d, 1e-9); // the same fixed point in every window
  EXPECT_GT(refused, windows / 2);
  EXPECT_EQ(resent, 0); // every step back differs from the refused iterate
  EXPECT_GT(free.theta.back(), kClosed + 0.01);
  EXPECT_GT(refusing.meanIterations(), free.meanIterations()); // the refused solves count
  std::printf("every third solve refused: %d refused, %.2f iterations per window (%.2f without), max |dθ| %.2e\n",
              refused, refusing.meanIterations(), free.meanIterations(), d);
  // the first solve of every window refused: the structure's prediction is pulled back toward
  // the window's start state, and the window still converges to the same kinematics
  double lastT = 0.0;
  const auto firstRefused = runCase(
      iqn, windows, dt,
      [&lastT](double t, const auto&, int) {
        const bool first = t > lastT;
        lastT = std::max(lastT, t);
        return first;
      },
      &refused, &resent);
  EXPECT_EQ(refused, windows - 1);
  EXPECT_EQ(resent, 0);
  d = 0.0;
  for (int n = 0; n < windows; ++n) d = std::max(d, std::abs(firstRefused.theta[n] - free.theta[n]));
  EXPECT_LT(d, 1e-9);
  std::printf("first solves refused: %.2f iterations per window, max |dθ| %.2e\n", firstRefused.meanIterations(), d);
}

TEST(CouplingScheme, ARefusedIterateStopsTheRunWhenNoStepBackHelps) {
  const std::string strong = lumped("scheme = \"strong\"\nacceleration = \"iqn-ils\"\n");
  // refused from window 1 on, whatever the kinematics
  try {
    runCase(strong, 5, 2e-5, [](double t, const auto&, int) { return t > 0.0; });
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("could not take the kinematics of window 1"), std::string::npos) << what;
    EXPECT_NE(what.find("not even"), std::string::npos) << what; // after every step back
    EXPECT_NE(what.find("the motion would invert a cell"), std::string::npos) << what;
  }
  // weak coupling has no other kinematics to offer
  try {
    runCase(lumped("scheme = \"weak\"\n"), 5, 2e-5, [](double t, const auto&, int) { return t > 0.0; });
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("could not take the kinematics of window 1 (t = 2e-05 s): the motion would invert a cell"),
              std::string::npos)
        << what;
  }
}
