#pragma once
/// \file GmshReader.hpp
/// Reading gmsh meshes (.msh 2.2 and 4.1, or .geo scripts meshed in memory) through the gmsh C++ API.

#include "fluid/fv/Mesh.hpp"
#include "fluid/fv/MeshInput.hpp"

#include <exception>
#include <filesystem>
#include <map>
#include <string>

namespace fsi::fluid::fv {

/// gmsh's own message for an error it raised (gmsh 4.8 throws a std::string; the logger's last
/// error is the fallback).
std::string gmshError(std::exception_ptr error);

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

/// Copies the mesh of the current gmsh model: 3-D linear elements (of the volume physical groups
/// when there are any) become cells, 2-D physical groups become patches named after them.
/// The gmsh model is cleared once its data is copied.
MeshInput meshInputFromGmshModel();

/// Reads a gmsh .msh file (format 2.2 or 4.1) into a new gmsh model and copies it; a .geo
/// geometry script is opened and meshed in 3-D in memory first (as `gmsh -3 file.geo`), with
/// `parameters` set (as `gmsh -setnumber name value`; every other parameter takes the script's
/// default, whatever an earlier script of the process set). Throws fsi::Error when the file is
/// missing, unreadable or has no usable cells/patches, or a parameter is not one of the script's.
MeshInput readGmshInput(const std::filesystem::path& file, const GeometryParameters& parameters = {});

/// Names of the 2-D physical groups (the patches) of a .msh file or a .geo script, the script
/// evaluated with `parameters` but not meshed; errors as readGmshInput.
std::vector<std::string> readGmshPatchNames(const std::filesystem::path& file, const GeometryParameters& parameters = {});

/// readGmshInput, then the mesh built from it (errors name the file).
Mesh readGmshMesh(const std::filesystem::path& file);

} // namespace fsi::fluid::fv
