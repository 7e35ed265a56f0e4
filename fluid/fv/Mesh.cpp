#include "fluid/fv/Mesh.hpp"

#include "common/Error.hpp"
#include "fluid/fv/Parallel.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <span>
#include <unordered_map>

namespace fsi::fluid::fv {

std::string pointText(const Vec3& x) { return common::concat(x.x(), ", ", x.y(), ", ", x.z()); }

namespace {

using FaceKey = std::array<int, 4>;

FaceKey makeKey(std::span<const int> nodes) {
  FaceKey key{-1, -1, -1, -1};
  assert(nodes.size() <= 4);
  const std::size_t n = nodes.size();
  for (std::size_t i = 0; i < n; ++i) {
    int v = nodes[i];
    std::size_t j = i;
    for (; j > 0 && key[j - 1] > v; --j) key[j] = key[j - 1];
    key[j] = v;
  }
  return key;
}

struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const {
    std::size_t h = 1469598103934665603ull;
    for (int v : k) h = (h ^ static_cast<std::size_t>(v + 1)) * 1099511628211ull;
    return h;
  }
};

/// Centre and area vector of a polygon by triangle fan about the vertex average.
void polygonGeometry(const std::vector<Vec3>& pts, std::span<const int> nodes, Vec3& centre, Vec3& area) {
  const std::size_t n = nodes.size();
  if (n == 3) {
    const Vec3& a = pts[nodes[0]];
    const Vec3& b = pts[nodes[1]];
    const Vec3& c = pts[nodes[2]];
    centre = (a + b + c) / 3.0;
    area = 0.5 * (b - a).cross(c - a);
    return;
  }
  Vec3 avg = Vec3::Zero();
  for (int v : nodes) avg += pts[v];
  avg /= static_cast<double>(n);
  Vec3 sumN = Vec3::Zero(), sumAc = Vec3::Zero();
  double sumA = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = pts[nodes[i]];
    const Vec3& q = pts[nodes[(i + 1) % n]];
    const Vec3 c = p + q + avg;
    const Vec3 nrm = (q - p).cross(avg - p);
    const double a = nrm.norm();
    sumN += nrm;
    sumA += a;
    sumAc += a * c;
  }
  centre = sumA > 0 ? Vec3(sumAc / (3.0 * sumA)) : avg;
  area = 0.5 * sumN;
}

std::size_t nodeCount(CellShape shape) {
  switch (shape) {
  case CellShape::Tetrahedron: return 4;
  case CellShape::Hexahedron: return 8;
  case CellShape::Prism: return 6;
  case CellShape::Pyramid: return 5;
  }
  return 0;
}

double signedVolume(const std::vector<Vec3>& pts, CellShape shape, std::span<const int> nodes) {
  Vec3 cEst = Vec3::Zero();
  for (int v : nodes) cEst += pts[v];
  cEst /= static_cast<double>(nodes.size());
  double vol = 0.0;
  std::vector<int> fn;
  for (const auto& lf : shapeFaces(shape)) {
    fn.clear();
    for (int l : lf) fn.push_back(nodes[l]);
    Vec3 c, s;
    polygonGeometry(pts, fn, c, s);
    vol += s.dot(c - cEst);
  }
  return vol / 3.0;
}

} // namespace

const std::vector<std::vector<int>>& shapeFaces(CellShape shape) {
  static const std::vector<std::vector<int>> tet{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {3, 1, 2}};
  static const std::vector<std::vector<int>> hex{{0, 3, 2, 1}, {0, 1, 5, 4}, {0, 4, 7, 3},
                                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {4, 5, 6, 7}};
  static const std::vector<std::vector<int>> prism{{0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {0, 3, 5, 2}, {1, 2, 5, 4}};
  static const std::vector<std::vector<int>> pyramid{{0, 3, 2, 1}, {0, 1, 4}, {3, 0, 4}, {1, 2, 4}, {2, 3, 4}};
  switch (shape) {
  case CellShape::Tetrahedron: return tet;
  case CellShape::Hexahedron: return hex;
  case CellShape::Prism: return prism;
  case CellShape::Pyramid: return pyramid;
  }
  return tet;
}

Mesh::Mesh(std::vector<Vec3> points, std::vector<CellShape> shapes, IndexLists cellNodes,
           const IndexLists& boundaryFaces, const std::vector<int>& boundaryPatch,
           std::vector<std::string> patchNames, std::vector<int> cellZones, std::vector<std::string> zoneNames)
    : points_(std::move(points)), shapes_(std::move(shapes)), cellNodes_(std::move(cellNodes)),
      cellZones_(std::move(cellZones)), zoneNames_(std::move(zoneNames)) {
  FSI_CHECK(!cellNodes_.empty(), "mesh has no 3-D cells");
  FSI_CHECK(static_cast<int>(shapes_.size()) == cellNodes_.size(), "mesh: one shape per cell expected");
  FSI_CHECK(boundaryFaces.size() == static_cast<int>(boundaryPatch.size()),
            "mesh: one patch index per boundary face expected");
  FSI_CHECK(cellZones_.empty() || static_cast<int>(cellZones_.size()) == cellNodes_.size(), "mesh: ",
            cellZones_.size(), " zone indices for ", cellNodes_.size(), " cells");
  if (cellZones_.empty()) {
    cellZones_.assign(static_cast<std::size_t>(cellNodes_.size()), 0);
    if (zoneNames_.empty()) zoneNames_.push_back("fluid");
  }
  for (int c = 0; c < cellNodes_.size(); ++c) {
    FSI_CHECK(cellNodes_[c].size() == nodeCount(shapes_[c]), "mesh: cell ", c, " has ", cellNodes_[c].size(), " nodes, not as many as its shape");
    for (int v : cellNodes_[c])
      FSI_CHECK(v >= 0 && v < static_cast<int>(points_.size()), "mesh: cell ", c, " refers to missing node ", v);
    const double vol = signedVolume(points_, shapes_[c], cellNodes_[c]);
    Vec3 centre = Vec3::Zero();
    for (int v : cellNodes_[c]) centre += points_[v];
    centre /= static_cast<double>(cellNodes_[c].size());
    FSI_CHECK(vol > 0.0, "mesh: inverted or degenerate cell ", c, " (signed volume ", vol, " m^3) near (",
              pointText(centre), ")");
  }
  buildTopology(boundaryFaces, boundaryPatch, patchNames);
  // Renumber the cells by reverse Cuthill-McKee: neighbouring cells get close indices, so the
  // matrix and face loops read memory nearly in order (gmsh's Delaunay numbering is scattered).
  const std::vector<int> order = reverseCuthillMcKee();
  bool identity = true;
  for (std::size_t i = 0; i < order.size() && identity; ++i) identity = order[i] == static_cast<int>(i);
  if (!identity) {
    std::vector<CellShape> shapes(order.size());
    IndexLists nodes;
    nodes.reserve(order.size(), cellNodes_.totalSize());
    std::vector<int> zones(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      shapes[i] = shapes_[order[i]];
      nodes.push_back(cellNodes_[order[i]]);
      zones[i] = cellZones_[order[i]];
    }
    shapes_ = std::move(shapes);
    cellNodes_ = std::move(nodes);
    cellZones_ = std::move(zones);
    owner_ = {};
    neighbour_ = {};
    faceNodes_ = {};
    patches_.clear();
    cellFaces_ = {};
    buildTopology(boundaryFaces, boundaryPatch, patchNames);
  }
  computeGeometry();
  FSI_CHECK(quality().minVolume > 0.0, "mesh: a cell has non-positive volume ", quality().minVolume, " m^3");
}

std::vector<int> Mesh::reverseCuthillMcKee() const {
  const int n = cellNodes_.size();
  std::vector<int> degree(n, 0);
  for (int f = 0; f < nInternal_; ++f) {
    ++degree[owner_[f]];
    ++degree[neighbour_[f]];
  }
  std::vector<int> start(n + 1, 0);
  for (int c = 0; c < n; ++c) start[c + 1] = start[c] + degree[c];
  std::vector<int> adj(start[n]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int f = 0; f < nInternal_; ++f) {
    adj[fill[owner_[f]]++] = neighbour_[f];
    adj[fill[neighbour_[f]]++] = owner_[f];
  }
  std::vector<int> order;
  order.reserve(n);
  std::vector<char> seen(n, 0);
  std::vector<int> level;
  auto bfs = [&](int root, std::vector<int>& out) { // Cuthill-McKee order of root's component
    std::size_t head = out.size();
    out.push_back(root);
    seen[root] = 1;
    while (head < out.size()) {
      const int c = out[head++];
      const std::size_t first = out.size();
      for (int k = start[c]; k < start[c + 1]; ++k)
        if (!seen[adj[k]]) {
          seen[adj[k]] = 1;
          out.push_back(adj[k]);
        }
      std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
                [&](int a, int b) { return degree[a] < degree[b] || (degree[a] == degree[b] && a < b); });
    }
  };
  for (int c0 = 0; c0 < n; ++c0) {
    if (seen[c0]) continue;
    // pseudo-peripheral root: last cell of a BFS from c0 (one sweep), lowest degree on ties
    level.clear();
    bfs(c0, level);
    int root = level.back();
    for (int c : level) seen[c] = 0;
    bfs(root, order);
  }
  std::reverse(order.begin(), order.end());
  return order;
}

int Mesh::findPatch(const std::string& name) const {
  for (std::size_t i = 0; i < patches_.size(); ++i)
    if (patches_[i].name == name) return static_cast<int>(i);
  return -1;
}

void Mesh::buildTopology(const IndexLists& boundaryFaces, const std::vector<int>& boundaryPatch,
                         const std::vector<std::string>& patchNames) {
  struct Entry {
    FaceKey key;
    int cell;
    int local;
  };
  std::vector<Entry> entries;
  std::size_t total = 0;
  const int nc = cellNodes_.size();
  for (int c = 0; c < nc; ++c) total += shapeFaces(shapes_[c]).size();
  entries.reserve(total);
  std::vector<int> fn;
  for (int c = 0; c < nc; ++c) {
    const auto& lfs = shapeFaces(shapes_[c]);
    for (std::size_t l = 0; l < lfs.size(); ++l) {
      fn.clear();
      for (int i : lfs[l]) fn.push_back(cellNodes_[c][i]);
      entries.push_back({makeKey(fn), c, static_cast<int>(l)});
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.key != b.key ? a.key < b.key : a.cell < b.cell;
  });

  auto localNodes = [&](int cell, int local) {
    std::array<int, 4> nodes{};
    const auto& lf = shapeFaces(shapes_[cell])[local];
    for (std::size_t i = 0; i < lf.size(); ++i) nodes[i] = cellNodes_[cell][lf[i]];
    return std::pair{nodes, lf.size()};
  };

  struct Internal {
    int own, nei, local;
  };
  std::vector<Internal> internal;
  std::vector<Entry> single;
  internal.reserve(entries.size() / 2);
  for (std::size_t i = 0; i < entries.size();) {
    std::size_t j = i + 1;
    while (j < entries.size() && entries[j].key == entries[i].key) ++j;
    FSI_CHECK(j - i <= 2, "mesh: a face is shared by ", j - i, " cells (non-manifold mesh)");
    if (j - i == 2) {
      internal.push_back({entries[i].cell, entries[i + 1].cell, entries[i].local});
    } else {
      single.push_back(entries[i]);
    }
    i = j;
  }
  entries = {};
  std::sort(internal.begin(), internal.end(),
            [](const Internal& a, const Internal& b) { return a.own != b.own ? a.own < b.own : a.nei < b.nei; });

  std::unordered_map<FaceKey, int, FaceKeyHash> bmap;
  bmap.reserve(static_cast<std::size_t>(boundaryFaces.size()) * 2);
  for (int b = 0; b < boundaryFaces.size(); ++b) {
    FSI_CHECK(boundaryFaces[b].size() >= 3 && boundaryFaces[b].size() <= 4, "mesh: boundary face ", b, " has ",
              boundaryFaces[b].size(), " nodes (3 or 4 expected)");
    bmap.emplace(makeKey(boundaryFaces[b]), boundaryPatch[b]);
  }

  const int nPatches = static_cast<int>(patchNames.size());
  std::vector<std::vector<Entry>> perPatch(nPatches);
  std::vector<Entry> unassigned;
  for (const auto& e : single) {
    auto it = bmap.find(e.key);
    if (it == bmap.end())
      unassigned.push_back(e);
    else
      perPatch[it->second].push_back(e);
  }
  if (!unassigned.empty()) {
    const auto [nodes, count] = localNodes(unassigned.front().cell, unassigned.front().local);
    Vec3 c = Vec3::Zero();
    for (std::size_t i = 0; i < count; ++i) c += points_[nodes[i]];
    c /= static_cast<double>(count);
    FSI_CHECK(false, "mesh: ", unassigned.size(),
              " boundary faces belong to no physical surface group (patch); first near (", pointText(c), ")");
  }

  nInternal_ = static_cast<int>(internal.size());
  const std::size_t nf = internal.size() + single.size();
  owner_.reserve(nf);
  neighbour_.reserve(internal.size());
  faceNodes_.reserve(nf, 4 * nf);
  auto addFaceNodes = [&](int cell, int local) {
    const auto [nodes, count] = localNodes(cell, local);
    faceNodes_.push_back(std::span<const int>(nodes.data(), count));
  };
  for (const auto& f : internal) {
    owner_.push_back(f.own);
    neighbour_.push_back(f.nei);
    addFaceNodes(f.own, f.local);
  }
  for (int p = 0; p < nPatches; ++p) {
    auto& list = perPatch[p];
    std::sort(list.begin(), list.end(), [](const Entry& a, const Entry& b) { return a.cell < b.cell; });
    Patch patch{patchNames[p], static_cast<int>(owner_.size()), static_cast<int>(list.size())};
    for (const auto& e : list) {
      owner_.push_back(e.cell);
      addFaceNodes(e.cell, e.local);
    }
    patches_.push_back(patch);
  }
  owner_.shrink_to_fit();
  neighbour_.shrink_to_fit();
  { // exact size: the reserve above assumed quadrilaterals
    IndexLists packed;
    packed.reserve(static_cast<std::size_t>(faceNodes_.size()), faceNodes_.totalSize());
    for (int f = 0; f < faceNodes_.size(); ++f) packed.push_back(faceNodes_[f]);
    faceNodes_ = std::move(packed);
  }
  std::vector<int> count(static_cast<std::size_t>(nc), 0);
  for (int f = 0; f < nFaces(); ++f) {
    ++count[owner_[f]];
    if (f < nInternal_) ++count[neighbour_[f]];
  }
  cellFaces_ = IndexLists::withSizes(count);
  std::fill(count.begin(), count.end(), 0);
  for (int f = 0; f < nFaces(); ++f) {
    cellFaces_.mutableList(owner_[f])[count[owner_[f]]++] = f;
    if (f < nInternal_) cellFaces_.mutableList(neighbour_[f])[count[neighbour_[f]]++] = f;
  }
}

namespace {
/// Sum over the fan triangles (p, q, a) of a polygon with more than three nodes, a the vertex
/// average, of S_t . (c_t - c_f): the difference between the volume of the pyramid on the
/// triangulated face and the one on the face's area vector and centre; zero for a planar face.
double fanWarp(const std::vector<Vec3>& pts, std::span<const int> nodes, const Vec3& centre) {
  const std::size_t n = nodes.size();
  Vec3 avg = Vec3::Zero();
  for (int v : nodes) avg += pts[v];
  avg /= static_cast<double>(n);
  double w = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = pts[nodes[i]];
    const Vec3& q = pts[nodes[(i + 1) % n]];
    w += 0.5 * (q - p).cross(avg - p).dot((p + q + avg) / 3.0 - centre);
  }
  return w;
}

/// Area vector of the triangle (a, b, c).
inline Vec3 triangleArea(const Vec3& a, const Vec3& b, const Vec3& c) { return 0.5 * (b - a).cross(c - a); }

/// Volume swept by the triangle whose corners move linearly from (a0, b0, c0) to (a1, b1, c1):
/// the mean corner displacement times the time integral of the (quadratic) area vector, by
/// Simpson's rule, which is exact.
inline double triangleSwept(const Vec3& a0, const Vec3& b0, const Vec3& c0, const Vec3& a1, const Vec3& b1,
                            const Vec3& c1) {
  const Vec3 s = triangleArea(a0, b0, c0) + triangleArea(a1, b1, c1) +
                 4.0 * triangleArea(0.5 * (a0 + a1), 0.5 * (b0 + b1), 0.5 * (c0 + c1));
  return ((a1 - a0) + (b1 - b0) + (c1 - c0)).dot(s) / 18.0;
}
} // namespace

void Mesh::computeGeometry() {
  const int nf = nFaces();
  const int nc = cellNodes_.size();
  faceCentres_.assign(nf, Vec3::Zero());
  faceAreas_.assign(nf, Vec3::Zero());
#pragma omp parallel for schedule(static)
  for (int f = 0; f < nf; ++f) {
    polygonGeometry(points_, faceNodes_[f], faceCentres_[f], faceAreas_[f]);
  }
  cellCentres_.assign(nc, Vec3::Zero());
  cellVolumes_.assign(nc, 0.0);
  // Volumes are those of the cells bounded by the triangulated faces (each face a fan about its
  // vertex average), the volumes whose changes Mesh::movePoints sweeps exactly; centres are the
  // centroids of the pyramids on the faces.
#pragma omp parallel for schedule(static)
  for (int c = 0; c < nc; ++c) {
    Vec3 cEst = Vec3::Zero();
    for (int f : cellFaces_[c]) cEst += faceCentres_[f];
    cEst /= static_cast<double>(cellFaces_[c].size());
    double sumV = 0.0, sumWarp = 0.0;
    Vec3 sumVc = Vec3::Zero();
    for (int f : cellFaces_[c]) {
      const double sign = owner_[f] == c ? 1.0 : -1.0;
      const double pyr = sign * faceAreas_[f].dot(faceCentres_[f] - cEst);
      sumV += pyr;
      sumVc += pyr * (0.75 * faceCentres_[f] + 0.25 * cEst);
      if (faceNodes_[f].size() > 3) sumWarp += sign * fanWarp(points_, faceNodes_[f], faceCentres_[f]);
    }
    cellVolumes_[c] = (sumV + sumWarp) / 3.0;
    cellCentres_[c] = std::abs(sumV) > 0 ? Vec3(sumVc / sumV) : cEst;
  }
  weights_.assign(nf, 1.0);
  deltaCoeffArea_.assign(nf, 0.0);
#pragma omp parallel for schedule(static)
  for (int f = 0; f < nf; ++f) {
    const Vec3& S = faceAreas_[f];
    const Vec3& co = cellCentres_[owner_[f]];
    Vec3 d;
    if (f < nInternal_) {
      const Vec3& cn = cellCentres_[neighbour_[f]];
      d = cn - co;
      const double dOwn = S.dot(faceCentres_[f] - co);
      const double dNei = S.dot(cn - faceCentres_[f]);
      weights_[f] = (dOwn + dNei) != 0.0 ? dNei / (dOwn + dNei) : 0.5;
    } else {
      d = faceCentres_[f] - co;
    }
    const double dS = std::max(d.dot(S), 1e-3 * d.norm() * S.norm());
    deltaCoeffArea_[f] = S.squaredNorm() / dS;
  }
}

namespace {
constexpr double rad2deg = 180.0 / 3.14159265358979323846;
} // namespace

double Mesh::faceNonOrthogonality(int f) const { return std::acos(faceOrthogonality(f)) * rad2deg; }

double Mesh::faceOrthogonality(int f) const {
  const Vec3& S = faceAreas_[f];
  const Vec3 d = delta(f);
  return std::clamp(d.dot(S) / (d.norm() * S.norm()), -1.0, 1.0);
}

double Mesh::faceSkewness(int f) const {
  const Vec3& S = faceAreas_[f];
  const Vec3 d = delta(f);
  const Vec3& co = cellCentres_[owner_[f]];
  const Vec3 xi = co + (S.dot(faceCentres_[f] - co) / S.dot(d)) * d;
  return (faceCentres_[f] - xi).norm() / d.norm();
}

MeshQuality Mesh::measureQuality() const {
  MeshQuality q;
  // the largest angle is that of the smallest cosine (acos decreases): one acos in all
  double minCos = 1.0, maxSkew = 0.0;
#pragma omp parallel for schedule(static) reduction(min : minCos) reduction(max : maxSkew) if (nInternal_ > parallelLoopSize)
  for (int f = 0; f < nInternal_; ++f) {
    minCos = std::min(minCos, faceOrthogonality(f));
    maxSkew = std::max(maxSkew, faceSkewness(f));
  }
  q.maxNonOrthogonality = nInternal_ > 0 ? std::acos(minCos) * rad2deg : 0.0;
  q.maxSkewness = maxSkew;
  q.minVolume = *std::min_element(cellVolumes_.begin(), cellVolumes_.end());
  q.maxVolume = *std::max_element(cellVolumes_.begin(), cellVolumes_.end());
  q.totalVolume = std::accumulate(cellVolumes_.begin(), cellVolumes_.end(), 0.0);
  return q;
}

const MeshQuality& Mesh::quality() const {
  if (qualityStale_) {
    quality_ = measureQuality();
    qualityStale_ = false;
  }
  return quality_;
}

double Mesh::meanNonOrthogonality() const {
  double sum = 0.0;
  for (int f = 0; f < nInternal_; ++f) sum += faceNonOrthogonality(f);
  return nInternal_ > 0 ? sum / nInternal_ : 0.0;
}

std::vector<double> Mesh::cellNonOrthogonality() const {
  std::vector<double> out(static_cast<std::size_t>(nCells()), 0.0);
  for (int f = 0; f < nInternal_; ++f)
    for (int c : {owner_[f], neighbour_[f]}) out[c] = std::max(out[c], faceNonOrthogonality(f));
  return out;
}

std::vector<double> Mesh::cellSkewness() const {
  std::vector<double> out(static_cast<std::size_t>(nCells()), 0.0);
  for (int f = 0; f < nInternal_; ++f)
    for (int c : {owner_[f], neighbour_[f]}) out[c] = std::max(out[c], faceSkewness(f));
  return out;
}

std::size_t Mesh::memoryBytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return bytes(points_) + bytes(shapes_) + cellNodes_.memoryBytes() + bytes(cellZones_) + faceNodes_.memoryBytes() +
         bytes(owner_) + bytes(neighbour_) + cellFaces_.memoryBytes() + bytes(cellCentres_) + bytes(faceCentres_) +
         bytes(faceAreas_) + bytes(cellVolumes_) + bytes(weights_) +
         bytes(deltaCoeffArea_);
}

std::vector<double> Mesh::sweptVolumes(const std::vector<Vec3>& newPoints) const {
  FSI_CHECK(newPoints.size() == points_.size(), "mesh motion: ", newPoints.size(), " points given, ",
            points_.size(), " expected");
  const int nf = nFaces();
  std::vector<double> swept(static_cast<std::size_t>(nf), 0.0);
  const std::vector<Vec3>& x0 = points_;
  const std::vector<Vec3>& x1 = newPoints;
#pragma omp parallel for schedule(static)
  for (int f = 0; f < nf; ++f) {
    const auto nodes = faceNodes_[f];
    const std::size_t n = nodes.size();
    if (n == 3) {
      swept[f] = triangleSwept(x0[nodes[0]], x0[nodes[1]], x0[nodes[2]], x1[nodes[0]], x1[nodes[1]], x1[nodes[2]]);
      continue;
    }
    Vec3 a0 = Vec3::Zero(), a1 = Vec3::Zero();
    for (int v : nodes) {
      a0 += x0[v];
      a1 += x1[v];
    }
    a0 /= static_cast<double>(n);
    a1 /= static_cast<double>(n);
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const int p = nodes[i], q = nodes[(i + 1) % n];
      s += triangleSwept(x0[p], x0[q], a0, x1[p], x1[q], a1);
    }
    swept[f] = s;
  }
  return swept;
}

std::vector<double> Mesh::movePoints(const std::vector<Vec3>& newPoints) {
  std::vector<double> swept = sweptVolumes(newPoints);
  setPoints(newPoints);
  return swept;
}

void Mesh::setPoints(const std::vector<Vec3>& newPoints) {
  FSI_CHECK(newPoints.size() == points_.size(), "mesh motion: ", newPoints.size(), " points given, ",
            points_.size(), " expected");
  points_ = newPoints;
  computeGeometry();
  qualityStale_ = true;
}

int Mesh::findInvertedCell() const {
  // every tetrahedron of the cell's decomposition (cell centre, face triangle) must have a
  // positive volume: a cell can keep a positive volume while folded
  const int nc = nCells();
  int first = nc;
#pragma omp parallel for schedule(static) reduction(min : first)
  for (int c = 0; c < nc; ++c) {
    const Vec3& x = cellCentres_[c];
    bool bad = !(cellVolumes_[c] > 0.0);
    for (int f : cellFaces_[c]) {
      if (bad) break;
      const double sign = owner_[f] == c ? 1.0 : -1.0;
      const auto nodes = faceNodes_[f];
      const std::size_t n = nodes.size();
      if (n == 3) {
        bad = sign * triangleArea(points_[nodes[0]], points_[nodes[1]], points_[nodes[2]]).dot(points_[nodes[0]] - x) <= 0.0;
        continue;
      }
      Vec3 a = Vec3::Zero(); // the fan's apex, as in the face geometry
      for (int v : nodes) a += points_[v];
      a /= static_cast<double>(n);
      for (std::size_t i = 0; i < n && !bad; ++i) {
        const Vec3& p = points_[nodes[i]];
        const Vec3& q = points_[nodes[(i + 1) % n]];
        bad = sign * triangleArea(p, q, a).dot(p - x) <= 0.0;
      }
    }
    if (bad) first = std::min(first, c);
  }
  return first < nc ? first : -1;
}

} // namespace fsi::fluid::fv
