#pragma once
/// \file Fvc.hpp
/// Explicit finite-volume operators: each returns a field.

#include "fluid/fv/Fields.hpp"
#include "fluid/fv/FvSettings.hpp"
#include "fluid/fv/Mesh.hpp"

#include <array>

namespace fsi::fluid::fv::fvc {

/// Sum of the outward face flux of every cell [flux unit]; boundary fluxes included.
Eigen::VectorXd div(const Mesh& mesh, const Eigen::VectorXd& faceFlux);

/// Linear interpolation of cell gradients to internal faces (boundary faces: owner value).
GradField interpolate(const Mesh& mesh, const GradField& cellGrad);

/// Deferred correction of the convection term for a higher-order scheme: the source to add to
/// an upwind fvm::div of the same flux (columns x, y, z).
Eigen::MatrixXd convectionCorrection(const Mesh& mesh, const Eigen::VectorXd& flux, const VectorField& u,
                                     const std::array<GradField, 3>& gradU, ConvectionScheme scheme);

/// Explicit non-orthogonal part of -laplacian(gamma u) moved to the right-hand side.
Eigen::MatrixXd laplacianCorrection(const Mesh& mesh, double gamma, const std::array<GradField, 3>& gradU);

/// Sum over each cell's internal faces of the outward flux k . grad(x)_f of the
/// non-orthogonal correction vectors with the interpolated gradient.
Eigen::VectorXd nonOrthFlux(const Mesh& mesh, const GradField& faceGrad, Eigen::VectorXd* faceFlux = nullptr);

} // namespace fsi::fluid::fv::fvc
