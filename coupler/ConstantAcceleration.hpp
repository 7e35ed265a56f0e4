#pragma once
/// \file ConstantAcceleration.hpp
/// Fixed under-relaxation x_{k+1} = x_k + w (H(x_k) - x_k).

#include "coupler/Acceleration.hpp"

namespace fsi::coupler {

/// Constant under-relaxation with factor w in (0, 1].
class ConstantAcceleration final : public Acceleration {
public:
  /// `w`: relaxation factor.
  explicit ConstantAcceleration(double w) : w_(w) {}
  void newWindow() override {}
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) override { return x + w_ * (xt - x); }
  void windowConverged() override {}

private:
  double w_;
};

} // namespace fsi::coupler
