#pragma once
/// \file CouplingData.hpp
/// Conversions between coupling messages and the vectors the schemes work on.

#include "common/transport/Messages.hpp"

#include <Eigen/Dense>

#include <vector>

namespace fsi::coupler {

/// Total moment of each body [N m].
Eigen::VectorXd momentsOf(const std::vector<transport::BodyLoads>& loads);
/// One kinematic quantity of every body.
enum class Quantity { Theta, Omega, Alpha };
/// The given quantity of every body.
Eigen::VectorXd quantityOf(const std::vector<transport::BodyKinematics>& k, Quantity q);
/// Stacks [θ of every body, ω of every body, α of every body].
Eigen::VectorXd stack(const std::vector<transport::BodyKinematics>& k);
/// Inverse of stack(); names and stop flags are copied from `like`.
std::vector<transport::BodyKinematics> unstack(const Eigen::VectorXd& x, const std::vector<transport::BodyKinematics>& like);
/// a + s (b − a) for every load component; when `a` is empty it is taken as zero.
std::vector<transport::BodyLoads> blend(const std::vector<transport::BodyLoads>& a,
                                        const std::vector<transport::BodyLoads>& b, double s);
/// Throws fsi::Error when a value is not finite or |α| exceeds `alphaLimit` [rad/s^2]; the
/// message ends with `remedy`.
void checkDivergence(const std::vector<transport::BodyKinematics>& k, double alphaLimit, std::uint32_t window, double t,
                     const char* remedy = "weak coupling: lower w; or use scheme = \"strong\"");
/// Throws fsi::Error with the fluid's reason when it could not take the kinematics of the window.
void checkTaken(const transport::Loads& loads, std::uint32_t window, double t);

} // namespace fsi::coupler
