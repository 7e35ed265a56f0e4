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


/// Deferred correction of the convection term of one velocity component u (cell values, cell
/// gradient gradU) for a higher-order scheme: the source to add to an upwind fvm::div of the same flux.
/// `faceWeights` (per face, in [0, 1]; null: 1 everywhere) scales each internal face's correction.
Eigen::VectorXd convectionCorrection(const Mesh& mesh, const Eigen::VectorXd& flux,
                                     const Eigen::Ref<const Eigen::VectorXd>& u, const GradField& gradU,
                                     ConvectionScheme scheme, const Eigen::VectorXd* faceWeights = nullptr);
/// Courant number of every cell, 0.5 sum|flux| dt / V, for the volume flux `flux` [m^3/s]
/// relative to the mesh over a step dt [s].
Eigen::VectorXd courantNumbers(const Mesh& mesh, const Eigen::VectorXd& flux, double dt);
/// Weights of an explicit face term blended out by the Courant number (OpenFOAM's CoBlended): on
/// each face 1 where the larger Courant number of its cells (a boundary face: its owner's)
/// is at most `from`, 0 where it is at least `to`, linear in between. `courant`: the cells' Courant
/// numbers of the convecting flux (courantNumbers()); 0 <= from < to.
Eigen::VectorXd courantBlendWeights(const Mesh& mesh, const Eigen::VectorXd& courant, double from, double to);
/// Limit on an explicit non-orthogonal correction (OpenFOAM's `limited` laplacian schemes): on
/// each face it is at most `ratio` times the orthogonal part |S|^2/(d.S) |x_N - x_P| of the cell
/// values `values`; ratio = psi / (1 - psi) for OpenFOAM's coefficient psi.
struct NonOrthLimit {
  const Eigen::VectorXd* values = nullptr; ///< the cell values, borrowed (none: no limit)
  double ratio = 0.0;                      ///< the largest correction / orthogonal part
};

/// Explicit non-orthogonal part of -laplacian(gamma u) of one component (cell gradient gradU),
/// moved to the right-hand side, limited by `limit` when it has values.
Eigen::VectorXd laplacianCorrection(const Mesh& mesh, double gamma, const GradField& gradU,
                                    const NonOrthLimit& limit = {});
/// Sum over each cell's internal faces of the outward flux k . grad(x)_f of the non-orthogonal
/// correction vectors k with the cell gradients linearly interpolated to the face, limited by
/// `limit` when it has values; the face values are written to `faceFlux` (all faces, zero at the
/// boundary) when given.
Eigen::VectorXd nonOrthFlux(const Mesh& mesh, const GradField& cellGrad, Eigen::VectorXd* faceFlux = nullptr,
                            const NonOrthLimit& limit = {});

} // namespace fsi::fluid::fv::fvc
