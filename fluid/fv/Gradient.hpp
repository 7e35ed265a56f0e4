#pragma once
/// \file Gradient.hpp
/// Cell-gradient reconstruction (weighted least squares or Gauss linear).

#include "fluid/fv/Fields.hpp"
#include "fluid/fv/FvSettings.hpp"
#include "fluid/fv/Mesh.hpp"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace fsi::fluid::fv {

/// How a boundary face enters the least-squares gradient of its cell.
enum class BoundaryStencil : char {
  Value,             ///< the given face value at the face centre
  Skip,              ///< left out where the cell's other faces determine the gradient
  ZeroNormalGradient ///< zero difference along the face normal only (the given value is ignored)
};

/// Computes cell gradients of scalars from cell values and boundary-face values. Besides the
/// plain stencil (every boundary face a Value) it holds variants with other boundary treatments;
/// a variant keeps its own weights only in the cells that have a face treated otherwise.
class Gradient {
public:
  /// Prepares the operator on `mesh` (borrowed; call update() after the mesh moves) with the
  /// variants given, each a treatment per boundary face (indexed face - nInternalFaces); variant
  /// i + 1 is variants[i], variant 0 the plain stencil. The Gauss scheme uses the values always.
  Gradient(const Mesh& mesh, GradientScheme scheme, std::vector<std::vector<BoundaryStencil>> variants = {});
  /// Recomputes the geometric factors after the mesh's points moved. Which boundary faces each
  /// cell's fit leaves out is kept as decided on the mesh it was built on, so that no cell
  /// changes its stencil while the mesh moves.
  void update();
  /// Gradient of a scalar given its cell values and its values on the boundary faces
  /// (indexed face - nInternalFaces; empty faces must carry the owner value), with `variant`.
  GradField operator()(const Eigen::Ref<const Eigen::VectorXd>& cell, const Eigen::Ref<const Eigen::VectorXd>& boundary,
                       int variant = 0) const;
  /// Gauss gradient whose face values are the linear interpolations moved to the face centres
  /// with the plain Gauss gradient (one skewness correction), whatever the scheme. For a linear
  /// field on tetrahedra its error is about a third of the plain Gauss gradient's; neither is
  /// exact. Arguments as for operator(); `plain`, when given, is the plain Gauss gradient of the
  /// same values, which then is not computed again.
  GradField correctedGauss(const Eigen::Ref<const Eigen::VectorXd>& cell, const Eigen::Ref<const Eigen::VectorXd>& boundary,
                           const GradField* plain = nullptr) const;
  /// Gradients of the three components of a vector field (one pass over the mesh), with `variant`.
  std::array<GradField, 3> vector(const VectorField& cell, const VectorField& boundary, int variant = 0) const;
  /// The scheme in use.
  GradientScheme scheme() const { return scheme_; }
  /// The boundary treatment of variant v >= 1 (indexed face - nInternalFaces).
  const std::vector<BoundaryStencil>& stencil(int v) const { return variants_[static_cast<std::size_t>(v - 1)]; }
  /// Heap bytes held.
  std::size_t memoryBytes() const;

private:
  /// Gauss gradient with linear face values, moved along each face's skewness vector with
  /// `correction` when it is given.
  GradField gauss(const Eigen::Ref<const Eigen::VectorXd>& cell, const Eigen::Ref<const Eigen::VectorXd>& boundary,
                  const GradField* correction) const;
  /// Inverse normal matrix of cell c's fit and the mask of its faces left out (bit k: face k of
  /// the cell) for the treatment `kind`; false if the fit is singular.
  template <class Kind> bool cellFit(int c, const Kind& kind, Eigen::Matrix3d& inverse, unsigned& mask) const;
  /// Inverse normal matrix of cell c's fit without the faces in `mask` (zero normal gradient
  /// where kind says so); false if singular.
  template <class Kind> bool maskedFit(int c, const Kind& kind, unsigned mask, Eigen::Matrix3d& inverse) const;
  /// Stencils, face masks and fits on the mesh as it is.
  void build();
  /// Fit of cell c for a variant: its inverse normal matrix (6 values, symmetric) and face mask.
  void fitOf(int c, int variant, const double*& inverse, unsigned& mask) const;
  /// Calls visit(other, d, |d|^2) for every face cell c's fit keeps (`other` as in other_, d from
  /// the cell centre to the other centre or the face centre);
  /// returns the fit's inverse normal matrix.
  template <class Visit> const double* visitStencil(int c, int variant, Visit&& visit) const;

  const Mesh* mesh_;
  GradientScheme scheme_;
  std::vector<std::vector<BoundaryStencil>> variants_;
  // least squares, per cell c and face k of mesh.cellFaces()[c] (flat index start + k): the other
  // cell, or -1 - (boundary face index); per cell the inverse A^-1 of A = sum d d^T / |d|^2 (d from
  // c outward to the other centre or the face centre), so that
  // grad_c = A^-1 sum d (value_other - value_c) / |d|^2 over the faces kept
  std::vector<int> other_;
  std::vector<std::array<double, 6>> inverse_;
  // per variant: altIndex[c] >= 0 indexes the fit of cell c in altInverse/altMask (cells with a
  // face treated otherwise than Value), -1 elsewhere (the plain fit applies)
  struct Variant {
    std::vector<int> altIndex;
    std::vector<std::array<double, 6>> altInverse;
    std::vector<unsigned char> altMask;
  };
  std::vector<Variant> alt_;
};

} // namespace fsi::fluid::fv
