#include "fluid/fv/GmshReader.hpp"

#include "common/Error.hpp"

#include <gmsh.h>

#include <array>
#include <malloc.h>
#include <map>
#include <mutex>
#include <span>
#include <omp.h>
#include <unordered_map>

namespace fsi::fluid::fv {

namespace {
std::once_flag gmshOnce;
int processThreads = 1; // OpenMP threads of the process before gmsh was initialised

std::string physicalName(int dim, int tag) {
  std::string name;
  gmsh::model::getPhysicalName(dim, tag, name);
  return name.empty() ? ("physical_" + std::to_string(dim) + "_" + std::to_string(tag)) : name;
}

} // namespace

std::string gmshError(std::exception_ptr error) {
  // gmsh 4.8 throws its message as a std::string; other versions an exception
  try {
    std::rethrow_exception(error);
  } catch (const std::string& message) {
    return message;
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
  }
  std::string last;
  try {
    gmsh::logger::getLastError(last);
  } catch (...) {
  }
  return last.empty() ? std::string("an error without a message") : last;
}

void ensureGmshInitialized() {
  std::call_once(gmshOnce, [] {
    // gmsh sets the OpenMP thread count of the whole process from General.NumThreads (default 1,
    // kept: multi-threaded meshing is not reproducible); restore the count the process started
    // with (OMP_NUM_THREADS or all cores) for the solver, here and after every reading
    processThreads = omp_get_max_threads();
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 2);
    omp_set_num_threads(processThreads);
  });
}

GmshSerialScope::GmshSerialScope() {
  ensureGmshInitialized();
  omp_set_num_threads(1);
}

GmshSerialScope::~GmshSerialScope() { omp_set_num_threads(processThreads); }

MeshInput meshInputFromGmshModel() {
  std::vector<Vec3> points;
  std::unordered_map<std::size_t, int> nodeIndex;
  {
    std::vector<std::size_t> nodeTags;
    std::vector<double> coords, param;
    gmsh::model::mesh::getNodes(nodeTags, coords, param, -1, -1, false, false);
    FSI_CHECK(!nodeTags.empty(), "gmsh model has no nodes");
    nodeIndex.reserve(nodeTags.size() * 2);
    points.resize(nodeTags.size());
    for (std::size_t i = 0; i < nodeTags.size(); ++i) {
      nodeIndex[nodeTags[i]] = static_cast<int>(i);
      points[i] = Vec3(coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]);
    }
  }
  auto index = [&](std::size_t tag) {
    auto it = nodeIndex.find(tag);
    FSI_CHECK(it != nodeIndex.end(), "gmsh mesh refers to undefined node ", tag);
    return it->second;
  };

  std::vector<CellShape> shapes;
  IndexLists cells;
  std::vector<int> zones;
  std::vector<std::string> zoneNames;
  auto addVolumeElements = [&](int entity, int zone) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> tags, nodes;
    gmsh::model::mesh::getElements(types, tags, nodes, 3, entity);
    for (std::size_t t = 0; t < types.size(); ++t) {
      CellShape shape;
      std::size_t nn;
      switch (types[t]) {
      case 4: shape = CellShape::Tetrahedron; nn = 4; break;
      case 5: shape = CellShape::Hexahedron; nn = 8; break;
      case 6: shape = CellShape::Prism; nn = 6; break;
      case 7: shape = CellShape::Pyramid; nn = 5; break;
      default:
        FSI_CHECK(false, "gmsh mesh: unsupported 3-D element type ", types[t],
                  " (only linear tetrahedra, hexahedra, prisms and pyramids)");
      }
      std::array<int, 8> cn{};
      for (std::size_t e = 0; e < tags[t].size(); ++e) {
        for (std::size_t k = 0; k < nn; ++k) cn[k] = index(nodes[t][e * nn + k]);
        shapes.push_back(shape);
        cells.push_back(std::span<const int>(cn.data(), nn));
        zones.push_back(zone);
      }
    }
  };
  gmsh::vectorpair volGroups;
  gmsh::model::getPhysicalGroups(volGroups, 3);
  if (volGroups.empty()) {
    zoneNames.push_back("fluid");
    gmsh::vectorpair ents;
    gmsh::model::getEntities(ents, 3);
    for (const auto& [d, tag] : ents) addVolumeElements(tag, 0);
  } else {
    for (const auto& [d, ptag] : volGroups) {
      const int zone = static_cast<int>(zoneNames.size());
      zoneNames.push_back(physicalName(3, ptag));
      std::vector<int> ents;
      gmsh::model::getEntitiesForPhysicalGroup(3, ptag, ents);
      for (int e : ents) addVolumeElements(e, zone);
    }
  }
  FSI_CHECK(!cells.empty(), "gmsh mesh has no 3-D elements");

  IndexLists bfaces;
  std::vector<int> bpatch;
  std::vector<std::string> patchNames;
  gmsh::vectorpair surfGroups;
  gmsh::model::getPhysicalGroups(surfGroups, 2);
  for (const auto& [d, ptag] : surfGroups) {
    const int patch = static_cast<int>(patchNames.size());
    patchNames.push_back(physicalName(2, ptag));
    std::vector<int> ents;
    gmsh::model::getEntitiesForPhysicalGroup(2, ptag, ents);
    for (int ent : ents) {
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> tags, nodes;
      gmsh::model::mesh::getElements(types, tags, nodes, 2, ent);
      for (std::size_t t = 0; t < types.size(); ++t) {
        std::size_t nn;
        switch (types[t]) {
        case 2: nn = 3; break;
        case 3: nn = 4; break;
        default: FSI_CHECK(false, "gmsh mesh: unsupported 2-D element type ", types[t], " in ", patchNames.back());
        }
        std::array<int, 4> fn{};
        for (std::size_t e = 0; e < tags[t].size(); ++e) {
          for (std::size_t k = 0; k < nn; ++k) fn[k] = index(nodes[t][e * nn + k]);
          bfaces.push_back(std::span<const int>(fn.data(), nn));
          bpatch.push_back(patch);
        }
      }
    }
  }
  FSI_CHECK(!patchNames.empty(), "gmsh mesh has no 2-D physical groups naming the boundary patches");
  // the model's memory is given back before the mesh is built (peak memory: not both at once)
  nodeIndex = {};
  gmsh::clear();
  malloc_trim(0);
  return MeshInput{std::move(points), std::move(shapes), std::move(cells), std::move(bfaces), std::move(bpatch),
                   std::move(patchNames), std::move(zones), std::move(zoneNames)};
}

namespace {

/// Reads `file` into a cleared gmsh model: a .msh file, or a .geo script evaluated with
/// `parameters` (and meshed in 3-D when `mesh`). Throws fsi::Error naming the file.
void openGmshFile(const std::filesystem::path& file, const GeometryParameters& parameters, bool mesh) {
  FSI_CHECK(std::filesystem::is_regular_file(file), "mesh file ", file.string(), " does not exist");
  gmsh::clear();
  const bool geometry = file.extension() == ".geo";
  FSI_CHECK(parameters.empty() || geometry, file.string(), ": parameters apply to .geo geometry scripts only");
  // a DefineConstant takes the value its parameter has in gmsh's ONELAB database, which outlives
  // the model: start from an empty database so that an earlier script's values do not carry over
  gmsh::onelab::clear();
  for (const auto& [name, value] : parameters) gmsh::onelab::setNumber(name, {value});
  try {
    // merge into the cleared model rather than open: gmsh::open leaves gmsh locked ("busy", every
    // later meshing refused) when the script has an error
    gmsh::merge(file.string());
    if (geometry) {
      // a DefineConstant that read the parameter lists gmsh among its clients; a name the script
      // never defines is a mistake (the mesh would silently keep the default)
      for (const auto& [name, value] : parameters) {
        std::string data;
        gmsh::onelab::get(data, name);
        FSI_CHECK(data.find("\"clients\"") != std::string::npos, file.string(), " defines no parameter '", name,
                  "' (DefineConstant[ ", name, " = {default, Name \"", name, "\"} ])");
      }
      // A geometry script: generate the 3-D mesh in memory (as `gmsh -3`), nothing is written.
      if (mesh) gmsh::model::mesh::generate(3);
    }
  } catch (...) {
    const std::string why = gmshError(std::current_exception());
    gmsh::clear();
    FSI_CHECK(false, "cannot ", geometry ? (mesh ? "mesh geometry file " : "evaluate geometry file ") : "read mesh file ",
              file.string(), ": gmsh: ", why);
  }
}

} // namespace

MeshInput readGmshInput(const std::filesystem::path& file, const GeometryParameters& parameters) {
  const GmshSerialScope serial; // reproducible meshing; the solver's threads come back at return
  openGmshFile(file, parameters, true);
  try {
    return meshInputFromGmshModel();
  } catch (const fsi::Error& e) {
    gmsh::clear();
    throw fsi::Error(file.string() + ": " + e.what());
  } catch (...) {
    const std::string why = gmshError(std::current_exception());
    gmsh::clear();
    throw fsi::Error(file.string() + ": gmsh: " + why);
  }
}

std::vector<std::string> readGmshPatchNames(const std::filesystem::path& file, const GeometryParameters& parameters) {
  const GmshSerialScope serial;
  openGmshFile(file, parameters, false);
  std::vector<std::string> names;
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 2);
  for (const auto& [dim, tag] : groups) names.push_back(physicalName(dim, tag));
  gmsh::clear();
  FSI_CHECK(!names.empty(), file.string(), ": no 2-D physical groups naming the boundary patches");
  return names;
}

Mesh readGmshMesh(const std::filesystem::path& file) {
  MeshInput input = readGmshInput(file);
  try {
    return buildMesh(std::move(input));
  } catch (const fsi::Error& e) {
    throw fsi::Error(file.string() + ": " + e.what());
  }
}

} // namespace fsi::fluid::fv
