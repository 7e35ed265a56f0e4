#include "structure/HingedValveModel.hpp"

#include "common/Error.hpp"
#include "common/checkpoint/ByteReader.hpp"
#include "common/checkpoint/ByteWriter.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

namespace fsi::structure {

HingedValveModel::HingedValveModel(std::vector<HingeBody> bodies, const std::vector<double>& initialAngles,
                                   const std::vector<double>& initialOmegas,
                                   std::unique_ptr<TimeIntegrator> integrator)
    : system_(std::move(bodies)), integrator_(std::move(integrator)),
      time_(std::numeric_limits<double>::quiet_NaN()), savedTime_(std::numeric_limits<double>::quiet_NaN()) {
  FSI_CHECK(integrator_ != nullptr, "a hinged valve model needs a time integrator");
  const std::size_t n = system_.size();
  FSI_CHECK(initialAngles.size() == n && initialOmegas.size() == n, "expected ", n,
            " initial angles and angular velocities, got ", initialAngles.size(), " and ", initialOmegas.size());
  for (std::size_t i = 0; i < n; ++i) {
    names_.push_back(system_.body(i).name);
    current_.push_back(system_.initialState(i, initialAngles[i], initialOmegas[i]));
  }
  integrator_->init(system_);
  saved_ = current_;
}

std::vector<double> HingedValveModel::inertias() const {
  std::vector<double> out;
  for (const auto& b : system_.bodies()) out.push_back(b.inertia);
  return out;
}

std::vector<std::pair<double, double>> HingedValveModel::stops() const {
  std::vector<std::pair<double, double>> s;
  for (const auto& b : system_.bodies()) s.emplace_back(b.closedAngle, b.openAngle);
  return s;
}

void HingedValveModel::saveState() {
  saved_ = current_;
  savedTime_ = time_;
  hasSaved_ = true;
}

void HingedValveModel::restoreState() {
  FSI_CHECK(hasSaved_, "restoreState() without a previous saveState()");
  current_ = saved_;
  time_ = savedTime_;
  pending_.clear();
  advanced_ = false;
}

void HingedValveModel::advance(double t, double dt, const std::vector<double>& moments) {
  const std::size_t n = system_.size();
  FSI_CHECK(moments.size() == n, "expected ", n, " moments (one per body), got ", moments.size());
  for (std::size_t i = 0; i < n; ++i)
    FSI_CHECK(std::isfinite(moments[i]), "the moment on body ", names_[i], " is not finite (", moments[i], ")");
  FSI_CHECK(std::isfinite(t) && std::isfinite(dt) && dt > 0.0, "advance from t = ", t, " s by dt = ", dt,
            " s: dt must be > 0");
  FSI_CHECK(std::isnan(time_) || std::abs(t - time_) <= 1e-6 * dt, "advance from t = ", t,
            " s but the structure is at t = ", time_, " s (restore the saved state before repeating a window)");
  system_.setWindow(t, dt, hasAccepted_ ? acceptedMoments_ : moments, moments);
  system_.takeEvents(); // nothing may be left from an earlier failed step
  std::vector<BodyState> x = current_;
  if (!hasAccepted_) // the initial acceleration of a free body, from the first window's moment
    for (std::size_t i = 0; i < n; ++i)
      if (x[i].stop == StopSide::None) x[i].alpha = system_.acceleration(i, t, x[i].theta, x[i].omega);
  double tt = t;
  integrator_->step(x, tt, dt);
  for (std::size_t i = 0; i < n; ++i)
    FSI_CHECK(std::isfinite(x[i].theta) && std::isfinite(x[i].omega) && std::isfinite(x[i].alpha),
              "the structure diverged in the window from t = ", t, " s: body ", names_[i],
              " has a state that is not finite (theta ", x[i].theta, " rad, omega ", x[i].omega, " rad/s, alpha ",
              x[i].alpha, " rad/s^2) under the moment ", moments[i], " N m");
  current_ = std::move(x);
  time_ = tt;
  pending_ = system_.takeEvents();
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const StopEvent& a, const StopEvent& b) { return a.time < b.time; });
  windowMoments_ = moments;
  advanced_ = true;
}

void HingedValveModel::accept() {
  FSI_CHECK(advanced_, "accept() without an advance() since the last accept() or restoreState()");
  acceptedMoments_ = windowMoments_;
  hasAccepted_ = true;
  accepted_.insert(accepted_.end(), pending_.begin(), pending_.end());
  pending_.clear();
  advanced_ = false;
}

std::vector<StopEvent> HingedValveModel::takeEvents() { return std::exchange(accepted_, {}); }

namespace {
void writeState(common::ByteWriter& out, const BodyState& s) {
  out.f64(s.theta);
  out.f64(s.omega);
  out.f64(s.alpha);
  out.u8(static_cast<std::uint8_t>(s.stop));
}
BodyState readState(common::ByteReader& in) {
  BodyState s;
  s.theta = in.f64();
  s.omega = in.f64();
  s.alpha = in.f64();
  const std::uint8_t stop = in.u8();
  if (stop > static_cast<std::uint8_t>(StopSide::Open)) in.fail(common::concat("unknown stop side ", int(stop)));
  s.stop = static_cast<StopSide>(stop);
  if (!std::isfinite(s.theta) || !std::isfinite(s.omega) || !std::isfinite(s.alpha))
    in.fail("a body state that is not finite");
  return s;
}
} // namespace

void HingedValveModel::writeCheckpoint(common::ByteWriter& out) const {
  out.section("hinged-valve");
  out.u64(names_.size());
  for (std::size_t i = 0; i < names_.size(); ++i) {
    out.text(names_[i]);
    writeState(out, current_[i]);
  }
  out.f64(time_);
  out.boolean(hasAccepted_);
  out.reals(acceptedMoments_);
  out.u64(accepted_.size());
  for (const auto& e : accepted_) {
    out.f64(e.time);
    out.text(e.body);
    out.u8(static_cast<std::uint8_t>(e.stop));
    out.boolean(e.release);
    out.f64(e.impactVelocity);
  }
}

void HingedValveModel::readCheckpoint(common::ByteReader& in) {
  in.section("hinged-valve");
  const std::size_t n = in.count(names_.size(), "number of bodies");
  FSI_CHECK(n == names_.size(), in.name(), ": the checkpoint has ", n, " bodies, this valve ", names_.size());
  std::vector<BodyState> state;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string name = in.text(256);
    FSI_CHECK(name == names_[i], in.name(), ": body ", i, " is \"", name, "\" in the checkpoint, \"", names_[i],
              "\" in this valve");
    state.push_back(readState(in));
    const HingeBody& b = system_.body(i);
    FSI_CHECK(state.back().theta >= b.closedAngle && state.back().theta <= b.openAngle, in.name(), ": body ", name,
              " at ", state.back().theta, " rad, outside its stops [", b.closedAngle, ", ", b.openAngle, "] rad");
  }
  const double time = in.f64();
  const bool hasAccepted = in.boolean();
  std::vector<double> moments = in.reals();
  FSI_CHECK(moments.size() == (hasAccepted ? n : moments.size()), in.name(), ": ", moments.size(),
            " accepted moments for ", n, " bodies");
  std::vector<StopEvent> events(in.count(in.left() / 26, "number of events"));
  for (auto& e : events) {
    e.time = in.f64();
    e.body = in.text(256);
    const std::uint8_t stop = in.u8();
    if (stop > static_cast<std::uint8_t>(StopSide::Open)) in.fail("unknown stop side of an event");
    e.stop = static_cast<StopSide>(stop);
    e.release = in.boolean();
    e.impactVelocity = in.f64();
  }
  current_ = std::move(state);
  time_ = time;
  saved_ = current_;
  savedTime_ = time_;
  hasSaved_ = false;
  hasAccepted_ = hasAccepted;
  acceptedMoments_ = std::move(moments);
  accepted_ = std::move(events);
  pending_.clear();
  windowMoments_.clear();
  advanced_ = false;
}

} // namespace fsi::structure
