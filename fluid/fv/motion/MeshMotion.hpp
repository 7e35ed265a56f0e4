#pragma once
/// \file MeshMotion.hpp
/// Interface of a mesh-motion method: the mesh points as a function of the bodies' angles.
/// Points are always displaced from the reference mesh, so the same angles give the same mesh.

#include "fluid/fv/Mesh.hpp"
#include "fluid/fv/motion/BodyMotion.hpp"

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fsi::fluid::fv {

/// How the nodes of a boundary patch may move.
enum class NodeConstraint {
  Fixed, ///< they stay (walls, inlets, outlets)
  Slide, ///< they slide in the patch's plane (symmetry and empty planes: slabs stay slabs; walls near bodies)
  Body   ///< they turn rigidly with a body
};

/// The constraint of one mesh patch's nodes.
struct PatchMotion {
  NodeConstraint constraint = NodeConstraint::Fixed; ///< constraint
  int body = -1;                                     ///< index of the body (NodeConstraint::Body)
  /// NodeConstraint::Slide: only nodes closer than this to a body node slide, the others stay [m]
  double slideWithin = std::numeric_limits<double>::infinity();
  /// NodeConstraint::Slide with slideWithin: the wall is a surface of revolution about this axis;
  /// its nodes turn about it by the azimuthal part of their displacement
  std::optional<HingeAxis> revolution;
};

/// Mesh-motion method (the mesh-motion solver of OpenFOAM's fvMeshMover).
class MeshMotion {
public:
  virtual ~MeshMotion() = default;
  /// The method's name as in case files.
  virtual const char* name() const = 0;
  /// Points of the mesh with the bodies at `angles` [rad] (one per body, in the settings' order).
  virtual std::vector<Vec3> points(const std::vector<double>& angles) const = 0;
};

/// Names of the mesh-motion methods, as in case files.
const std::vector<std::string>& meshMotionNames();

/// The method of `spec` ("none", "rigid", "smoothing") on the reference mesh `mesh` (its points
/// are copied) for `bodies`, with one PatchMotion per mesh patch. Throws fsi::Error for a body
/// whose hinge axis would take it out of a plane its nodes lie in, or a node shared by two bodies.
std::unique_ptr<MeshMotion> makeMeshMotion(const MotionSpec& spec, const Mesh& mesh, const std::vector<BodySpec>& bodies,
                                           const std::vector<PatchMotion>& patches);

} // namespace fsi::fluid::fv
