#include "fluid/fv/LinearSolver.hpp"

#include "common/Error.hpp"
#include "common/Log.hpp"
#include "fluid/fv/Amg.hpp"
#include "fluid/fv/Parallel.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>

#include <algorithm>

namespace fsi::fluid::fv {

namespace {
double relResidual(const SparseMatrixRM& a, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  const double nb = b.norm();
  const double nr = (b - a * x).norm();
  return nb > 0 ? nr / nb : nr;
}
} // namespace

namespace {
/// y = A D^-1 x for a row-major A and the inverse diagonal D^-1 (the right-preconditioned operator).
void multiplyScaled(const CsrView& a, const Eigen::VectorXd& dinv, const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  const int n = a.rows;
  const int* outer = a.outer;
  const int* inner = a.inner;
  const double* v = a.values;
  const double* xp = x.data();
  const double* dp = dinv.data();
  double* yp = y.data();
#pragma omp parallel for schedule(static) if (n > parallelLoopSize)
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int k = outer[i]; k < outer[i + 1]; ++k) s += v[k] * dp[inner[k]] * xp[inner[k]];
    yp[i] = s;
  }
}
} // namespace

SolveStatus solveBiCGStab(const CsrView& a, const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x,
                          double tolerance, int maxIterations) {
  // Right-preconditioned BiCGSTAB (Jacobi) with fused, OpenMP-parallel vector loops; the same
  // algorithm and stopping test (|b - A x| / |b|) as Eigen::BiCGSTAB. The preconditioned vectors
  // D^-1 p and D^-1 s are not stored: the products scale on the fly and x gains D^-1 (alpha p + omega s).
  SolveStatus st;
  const int n = a.rows;
  const double nb = b.norm();
  if (nb == 0.0) {
    x.setZero();
    return st;
  }
  Eigen::VectorXd r(n), r0(n), p(n), v(n), t(n), dinv(n);
  {
    const int* outer = a.outer;
    const int* inner = a.inner;
    const double* val = a.values;
#pragma omp parallel for schedule(static) if (n > parallelLoopSize)
    for (int i = 0; i < n; ++i) {
      double d = 0.0;
      for (int k = outer[i]; k < outer[i + 1]; ++k)
        if (inner[k] == i) d = val[k];
      dinv[i] = d != 0.0 ? 1.0 / d : 1.0;
    }
  }
  multiply(a, x, t);
  double rr = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : rr) if (n > parallelLoopSize)
  for (int i = 0; i < n; ++i) {
    r[i] = b[i] - t[i];
    r0[i] = r[i];
    p[i] = 0.0;
    v[i] = 0.0;
    rr += r[i] * r[i];
  }
  st.initialResidual = std::sqrt(rr) / nb;
  st.finalResidual = st.initialResidual;
  if (st.initialResidual <= tolerance) return st;
  const double tol2 = tolerance * tolerance * nb * nb;
  double rho = 1.0, alpha = 1.0, omega = 1.0;
  double r0sq = rr;
  int restarts = 0;
  for (int it = 1; it <= maxIterations; ++it) {
    double rhoNew = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : rhoNew) if (n > parallelLoopSize)
    for (int i = 0; i < n; ++i) rhoNew += r0[i] * r[i];
    if (std::abs(rhoNew) < 1e-32 * r0sq) { // r0 nearly orthogonal to r: restart with r0 = r
      r0 = r;
      r0sq = rr;
      rhoNew = rr;
      rho = alpha = omega = 1.0;
      p.setZero();
      v.setZero();
      if (++restarts > 10) break;
    }
    const double beta = (rhoNew / rho) * (alpha / omega);
    rho = rhoNew;
#pragma omp parallel for schedule(static) if (n > parallelLoopSize)
    for (int i = 0; i < n; ++i) p[i] = r[i] + beta * (p[i] - omega * v[i]);
    multiplyScaled(a, dinv, p, v);
    double r0v = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : r0v) if (n > parallelLoopSize)
    for (int i = 0; i < n; ++i) r0v += r0[i] * v[i];
    alpha = rho / r0v;
#pragma omp parallel for schedule(static) if (n > parallelLoopSize)
    for (int i = 0; i < n; ++i) r[i] -= alpha * v[i]; // s
    multiplyScaled(a, dinv, r, t);
    double ts = 0.0, tt = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : ts, tt) if (n > parallelLoopSize)
    for (int i = 0; i < n; ++i) {
      ts += t[i] * r[i];
      tt += t[i] * t[i];
    }
    omega = tt > 0.0 ? ts / tt : 0.0;
    rr = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : rr) if (n > parallelLoopSize)
    for (int i = 0; i < n; ++i) {
      x[i] += dinv[i] * (alpha * p[i] + omega * r[i]);
      r[i] -= omega * t[i];
      rr += r[i] * r[i];
    }
    st.iterations = it;
    st.finalResidual = std::sqrt(rr) / nb;
    if (rr <= tol2) return st;
    if (omega == 0.0) break;
  }
  st.converged = false;
  return st;
}

/// A CHOLMOD supernodal Cholesky factor (shared by the solver and the snapshots that use it).
struct CholmodFactor {
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> llt;
};

struct PressureSolver::Impl {
  Eigen::ConjugateGradient<SparseMatrixRM, Eigen::Lower | Eigen::Upper,
                           Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>>
      pcg;
  Snapshot s;
  bool refresh = false; // AMG: the matrix changed since the hierarchy's finest level was set up
  const SparseMatrixRM* matrix = nullptr; // borrowed (see setMatrix)
  std::size_t bytes = 0;
};

PressureSolver::PressureSolver(Kind kind, double tolerance, int maxIterations, bool reuse)
    : kind_(kind), tolerance_(tolerance), maxIterations_(maxIterations), reuse_(reuse), impl_(std::make_unique<Impl>()) {}

PressureSolver::~PressureSolver() = default;

void PressureSolver::setUp() {
  const SparseMatrixRM& a = *impl_->matrix;
  Snapshot& s = impl_->s;
  s = Snapshot{};
  if (kind_ == Kind::Cholmod) {
    // a new factor object: an earlier one may still be held by a snapshot
    s.factor = std::make_shared<CholmodFactor>();
    const Eigen::SparseMatrix<double> col = a;
    s.factor->llt.compute(col);
    FSI_CHECK(s.factor->llt.info() == Eigen::Success,
              "pressure matrix factorisation failed (matrix not positive definite?)");
    impl_->bytes = static_cast<std::size_t>(s.factor->llt.cholmod().memory_inuse);
  } else if (kind_ == Kind::Amg) {
    s.amg = std::make_shared<AmgPreconditioner>(a);
    impl_->refresh = false;
    impl_->bytes = s.amg->memoryBytes();
    if (setups_ == 0)
      common::logInfo("fv: pressure AMG, ", s.amg->levels(), " levels, operator complexity ",
                      s.amg->operatorComplexity(), ", ", impl_->bytes / 1048576.0, " MiB");
  } else {
    impl_->pcg.setTolerance(tolerance_);
    impl_->pcg.setMaxIterations(maxIterations_);
    impl_->pcg.compute(a);
    FSI_CHECK(impl_->pcg.info() == Eigen::Success, "pressure preconditioner construction failed");
    impl_->bytes = static_cast<std::size_t>(a.nonZeros()) * 12;
  }
  ++setups_;
}

void PressureSolver::setMatrix(const SparseMatrixRM& a) {
  impl_->matrix = &a;
  setUp();
}

void PressureSolver::matrixChanged() {
  Snapshot& s = impl_->s;
  if (!reuse_) {
    setUp();
  } else if (kind_ == Kind::Cholmod && s.last <= cholmodStaleIterations) {
    s.stale = true;
  } else if (kind_ == Kind::Amg && (s.baseline < 0 || s.last <= s.baseline + amgRebuildGrowth)) {
    s.stale = true;
    impl_->refresh = true;
  } else {
    setUp();
  }
}

PressureSolver::Snapshot PressureSolver::snapshot() const { return impl_->s; }

void PressureSolver::restore(const Snapshot& s) {
  if (kind_ == Kind::Pcg) {
    setUp();
    return;
  }
  impl_->s = s;
  impl_->refresh = kind_ == Kind::Amg; // the finest level follows the restored matrix
}

SolveStatus PressureSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  return solve(b, x, tolerance_, true);
}

SolveStatus PressureSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) {
  return solve(b, x, tolerance, false);
}

SolveStatus PressureSolver::solveReduced(const Eigen::VectorXd& b, Eigen::VectorXd& x, double fraction) {
  return solve(b, x, tolerance_, false, fraction);
}

SolveStatus PressureSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance, bool counted,
                                  double fraction) {
  SolveStatus st;
  st.initialResidual = relResidual(*impl_->matrix, b, x);
  tolerance = std::max(tolerance, fraction * st.initialResidual);
  if (b.norm() == 0.0) {
    x.setZero();
    return st;
  }
  Snapshot& s = impl_->s;
  if (kind_ == Kind::Cholmod && !s.stale) {
    x = s.factor->llt.solve(b);
    st.converged = s.factor->llt.info() == Eigen::Success;
    st.finalResidual = relResidual(*impl_->matrix, b, x);
  } else if (kind_ == Kind::Cholmod) {
    const auto& llt = s.factor->llt;
    const CgResult r = preconditionedCg(
        *impl_->matrix, [&](const Eigen::VectorXd& rv, Eigen::VectorXd& z) { z = llt.solve(rv); }, b, x, tolerance,
        maxIterations_);
    st.iterations = r.iterations;
    st.finalResidual = r.finalResidual;
    st.converged = r.converged;
    if (counted) s.last = r.iterations;
  } else if (kind_ == Kind::Amg) {
    if (impl_->refresh) {
      s.amg->refreshFinest();
      impl_->refresh = false;
    }
    const CgResult r = amgCg(*impl_->matrix, *s.amg, b, x, tolerance, maxIterations_);
    st.iterations = r.iterations;
    st.finalResidual = r.finalResidual;
    st.converged = r.converged;
    if (counted) {
      s.last = r.iterations;
      if (s.baseline < 0) s.baseline = r.iterations;
    }
  } else {
    Eigen::VectorXd guess = x;
    impl_->pcg.setTolerance(tolerance);
    x = impl_->pcg.solveWithGuess(b, guess);
    impl_->pcg.setTolerance(tolerance_);
    st.iterations = static_cast<int>(impl_->pcg.iterations());
    st.finalResidual = impl_->pcg.error();
    st.converged = impl_->pcg.info() == Eigen::Success;
  }
  return st;
}

std::size_t PressureSolver::memoryBytes() const { return impl_->bytes; }

} // namespace fsi::fluid::fv
