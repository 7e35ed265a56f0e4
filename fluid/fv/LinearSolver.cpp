#include "fluid/fv/LinearSolver.hpp"

#include "common/Error.hpp"
#include "common/Log.hpp"
#include "fluid/fv/Amg.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>

namespace fsi::fluid::fv {

namespace {
double relResidual(const SparseMatrixRM& a, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  const double nb = b.norm();
  const double nr = (b - a * x).norm();
  return nb > 0 ? nr / nb : nr;
}
} // namespace

SolveStatus solveBiCGStab(const SparseMatrixRM& a, const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                          int maxIterations) {
  SolveStatus st;
  st.initialResidual = relResidual(a, b, x);
  if (st.initialResidual <= tolerance || b.norm() == 0.0) {
    if (b.norm() == 0.0) x.setZero();
    st.finalResidual = b.norm() == 0.0 ? 0.0 : st.initialResidual;
    return st;
  }
  Eigen::BiCGSTAB<SparseMatrixRM, Eigen::DiagonalPreconditioner<double>> solver;
  solver.setTolerance(tolerance);
  solver.setMaxIterations(maxIterations);
  solver.compute(a);
  Eigen::VectorXd guess = x;
  x = solver.solveWithGuess(b, guess);
  st.iterations = static_cast<int>(solver.iterations());
  st.finalResidual = solver.error();
  st.converged = solver.info() == Eigen::Success;
  return st;
}

struct PressureSolver::Impl {
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> cholmod;
  Eigen::ConjugateGradient<SparseMatrixRM, Eigen::Lower | Eigen::Upper,
                           Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>>
      pcg;
  std::unique_ptr<AmgPreconditioner> amg;
  SparseMatrixRM matrix;
  std::size_t bytes = 0;
};

PressureSolver::PressureSolver(Kind kind, double tolerance, int maxIterations)
    : kind_(kind), tolerance_(tolerance), maxIterations_(maxIterations), impl_(std::make_unique<Impl>()) {}

PressureSolver::~PressureSolver() = default;

void PressureSolver::setMatrix(const SparseMatrixRM& a) {
  impl_->matrix = a;
  if (kind_ == Kind::Cholmod) {
    Eigen::SparseMatrix<double> col = a;
    impl_->cholmod.compute(col);
    FSI_CHECK(impl_->cholmod.info() == Eigen::Success,
              "pressure matrix factorisation failed (matrix not positive definite?)");
    impl_->bytes = static_cast<std::size_t>(impl_->cholmod.cholmod().memory_inuse);
  } else if (kind_ == Kind::Amg) {
    impl_->amg.reset();
    impl_->amg = std::make_unique<AmgPreconditioner>(impl_->matrix);
    impl_->bytes = impl_->amg->memoryBytes();
    common::logInfo("fv: pressure AMG, ", impl_->amg->levels(), " levels, operator complexity ",
                    impl_->amg->operatorComplexity(), ", ", impl_->bytes / 1048576.0, " MiB");
  } else {
    impl_->pcg.setTolerance(tolerance_);
    impl_->pcg.setMaxIterations(maxIterations_);
    impl_->pcg.compute(impl_->matrix);
    FSI_CHECK(impl_->pcg.info() == Eigen::Success, "pressure preconditioner construction failed");
    impl_->bytes = static_cast<std::size_t>(a.nonZeros()) * 12;
  }
}

SolveStatus PressureSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  SolveStatus st;
  st.initialResidual = relResidual(impl_->matrix, b, x);
  if (b.norm() == 0.0) {
    x.setZero();
    return st;
  }
  if (kind_ == Kind::Cholmod) {
    x = impl_->cholmod.solve(b);
    st.converged = impl_->cholmod.info() == Eigen::Success;
    st.finalResidual = relResidual(impl_->matrix, b, x);
  } else if (kind_ == Kind::Amg) {
    const CgResult r = amgCg(impl_->matrix, *impl_->amg, b, x, tolerance_, maxIterations_);
    st.iterations = r.iterations;
    st.finalResidual = r.finalResidual;
    st.converged = r.converged;
  } else {
    Eigen::VectorXd guess = x;
    x = impl_->pcg.solveWithGuess(b, guess);
    st.iterations = static_cast<int>(impl_->pcg.iterations());
    st.finalResidual = impl_->pcg.error();
    st.converged = impl_->pcg.info() == Eigen::Success;
  }
  return st;
}

std::size_t PressureSolver::memoryBytes() const { return impl_->bytes; }

} // namespace fsi::fluid::fv
