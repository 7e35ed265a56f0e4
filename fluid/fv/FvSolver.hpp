#pragma once
/// \file FvSolver.hpp
/// Cell-centred finite-volume solver of the incompressible laminar Navier-Stokes equations on a
/// mesh that may move (ALE): BDF2 in time, collocated incremental pressure correction with
/// Rhie-Chow face fluxes (cell velocities interpolated to the face centres with a skewness
/// correction, and the flux's own Rhie-Chow part carried over from the previous time levels),
/// convection by the flux relative to the mesh, mesh fluxes from the exact swept volumes.

#include "fluid/fv/Fields.hpp"
#include "fluid/fv/FvMatrix.hpp"
#include "fluid/fv/FvSettings.hpp"
#include "fluid/fv/Fvm.hpp"
#include "fluid/fv/Gradient.hpp"
#include "fluid/fv/LinearSolver.hpp"
#include "fluid/fv/Mesh.hpp"
#include "fluid/fv/patch/PatchCondition.hpp"

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace fsi::fluid::fv {

namespace fvc {
struct NonOrthLimit;
}

class MeshMotion;
class MovingWallCondition;

/// Figures of one time step.
struct StepReport {
  double time = 0.0;            ///< time at the end of the step [s]
  double courant = 0.0;         ///< largest cell Courant number of the flux relative to the mesh [-]
  Vec3 courantAt = Vec3::Zero(); ///< centre of the cell with the largest Courant number [m]
  double continuityError = 0.0; ///< largest |div(phi)| dt / V after the correction [-]
  SolveStatus momentum;         ///< worst momentum component solve of the last outer iteration
  SolveStatus pressure;         ///< last pressure solve
  bool converged = true;        ///< every linear solve reached its tolerance
};

/// Wall time spent in the parts of the steps so far [s].
struct FvTimings {
  double motion = 0.0;   ///< mesh motion: the points for the bodies' angles
  double geometry = 0.0; ///< the moved mesh: swept volumes, geometry, gradient fits, pressure matrix and solver
  double flow = 0.0;     ///< the flow: predictor, pressure correction, diagnostics
};

/// The bodies' next motion cannot be taken: it inverts a cell, or a mesh made anew for it is still
/// beyond the remeshing limits. The mesh is left as it was before the motion.
class MotionRejected final : public fsi::Error {
public:
  using fsi::Error::Error;
};

/// Quality of a moved mesh.
struct MotionQuality {
  bool accepted = true;         ///< the motion was applied (within the limits, when there were any)
  int invertedCell = -1;        ///< first inverted cell, or -1
  Vec3 worstAt = Vec3::Zero();  ///< centre of the inverted cell, or of the one with the smallest volume ratio [m]
  double minVolumeRatio = 0.0;  ///< smallest cell volume / its volume on the mesh as made
  double maxNonOrthogonality = 0.0; ///< [deg]
  double maxSkewness = 0.0;     ///< [-]
};

/// Flow fields given on a new mesh (transferred from the old one).
struct MeshFields {
  VectorField u;     ///< cell velocities [m/s]
  Eigen::VectorXd p; ///< cell pressures [Pa]
};

/// What a mesh replacement did.
struct RemeshReport {
  double divergenceBefore = 0.0; ///< largest |div F(u)| dt / V of the transferred velocity [-]
  double divergenceAfter = 0.0;  ///< the same for the projected face fluxes [-]
  SolveStatus projection;        ///< the projection's pressure solve
};

/// Incompressible laminar flow solver on a mesh it owns. Order of a time step: moveBodies() (or
/// movePoints()) for the new time level when the mesh moves, then step().
class FvSolver {
public:
  /// Takes the mesh and settings; every mesh patch must have a condition (fsi::Error otherwise).
  FvSolver(std::unique_ptr<Mesh> mesh, FvSettings settings);
  ~FvSolver();

  /// What a step starts from: the fields and, once the mesh has moved, the mesh's time levels.
  /// Saved and restored to repeat a coupling window; boundary values, gradients and every
  /// geometric factor are derived from it.
  struct State {
    std::shared_ptr<Mesh> mesh;                  ///< the mesh (set up at `reference` and `meshAngles`)
    std::shared_ptr<const std::vector<Vec3>> reference; ///< its points as made [m]
    std::vector<double> meshAngles;              ///< the bodies' angles it was made at [rad]
    std::shared_ptr<const MeshMotion> motion;    ///< the mesh motion set up on it (none: static)
    VectorField u, uOld;                         ///< cell velocities, new and previous level [m/s]
    Eigen::VectorXd p;                           ///< cell pressures [Pa]
    Eigen::VectorXd phi, phiOld;                 ///< absolute face fluxes, new and previous level [m^3/s]
    Eigen::VectorXd rhieChow, rhieChowOld;       ///< phi - flux of the cell velocities, both levels [m^3/s]
    double time = 0.0, dtOld = 0.0;              ///< time [s] and last step [s]
    long steps = 0;                              ///< steps taken
    std::vector<Vec3> points;                    ///< mesh points (empty while the mesh has not moved) [m]
    std::vector<double> volume, volumeOld;       ///< cell volumes at the last two time levels [m^3]
    std::vector<double> swept, sweptOld;         ///< face swept volumes of this step and the last [m^3]
    std::vector<BodyState> bodies;               ///< the bodies' angles and velocities
    PressureSolver::Snapshot pressureSolver;     ///< preconditioner in use and its reuse counters
    std::shared_ptr<const std::vector<Vec3>> pressureSetupPoints; ///< mesh points its factor or hierarchy was set up at [m]
    std::map<std::string, std::vector<double>> patchStates; ///< the conditions' own states by patch (saveState() only)
  };

  /// Advances the solution from time() by dt [s] on the mesh as it is now.
  StepReport step(double dt);
  /// Current time [s].
  double time() const { return s_.time; }
  /// Sets the current time [s] (e.g. before the first step) and the boundary pressures at it.
  void setTime(double t);
  /// Number of steps taken.
  long steps() const { return s_.steps; }
  /// Makes the next step first order (implicit Euler) and BDF2 start again after it: for a wall
  /// velocity that jumps (a body stopped by a stop), whose BDF2 derivative would overshoot.
  void restartTimeScheme() { s_.dtOld = 0.0; }

  /// Moves the bodies to their state at the end of the next step (one per settings().bodies):
  /// the mesh follows by the mesh motion, the body walls take the rigid-body velocity. With
  /// `limits`, a motion that would cross one (or invert a cell) is not applied (`accepted` false:
  /// nothing changed); without, an inverted cell is a MotionRejected as for movePoints().
  MotionQuality moveBodies(const std::vector<BodyState>& bodies, const RemeshSpec* limits = nullptr);
  /// Moves the mesh points to their position at the end of the next step. The single entry point
  /// of a moved mesh: adds the volumes the faces sweep to the step's mesh fluxes, keeps the old
  /// volumes, and refreshes every geometric factor (gradients, pressure matrix and solver).
  /// Throws MotionRejected naming the cell and its position if the motion inverts a cell (the
  /// points left as they were), unless `limits` are given (then see moveBodies()).
  MotionQuality movePoints(const std::vector<Vec3>& points, const RemeshSpec* limits = nullptr);
  /// The bodies' states (their angles in the mesh at first).
  const std::vector<BodyState>& bodies() const { return s_.bodies; }
  /// Replaces the mesh by `mesh`, made with the bodies at `meshAngles` [rad] (empty: at their
  /// present angles), carrying `fields` (given on its cells): every geometric factor and the mesh
  /// motion are set up anew, the face fluxes made divergence-free by a projection (which also
  /// corrects u), and the time scheme restarts with a first-order step. `dt` [s] scales the
  /// reported divergence.
  RemeshReport replaceMesh(std::unique_ptr<Mesh> mesh, const MeshFields& fields, double dt,
                           const std::vector<double>& meshAngles = {});
  /// Wall time spent so far in the parts of the steps.
  const FvTimings& timings() const { return timings_; }
  /// Factorisations or AMG hierarchies of the pressure matrix set up so far.
  int pressureSetups() const { return pressureSolver_->setups(); }

  /// The mesh.
  const Mesh& mesh() const { return *mesh_; }
  /// The bodies' angles the mesh was made at [rad].
  const std::vector<double>& meshAngles() const { return s_.meshAngles; }
  /// The settings.
  const FvSettings& settings() const { return settings_; }
  /// The condition of mesh patch `patch`.
  const PatchCondition& condition(int patch) const { return *conditions_[static_cast<std::size_t>(patch)]; }
  /// Index of the mesh patch named `name`; fsi::Error if there is none.
  int patchIndex(const std::string& name) const;
  /// Cell velocities [m/s].
  const VectorField& velocity() const { return s_.u; }
  /// Cell pressures [Pa].
  const Eigen::VectorXd& pressure() const { return s_.p; }
  /// Absolute volumetric face fluxes [m^3/s] (along the face area vectors).
  const Eigen::VectorXd& faceFlux() const { return s_.phi; }
  /// Face fluxes of the mesh motion in the last step [m^3/s] (empty while the mesh has not moved).
  const Eigen::VectorXd& meshFlux() const { return meshPhi_; }
  /// Boundary-face pressures [Pa], indexed face - nInternalFaces.
  const Eigen::VectorXd& boundaryPressure() const { return pb_; }
  /// Boundary-face velocities [m/s], indexed face - nInternalFaces.
  const VectorField& boundaryVelocity() const { return ub_; }
  /// Per boundary face: wall friction of the whole velocity difference (not only its tangential part).
  const std::vector<char>& wholeWallDifference() const { return wholeDifference_; }
  /// Cell gradients of the velocity components (zero normal gradient on pressure patches).
  std::array<GradField, 3> velocityGradient() const;
  /// Pressure gradient for extrapolation to the boundary (faces, probes): least squares of the
  /// interior values, without the zero-gradient faces (the momentum's for the Gauss scheme).
  GradField extrapolationGradient() const;

  /// Replaces the velocity field (e.g. an initial condition) and recomputes the face fluxes.
  void setVelocity(const VectorField& u);
  /// Replaces the pressure field [Pa].
  void setPressure(const Eigen::VectorXd& p);

  /// Copies the current state.
  State saveState() const;
  /// Restores a state copied by saveState() (mesh points and every derived factor included).
  void restoreState(const State& state);
  /// Restores a state read from a checkpoint, which holds no factor or hierarchy but the points it
  /// was set up at and the reuse counters: sets it up anew at those points, as the run that wrote
  /// the checkpoint had it, so that the next steps are the same bit for bit. `state.mesh` is the
  /// mesh in use (made anew after a remesh), `state.motion` may be null (set up anew).
  void restoreCheckpoint(const State& state);

private:
  /// Sets up everything that depends on the mesh (at its points as made): conditions, gradient,
  /// matrix pattern, wall cells, pressure matrix, the mesh motion (or takes `motion`, set up on
  /// this mesh before) and, with `pressure`, a new pressure factor or hierarchy.
  void setUpMesh(std::shared_ptr<const MeshMotion> motion = nullptr, bool pressure = true);
  void buildConditions();
  BoundaryFace boundaryFace(int f, double meshFlux) const;
  void updateBoundaryVelocity(double t);
  /// Pressure gradient gradP_ (zero-gradient pressure on the patches that do not fix it) and the
  /// boundary face pressures pb_ (fixed, or extrapolated with extrapolationGradient()).
  void updatePressureGradient(double t);
  /// Refreshes what depends on the geometry after the points changed.
  void geometryChanged();
  void buildPressureMatrix();
  /// Fills wallFreeCells_ and wholeDifference_: cells on a wall or velocity inlet whose
  /// least-squares fit without the faces `stencil` skips (and without empty faces) is full rank
  /// with a row to spare take the interior pressure gradient and tangential wall friction.
  void classifyWallCells(const std::vector<BoundaryStencil>& stencil);

  /// Time coefficients of a step of dt after the state's last step.
  TimeCoefficients timeCoefficients(double dt) const;
  /// Shifts the time levels and forms the mesh flux of the step; returns the convecting flux.
  Eigen::VectorXd beginStep(const TimeCoefficients& tc);
  /// Momentum predictor: solves for u with the old pressure gradient; returns the momentum diagonal.
  /// `courant`: the cells' Courant numbers of `convFlux` when a Courant-number blend is set (else empty).
  Eigen::VectorXd predictMomentum(const TimeCoefficients& tc, const Eigen::VectorXd& convFlux,
                                  const Eigen::VectorXd& courant, double t1, StepReport& rep);
  FvMatrix assembleMomentum(const TimeCoefficients& tc, const Eigen::VectorXd& convFlux,
                            const Eigen::VectorXd& courant) const;
  /// Pressure correction: makes the face fluxes divergence-free, corrects u and p; `courant` as
  /// for predictMomentum() (it blends the carried flux).
  void correctPressure(const TimeCoefficients& tc, const Eigen::VectorXd& courant,
                       const Eigen::VectorXd& momentumDiag, double t1, StepReport& rep);
  /// Carries the Rhie-Chow flux over, closes the step and fills the diagnostics.
  void endStep(double dt, StepReport& rep);
  /// Flux of a cell velocity field through every face: linear interpolation corrected to the face
  /// centre with the interpolated gradient on internal faces, the conditions' fluxes at the boundary.
  Eigen::VectorXd velocityFlux(const VectorField& u) const;
  /// The conditions' own states by the names of their patches (a Windkessel's pressures).
  std::map<std::string, std::vector<double>> patchStates() const;
  /// Sets the conditions' own states (a patch the mesh has not is an error).
  void setPatchStates(const std::map<std::string, std::vector<double>>& states);
  /// The limit of the explicit non-orthogonal corrections of a field with cell values `values`
  /// (borrowed) from FvSettings::nonOrthLimit (none at 1).
  fvc::NonOrthLimit nonOrthLimit(const Eigen::VectorXd& values) const;
  /// Rhie-Chow flux of the predicted velocity; `momentumDiag` is the diagonal of the momentum
  /// matrix (its part without the time term weights the carried-over Rhie-Chow flux, which
  /// FvSettings::rhieChowCarryCourant fades out by the cells' Courant numbers `courant`).
  Eigen::VectorXd predictedFlux(const TimeCoefficients& tc, const Eigen::VectorXd& courant,
                                const Eigen::VectorXd& momentumDiag) const;
  void removeEmptyComponent(VectorField& u) const;
  bool moving() const { return !s_.volume.empty(); }
  /// The face fluxes relative to the mesh, phi - meshPhi (phi on a mesh at rest).
  Eigen::VectorXd relativeFlux() const { return meshPhi_.size() > 0 ? Eigen::VectorXd(s_.phi - meshPhi_) : s_.phi; }

  std::shared_ptr<Mesh> mesh_;
  FvSettings settings_;
  double nu_ = 0.0;
  std::vector<std::unique_ptr<PatchCondition>> conditions_; ///< per mesh patch
  std::vector<std::string> conditionPatches_;              ///< the patch name of each condition
  std::vector<MovingWallCondition*> bodyWalls_;             ///< per body: its wall (owned by conditions_)
  std::shared_ptr<const MeshMotion> motion_;
  std::vector<double> referenceVolumes_; ///< cell volumes of the mesh as made (quality of a motion)
  std::optional<Vec3> emptyNormal_;
  std::unique_ptr<Gradient> gradient_; ///< with the variants of FvSolver.cpp (interior, wall pressure, outlet velocity)
  std::vector<int> wallFreeCells_;     ///< cells whose momentum pressure gradient is the interior one
  std::vector<char> wholeDifference_;  ///< per boundary face: wall viscous flux of the whole u_P - u_wall
  std::unique_ptr<MatrixPattern> pattern_;
  SparseMatrixRM pressureMatrix_;
  Eigen::VectorXd momentumValues_; ///< momentum matrix in the pressure matrix's structure
  std::unique_ptr<PressureSolver> pressureSolver_;
  bool hasFixedPressure_ = false;

  State s_;                          ///< what the next step starts from
  VectorField uOldOld_, ub_;         ///< velocity two levels back (during a step), boundary velocities
  Eigen::VectorXd pb_, meshPhi_;     ///< boundary pressures, mesh flux of the last step
  GradField gradP_;                  ///< the momentum's pressure gradient
  FvTimings timings_;
};

} // namespace fsi::fluid::fv
