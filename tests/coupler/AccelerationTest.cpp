#include "common/Error.hpp"
#include "coupler/Acceleration.hpp"
#include "coupler/AitkenAcceleration.hpp"
#include "coupler/ConstantAcceleration.hpp"
#include "coupler/IqnIlsAcceleration.hpp"

#include <gtest/gtest.h>

using namespace fsi::coupler;

namespace {

/// Iterations of x_{k+1} = accel(x_k, H(x_k)) until |H(x) - x| < tol, for H(x) = A x + b.
int iterationsToConverge(Acceleration& acc, const Eigen::MatrixXd& A, const Eigen::VectorXd& b, Eigen::VectorXd x,
                         double tol, int maxIt = 500) {
  acc.newWindow();
  for (int k = 1; k <= maxIt; ++k) {
    const Eigen::VectorXd xt = A * x + b;
    if ((xt - x).norm() < tol) {
      acc.windowConverged();
      return k;
    }
    x = acc.next(x, xt);
  }
  return maxIt + 1;
}

/// The added-mass map of one leaflet: α̃ = (P − I_a α)/I, θ and ω following by Newmark.
Eigen::MatrixXd addedMassMap(double ratio, int bodies, Eigen::VectorXd& b) {
  // x = [θ.., ω.., α..] scaled to order one; each body's θ̃, ω̃, α̃ depend on its own α only.
  const int n = 3 * bodies;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  b = Eigen::VectorXd::Ones(n);
  for (int i = 0; i < bodies; ++i)
    for (int q = 0; q < 3; ++q) A(q * bodies + i, 2 * bodies + i) = -ratio * (q == 2 ? 1.0 : 0.25 * (q + 1));
  return A;
}

} // namespace

TEST(Acceleration, FactoryListsValidNames) {
  AccelerationSettings s;
  s.name = "broyden";
  try {
    makeAcceleration(s);
    FAIL();
  } catch (const fsi::Error& e) {
    EXPECT_NE(std::string(e.what()).find("\"constant\", \"aitken\", \"iqn-ils\""), std::string::npos);
  }
}

TEST(Acceleration, ConstantRelaxationConvergesAtTheAnalyticRate) {
  // Scalar H(x) = -r x + 1: the error shrinks by |1 - w (1 + r)| per iteration.
  const double r = 4.7, w = 0.1;
  Eigen::MatrixXd A(1, 1);
  A << -r;
  Eigen::VectorXd b(1);
  b << 1.0;
  AccelerationSettings s;
  s.name = "constant";
  s.relaxation = w;
  auto acc = makeAcceleration(s);
  const int k = iterationsToConverge(*acc, A, b, Eigen::VectorXd::Zero(1), 1e-10);
  const double rate = std::abs(1 - w * (1 + r));
  const double expected = std::log(1e-10 / (1.0 + r)) / std::log(rate) + 1;
  EXPECT_NEAR(k, expected, 2.0);
}

TEST(Acceleration, AitkenSolvesAScalarLinearMapInTwoSteps) {
  Eigen::MatrixXd A(1, 1);
  A << -4.7;
  Eigen::VectorXd b(1);
  b << 1.0;
  AitkenAcceleration acc(0.5);
  EXPECT_LE(iterationsToConverge(acc, A, b, Eigen::VectorXd::Zero(1), 1e-10), 4);
}

TEST(Acceleration, IqnIlsSolvesALinearMapInAtMostRankPlusTwoIterations) {
  Eigen::VectorXd b;
  const Eigen::MatrixXd A = addedMassMap(4.7, 2, b); // rank 2 (one column per body's α)
  IqnIlsAcceleration acc(0.1, 0, 1e-10, 50);
  const int k = iterationsToConverge(acc, A, b, Eigen::VectorXd::Zero(6), 1e-10);
  EXPECT_LE(k, 2 + 2 + 1);
  ConstantAcceleration slow(0.1);
  EXPECT_GT(iterationsToConverge(slow, A, b, Eigen::VectorXd::Zero(6), 1e-10), 3 * k);
}

TEST(Acceleration, IqnIlsReuseMakesTheNextWindowCheaper) {
  Eigen::VectorXd b;
  const Eigen::MatrixXd A = addedMassMap(8.0, 2, b);
  IqnIlsAcceleration acc(0.1, 4, 1e-10, 50);
  const int first = iterationsToConverge(acc, A, b, Eigen::VectorXd::Zero(6), 1e-10);
  const int second = iterationsToConverge(acc, A, b * 1.3, Eigen::VectorXd::Zero(6), 1e-10);
  EXPECT_LT(second, first);
  EXPECT_LE(second, 3);
}

TEST(Acceleration, IqnIlsFilterDropsDependentColumnsOnAOneBodyProblem) {
  // One body: α is the only independent direction, so at most one useful column exists; the
  // filter must keep the update well posed (no blow-up) when many nearly parallel columns are offered.
  Eigen::VectorXd b;
  const Eigen::MatrixXd A = addedMassMap(20.0, 1, b);
  IqnIlsAcceleration acc(0.05, 10, 1e-8, 50);
  for (int window = 0; window < 20; ++window) {
    const int k = iterationsToConverge(acc, A, b * (1.0 + 0.01 * window), Eigen::VectorXd::Zero(3), 1e-10);
    EXPECT_LE(k, 5) << "window " << window;
    EXPECT_LE(acc.columnsUsed(), 3);
  }
}
