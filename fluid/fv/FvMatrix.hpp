#pragma once
/// \file FvMatrix.hpp
/// Finite-volume matrix in face-addressed (LDU) form with a multi-component source.

#include "fluid/fv/Mesh.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace fsi::fluid::fv {

/// Row-major sparse matrix used by the linear solvers (row-major gives threaded products).
using SparseMatrixRM = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

/// Matrix of a discretised transport equation: for every cell P,
/// diag_P x_P + sum_faces(offdiag) x_N = source_P (for each of the source's columns).
class FvMatrix {
public:
  /// Zero matrix on `mesh` (borrowed, must outlive the matrix) with `components` source columns.
  FvMatrix(const Mesh& mesh, int components);

  /// Diagonal coefficient per cell.
  Eigen::VectorXd diag;
  /// Coefficient of the neighbour value in the owner's row, per internal face.
  Eigen::VectorXd upper;
  /// Coefficient of the owner value in the neighbour's row, per internal face.
  Eigen::VectorXd lower;
  /// Right-hand side, one column per component.
  Eigen::MatrixXd source;

  /// Adds another matrix term by term.
  FvMatrix& operator+=(const FvMatrix& other);
  /// The mesh the matrix lives on.
  const Mesh& mesh() const { return *mesh_; }
  /// Residual b - A x of column `component` for the given x.
  Eigen::VectorXd residual(const Eigen::VectorXd& x, int component) const;

private:
  const Mesh* mesh_;
};

/// CSR pattern of a mesh's cell-to-cell matrix with the positions of each LDU coefficient.
class MatrixPattern {
public:
  /// Builds the pattern of `mesh` (borrowed).
  explicit MatrixPattern(const Mesh& mesh);
  /// Writes the coefficients of `m` into `out` (allocated with the pattern on first use).
  void fill(const FvMatrix& m, SparseMatrixRM& out) const;

private:
  SparseMatrixRM pattern_;
  std::vector<int> diagPos_, upperPos_, lowerPos_;
};

} // namespace fsi::fluid::fv
