#pragma once
/// \file Gradient.hpp
/// Cell-gradient reconstruction (weighted least squares or Gauss linear).

#include "fluid/fv/Fields.hpp"
#include "fluid/fv/FvSettings.hpp"
#include "fluid/fv/Mesh.hpp"

#include <Eigen/Core>
#include <vector>

namespace fsi::fluid::fv {

/// Computes cell gradients of scalars from cell values and boundary-face values.
class Gradient {
public:
  /// Prepares the operator on `mesh` (borrowed; call update() after the mesh moves).
  Gradient(const Mesh& mesh, GradientScheme scheme);
  /// Recomputes the geometric factors (after mesh motion).
  void update();
  /// Gradient of a scalar given its cell values and its values on the boundary faces
  /// (indexed face - nInternalFaces; empty faces must carry the owner value).
  GradField operator()(const Eigen::Ref<const Eigen::VectorXd>& cell, const Eigen::Ref<const Eigen::VectorXd>& boundary) const;
  /// The scheme in use.
  GradientScheme scheme() const { return scheme_; }

private:
  const Mesh* mesh_;
  GradientScheme scheme_;
  std::vector<Eigen::Matrix3d> inverse_; // least squares: inverse of sum w d d^T per cell
};

} // namespace fsi::fluid::fv
