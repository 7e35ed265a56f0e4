#pragma once
/// \file Fields.hpp
/// Field value types: plain Eigen containers indexed by cell or face.

#include <Eigen/Core>

namespace fsi::fluid::fv {

/// One value per cell (or per face for face fields).
using ScalarField = Eigen::VectorXd;
/// Three components per cell, one row per cell (columns x, y, z).
using VectorField = Eigen::Matrix<double, Eigen::Dynamic, 3>;
/// Cell gradients of a scalar: one row per cell.
using GradField = Eigen::Matrix<double, Eigen::Dynamic, 3>;

} // namespace fsi::fluid::fv
