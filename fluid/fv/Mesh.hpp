#pragma once
/// \file Mesh.hpp
/// Face-based unstructured finite-volume mesh: owner/neighbour connectivity, boundary patches,
/// geometry and quality metrics. Geometry can be recomputed from moved points (ALE).

#include "fluid/fv/IndexLists.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fsi::fluid::fv {

/// Three-component real vector [unit of the quantity].
using Vec3 = Eigen::Vector3d;

/// "x, y, z" of a point or vector, as messages and logs write it.
std::string pointText(const Vec3& x);

/// Shape of a linear 3-D cell as read from the mesh file.
enum class CellShape : std::uint8_t { Tetrahedron, Hexahedron, Prism, Pyramid };

/// A named contiguous range of boundary faces.
struct Patch {
  std::string name;   ///< physical group name
  int start = 0;      ///< first face index (global face numbering)
  int size = 0;       ///< number of faces
  /// One past the last face index.
  int end() const { return start + size; }
};

/// Quality summary of a mesh.
struct MeshQuality {
  double maxNonOrthogonality = 0.0;  ///< largest angle between d and S over internal faces [deg]
  double maxSkewness = 0.0;          ///< largest OpenFOAM-style face skewness [-]
  double minVolume = 0.0;            ///< smallest cell volume [m^3]
  double maxVolume = 0.0;            ///< largest cell volume [m^3]
  double totalVolume = 0.0;          ///< sum of cell volumes [m^3]
};

/// Unstructured mesh with faces ordered internal first, then boundary faces patch by patch.
/// Internal face area vectors point from owner to neighbour; boundary ones point out of the domain.
class Mesh {
public:
  /// Builds the mesh from points, cells (shape + node indices) and boundary faces.
  /// `cellZones` gives a zone index per cell (may be empty); `boundaryFaces` lists each boundary
  /// face by its node indices and `boundaryPatch` the patch index of each of them.
  /// Throws fsi::Error for inverted cells, unmatched faces or faces shared by more than two cells.
  Mesh(std::vector<Vec3> points, std::vector<CellShape> shapes, IndexLists cellNodes,
       const IndexLists& boundaryFaces, const std::vector<int>& boundaryPatch,
       std::vector<std::string> patchNames, std::vector<int> cellZones = {},
       std::vector<std::string> zoneNames = {});

  /// Number of cells.
  int nCells() const { return static_cast<int>(cellVolumes_.size()); }
  /// Number of faces (internal and boundary).
  int nFaces() const { return static_cast<int>(owner_.size()); }
  /// Number of internal faces (they come first).
  int nInternalFaces() const { return nInternal_; }
  /// Number of boundary faces.
  int nBoundaryFaces() const { return nFaces() - nInternal_; }

  /// Owner cell of every face.
  const std::vector<int>& owner() const { return owner_; }
  /// Neighbour cell of every internal face.
  const std::vector<int>& neighbour() const { return neighbour_; }
  /// Node indices of every face (ordered so that the right-hand normal is the area vector).
  const IndexLists& faceNodes() const { return faceNodes_; }
  /// Boundary patches in face order.
  const std::vector<Patch>& patches() const { return patches_; }
  /// Index of the patch named `name`, or -1.
  int findPatch(const std::string& name) const;
  /// Faces of each cell (indices into the face list).
  const IndexLists& cellFaces() const { return cellFaces_; }

  /// Mesh points [m].
  const std::vector<Vec3>& points() const { return points_; }
  /// Cell shapes as read.
  const std::vector<CellShape>& cellShapes() const { return shapes_; }
  /// Cell node indices as read (gmsh/VTK linear ordering).
  const IndexLists& cellNodes() const { return cellNodes_; }
  /// Zone index per cell.
  const std::vector<int>& cellZones() const { return cellZones_; }
  /// Zone names.
  const std::vector<std::string>& zoneNames() const { return zoneNames_; }

  /// Cell centroids [m].
  const std::vector<Vec3>& cellCentres() const { return cellCentres_; }
  /// Cell volumes [m^3].
  const std::vector<double>& cellVolumes() const { return cellVolumes_; }
  /// Face centroids [m].
  const std::vector<Vec3>& faceCentres() const { return faceCentres_; }
  /// Face area vectors [m^2].
  const std::vector<Vec3>& faceAreas() const { return faceAreas_; }
  /// Area magnitude of face f [m^2].
  double faceAreaMag(int f) const { return faceAreas_[f].norm(); }
  /// Linear interpolation weight of the owner value at every internal face (1 at boundaries).
  const std::vector<double>& weights() const { return weights_; }
  /// Owner-to-neighbour vector of internal face f, owner-to-face-centre vector of a boundary face [m].
  Vec3 delta(int f) const {
    return f < nInternal_ ? Vec3(cellCentres_[neighbour_[f]] - cellCentres_[owner_[f]])
                          : Vec3(faceCentres_[f] - cellCentres_[owner_[f]]);
  }
  /// Implicit Laplacian coefficient |S|^2 / (d . S) of every face (over-relaxed split) [m].
  const std::vector<double>& deltaCoeffArea() const { return deltaCoeffArea_; }
  /// Non-orthogonal correction vector k = S - d |S|^2/(d . S) of face f [m^2].
  Vec3 nonOrthCorrection(int f) const { return faceAreas_[f] - deltaCoeffArea_[f] * delta(f); }
  /// Per-cell non-orthogonality (largest over its internal faces) [deg], computed on each call.
  std::vector<double> cellNonOrthogonality() const;
  /// Mean over the internal faces of the angle between d and S [deg].
  double meanNonOrthogonality() const;
  /// Per-cell skewness (largest over its internal faces) [-], computed on each call.
  std::vector<double> cellSkewness() const;
  /// Heap bytes held by the mesh (approximate).
  std::size_t memoryBytes() const;
  /// Quality summary (measured when first asked for after the points moved).
  const MeshQuality& quality() const;

  /// Volume swept by every face [m^3] (positive along the area vector) when the points move
  /// linearly from points() to `newPoints`: exact for the triangulated faces, so that the swept
  /// volumes of a cell's faces add up to its change of volume (geometric conservation).
  std::vector<double> sweptVolumes(const std::vector<Vec3>& newPoints) const;
  /// Moves the points and recomputes all geometry; returns sweptVolumes(newPoints).
  std::vector<double> movePoints(const std::vector<Vec3>& newPoints);
  /// Sets the points and recomputes all geometry (no swept volumes; e.g. to restore a state).
  void setPoints(const std::vector<Vec3>& newPoints);
  /// First cell (lowest index) with a non-positive volume or a non-positive tetrahedron between
  /// its centre and a triangle of a face, or -1 if there is none.
  int findInvertedCell() const;
  /// Internal face f's centre minus the point between its two cell centres that its weight
  /// interpolates to (the vector a skewness correction moves a face value along) [m].
  Vec3 skewVector(int f) const {
    return faceCentres_[f] - (weights_[f] * cellCentres_[owner_[f]] + (1.0 - weights_[f]) * cellCentres_[neighbour_[f]]);
  }

private:
  std::vector<int> reverseCuthillMcKee() const; // new-to-old cell order
  double faceNonOrthogonality(int f) const; // angle between d and S of internal face f [deg]
  double faceOrthogonality(int f) const;    // cosine of that angle [-]
  double faceSkewness(int f) const;         // OpenFOAM-style skewness of internal face f [-]
  void buildTopology(const IndexLists& boundaryFaces, const std::vector<int>& boundaryPatch,
                     const std::vector<std::string>& patchNames);
  void computeGeometry();
  MeshQuality measureQuality() const;

  std::vector<Vec3> points_;
  std::vector<CellShape> shapes_;
  IndexLists cellNodes_;
  std::vector<int> cellZones_;
  std::vector<std::string> zoneNames_;
  IndexLists faceNodes_;
  std::vector<int> owner_, neighbour_;
  int nInternal_ = 0;
  std::vector<Patch> patches_;
  IndexLists cellFaces_;
  std::vector<Vec3> cellCentres_, faceCentres_, faceAreas_;
  std::vector<double> cellVolumes_, weights_, deltaCoeffArea_;
  mutable MeshQuality quality_;
  mutable bool qualityStale_ = true;
};

/// Local faces of a cell shape in gmsh node order, each oriented outward for a positive element.
const std::vector<std::vector<int>>& shapeFaces(CellShape shape);

} // namespace fsi::fluid::fv
