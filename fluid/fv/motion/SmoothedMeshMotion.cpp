#include "fluid/fv/motion/SmoothedMeshMotion.hpp"

#include "common/Error.hpp"
#include "common/Log.hpp"
#include "fluid/fv/PointSearch.hpp"

#include "fluid/fv/motion/NodeLaplacian.hpp"

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace fsi::fluid::fv {

namespace {

/// Two face normals whose cross product is smaller than this belong to one plane.
constexpr double kSameNormal = 1e-6;
/// A face of a surface of revolution at a node: the sine of its normal's angle to the node's
/// meridian plane is below this (the facets of a curved wall lean by about their size over the radius).
constexpr double kRevolutionTilt = 0.25;

/// The unit azimuthal direction about `ax` at x, and x's distance to the axis (0: on it, no direction).
std::pair<Vec3, double> azimuthalAt(const HingeAxis& ax, const Vec3& x) {
  const Vec3 rel = x - ax.point;
  const Vec3 radial = rel - rel.dot(ax.direction) * ax.direction;
  const double r = radial.norm();
  return {r > 0.0 ? Vec3(ax.direction.cross(radial / r)) : Vec3::Zero(), r};
}

/// The nodes of the bodies' patches (each once); fsi::Error if there are none.
std::vector<Vec3> bodyPoints(const Mesh& mesh, const std::vector<PatchMotion>& patches) {
  std::vector<char> seen(mesh.points().size(), 0);
  std::vector<Vec3> points;
  for (std::size_t pi = 0; pi < mesh.patches().size(); ++pi) {
    if (patches[pi].constraint != NodeConstraint::Body) continue;
    for (int f = mesh.patches()[pi].start; f < mesh.patches()[pi].end(); ++f)
      for (int v : mesh.faceNodes()[f])
        if (!seen[v]) {
          seen[v] = 1;
          points.push_back(mesh.points()[v]);
        }
  }
  FSI_CHECK(!points.empty(), "mesh motion: the bodies' patches have no nodes");
  return points;
}

/// Adds the plane of normal `normal` of patch `patch` to a node's planes unless it is there.
void addPlane(std::vector<std::pair<int, Vec3>>& planes, int patch, const Vec3& normal) {
  const auto same = [&](const auto& e) { return e.second.cross(normal).norm() < kSameNormal; };
  if (std::find_if(planes.begin(), planes.end(), same) == planes.end()) planes.emplace_back(patch, normal);
}

} // namespace

SmoothedMeshMotion::SmoothedMeshMotion(const Mesh& mesh, std::vector<BodySpec> bodies,
                                       const std::vector<PatchMotion>& patches, const MotionSpec& spec)
    : reference_(mesh.points()), bodies_(std::move(bodies)), rotationBlend_(spec.blend == "rotation") {
  const PointSearch bodyNodes(bodyPoints(mesh, patches));
  classifyNodes(mesh, patches, bodyNodes);
  solveBlend(mesh, spec, bodyNodes);
}

SmoothedMeshMotion::~SmoothedMeshMotion() = default;

void SmoothedMeshMotion::classifyNodes(const Mesh& mesh, const std::vector<PatchMotion>& patches,
                                       const PointSearch& bodyNodes) {
  const int n = static_cast<int>(reference_.size());
  bodyOf_.assign(static_cast<std::size_t>(n), -1);
  fixed_.assign(static_cast<std::size_t>(n), 0);
  // per node: the distinct face normals of the sliding patches at the node, with their patch (a
  // node where a patch bends, or where two patches meet, is held to the line or point of its planes)
  std::vector<std::vector<std::pair<int, Vec3>>> planes(static_cast<std::size_t>(n));
  bool nearOnly = false; // a patch whose nodes slide only near a body
  for (std::size_t pi = 0; pi < mesh.patches().size(); ++pi) {
    const Patch& pa = mesh.patches()[pi];
    const PatchMotion& pm = patches[pi];
    for (int f = pa.start; f < pa.end(); ++f) {
      const Vec3 nf = mesh.faceAreas()[f].normalized();
      for (int v : mesh.faceNodes()[f]) {
        if (pm.constraint == NodeConstraint::Body) {
          FSI_CHECK(bodyOf_[v] < 0 || bodyOf_[v] == pm.body, "mesh motion: node ", v, " at (", pointText(reference_[v]),
                    ") belongs to bodies '", bodies_[bodyOf_[v]].name,
                    "' and '", bodies_[pm.body].name, "'; bodies must not touch");
          bodyOf_[v] = pm.body;
        } else if (pm.constraint == NodeConstraint::Fixed) {
          fixed_[v] = 1;
        } else if (pm.slideWithin != std::numeric_limits<double>::infinity()) {
          nearOnly = true; // the second pass, once the body nodes are known
        } else {
          addPlane(planes[v], static_cast<int>(pi), nf);
        }
      }
    }
  }
  wallReach_.assign(static_cast<std::size_t>(n), 0.0);
  revolutionOf_.assign(static_cast<std::size_t>(n), -1);
  if (nearOnly) addSlidingWalls(mesh, patches, bodyNodes, planes);
  slideStart_.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int v = 0; v < n; ++v) {
    std::vector<Vec3> basis; // orthonormal normals of the node's planes
    std::vector<char> isWall; // per normal: of a sliding wall
    for (const auto& [pi, normal] : planes[v]) {
      Vec3 nv = normal;
      if (bodyOf_[v] >= 0) {
        const BodySpec& b = bodies_[bodyOf_[v]];
        FSI_CHECK(b.axis.direction.cross(nv).norm() < 1e-6, "[fluid.bodies.", b.name, "] axis_direction (",
                  pointText(b.axis.direction), ") is not normal to the plane of patch '", mesh.patches()[pi].name, "' (normal ", pointText(nv), ") that the body's nodes lie in: turning about it would take the body out of that plane");
        continue;
      }
      for (const Vec3& e : basis) nv -= nv.dot(e) * e;
      if (nv.norm() > 1e-6) {
        basis.push_back(nv.normalized());
        isWall.push_back(patches[pi].slideWithin != std::numeric_limits<double>::infinity());
      }
    }
    if (bodyOf_[v] < 0 && basis.size() >= 3) fixed_[v] = 1;
    if (fixed_[v] || bodyOf_[v] >= 0) wallReach_[v] = 0.0;
    if (bodyOf_[v] < 0 && !fixed_[v]) {
      slideNormals_.insert(slideNormals_.end(), basis.begin(), basis.end());
      slideIsWall_.insert(slideIsWall_.end(), isWall.begin(), isWall.end());
    }
    slideStart_[v + 1] = static_cast<int>(slideNormals_.size());
  }
}

void SmoothedMeshMotion::addSlidingWalls(const Mesh& mesh, const std::vector<PatchMotion>& patches,
                                         const PointSearch& bodyNodes,
                                         std::vector<std::vector<std::pair<int, Vec3>>>& planes) {
  const int n = static_cast<int>(reference_.size());
  std::vector<char> twoAxes(static_cast<std::size_t>(n), 0);
  for (std::size_t pi = 0; pi < mesh.patches().size(); ++pi) {
    const PatchMotion& pm = patches[pi];
    if (pm.constraint != NodeConstraint::Slide || pm.slideWithin == std::numeric_limits<double>::infinity()) continue;
    const int axis = pm.revolution ? static_cast<int>(revolutionAxes_.size()) : -1;
    if (pm.revolution) revolutionAxes_.push_back(*pm.revolution);
    for (int f = mesh.patches()[pi].start; f < mesh.patches()[pi].end(); ++f) {
      const Vec3 nf = mesh.faceAreas()[f].normalized();
      for (int v : mesh.faceNodes()[f]) {
        if (bodyOf_[v] >= 0) continue;
        if (bodyNodes.nearest(reference_[v]).second >= pm.slideWithin * pm.slideWithin) {
          fixed_[v] = 1;
          continue;
        }
        double& reach = wallReach_[v];
        reach = reach > 0.0 ? std::min(reach, pm.slideWithin) : pm.slideWithin;
        if (axis < 0) {
          addPlane(planes[v], static_cast<int>(pi), nf);
          continue;
        }
        const HingeAxis& ax = revolutionAxes_[static_cast<std::size_t>(axis)];
        const auto [azimuthal, r] = azimuthalAt(ax, reference_[v]);
        if (r < 1e-9) { // on the axis: it stays
          fixed_[v] = 1;
          continue;
        }
        FSI_CHECK(std::abs(nf.dot(azimuthal)) < kRevolutionTilt, "[fluid.patches.", mesh.patches()[pi].name,
                  "] mesh_slide_axis: the wall is not a surface of revolution about the axis through (",
                  pointText(ax.point), ") along (", pointText(ax.direction), "): its face at (",
                  pointText(mesh.faceCentres()[f]), ") has the normal (", pointText(nf), ")");
        twoAxes[v] = twoAxes[v] || (revolutionOf_[v] >= 0 && revolutionOf_[v] != axis);
        revolutionOf_[v] = axis;
      }
    }
  }
  // a node of a surface of revolution that also lies in a sliding plane or on another such surface stays
  for (int v = 0; v < n; ++v)
    if (revolutionOf_[v] >= 0 && (twoAxes[v] || !planes[v].empty())) fixed_[v] = 1;
}

Vec3 SmoothedMeshMotion::revolutionPoint(int v, const Vec3& d) const {
  const HingeAxis& ax = revolutionAxes_[static_cast<std::size_t>(revolutionOf_[v])];
  const auto [azimuthal, r] = azimuthalAt(ax, reference_[v]);
  return ax.point + ax.rotation(d.dot(azimuthal) / r) * (reference_[v] - ax.point);
}

void SmoothedMeshMotion::solveBlend(const Mesh& mesh, const MotionSpec& spec, const PointSearch& bodyNodes) {
  const int n = static_cast<int>(reference_.size());
  const int nb = static_cast<int>(bodies_.size());
  // edges of the faces (every cell edge is one)
  std::vector<std::pair<int, int>> edges;
  edges.reserve(static_cast<std::size_t>(mesh.faceNodes().totalSize()));
  for (int f = 0; f < mesh.nFaces(); ++f) {
    const auto nodes = mesh.faceNodes()[f];
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const int a = nodes[i], b = nodes[(i + 1) % nodes.size()];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  // distance of the edges to the bodies
  std::vector<double> weight(edges.size());
  const double q = spec.diffusivityExponent;
#pragma omp parallel for schedule(static)
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const Vec3& a = reference_[edges[e].first];
    const Vec3& b = reference_[edges[e].second];
    const double len2 = (b - a).squaredNorm();
    const double d = std::max(std::sqrt(bodyNodes.nearest(0.5 * (a + b)).second), std::sqrt(len2));
    weight[e] = std::pow(d, -q) / len2;
  }
  // unknowns: nodes neither on a body nor fixed (a node of no edge, which no cell uses, stays)
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  for (const auto& [a, b] : edges) used[a] = used[b] = 1;
  for (int v = 0; v < n; ++v)
    if (!used[v]) {
      fixed_[v] = 1;
      wallReach_[v] = 0.0;
    }
  std::vector<int> unknown(static_cast<std::size_t>(n), -1);
  int nu = 0;
  for (int v = 0; v < n; ++v)
    if (bodyOf_[v] < 0 && !fixed_[v]) unknown[v] = nu++;
  const int columns = rotationBlend_ ? 1 : 3;
  // Dirichlet value of node v for body b and column k
  auto value = [&](int v, int b, int k) {
    if (bodyOf_[v] != b) return 0.0;
    return rotationBlend_ ? 1.0 : (reference_[v] - bodies_[b].axis.point)[k];
  };
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nu, nb * columns);
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(4 * edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    const double w = weight[e];
    const int ia = unknown[a], ib = unknown[b];
    if (ia >= 0) triplets.emplace_back(ia, ia, w);
    if (ib >= 0) triplets.emplace_back(ib, ib, w);
    if (ia >= 0 && ib >= 0) {
      triplets.emplace_back(ia, ib, -w);
      triplets.emplace_back(ib, ia, -w);
    }
    for (int body = 0; body < nb; ++body)
      for (int k = 0; k < columns; ++k) {
        if (ia >= 0 && ib < 0) rhs(ia, body * columns + k) += w * value(b, body, k);
        if (ib >= 0 && ia < 0) rhs(ib, body * columns + k) += w * value(a, body, k);
      }
  }
  // a sliding wall's node at t = distance to the bodies / its slide distance is held toward zero by
  // a spring of t^2 / (1 - t) times its edges' weight: free next to the bodies, fixed at t = 1
  std::vector<double> nodeWeight(static_cast<std::size_t>(n), 0.0);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    nodeWeight[edges[e].first] += weight[e];
    nodeWeight[edges[e].second] += weight[e];
  }
  for (int v = 0; v < n; ++v)
    if (unknown[v] >= 0 && wallReach_[v] > 0.0) {
      const double t = std::sqrt(bodyNodes.nearest(reference_[v]).second) / wallReach_[v];
      triplets.emplace_back(unknown[v], unknown[v], nodeWeight[v] * t * t / (1.0 - t));
    }
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(nu, nb * columns);
  if (nu > 0) x = NodeLaplacian(triplets, nu).solve(rhs);
  triplets = {};
  for (int body = 0; body < nb; ++body) {
    auto field = [&](int k) {
      std::vector<double> f(static_cast<std::size_t>(n));
      for (int v = 0; v < n; ++v) f[v] = unknown[v] >= 0 ? x(unknown[v], body * columns + k) : value(v, body, k);
      return f;
    };
    if (rotationBlend_)
      shares_.push_back(field(0));
    else
      offsets_.push_back({field(0), field(1), field(2)});
  }
  if (std::find_if(wallReach_.begin(), wallReach_.end(), [](double t) { return t > 0.0; }) != wallReach_.end())
    setUpWallCorrection(edges, weight);
  common::logInfo("fv: mesh motion by smoothing (", rotationBlend_ ? "rotation" : "displacement", " blend), ", nu,
                  " of ", n, " nodes free, ", edges.size(), " edges");
}

void SmoothedMeshMotion::setUpWallCorrection(const std::vector<std::pair<int, int>>& edges,
                                             const std::vector<double>& weight) {
  const int n = static_cast<int>(reference_.size());
  std::vector<char> wall(static_cast<std::size_t>(n), 0); // a node on a sliding wall
  for (int v = 0; v < n; ++v) wall[v] = wallReach_[v] > 0.0;
  correctionUnknown_.assign(static_cast<std::size_t>(n), -1);
  int nu = 0;
  for (int v = 0; v < n; ++v)
    if (bodyOf_[v] < 0 && !fixed_[v] && !wall[v]) correctionUnknown_[v] = nu++;
  std::vector<Eigen::Triplet<double>> triplets;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    const int ia = correctionUnknown_[a], ib = correctionUnknown_[b];
    if (ia >= 0) triplets.emplace_back(ia, ia, weight[e]);
    if (ib >= 0) triplets.emplace_back(ib, ib, weight[e]);
    if (ia >= 0 && ib >= 0) {
      triplets.emplace_back(ia, ib, -weight[e]);
      triplets.emplace_back(ib, ia, -weight[e]);
    }
    if (ia >= 0 && wall[b]) wallCoupling_.emplace_back(ia, b, weight[e]);
    if (ib >= 0 && wall[a]) wallCoupling_.emplace_back(ib, a, weight[e]);
  }
  if (nu > 0 && !wallCoupling_.empty()) correction_ = std::make_unique<NodeLaplacian>(triplets, nu);
}

Vec3 SmoothedMeshMotion::blendedDisplacement(int v, const std::vector<Eigen::Matrix3d>& rot,
                                             const std::vector<double>& turn) const {
  const Vec3& x = reference_[v];
  Vec3 d = Vec3::Zero();
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const HingeAxis& ax = bodies_[b].axis;
    if (rotationBlend_) {
      const double s = shares_[b][v];
      if (s != 0.0) d += ax.rotation(s * turn[b]) * (x - ax.point) - (x - ax.point);
    } else {
      const Vec3 h(offsets_[b][0][v], offsets_[b][1][v], offsets_[b][2][v]);
      d += rot[b] * h - h;
    }
  }
  return d;
}

std::vector<Vec3> SmoothedMeshMotion::points(const std::vector<double>& angles) const {
  const int nb = static_cast<int>(bodies_.size());
  std::vector<Eigen::Matrix3d> rot(static_cast<std::size_t>(nb));
  std::vector<double> turn(static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b) {
    turn[b] = angles[b] - bodies_[b].meshAngle;
    rot[b] = bodies_[b].axis.rotation(turn[b]);
  }
  const int n = static_cast<int>(reference_.size());
  std::vector<Vec3> d(static_cast<std::size_t>(n), Vec3::Zero()); // displacements of the free nodes
#pragma omp parallel for schedule(static)
  for (int v = 0; v < n; ++v)
    if (bodyOf_[v] < 0 && !fixed_[v]) d[v] = blendedDisplacement(v, rot, turn);
  if (correction_) { // the harmonic extension of what the sliding walls' nodes drop
    std::vector<Vec3> dropped(static_cast<std::size_t>(n), Vec3::Zero()); // by each sliding wall node
#pragma omp parallel for schedule(static)
    for (int w = 0; w < n; ++w) {
      if (wallReach_[w] <= 0.0) continue;
      if (revolutionOf_[w] >= 0)
        dropped[w] = revolutionPoint(w, d[w]) - reference_[w] - d[w];
      else
        for (int k = slideStart_[w]; k < slideStart_[w + 1]; ++k)
          if (slideIsWall_[k]) dropped[w] -= d[w].dot(slideNormals_[k]) * slideNormals_[k];
    }
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(correction_->size(), 3);
    for (const auto& [row, w, weight] : wallCoupling_) rhs.row(row) += weight * dropped[w].transpose();
    const Eigen::MatrixXd c = correction_->solve(rhs);
    for (int v = 0; v < n; ++v)
      if (correctionUnknown_[v] >= 0) d[v] += c.row(correctionUnknown_[v]).transpose();
  }
  std::vector<Vec3> out(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static)
  for (int v = 0; v < n; ++v) {
    const Vec3& x = reference_[v];
    if (bodyOf_[v] >= 0) {
      const HingeAxis& ax = bodies_[bodyOf_[v]].axis;
      out[v] = ax.point + rot[bodyOf_[v]] * (x - ax.point);
      continue;
    }
    if (!fixed_[v] && revolutionOf_[v] >= 0) {
      out[v] = revolutionPoint(v, d[v]);
      continue;
    }
    Vec3 dv = d[v];
    for (int k = slideStart_[v]; k < slideStart_[v + 1]; ++k) dv -= dv.dot(slideNormals_[k]) * slideNormals_[k];
    out[v] = x + dv;
  }
  return out;
}

} // namespace fsi::fluid::fv
