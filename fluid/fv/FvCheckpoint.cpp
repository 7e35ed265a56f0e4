#include "fluid/fv/FvCheckpoint.hpp"

#include "common/Error.hpp"
#include "common/checkpoint/Crc32.hpp"

#include <cmath>

namespace fsi::fluid::fv {

namespace {

/// A field with `rows` rows of `Cols` columns (Eigen column-major), preceded by its row count.
template <class M> void writeField(common::ByteWriter& out, const M& m) {
  out.u64(static_cast<std::uint64_t>(m.rows()));
  out.reals(m.data(), static_cast<std::size_t>(m.size()));
}

/// Reads a field written by writeField; its row count must be `rows`.
template <class M> M readField(common::ByteReader& in, Eigen::Index rows, const char* what) {
  const std::size_t stored = in.count(in.left(), "rows of a field");
  if (stored != static_cast<std::size_t>(rows))
    in.fail(common::concat(what, " has ", stored, " rows, this mesh needs ", rows));
  M m(rows, M::ColsAtCompileTime == Eigen::Dynamic ? 1 : M::ColsAtCompileTime);
  in.realsInto(m.data(), static_cast<std::size_t>(m.size()));
  for (Eigen::Index i = 0; i < m.size(); ++i)
    if (!std::isfinite(m.data()[i])) in.fail(common::concat(what, " holds a value that is not finite"));
  return m;
}

/// CRC-32 of points (their doubles bit for bit).
std::uint32_t pointsCrc(const std::vector<Vec3>& points) {
  std::uint32_t crc = 0;
  for (const Vec3& x : points) crc = common::crc32(x.data(), 3 * sizeof(double), crc);
  return crc;
}

void writePoints(common::ByteWriter& out, const std::vector<Vec3>& points) {
  out.u64(points.size());
  for (const Vec3& x : points) out.reals(x.data(), 3);
}

std::vector<Vec3> readPoints(common::ByteReader& in, std::size_t expected, const char* what) {
  const std::size_t n = in.count(in.left() / 24, what);
  if (n != expected) in.fail(common::concat(what, ": ", n, " points, the mesh has ", expected));
  std::vector<Vec3> points(n);
  for (Vec3& x : points) {
    in.realsInto(x.data(), 3);
    if (!x.allFinite()) in.fail(common::concat(what, " hold a value that is not finite"));
  }
  return points;
}

std::vector<double> readLevel(common::ByteReader& in, std::size_t expected, const char* what) {
  std::vector<double> v = in.reals(expected);
  for (const double x : v)
    if (!std::isfinite(x)) in.fail(common::concat(what, " holds a value that is not finite"));
  return v;
}

} // namespace

void writeSolverState(common::ByteWriter& out, const FvSolver::State& s, const Mesh& mesh) {
  out.section("fv-mesh");
  out.u64(static_cast<std::uint64_t>(mesh.nCells()));
  out.u64(static_cast<std::uint64_t>(mesh.nFaces()));
  out.u64(mesh.points().size());
  out.reals(s.meshAngles);
  out.u32(pointsCrc(*s.reference));
  const bool moved = !s.volume.empty();
  out.boolean(moved);
  if (moved) {
    writePoints(out, s.points.empty() ? mesh.points() : s.points);
    out.reals(s.volume);
    out.reals(s.volumeOld);
    out.reals(s.swept);
    out.reals(s.sweptOld);
  }
  const bool ownSetupPoints = s.pressureSetupPoints && s.pressureSetupPoints != s.reference;
  out.boolean(ownSetupPoints);
  if (ownSetupPoints) writePoints(out, *s.pressureSetupPoints);
  out.boolean(s.pressureSolver.stale);
  out.i64(s.pressureSolver.baseline);
  out.i64(s.pressureSolver.last);
  out.section("fv-bodies");
  out.u64(s.bodies.size());
  for (const BodyState& b : s.bodies) {
    out.f64(b.angle);
    out.f64(b.omega);
  }
  out.section("fv-fields");
  writeField(out, s.u);
  writeField(out, s.uOld);
  writeField(out, s.p);
  writeField(out, s.phi);
  writeField(out, s.phiOld);
  writeField(out, s.rhieChow);
  writeField(out, s.rhieChowOld);
  out.f64(s.time);
  out.f64(s.dtOld);
  out.i64(s.steps);
  out.section("fv-patch-states");
  out.u64(s.patchStates.size());
  for (const auto& [patch, values] : s.patchStates) {
    out.text(patch);
    out.reals(values);
  }
}

FvSolver::State readSolverState(common::ByteReader& in, const MeshAt& meshAt) {
  in.section("fv-mesh");
  const std::uint64_t cells = in.u64(), faces = in.u64(), points = in.u64();
  const std::vector<double> angles = readLevel(in, common::ByteReader::npos, "the mesh angles");
  const std::uint32_t referenceCrc = in.u32();
  FvSolver::State s = meshAt(angles);
  const Mesh& mesh = *s.mesh;
  FSI_CHECK(cells == static_cast<std::uint64_t>(mesh.nCells()) && faces == static_cast<std::uint64_t>(mesh.nFaces()) &&
                points == mesh.points().size(),
            in.name(), ": written for a mesh of ", cells, " cells, ", faces, " faces and ", points,
            " points; the mesh made for it has ", mesh.nCells(), ", ", mesh.nFaces(), " and ", mesh.points().size());
  FSI_CHECK(pointsCrc(*s.reference) == referenceCrc, in.name(),
            ": the mesh made for it has other points than the one it was written on (CRC-32 ", pointsCrc(*s.reference),
            ", recorded ", referenceCrc, "): the mesh file or its geometry script changed, or meshing is not reproducible");
  const auto n = static_cast<std::size_t>(mesh.nCells()), nf = static_cast<std::size_t>(mesh.nFaces());
  if (in.boolean()) {
    s.points = readPoints(in, mesh.points().size(), "the mesh points");
    s.volume = readLevel(in, n, "the cell volumes");
    s.volumeOld = readLevel(in, n, "the previous cell volumes");
    s.swept = readLevel(in, nf, "the swept volumes");
    s.sweptOld = readLevel(in, nf, "the previous swept volumes");
  }
  s.pressureSetupPoints = s.reference;
  if (in.boolean())
    s.pressureSetupPoints =
        std::make_shared<const std::vector<Vec3>>(readPoints(in, mesh.points().size(), "the pressure set-up points"));
  s.pressureSolver = {};
  s.pressureSolver.stale = in.boolean();
  s.pressureSolver.baseline = static_cast<int>(in.i64());
  s.pressureSolver.last = static_cast<int>(in.i64());
  FSI_CHECK(s.pressureSolver.baseline >= -1 && s.pressureSolver.last >= 0, in.name(), ": bad pressure solver counters ",
            s.pressureSolver.baseline, ", ", s.pressureSolver.last);
  in.section("fv-bodies");
  s.bodies.resize(in.count(in.left() / 16, "number of bodies"));
  FSI_CHECK(s.bodies.size() == angles.size(), in.name(), ": ", s.bodies.size(), " bodies, but mesh angles of ",
            angles.size());
  for (BodyState& b : s.bodies) {
    b.angle = in.f64();
    b.omega = in.f64();
    FSI_CHECK(std::isfinite(b.angle) && std::isfinite(b.omega), in.name(), ": a body's state is not finite");
  }
  in.section("fv-fields");
  s.u = readField<VectorField>(in, mesh.nCells(), "u");
  s.uOld = readField<VectorField>(in, mesh.nCells(), "uOld");
  s.p = readField<Eigen::VectorXd>(in, mesh.nCells(), "p");
  s.phi = readField<Eigen::VectorXd>(in, mesh.nFaces(), "phi");
  s.phiOld = readField<Eigen::VectorXd>(in, mesh.nFaces(), "phiOld");
  s.rhieChow = readField<Eigen::VectorXd>(in, mesh.nFaces(), "rhieChow");
  s.rhieChowOld = readField<Eigen::VectorXd>(in, mesh.nFaces(), "rhieChowOld");
  s.time = in.f64();
  s.dtOld = in.f64();
  s.steps = in.i64();
  FSI_CHECK(std::isfinite(s.time) && std::isfinite(s.dtOld) && s.dtOld >= 0 && s.steps >= 0, in.name(),
            ": bad time ", s.time, ", last step ", s.dtOld, " or step count ", s.steps);
  in.section("fv-patch-states");
  const std::size_t states = in.count(in.left() / 16, "number of patch states");
  for (std::size_t i = 0; i < states; ++i) {
    std::string patch = in.text(4096);
    FSI_CHECK(mesh.findPatch(patch) >= 0, in.name(), ": a state for patch '", patch, "', which the mesh has not");
    s.patchStates[patch] = in.reals(common::ByteReader::npos); // checked by the condition it is for
  }
  return s;
}

void writeModelCheckpoint(common::ByteWriter& out, const FvSolver::State& state, const Mesh& mesh,
                          const FvModelState& model, const VtkWriter* vtk) {
  out.section("fv-model");
  out.i64(model.accepted);
  const auto entries = vtk ? vtk->entries() : std::vector<std::pair<double, std::string>>{};
  out.u64(entries.size());
  for (const auto& [t, file] : entries) {
    out.f64(t);
    out.text(file);
  }
  out.u64(model.atStop.size());
  for (const auto& [body, stopped] : model.atStop) {
    out.text(body);
    out.boolean(stopped);
  }
  out.boolean(model.stopChanged);
  writeSolverState(out, state, mesh);
}

FvSolver::State readModelCheckpoint(common::ByteReader& in, const MeshAt& meshAt, FvModelState& model, VtkWriter* vtk) {
  in.section("fv-model");
  const std::int64_t count = in.i64();
  FSI_CHECK(count >= 0, in.name(), ": negative count of accepted windows");
  std::vector<std::pair<double, std::string>> entries(in.count(in.left() / 16, "number of VTK files"));
  for (auto& [t, file] : entries) {
    t = in.f64();
    file = in.text(4096);
  }
  FvModelState m;
  m.accepted = static_cast<long>(count);
  const std::size_t bodies = in.count(in.left() / 9, "number of stop states");
  for (std::size_t b = 0; b < bodies; ++b) {
    const std::string body = in.text(4096);
    m.atStop[body] = in.boolean();
  }
  m.stopChanged = in.boolean();
  FvSolver::State state = readSolverState(in, meshAt);
  in.expectEnd();
  model = std::move(m);
  if (vtk) vtk->restoreEntries(std::move(entries));
  return state;
}

} // namespace fsi::fluid::fv
