#pragma once
/// \file NodeLaplacian.hpp
/// The symmetric positive definite node Laplacian of a smoothing problem, factored once and
/// solved for any number of right-hand sides.

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <memory>
#include <vector>

namespace fsi::fluid::fv {

/// Solver of L x = b for an SPD node Laplacian: a CHOLMOD factor where its fill stays moderate
/// (slabs, small meshes), AMG-preconditioned CG otherwise (the factor of a 3-D node Laplacian
/// costs more memory than the flow solver's own set-up). CHOLMOD does not appear in this header.
class NodeLaplacian {
public:
  /// The n x n matrix given by its triplets (duplicates summed); fsi::Error if it is singular.
  NodeLaplacian(const std::vector<Eigen::Triplet<double>>& triplets, int n);
  ~NodeLaplacian();
  NodeLaplacian(const NodeLaplacian&) = delete;
  NodeLaplacian& operator=(const NodeLaplacian&) = delete;
  /// The solution of L X = B, column by column; fsi::Error if CG does not converge.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;
  /// Number of unknowns.
  int size() const { return n_; }

private:
  struct Impl;
  int n_;
  std::unique_ptr<Impl> impl_;
};

} // namespace fsi::fluid::fv
