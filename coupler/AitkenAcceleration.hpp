#pragma once
/// \file AitkenAcceleration.hpp
/// Aitken's dynamic under-relaxation (Irons & Tuck form).

#include "coupler/Acceleration.hpp"

namespace fsi::coupler {

/// w_k = -w_{k-1} r_{k-1}.(r_k - r_{k-1}) / |r_k - r_{k-1}|^2, starting each window from w0.
class AitkenAcceleration final : public Acceleration {
public:
  /// `w0`: factor of the first iteration of each window.
  explicit AitkenAcceleration(double w0) : w0_(w0) {}
  void newWindow() override;
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) override;
  void windowConverged() override {}
  /// Starts again from w0 at the next iteration (the last step was not this method's).
  void forget() override { previousResidual_.resize(0); }
  /// Factor used in the last iteration.
  double factor() const { return w_; }

private:
  double w0_;
  double w_ = 0.0;
  Eigen::VectorXd previousResidual_;
};

} // namespace fsi::coupler
