#pragma once
/// \file Fvm.hpp
/// Implicit finite-volume operators: each returns the matrix contribution of a term on the
/// internal faces and cells (boundary faces are added by the boundary conditions).

#include "fluid/fv/Fields.hpp"
#include "fluid/fv/FvMatrix.hpp"

#include <vector>

namespace fsi::fluid::fv {

/// Coefficients of a backward-differentiation time derivative:
/// d(V u)/dt ~ (c0 V u^{n+1} + c1 V^n u^n + c2 V^{n-1} u^{n-1}) / V [1/s].
struct TimeCoefficients {
  double c0 = 0.0; ///< coefficient of the new level [1/s]
  double c1 = 0.0; ///< coefficient of the old level [1/s]
  double c2 = 0.0; ///< coefficient of the old-old level [1/s]
  double dt = 0.0; ///< the step [s]
  /// Implicit Euler for step dt [s].
  static TimeCoefficients euler(double dt);
  /// Variable-step BDF2 for step dt after a step dtOld [s].
  static TimeCoefficients bdf2(double dt, double dtOld);
  /// BDF2 (an old-old level takes part), not Euler.
  bool secondOrder() const { return c2 != 0.0; }
};

namespace fvm {

/// Time derivative d(V u)/dt with the new, old and old-old cell volumes (ALE) [m^3].
FvMatrix ddt(const Mesh& mesh, const TimeCoefficients& tc, const VectorField& uOld, const VectorField& uOldOld,
             const std::vector<double>& volOld, const std::vector<double>& volOldOld);

/// Convection div(F u) by upwinding with the face flux F (relative to the mesh for ALE) [m^3/s];
/// internal faces only.
FvMatrix div(const Mesh& mesh, const Eigen::VectorXd& flux, int components);

/// Diffusion -laplacian(gamma u) with the orthogonal part of each face implicit, gamma [m^2/s];
/// internal faces only (sign: positive diagonal).
FvMatrix laplacian(const Mesh& mesh, double gamma, int components);
/// Adds div(F u) (as div()) to the coefficients of m.
void addDiv(const Mesh& mesh, const Eigen::VectorXd& flux, FvMatrix& m);
/// Adds -laplacian(gamma u) (as laplacian()) to the coefficients of m.
void addLaplacian(const Mesh& mesh, double gamma, FvMatrix& m);

} // namespace fvm
} // namespace fsi::fluid::fv
