#include "FvTestMeshes.hpp"

#include "fluid/fv/GmshReader.hpp"
#include "fluid/fv/MeshInput.hpp"
#include "tests/support/ScratchFolder.hpp"

#include <gmsh.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <unistd.h>
#include <vector>

namespace fsi::fluid::fv::test {

namespace {

/// Groups the surfaces of the model into physical groups by the name `classify` gives their centre.
template <class F>
void namePatches(F classify) {
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  std::map<std::string, std::vector<int>> groups;
  for (const auto& [dim, tag] : surfaces) {
    double x, y, z;
    gmsh::model::occ::getCenterOfMass(dim, tag, x, y, z);
    groups[classify(x, y, z)].push_back(tag);
  }
  for (const auto& [name, tags] : groups) {
    const int pg = gmsh::model::addPhysicalGroup(2, tags);
    gmsh::model::setPhysicalName(2, pg, name);
  }
  gmsh::vectorpair volumes;
  gmsh::model::getEntities(volumes, 3);
  std::vector<int> vt;
  for (const auto& [d, t] : volumes) vt.push_back(t);
  const int pv = gmsh::model::addPhysicalGroup(3, vt);
  gmsh::model::setPhysicalName(3, pv, "fluid");
}

/// Fresh model with the mesh-size options at their defaults (options outlive gmsh::clear()).
void newModel(const std::string& name) {
  ensureGmshInitialized();
  gmsh::clear();
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0.0);
  gmsh::option::setNumber("Mesh.MeshSizeMax", 1e22);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 1);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 1);
  gmsh::model::add(name);
}

void writeMesh(const std::filesystem::path& file, double version) {
  gmsh::option::setNumber("Mesh.MshFileVersion", version);
  gmsh::option::setNumber("Mesh.Binary", 0);
  gmsh::write(file.string());
  gmsh::clear();
}

std::string boxName(double x, double y, double z, double lx, double ly, double lz) {
  const double e = 1e-9;
  if (std::abs(x) < e) return "left";
  if (std::abs(x - lx) < e) return "right";
  if (std::abs(y) < e) return "bottom";
  if (std::abs(y - ly) < e) return "top";
  if (std::abs(z) < e) return "back";
  return "front";
}

} // namespace

std::filesystem::path scratchDir(const std::string& name) { return fsi::test::scratchFolder("fsi_fv_test_" + name); }

std::filesystem::path makeBoxMesh(const std::filesystem::path& file, BoxCells cells, int nx, int ny, int nz,
                                  double lx, double ly, double lz, double version) {
  newModel("box");
  if (cells == BoxCells::Tetrahedra) {
    gmsh::model::occ::addBox(0, 0, 0, lx, ly, lz);
    gmsh::model::occ::synchronize();
    const double h = std::min({lx / nx, ly / ny, lz / nz});
    gmsh::option::setNumber("Mesh.MeshSizeMin", h);
    gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  } else {
    const int s = gmsh::model::occ::addRectangle(0, 0, 0, lx, ly);
    gmsh::model::occ::synchronize();
    gmsh::vectorpair curves;
    gmsh::model::getBoundary({{2, s}}, curves, false, false, false);
    for (const auto& [d, c] : curves) {
      double x0, y0, z0, x1, y1, z1;
      gmsh::model::getBoundingBox(1, std::abs(c), x0, y0, z0, x1, y1, z1);
      gmsh::model::mesh::setTransfiniteCurve(std::abs(c), (x1 - x0 > y1 - y0 ? nx : ny) + 1);
    }
    gmsh::model::mesh::setTransfiniteSurface(s);
    if (cells == BoxCells::Hexahedra) gmsh::model::mesh::setRecombine(2, s);
    gmsh::vectorpair out;
    gmsh::model::occ::extrude({{2, s}}, 0, 0, lz, out, {nz}, {}, true);
    gmsh::model::occ::synchronize();
  }
  namePatches([&](double x, double y, double z) { return boxName(x, y, z, lx, ly, lz); });
  {
    const fsi::fluid::fv::GmshSerialScope serial; // reproducible meshes
    gmsh::model::mesh::generate(3);
  }
  writeMesh(file, version);
  return file;
}

std::filesystem::path makePipeMesh(const std::filesystem::path& file, double r, double l, double h, double version) {
  newModel("pipe");
  gmsh::model::occ::addCylinder(0, 0, 0, l, 0, 0, r);
  gmsh::model::occ::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMin", h);
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  namePatches([&](double x, double, double) {
    if (std::abs(x) < 1e-9) return std::string("inlet");
    if (std::abs(x - l) < 1e-9) return std::string("outlet");
    return std::string("wall");
  });
  {
    const fsi::fluid::fv::GmshSerialScope serial; // reproducible meshes
    gmsh::model::mesh::generate(3);
  }
  writeMesh(file, version);
  return file;
}

std::filesystem::path makeAnnulusSlab(const std::filesystem::path& file, double r1, double r2, double thickness,
                                      double h, bool quads) {
  newModel("annulus");
  const int outer = gmsh::model::occ::addDisk(0, 0, 0, r2, r2);
  const int inner = gmsh::model::occ::addDisk(0, 0, 0, r1, r1);
  gmsh::vectorpair ring, map;
  std::vector<gmsh::vectorpair> maps;
  gmsh::model::occ::cut({{2, outer}}, {{2, inner}}, ring, maps);
  gmsh::model::occ::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMin", h);
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  if (quads) {
    gmsh::vectorpair curves;
    gmsh::model::getBoundary(ring, curves, false, false, false);
    const int around = static_cast<int>(std::lround(2.0 * 3.14159265358979 * 0.5 * (r1 + r2) / h));
    for (const auto& [d, c] : curves) gmsh::model::mesh::setTransfiniteCurve(std::abs(c), around + 1);
    gmsh::model::mesh::setRecombine(2, ring.front().second);
    gmsh::option::setNumber("Mesh.Algorithm", 8); // frontal-Delaunay for quads
  }
  gmsh::vectorpair out;
  gmsh::model::occ::extrude(ring, 0, 0, thickness, out, {1}, {}, true);
  gmsh::model::occ::synchronize();
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  std::map<std::string, std::vector<int>> groups;
  for (const auto& [dim, tag] : surfaces) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(dim, tag, x0, y0, z0, x1, y1, z1);
    const std::string name = z1 - z0 < 0.1 * thickness ? (z0 < 0.5 * thickness ? "back" : "front")
                             : x1 - x0 < r1 + r2 ? "inner" : "outer";
    groups[name].push_back(tag);
  }
  for (const auto& [name, tags] : groups) gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, tags), name);
  gmsh::vectorpair volumes;
  gmsh::model::getEntities(volumes, 3);
  std::vector<int> vt;
  for (const auto& [d, t] : volumes) vt.push_back(t);
  gmsh::model::setPhysicalName(3, gmsh::model::addPhysicalGroup(3, vt), "fluid");
  {
    const fsi::fluid::fv::GmshSerialScope serial; // reproducible meshes
    gmsh::model::mesh::generate(3);
  }
  if (quads) gmsh::option::setNumber("Mesh.Algorithm", 6);
  writeMesh(file, 4.1);
  return file;
}

std::filesystem::path makePlateMesh(const std::filesystem::path& dir, const std::map<std::string, double>& values) {
  newModel("plate"); // the size limits an earlier mesh of the process set are not the script's
  writeMeshInput(readGmshInput(std::filesystem::path(FSI_FV_CASES_DIR) / "fsi_hinged_plate" / "plate.geo", values),
                 dir / "plate.fsimesh");
  return dir / "plate.fsimesh";
}

} // namespace fsi::fluid::fv::test
