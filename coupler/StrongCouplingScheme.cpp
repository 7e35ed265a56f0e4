#include "coupler/StrongCouplingScheme.hpp"

#include "coupler/CouplingData.hpp"
#include "coupler/SolverLink.hpp"
#include "common/Error.hpp"
#include "common/Log.hpp"
#include "common/checkpoint/ByteReader.hpp"
#include "common/checkpoint/ByteWriter.hpp"

#include <algorithm>
#include <limits>

namespace fsi::coupler {

StrongCouplingScheme::StrongCouplingScheme(SolverLink& link, const CouplingSettings& settings)
    : link_(link), settings_(settings), acceleration_(makeAcceleration(settings.acceleration)),
      theta_("theta", settings.absTheta, settings.relTolerance),
      omega_("omega", settings.absOmega, settings.relTolerance),
      moment_("moment", settings.absMoment, settings.relTolerance) {}

std::vector<transport::BodyLoads> StrongCouplingScheme::predictLoads() const {
  if (settings_.extrapolation == 0 || acceptedBefore_.size() != accepted_.size()) return accepted_;
  return blend(acceptedBefore_, accepted_, 2.0); // 2 L_n − L_{n−1}
}

namespace {
/// Scale of each stacked quantity, so that θ, ω and α rows weigh alike in the least squares.
Eigen::VectorXd scalesOf(const std::vector<transport::BodyKinematics>& k) {
  const auto n = static_cast<Eigen::Index>(k.size());
  Eigen::VectorXd s(3 * n);
  const double floors[3] = {1e-3, 1e-3, 1.0};
  const Quantity qs[3] = {Quantity::Theta, Quantity::Omega, Quantity::Alpha};
  for (int q = 0; q < 3; ++q)
    s.segment(q * n, n).setConstant(std::max(quantityOf(k, qs[q]).lpNorm<Eigen::Infinity>(), floors[q]));
  return s;
}
/// True when a body's stop state differs between the two kinematics (an impact or a release).
bool stopsChanged(const std::vector<transport::BodyKinematics>& a, const std::vector<transport::BodyKinematics>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].atStop != b[i].atStop) return true;
  return false;
}
/// The kinematics a + s (b − a) (θ, ω, α; names and stop flags of b).
std::vector<transport::BodyKinematics> between(const std::vector<transport::BodyKinematics>& a,
                                               const std::vector<transport::BodyKinematics>& b, double s) {
  return unstack(stack(a) + s * (stack(b) - stack(a)), b);
}
} // namespace

transport::Loads StrongCouplingScheme::retreat(Step& step, std::vector<transport::BodyKinematics>& x,
                                               const std::vector<transport::BodyKinematics>& anchor,
                                               const std::vector<transport::BodyKinematics>& target,
                                               transport::Loads loads, int& retreats, bool fromAcceleration) {
  // an accelerated iterate refused: its secants described the map poorly, start the model afresh
  if (fromAcceleration) acceleration_->forget();
  double fraction = std::min(settings_.acceleration.relaxation, 0.5);
  // a method without secants proposes that very step: the first try is then half of it
  const Eigen::VectorXd refused = stack(x), first = stack(between(anchor, target, fraction));
  if ((refused - first).norm() <= 1e-12 * (1.0 + refused.norm())) fraction *= 0.5;
  for (int tries = 1; !loads.rejected.empty(); ++tries, fraction *= 0.5) {
    FSI_CHECK(tries <= maxRetreats, "coupling: the fluid could not take the kinematics of window ", step.window,
              " (t = ", step.t, " s), not even ", fraction * 2.0, " of the way from the last it took: ", loads.rejected);
    common::logWarning("window ", step.window, " (t = ", step.t, " s): the fluid could not take iterate ",
                       step.iteration, " (", loads.rejected, "); trying ", fraction, " of the way from the last it took");
    x = between(anchor, target, fraction);
    step.iteration += 1;
    step.action = transport::Action::Repeat;
    loads = link_.solveFluid(step, x);
    ++retreats;
  }
  return loads;
}

WindowResult StrongCouplingScheme::runWindow(std::uint32_t window, double t, double dt) {
  acceleration_->newWindow();
  const auto predicted = predictLoads();
  Step step{window, 0, t, dt, transport::Action::Advance};
  auto [structure, loads] = link_.solveStructureThenFluid(step, predicted);
  // an iterate may go beyond alpha_limit on its way; the window's last state may not
  const double noLimit = std::numeric_limits<double>::infinity();
  checkDivergence(structure.bodies, noLimit, window, t);
  // a stop reached or left changes the fixed-point map: earlier windows' secants mislead
  if (stopsChanged(structure.bodies, lastKinematics_)) acceleration_->forget();
  const Eigen::VectorXd scale = scalesOf(structure.bodies);
  auto x = structure.bodies;
  int retreats = 0; // fluid solves of kinematics pulled back after a rejection
  if (!loads.rejected.empty()) {
    // the predicted motion is more than the mesh can take: pull it back toward no motion at all
    if (lastKinematics_.empty()) checkTaken(loads, window, t); // the first window has no start state to go back to
    loads = retreat(step, x, lastKinematics_, std::vector<transport::BodyKinematics>(x), loads, retreats, false);
  }
  Eigen::VectorXd previousMoments = momentsOf(blend(predicted, loads.bodies, 0.0));

  WindowResult result;
  step.action = transport::Action::Repeat;
  for (int k = 1;; ++k) {
    step.iteration += 1;
    structure = link_.solveStructure(step, loads.bodies);
    checkDivergence(structure.bodies, noLimit, window, t);
    const auto& xt = structure.bodies;
    const bool cTheta = theta_.measure(quantityOf(x, Quantity::Theta), quantityOf(xt, Quantity::Theta));
    const bool cOmega = omega_.measure(quantityOf(x, Quantity::Omega), quantityOf(xt, Quantity::Omega));
    const bool cMoment = moment_.measure(previousMoments, momentsOf(loads.bodies));
    result.residual =
        std::max({theta_.relativeResidual(), omega_.relativeResidual(), moment_.relativeResidual()});
    result.iterations = k + retreats;
    if (cTheta && cOmega && cMoment) break;
    if (k >= settings_.maxIterations) {
      result.converged = false; // reported in history.csv; the run loop stops or warns
      break;
    }
    const Eigen::VectorXd next =
        acceleration_->next(stack(x).cwiseQuotient(scale), stack(xt).cwiseQuotient(scale)).cwiseProduct(scale);
    const auto taken = x;
    x = unstack(next, xt);
    previousMoments = momentsOf(loads.bodies);
    loads = link_.solveFluid(step, x);
    // in place of the rejected proposal, a relaxed fixed-point step toward the structure's answer
    if (!loads.rejected.empty()) loads = retreat(step, x, taken, xt, loads, retreats, true);
  }
  checkDivergence(structure.bodies, settings_.alphaLimit, window, t,
                  result.converged ? "the window's converged state; check the case's loads"
                                   : "the window's last iterate, not converged; check the case's loads");
  acceleration_->windowConverged();
  lastKinematics_ = structure.bodies;
  result.kinematics = structure.bodies;
  result.loads = loads;
  acceptedBefore_ = accepted_;
  accepted_ = loads.bodies;
  return result;
}

void StrongCouplingScheme::writeCheckpoint(common::ByteWriter& out) const {
  out.section("strong");
  writeLoads(out, accepted_);
  writeLoads(out, acceptedBefore_);
  writeKinematics(out, lastKinematics_);
  acceleration_->writeCheckpoint(out);
}

void StrongCouplingScheme::readCheckpoint(common::ByteReader& in) {
  in.section("strong");
  accepted_ = readLoads(in);
  acceptedBefore_ = readLoads(in);
  lastKinematics_ = readKinematics(in);
  acceleration_->readCheckpoint(in);
}

} // namespace fsi::coupler
