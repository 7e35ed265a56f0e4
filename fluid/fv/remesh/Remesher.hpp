#pragma once
/// \file Remesher.hpp
/// Remeshing: watches the quality the next motion would give the mesh and, before a limit is
/// crossed or a cell inverted, makes the mesh anew from its geometry script at the bodies'
/// present angles and carries the flow over to it.

#include "fluid/fv/FvSettings.hpp"
#include "fluid/fv/FvSolver.hpp"
#include "fluid/fv/MeshInput.hpp"

#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace fsi::fluid::fv {

/// One remesh.
struct RemeshRecord {
  double time = 0.0;                 ///< [s]
  std::vector<double> angles;        ///< the bodies' angles the mesh was made at [rad]
  MotionQuality before;              ///< what the next motion would have given the old mesh
  MotionQuality after;               ///< what it gives the new one
  int cellsBefore = 0, cellsAfter = 0;
  double meshSeconds = 0.0;          ///< making the mesh (the geometry script, in fsi-mesh)
  double transferSeconds = 0.0;      ///< carrying the fields over
  double projectionSeconds = 0.0;    ///< setting the solver up on the new mesh and the projection
  RemeshReport report;               ///< the projection
};

/// Decides and carries out remeshing for a solver whose bodies each have a geometry parameter.
class Remesher {
public:
  /// Makes a mesh from its geometry parameters (the script's numbers; fsi::Error on failure).
  using MeshMaker = std::function<std::unique_ptr<Mesh>(const GeometryParameters&)>;
  /// Limits `spec`; the geometry script `script` (for messages) and its fixed numbers
  /// `parameters`; the bodies (for their angle parameters); `make` builds a mesh.
  Remesher(RemeshSpec spec, std::string script, GeometryParameters parameters, std::vector<BodySpec> bodies,
           MeshMaker make);
  /// The angle range [rad] a mesh may be made at, per body in order (unset: any angle): a
  /// remesh at an angle beyond it makes the geometry at the nearest limit.
  void setAngleLimits(std::vector<std::pair<double, double>> limits);
  /// The parameters for a mesh with the bodies at `angles` [rad] (limited by setAngleLimits).
  GeometryParameters parametersAt(const std::vector<double>& angles) const;
  /// Called after a remesh, before the motion that needed it, with its record (`after` not yet set).
  using RemeshedHook = std::function<void(const RemeshRecord&)>;
  /// Moves the solver's bodies to `next` (their state at the end of the step dt [s]); where the
  /// moved mesh would cross a limit or invert a cell, first makes the mesh anew at the bodies'
  /// present angles, carries the flow over to it and calls `remeshed`; logs and records it.
  /// MotionRejected naming the angles if the motion still crosses a limit on the new mesh (which
  /// stays, recorded).
  MotionQuality move(FvSolver& solver, const std::vector<BodyState>& next, double dt,
                     const RemeshedHook& remeshed = {});
  /// Makes the mesh anew at the bodies' present angles and carries the flow over to it (the
  /// projection for a step dt [s]); not recorded, `before` and `after` unset.
  RemeshRecord remesh(FvSolver& solver, double dt);
  /// A mesh made with the bodies at `angles` [rad], as a remesh makes it.
  std::unique_ptr<Mesh> meshAt(const std::vector<double>& angles) const { return make_(parametersAt(angles)); }
  /// Every remesh so far.
  const std::vector<RemeshRecord>& records() const { return records_; }

private:
  RemeshSpec spec_;
  std::string script_;
  GeometryParameters parameters_;
  std::vector<BodySpec> bodies_;
  /// `angles` within the limits.
  std::vector<double> limited(std::vector<double> angles) const;

  MeshMaker make_;
  std::vector<std::pair<double, double>> limits_;
  std::vector<RemeshRecord> records_;
};

} // namespace fsi::fluid::fv
