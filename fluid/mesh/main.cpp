/// \file main.cpp
/// fsi-mesh: converts a gmsh mesh (.msh 2.2 or 4.1) or geometry script (.geo, meshed in 3-D in
/// memory) into the .fsimesh file the finite-volume fluid model reads. fsi-fluid runs it by
/// itself for .msh and .geo meshes; run it by hand to convert a large mesh once.
/// `--set name=value` sets a number of the script (a gmsh `DefineConstant` ONELAB parameter, as
/// `gmsh -setnumber name value`) before it is meshed. `--check` also builds the finite-volume
/// mesh and prints its size and quality (non-orthogonality, skewness, volumes) on standard output.
/// `--patches` prints the patch names ("patch <name>", one per line) without meshing a script,
/// for checking a case before a run.

#include "common/Error.hpp"
#include "fluid/fv/GmshReader.hpp"
#include "fluid/fv/MeshInput.hpp"
#include "fluid/fv/SliverPeeling.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <utility>
#include <vector>

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: fsi-mesh [--check] [--set name=value]... <mesh.msh | geometry.geo> <output.fsimesh>\n"
               "       fsi-mesh --patches [--set name=value]... <mesh.msh | geometry.geo>\n"
               "  converts a gmsh mesh (3-D linear cells; 2-D physical groups name the patches)\n"
               "  --set name=value  sets the number `name` of a .geo script (a DefineConstant\n"
               "                    parameter, as gmsh -setnumber) before meshing\n"
               "  --check           prints the cells, faces and quality of the finite-volume mesh\n"
               "  --patches         prints the patch names, one per line, without meshing a script\n");
  return 2;
}

/// Parses "name=value" (value a real number); throws fsi::Error naming what is accepted.
std::pair<std::string, double> parseSetting(const std::string& text) {
  const auto eq = text.find('=');
  FSI_CHECK(eq != std::string::npos && eq > 0 && eq + 1 < text.size(), "fsi-mesh: --set ", text,
            ": expected name=value with a real number as value");
  const std::string name = text.substr(0, eq);
  const std::string value = text.substr(eq + 1);
  char* end = nullptr;
  errno = 0;
  const double number = std::strtod(value.c_str(), &end);
  FSI_CHECK(errno == 0 && end != value.c_str() && *end == '\0', "fsi-mesh: --set ", text, ": '", value,
            "' is not a real number");
  return {name, number};
}

/// One line per figure of the finite-volume mesh built from `input`.
void printQuality(const fsi::fluid::fv::MeshInput& input, const std::string& name) {
  using fsi::fluid::fv::CellShape;
  std::size_t tets = 0, prisms = 0, hexes = 0, pyramids = 0;
  for (CellShape s : input.shapes) {
    tets += s == CellShape::Tetrahedron;
    prisms += s == CellShape::Prism;
    hexes += s == CellShape::Hexahedron;
    pyramids += s == CellShape::Pyramid;
  }
  const fsi::fluid::fv::Mesh mesh = fsi::fluid::fv::buildMesh(input);
  const auto& q = mesh.quality();
  const auto nonOrth = mesh.cellNonOrthogonality();
  const auto worst = std::max_element(nonOrth.begin(), nonOrth.end()) - nonOrth.begin();
  const auto& at = mesh.cellCentres().at(static_cast<std::size_t>(worst));
  std::printf("%s\n  cells %d (tetrahedra %zu, prisms %zu, hexahedra %zu, pyramids %zu), faces %d (boundary %d), "
              "points %zu\n  non-orthogonality max %.2f deg, mean %.2f deg (worst cell at %.6g %.6g %.6g m)\n"
              "  skewness max %.3f\n  cell volume min %.4g m^3, max %.4g m^3, total %.6g m^3\n",
              name.c_str(), mesh.nCells(), tets, prisms, hexes, pyramids, mesh.nFaces(), mesh.nBoundaryFaces(),
              mesh.points().size(), q.maxNonOrthogonality, mesh.meanNonOrthogonality(), at.x(), at.y(), at.z(),
              q.maxSkewness, q.minVolume, q.maxVolume, q.totalVolume);
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  std::vector<std::pair<std::string, double>> settings;
  bool check = false, patches = false;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "--check") {
        check = true;
      } else if (arg == "--patches") {
        patches = true;
      } else if (arg == "--set") {
        if (i + 1 >= argc) return usage();
        settings.push_back(parseSetting(argv[++i]));
      } else if (arg.rfind("--set=", 0) == 0) {
        settings.push_back(parseSetting(arg.substr(6)));
      } else if (arg.rfind("--", 0) == 0) {
        return usage();
      } else {
        files.push_back(arg);
      }
    }
    if (files.size() != (patches ? 1u : 2u) || (patches && check)) return usage();
    const bool geometry = files[0].size() > 4 && files[0].compare(files[0].size() - 4, 4, ".geo") == 0;
    FSI_CHECK(settings.empty() || geometry, "fsi-mesh: --set applies to .geo geometry scripts only, not to ",
              files[0]);
    fsi::fluid::fv::GeometryParameters parameters;
    for (const auto& [name, value] : settings) parameters[name] = value;
    if (patches) {
      for (const auto& name : fsi::fluid::fv::readGmshPatchNames(files[0], parameters))
        std::printf("patch %s\n", name.c_str());
      return 0;
    }
    fsi::fluid::fv::MeshInput input = fsi::fluid::fv::readGmshInput(files[0], parameters);
    const auto peeled = fsi::fluid::fv::peelBoundarySlivers(input);
    if (peeled.cells > 0)
      std::printf("%s: %d tetrahedra lying flat on the boundary removed (%.4g m^3; the first at %.6g %.6g %.6g m)\n",
                  files[0].c_str(), peeled.cells, peeled.volume, peeled.firstAt.x(), peeled.firstAt.y(),
                  peeled.firstAt.z());
    fsi::fluid::fv::writeMeshInput(input, files[1]);
    if (check) printQuality(input, files[0]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (...) { // gmsh throws std::string
    std::fprintf(stderr, "%s: gmsh: %s\n", argv[1], fsi::fluid::fv::gmshError(std::current_exception()).c_str());
    return 1;
  }
  return 0;
}
