#pragma once
/// \file FvTestMeshes.hpp
/// Small meshes generated with the gmsh API (OpenCASCADE geometry) for the fv tests.

#include <filesystem>
#include <map>
#include <string>

namespace fsi::fluid::fv::test {

/// Element kind of a generated box mesh.
enum class BoxCells { Tetrahedra, Hexahedra, Prisms };

/// Fresh scratch folder for one test (removed and recreated); the process removes its folders at
/// its end when every test passed, unless FSI_KEEP_SCRATCH is set.
std::filesystem::path scratchDir(const std::string& name);

/// Box [0,lx]x[0,ly]x[0,lz] with n cells per unit length... given per direction; patches
/// "left"/"right" (x), "bottom"/"top" (y), "back"/"front" (z). Written as .msh `version` (2.2 or 4.1).
std::filesystem::path makeBoxMesh(const std::filesystem::path& file, BoxCells cells, int nx, int ny, int nz,
                                  double lx, double ly, double lz, double version = 4.1);

/// Tetrahedral pipe of radius r and length l along x from x = 0, mesh size h; patches
/// "inlet" (x = 0), "outlet" (x = l), "wall".
std::filesystem::path makePipeMesh(const std::filesystem::path& file, double r, double l, double h,
                                   double version = 4.1);

/// One-layer slab of the annulus r1 < r < r2 (axis z, thickness `thickness`), triangles of size h
/// extruded into prisms, or quadrilaterals (`quads`: n cells around, radial cells by h) into
/// hexahedra; patches "inner", "outer", "back" (z = 0), "front".
std::filesystem::path makeAnnulusSlab(const std::filesystem::path& file, double r1, double r2, double thickness,
                                      double h, bool quads = false);

/// The hinged-plate channel of cases/fsi_hinged_plate (plate.geo) with the given parameters,
/// meshed into `dir`.
std::filesystem::path makePlateMesh(const std::filesystem::path& dir, const std::map<std::string, double>& values);

} // namespace fsi::fluid::fv::test
