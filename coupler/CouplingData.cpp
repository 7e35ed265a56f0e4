#include "coupler/CouplingData.hpp"

#include "common/Error.hpp"

#include <cmath>

namespace fsi::coupler {

Eigen::VectorXd momentsOf(const std::vector<transport::BodyLoads>& loads) {
  Eigen::VectorXd m(static_cast<Eigen::Index>(loads.size()));
  for (std::size_t i = 0; i < loads.size(); ++i) m[static_cast<Eigen::Index>(i)] = loads[i].moment();
  return m;
}

Eigen::VectorXd quantityOf(const std::vector<transport::BodyKinematics>& k, Quantity q) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(k.size()));
  for (std::size_t i = 0; i < k.size(); ++i)
    v[static_cast<Eigen::Index>(i)] = q == Quantity::Theta ? k[i].theta : q == Quantity::Omega ? k[i].omega : k[i].alpha;
  return v;
}

Eigen::VectorXd stack(const std::vector<transport::BodyKinematics>& k) {
  const auto n = static_cast<Eigen::Index>(k.size());
  Eigen::VectorXd x(3 * n);
  x << quantityOf(k, Quantity::Theta), quantityOf(k, Quantity::Omega), quantityOf(k, Quantity::Alpha);
  return x;
}

std::vector<transport::BodyKinematics> unstack(const Eigen::VectorXd& x, const std::vector<transport::BodyKinematics>& like) {
  const auto n = static_cast<Eigen::Index>(like.size());
  auto k = like;
  for (Eigen::Index i = 0; i < n; ++i) {
    auto& b = k[static_cast<std::size_t>(i)];
    b.theta = x[i];
    b.omega = x[n + i];
    b.alpha = x[2 * n + i];
  }
  return k;
}

std::vector<transport::BodyLoads> blend(const std::vector<transport::BodyLoads>& a,
                                        const std::vector<transport::BodyLoads>& b, double s) {
  std::vector<transport::BodyLoads> out = b;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const transport::BodyLoads zero{b[i].body, 0.0, 0.0, {0, 0, 0}};
    const auto& from = i < a.size() && a[i].body == b[i].body ? a[i] : zero;
    auto& o = out[i];
    o.momentPressure = from.momentPressure + s * (b[i].momentPressure - from.momentPressure);
    o.momentViscous = from.momentViscous + s * (b[i].momentViscous - from.momentViscous);
    for (int j = 0; j < 3; ++j) o.force[j] = from.force[j] + s * (b[i].force[j] - from.force[j]);
  }
  return out;
}

void checkDivergence(const std::vector<transport::BodyKinematics>& k, double alphaLimit, std::uint32_t window, double t,
                     const char* remedy) {
  for (const auto& b : k) {
    FSI_CHECK(std::isfinite(b.theta) && std::isfinite(b.omega) && std::isfinite(b.alpha), "coupling diverged in window ",
              window, " (t = ", t, " s): body ", b.body, " has a non-finite state");
    FSI_CHECK(std::abs(b.alpha) <= alphaLimit, "coupling diverged in window ", window, " (t = ", t, " s): body ", b.body,
              " has |alpha| = ", std::abs(b.alpha), " rad/s^2, above [coupling] alpha_limit = ", alphaLimit,
              " (", remedy, ")");
  }
}

void checkTaken(const transport::Loads& loads, std::uint32_t window, double t) {
  FSI_CHECK(loads.rejected.empty(), "coupling: the fluid could not take the kinematics of window ", window, " (t = ", t,
            " s): ", loads.rejected);
}

} // namespace fsi::coupler
