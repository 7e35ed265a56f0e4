#include "coupler/AitkenAcceleration.hpp"

#include <algorithm>
#include <cmath>

namespace fsi::coupler {

void AitkenAcceleration::newWindow() { previousResidual_.resize(0); }

Eigen::VectorXd AitkenAcceleration::next(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) {
  const Eigen::VectorXd r = xt - x;
  if (previousResidual_.size() != r.size()) {
    w_ = w0_;
  } else {
    const Eigen::VectorXd dr = r - previousResidual_;
    const double denom = dr.squaredNorm();
    if (denom > 0.0) w_ = -w_ * previousResidual_.dot(dr) / denom;
    if (!std::isfinite(w_) || w_ == 0.0) w_ = w0_;
  }
  previousResidual_ = r;
  return x + w_ * r;
}

} // namespace fsi::coupler
