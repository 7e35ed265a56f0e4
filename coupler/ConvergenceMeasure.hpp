#pragma once
/// \file ConvergenceMeasure.hpp
/// Interface of a convergence test on one coupling quantity between two iterations.

#include <Eigen/Dense>

#include <string>

namespace fsi::coupler {

/// Decides whether the change of one quantity between iterations is small enough.
class ConvergenceMeasure {
public:
  virtual ~ConvergenceMeasure() = default;
  /// Measures the change from `previous` to `current`; returns true when converged.
  virtual bool measure(const Eigen::VectorXd& previous, const Eigen::VectorXd& current) = 0;
  /// Relative size of the last change, |current - previous|_inf / |current|_inf (no unit).
  virtual double relativeResidual() const = 0;
  /// Name of the quantity (for logs).
  virtual const std::string& quantity() const = 0;
};

/// Converged when |Δ|_inf <= absolute limit or |Δ|_inf <= relative limit * |current|_inf.
class ResidualConvergenceMeasure final : public ConvergenceMeasure {
public:
  /// `absolute` in the quantity's unit; `relative` without unit.
  ResidualConvergenceMeasure(std::string quantity, double absolute, double relative)
      : quantity_(std::move(quantity)), absolute_(absolute), relative_(relative) {}
  bool measure(const Eigen::VectorXd& previous, const Eigen::VectorXd& current) override {
    const double change = (current - previous).lpNorm<Eigen::Infinity>();
    const double size = current.lpNorm<Eigen::Infinity>();
    relativeResidual_ = size > 0.0 ? change / size : change;
    return change <= absolute_ || change <= relative_ * size;
  }
  double relativeResidual() const override { return relativeResidual_; }
  const std::string& quantity() const override { return quantity_; }

private:
  std::string quantity_;
  double absolute_;
  double relative_;
  double relativeResidual_ = 0.0;
};

} // namespace fsi::coupler
