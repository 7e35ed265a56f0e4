#include "structure/NewmarkIntegrator.hpp"

#include "common/Error.hpp"
#include "structure/HingeSystem.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace fsi::structure {

namespace {

/// Most stop events one body may go through within a single step before the step is refused.
constexpr int maxEventsPerStep = 10000;

} // namespace

NewmarkIntegrator::NewmarkIntegrator(double beta, double gamma) : beta_(beta), gamma_(gamma) {
  FSI_CHECK(gamma >= 0.5 && gamma <= 1.0, "Newmark gamma = ", gamma, " must be in [0.5, 1]");
  FSI_CHECK(beta >= 0.5 * gamma && beta <= 1.0, "Newmark beta = ", beta, " must be in [gamma/2, 1] = [",
            0.5 * gamma, ", 1]");
}

NewmarkIntegrator NewmarkIntegrator::generalizedAlpha(double rhoInfinity) {
  FSI_CHECK(rhoInfinity >= 0.0 && rhoInfinity <= 1.0, "generalized-alpha rho_infinity = ", rhoInfinity,
            " must be in [0, 1]");
  const double alphaM = (2.0 * rhoInfinity - 1.0) / (rhoInfinity + 1.0);
  const double alphaF = rhoInfinity / (rhoInfinity + 1.0);
  const double gamma = 0.5 - alphaM + alphaF;
  const double beta = 0.25 * (1.0 - alphaM + alphaF) * (1.0 - alphaM + alphaF);
  return NewmarkIntegrator(beta, gamma, alphaM, alphaF, rhoInfinity);
}

NewmarkIntegrator::NewmarkIntegrator(double beta, double gamma, double alphaM, double alphaF, double rhoInfinity)
    : beta_(beta), gamma_(gamma), alphaM_(alphaM), alphaF_(alphaF), rhoInfinity_(rhoInfinity) {}

void NewmarkIntegrator::init(HingeSystem& system) { system_ = &system; }

std::string NewmarkIntegrator::name() const {
  if (carriesAcceleration()) return common::concat("generalized_alpha(rho_infinity=", rhoInfinity_, ")");
  return common::concat("newmark(beta=", beta_, ", gamma=", gamma_, ")");
}

NewmarkIntegrator::SubStep NewmarkIntegrator::subStep(std::size_t i, const BodyState& s, double alphaA, double tau,
                                                      double tB) const {
  const HingeBody& b = system_->body(i);
  const double dPred = tau * (s.omega + tau * (0.5 - beta_) * alphaA);
  const double omegaPred = s.omega + tau * (1.0 - gamma_) * alphaA;
  // With αm = αf = 0 this is Newmark's equation of motion at tB, term for term.
  const double f = 1.0 - alphaF_;
  const double alpha = (system_->moment(i, tB - alphaF_ * tau) - alphaM_ * b.inertia * alphaA -
                        b.spring * (s.theta + f * dPred - b.restAngle) -
                        b.damping * (f * omegaPred + alphaF_ * s.omega)) /
                       ((1.0 - alphaM_) * b.inertia + f * b.spring * beta_ * tau * tau + f * b.damping * gamma_ * tau);
  // Written as τ (ω0 + τ (...)) so that its sign stays right for tiny τ at a stop.
  const double dtheta = tau * (s.omega + tau * ((0.5 - beta_) * alphaA + beta_ * alpha));
  return SubStep{dtheta, omegaPred + gamma_ * tau * alpha, alpha};
}

BodyState NewmarkIntegrator::advanceBody(std::size_t i, BodyState s, double tBegin, double tEnd) {
  HingeSystem& sys = *system_;
  const HingeBody& b = sys.body(i);
  double tc = tBegin;
  for (int events = 0;; ++events) {
    FSI_CHECK(events < maxEventsPerStep, "body ", b.name, ": more than ", maxEventsPerStep,
              " stop events within one step from t = ", tBegin, " s");
    if (s.stop != StopSide::None) {
      const double tr = sys.releaseTime(i, s.stop, tc, tEnd);
      if (!(tr < tEnd)) return BodyState{sys.stopAngle(i, s.stop), 0.0, 0.0, s.stop};
      s = sys.release(i, s.stop, tr);
      tc = tr;
      continue;
    }
    // Newmark: the equation of motion at the start; generalized-alpha: the carried acceleration
    // (after an impact or a release, HingeSystem gives the equation of motion's there).
    const double alphaA = carriesAcceleration() ? s.alpha : sys.acceleration(i, tc, s.theta, s.omega);
    const double h = tEnd - tc;
    const SubStep full = subStep(i, s, alphaA, h, tEnd);
    // Which stop, if any, the end of the step lies beyond (or on, moving into it).
    auto beyond = [&](const SubStep& r) {
      const double toClosed = (s.theta - b.closedAngle) + r.dtheta;
      const double toOpen = (b.openAngle - s.theta) - r.dtheta;
      if (toClosed < 0.0 || (toClosed == 0.0 && r.omega < 0.0)) return StopSide::Closed;
      if (toOpen < 0.0 || (toOpen == 0.0 && r.omega > 0.0)) return StopSide::Open;
      return StopSide::None;
    };
    const StopSide side = beyond(full);
    if (side == StopSide::None) {
      const double theta = std::clamp(s.theta + full.dtheta, b.closedAngle, b.openAngle);
      return BodyState{theta, full.omega, full.alpha, StopSide::None};
    }
    // Bisection for the shortest sub-step that lands on (or beyond) the stop; the start is inside.
    double lo = 0.0, hi = h;
    SubStep hit = full;
    while (true) {
      const double mid = lo + 0.5 * (hi - lo);
      if (mid <= lo || mid >= hi || hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * hi) break;
      const SubStep r = subStep(i, s, alphaA, mid, tc + mid);
      if (beyond(r) == side) {
        hi = mid;
        hit = r;
      } else {
        lo = mid;
      }
    }
    const double tHit = hi == h ? tEnd : tc + hi;
    s = sys.impact(i, side, tHit, hit.omega);
    tc = tHit;
    if (!(tc < tEnd)) {
      // The impact is at the end of the step: report the state just after it.
      if (s.stop == StopSide::None) s.alpha = sys.acceleration(i, tc, s.theta, s.omega);
      return s;
    }
  }
}

void NewmarkIntegrator::step(std::vector<BodyState>& x, double& t, double dt) {
  FSI_CHECK(system_ != nullptr, "NewmarkIntegrator::step() before init()");
  FSI_CHECK(x.size() == system_->size(), "expected the states of ", system_->size(), " bodies, got ", x.size());
  FSI_CHECK(std::isfinite(dt) && dt > 0.0, "the time step must be > 0, got ", dt, " s");
  const double tEnd = t + dt;
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = advanceBody(i, x[i], t, tEnd);
  t = tEnd;
}

} // namespace fsi::structure
