#pragma once
/// \file MeshLoader.hpp
/// Loading the solver's mesh: gmsh files are converted by the `fsi-mesh` tool in a separate
/// process, so the solver process neither loads gmsh and its geometry libraries nor holds the
/// gmsh model in memory.

#include "fluid/fv/Mesh.hpp"
#include "fluid/fv/MeshInput.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fsi::fluid::fv {

/// Reads `file`: a gmsh .msh (2.2 or 4.1) or .geo script (meshed with `parameters`) through
/// `fsi-mesh`, or a .fsimesh file written by `fsi-mesh` directly. `fsi-mesh` is looked up next
/// to the running executable unless FSI_MESH_TOOL names it. Throws fsi::Error (naming the file
/// and carrying the converter's message) for any failure.
Mesh loadMesh(const std::filesystem::path& file, const GeometryParameters& parameters = {});

/// The patch names of the mesh `file` would give, without meshing a .geo script (`fsi-mesh
/// --patches`, which evaluates it with `parameters`); errors as loadMesh.
std::vector<std::string> meshPatchNames(const std::filesystem::path& file, const GeometryParameters& parameters = {});

} // namespace fsi::fluid::fv
