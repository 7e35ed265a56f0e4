#include "fluid/fv/SliverPeeling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

namespace fsi::fluid::fv {

namespace {

using Triple = std::array<int, 3>;

Triple sorted(Triple t) {
  std::sort(t.begin(), t.end());
  return t;
}

/// The faces of a tetrahedron, each with the node opposite to it.
std::array<std::pair<Triple, int>, 4> tetFaces(std::span<const int> n) {
  return {{{{n[1], n[2], n[3]}, n[0]}, {{n[0], n[2], n[3]}, n[1]}, {{n[0], n[1], n[3]}, n[2]}, {{n[0], n[1], n[2]}, n[3]}}};
}

/// Unit normal of face `f` pointing away from the node `opposite`.
Vec3 outwardNormal(const std::vector<Vec3>& p, const Triple& f, int opposite) {
  Vec3 n = (p[f[1]] - p[f[0]]).cross(p[f[2]] - p[f[0]]);
  if (n.dot(p[opposite] - p[f[0]]) > 0.0) n = -n;
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

/// `in` without the cells `removed` and the boundary faces `faceGone`, with the faces `added`
/// (those of patch -1 left out).
MeshInput without(MeshInput in, const std::vector<char>& removed, const std::vector<char>& faceGone,
                  const std::vector<std::pair<Triple, int>>& added) {
  MeshInput out;
  out.points = std::move(in.points);
  out.patchNames = std::move(in.patchNames);
  out.zoneNames = std::move(in.zoneNames);
  for (int c = 0; c < in.cellNodes.size(); ++c)
    if (!removed[c]) {
      out.shapes.push_back(in.shapes[c]);
      out.cellNodes.push_back(in.cellNodes[c]);
      out.cellZones.push_back(in.cellZones[c]);
    }
  for (int b = 0; b < in.boundaryFaces.size(); ++b)
    if (!faceGone[b]) {
      out.boundaryFaces.push_back(in.boundaryFaces[b]);
      out.boundaryPatch.push_back(in.boundaryPatch[b]);
    }
  for (const auto& [face, patch] : added)
    if (patch >= 0) {
      out.boundaryFaces.push_back(std::span<const int>(face.data(), face.size()));
      out.boundaryPatch.push_back(patch);
    }
  return out;
}

} // namespace

PeelReport peelBoundarySlivers(MeshInput& in, double minAngleDeg) {
  PeelReport report;
  // two faces meeting inside at angle a have outward normals at 180 - a degrees
  const double cosLimit = std::cos((180.0 - minAngleDeg) * std::numbers::pi / 180.0);
  std::map<Triple, int> boundary; // sorted triangle -> boundary face index
  for (int b = 0; b < in.boundaryFaces.size(); ++b)
    if (in.boundaryFaces[b].size() == 3) {
      const auto f = in.boundaryFaces[b];
      boundary.emplace(sorted({f[0], f[1], f[2]}), b);
    }
  std::vector<char> removed(in.cellNodes.size(), 0);
  std::vector<char> faceGone(in.boundaryFaces.size(), 0);
  std::vector<std::pair<Triple, int>> added; // new boundary triangles and their patch
  bool changed = true;
  for (int pass = 0; changed && pass < 10; ++pass) {
    changed = false;
    for (int c = 0; c < in.cellNodes.size(); ++c) {
      if (removed[c] || in.shapes[c] != CellShape::Tetrahedron) continue;
      const auto faces = tetFaces(in.cellNodes[c]);
      std::array<int, 4> onBoundary{};
      int count = 0;
      for (int l = 0; l < 4; ++l) {
        const auto it = boundary.find(sorted(faces[l].first));
        onBoundary[l] = it == boundary.end() ? -1 : it->second;
        count += onBoundary[l] >= 0;
      }
      if (count < 2 || count == 4) continue;
      auto patchOf = [&](int b) { return b < static_cast<int>(in.boundaryPatch.size()) ? in.boundaryPatch[b] : added[b - in.boundaryPatch.size()].second; };
      int patch = -1;
      bool flat = false, onePatch = true;
      for (int a = 0; a < 4; ++a) {
        if (onBoundary[a] < 0) continue;
        if (patch < 0) patch = patchOf(onBoundary[a]);
        onePatch = onePatch && patchOf(onBoundary[a]) == patch;
        for (int b = a + 1; b < 4; ++b)
          if (onBoundary[b] >= 0 &&
              outwardNormal(in.points, faces[a].first, faces[a].second)
                      .dot(outwardNormal(in.points, faces[b].first, faces[b].second)) >= cosLimit)
            flat = true;
      }
      if (!flat || !onePatch) continue;
      removed[c] = 1;
      changed = true;
      Vec3 centre = Vec3::Zero();
      for (int n : in.cellNodes[c]) centre += in.points[n];
      const auto& p = in.points;
      const auto n = in.cellNodes[c];
      report.volume += std::abs((p[n[1]] - p[n[0]]).dot((p[n[2]] - p[n[0]]).cross(p[n[3]] - p[n[0]]))) / 6.0;
      if (report.cells++ == 0) report.firstAt = centre / 4.0;
      for (int l = 0; l < 4; ++l) {
        const Triple key = sorted(faces[l].first);
        if (onBoundary[l] >= 0) {
          boundary.erase(key);
          if (onBoundary[l] < static_cast<int>(faceGone.size())) faceGone[onBoundary[l]] = 1;
          else added[onBoundary[l] - faceGone.size()].second = -1;
        } else {
          boundary.emplace(key, static_cast<int>(faceGone.size() + added.size()));
          added.push_back({faces[l].first, patch});
        }
      }
    }
  }
  if (report.cells > 0) in = without(std::move(in), removed, faceGone, added);
  return report;
}

} // namespace fsi::fluid::fv
