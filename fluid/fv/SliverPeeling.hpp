#pragma once
/// \file SliverPeeling.hpp
/// Removal of tetrahedra that lie flat on the boundary, before a mesh is built.

#include "fluid/fv/MeshInput.hpp"

namespace fsi::fluid::fv {

/// What peelBoundarySlivers removed.
struct PeelReport {
  int cells = 0;           ///< tetrahedra removed
  double volume = 0.0;     ///< their volume [m^3]
  Vec3 firstAt = Vec3::Zero(); ///< centre of the first one removed [m]
};

/// Removes every tetrahedron with two faces on one patch that meet inside it at a dihedral angle
/// of at least `minAngleDeg`: its four nodes lie nearly on one surface (a mesher leaves such cells
/// in the creases of a curved wall's surface mesh, a few hundredths of the neighbours' volume, and
/// their gradients and fluxes make the flow unstable). Its other faces become faces of that patch,
/// so the boundary moves inward by the cell's height. Cells made slivers of the boundary by a
/// removal are removed in turn. Points are kept.
PeelReport peelBoundarySlivers(MeshInput& input, double minAngleDeg = 170.0);

} // namespace fsi::fluid::fv
