#pragma once
/// \file SmoothedMeshMotion.hpp
/// Bodies turn rigidly, other boundary nodes stay or slide in their plane, interior nodes follow
/// by a Laplacian smoothing whose diffusivity grows toward the bodies.

#include "fluid/fv/motion/MeshMotion.hpp"

#include <array>
#include <memory>
#include <tuple>

namespace fsi::fluid::fv {

class NodeLaplacian;
class PointSearch;

/// Smoothed mesh motion. On the reference mesh the edge-graph Laplacian with weights
/// (1 / max(d, |e|))^q / |e|^2 (d: distance of the edge's midpoint to the nearest body node,
/// q: MotionSpec::diffusivityExponent) is solved once (CHOLMOD where the factor's fill stays
/// moderate, AMG-preconditioned CG otherwise), with Dirichlet values on body and fixed nodes, for
///  - blend "rotation": per body the share s of its rotation (1 on the body, 0 on other bodies
///    and fixed boundaries); a node turns about each body's axis by s times that body's angle;
///  - blend "displacement": per body the harmonic extension of the node's offset from the hinge
///    axis; a node moves by (R - I) times it, R the body's rotation.
/// Nodes on symmetry and empty planes then drop the displacement normal to their planes.
/// Nodes of a wall that slides near the bodies (PatchMotion::slideWithin L) are free in that
/// problem, held toward zero by a spring of t^2 / (1 - t) times their edges' weight (t: distance to
/// the bodies / L; fixed from t = 1), and drop the displacement normal to the wall; the other free
/// nodes then add the harmonic extension (same weights, zero on bodies and fixed nodes) of what the
/// wall nodes dropped, so that the cells between a body and the wall share the body's motion
/// toward the wall rather than the wall's first layer taking it all. On a wall that is a surface of
/// revolution (PatchMotion::revolution) the nodes instead turn about its axis by their
/// displacement's azimuthal part, so they stay on the surface exactly; what they drop is extended
/// as above.
/// Setting up costs one solve per body (three for "displacement"); each motion is a pass over the
/// nodes, plus with sliding walls one solve with three right-hand sides on a factor kept.
class SmoothedMeshMotion final : public MeshMotion {
public:
  /// Motion of the reference mesh `mesh` (points copied) for `bodies`, one PatchMotion per patch.
  SmoothedMeshMotion(const Mesh& mesh, std::vector<BodySpec> bodies, const std::vector<PatchMotion>& patches,
                     const MotionSpec& spec);
  ~SmoothedMeshMotion() override;
  const char* name() const override { return "smoothing"; }
  std::vector<Vec3> points(const std::vector<double>& angles) const override;
  /// Share of body b's rotation at every node (blend "rotation"; empty otherwise).
  const std::vector<double>& share(int body) const { return shares_[static_cast<std::size_t>(body)]; }

private:
  void classifyNodes(const Mesh& mesh, const std::vector<PatchMotion>& patches, const PointSearch& bodyNodes);
  /// Adds the planes of the sliding walls' nodes closer than their slide distance to a body (or,
  /// on a surface of revolution, its axis), and fixes the other nodes of those walls.
  void addSlidingWalls(const Mesh& mesh, const std::vector<PatchMotion>& patches, const PointSearch& bodyNodes,
                       std::vector<std::vector<std::pair<int, Vec3>>>& planes);
  /// Solves the smoothing problem for the Dirichlet values `values(body, node, column)` given
  /// on the body nodes (zero on fixed ones); returns one node field per column and body.
  void solveBlend(const Mesh& mesh, const MotionSpec& spec, const PointSearch& bodyNodes);
  /// Sets up the correction of the sliding walls (edges with their weights).
  void setUpWallCorrection(const std::vector<std::pair<int, int>>& edges, const std::vector<double>& weight);
  /// Where node v of a surface of revolution goes for the displacement d: turned about the axis by
  /// d's azimuthal part over its radius (it stays on the surface exactly).
  Vec3 revolutionPoint(int v, const Vec3& d) const;
  /// Displacement of node v for the rotations `rot` and turns `turn`, before the wall correction.
  Vec3 blendedDisplacement(int v, const std::vector<Eigen::Matrix3d>& rot, const std::vector<double>& turn) const;

  std::vector<Vec3> reference_;
  std::vector<BodySpec> bodies_;
  bool rotationBlend_ = true;
  std::vector<int> bodyOf_;       ///< per node: its body, or -1
  std::vector<char> fixed_;       ///< per node: it stays
  std::vector<int> slideStart_;   ///< per node: first of its plane normals in slideNormals_ (CSR)
  std::vector<Vec3> slideNormals_; ///< orthonormal normals of the planes a node slides in
  std::vector<char> slideIsWall_;  ///< per normal in slideNormals_: of a sliding wall
  std::vector<double> wallReach_;  ///< per node on a sliding wall: its slide distance [m] (0: not such a node)
  std::vector<HingeAxis> revolutionAxes_; ///< axes of the sliding walls that are surfaces of revolution
  std::vector<int> revolutionOf_;  ///< per node: its axis in revolutionAxes_, or -1
  std::vector<std::vector<double>> shares_;                 ///< blend "rotation": per body
  std::vector<std::array<std::vector<double>, 3>> offsets_; ///< blend "displacement": per body
  std::vector<int> correctionUnknown_;          ///< per node: its row in the wall correction, or -1
  std::vector<std::tuple<int, int, double>> wallCoupling_; ///< (row, wall node, weight) of the correction
  std::unique_ptr<NodeLaplacian> correction_;   ///< the wall correction's Laplacian (null: no sliding wall)
};

} // namespace fsi::fluid::fv
