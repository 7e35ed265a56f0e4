#include "fluid/fv/motion/NodeLaplacian.hpp"

#include "common/Error.hpp"
#include "common/Log.hpp"
#include "fluid/fv/Amg.hpp"

#include <Eigen/CholmodSupport>

#include <optional>

namespace fsi::fluid::fv {

struct NodeLaplacian::Impl {
  std::optional<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>>> llt; ///< the factor, or
  SparseMatrixRM matrix;                                                      ///< the matrix for CG
  std::unique_ptr<AmgPreconditioner> amg;                                     ///< and its preconditioner
};

NodeLaplacian::NodeLaplacian(const std::vector<Eigen::Triplet<double>>& triplets, int n)
    : n_(n), impl_(std::make_unique<Impl>()) {
  {
    Eigen::SparseMatrix<double> l(n, n);
    l.setFromTriplets(triplets.begin(), triplets.end());
    auto& llt = impl_->llt.emplace();
    llt.analyzePattern(l);
    const double fill = llt.cholmod().lnz; // nonzeros of the factor, from the symbolic analysis
    if (llt.info() == Eigen::Success && fill <= 40.0 * n) {
      llt.factorize(l);
      FSI_CHECK(llt.info() == Eigen::Success, "mesh motion: the smoothing matrix is singular (a part of the mesh ",
                "touches neither a body nor a fixed boundary)");
      return;
    }
    impl_->llt.reset();
  }
  impl_->matrix = SparseMatrixRM(n, n);
  impl_->matrix.setFromTriplets(triplets.begin(), triplets.end());
  impl_->matrix.makeCompressed();
  impl_->amg = std::make_unique<AmgPreconditioner>(impl_->matrix);
}

NodeLaplacian::~NodeLaplacian() = default;

Eigen::MatrixXd NodeLaplacian::solve(const Eigen::MatrixXd& b) const {
  if (impl_->llt) return impl_->llt->solve(b);
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n_, b.cols());
  for (int k = 0; k < b.cols(); ++k) {
    Eigen::VectorXd xk = Eigen::VectorXd::Zero(n_);
    const Eigen::VectorXd bk = b.col(k);
    if (bk.squaredNorm() == 0.0) continue;
    const CgResult r = amgCg(impl_->matrix, *impl_->amg, bk, xk, 1e-10, 2000);
    FSI_CHECK(r.finalResidual < 1e-6, "mesh motion: the smoothing equations did not converge (residual ",
              r.finalResidual, " after ", r.iterations,
              " iterations); a part of the mesh may touch neither a body nor a fixed boundary");
    if (!r.converged)
      common::logWarning("mesh motion: smoothing equations solved to a relative residual of ", r.finalResidual);
    x.col(k) = xk;
  }
  return x;
}

} // namespace fsi::fluid::fv
