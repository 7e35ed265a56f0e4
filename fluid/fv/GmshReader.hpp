#pragma once
/// \file GmshReader.hpp
/// Reading gmsh meshes (.msh 2.2 and 4.1) through the gmsh C++ API into a fv::Mesh.

#include "fluid/fv/Mesh.hpp"

#include <filesystem>

namespace fsi::fluid::fv {

/// Initialises the gmsh library once per process (quiet terminal); safe to call repeatedly.
void ensureGmshInitialized();

/// While alive, OpenMP runs one thread (gmsh meshes multi-threaded, and not reproducibly, when
/// OpenMP has more); restores the process's thread count on destruction. Initialises gmsh.
class GmshSerialScope {
public:
  GmshSerialScope();
  ~GmshSerialScope();
  GmshSerialScope(const GmshSerialScope&) = delete;
  GmshSerialScope& operator=(const GmshSerialScope&) = delete;
};

/// Converts the mesh of the current gmsh model: 3-D linear elements (of the volume physical
/// groups when there are any) become cells, 2-D physical groups become patches named after them.
Mesh meshFromGmshModel();

/// Reads a gmsh .msh file (format 2.2 or 4.1) into a new gmsh model and converts it; a .geo
/// geometry script is opened and meshed in 3-D in memory first (as `gmsh -3 file.geo`).
/// Throws fsi::Error when the file is missing, unreadable or has no usable cells/patches.
Mesh readGmshMesh(const std::filesystem::path& file);

} // namespace fsi::fluid::fv
