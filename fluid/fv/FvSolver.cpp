#include "fluid/fv/FvSolver.hpp"

#include "common/Error.hpp"
#include "common/Log.hpp"
#include "fluid/fv/Fvc.hpp"
#include "fluid/fv/Fvm.hpp"
#include "fluid/fv/motion/MeshMotion.hpp"
#include "fluid/fv/patch/MovingWallCondition.hpp"
#include "fluid/fv/patch/PatchConditionFactory.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <numbers>

namespace fsi::fluid::fv {

namespace {
// gradient variants (Gradient's variant indices)
constexpr int interiorPressure = 1; ///< without the faces where the pressure is not fixed (extrapolation)
constexpr int wallPressure = 2;     ///< zero normal gradient where the pressure is not fixed
constexpr int outletVelocity = 3;   ///< zero normal gradient of the velocity on pressure patches

/// The boundary treatments of the three gradient variants. The zero normal gradient, unlike the
/// face value set to the cell value, leaves the gradient along the wall unbiased.
std::vector<std::vector<BoundaryStencil>> gradientVariants(const Mesh& m,
                                                           const std::vector<std::unique_ptr<PatchCondition>>& bc) {
  using BS = BoundaryStencil;
  const auto nb = static_cast<std::size_t>(m.nBoundaryFaces());
  std::vector<BS> skip(nb, BS::Value), pres(nb, BS::Value), vel(nb, BS::Value);
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    const Patch& pa = m.patches()[pi];
    if (bc[pi]->type() == PatchType::Empty) continue;
    for (int f = pa.start; f < pa.end(); ++f) {
      const int b = f - m.nInternalFaces();
      if (bc[pi]->fixesPressure()) {
        vel[b] = BS::ZeroNormalGradient;
      } else {
        skip[b] = BS::Skip;
        pres[b] = BS::ZeroNormalGradient;
      }
    }
  }
  return {skip, pres, vel};
}

constexpr double rad2deg = 180.0 / std::numbers::pi;
/// Relative tolerance of the projection after a remesh (one solve: the new fluxes divergence-free to round-off).
constexpr double projectionTolerance = 1e-12;

/// Adds the wall time of its lifetime to a counter [s].
class ScopedTimer {
public:
  explicit ScopedTimer(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};
} // namespace

FvSolver::FvSolver(std::unique_ptr<Mesh> mesh, FvSettings settings)
    : mesh_(std::move(mesh)), settings_(std::move(settings)) {
  FSI_CHECK(settings_.density > 0 && settings_.viscosity > 0, "fluid density and viscosity must be positive");
  nu_ = settings_.viscosity / settings_.density;
  for (const BodySpec& b : settings_.bodies) {
    s_.bodies.push_back({b.meshAngle, 0.0});
    s_.meshAngles.push_back(b.meshAngle);
  }
  // auto: a CHOLMOD factor where it is set up rarely or cheaply (a fixed mesh, or a slab, whose
  // fill stays small), AMG for a moving 3-D mesh, whose matrix keeps changing
  bool slab = false;
  for (const auto& [name, spec] : settings_.patches) slab = slab || spec.type == PatchType::Empty;
  const bool moves = settings_.motion.method != "none" && !settings_.bodies.empty();
  PressureSolver::Kind kind = PressureSolver::Kind::Amg;
  if (settings_.pressureSolver == "cholmod" ||
      (settings_.pressureSolver == "auto" && mesh_->nCells() <= settings_.cholmodMaxCells && (slab || !moves)))
    kind = PressureSolver::Kind::Cholmod;
  else if (settings_.pressureSolver == "pcg")
    kind = PressureSolver::Kind::Pcg;
  pressureSolver_ =
      std::make_unique<PressureSolver>(kind, settings_.pressureTolerance, settings_.pressureMaxIterations,
                                       settings_.pressureReuse);
  setUpMesh();
  const int n = mesh_->nCells();
  s_.u = VectorField::Zero(n, 3);
  for (int c = 0; c < n; ++c) s_.u.row(c) = settings_.initialVelocity.transpose();
  s_.p = Eigen::VectorXd::Constant(n, settings_.initialPressure);
  pb_.setConstant(settings_.initialPressure);
  setVelocity(s_.u);
  updatePressureGradient(s_.time);
}

void FvSolver::setUpMesh(std::shared_ptr<const MeshMotion> motion, bool pressure) {
  const Mesh& m = *mesh_;
  s_.mesh = mesh_;
  s_.reference = std::make_shared<const std::vector<Vec3>>(m.points());
  referenceVolumes_ = m.cellVolumes();
  for (std::size_t b = 0; b < settings_.bodies.size(); ++b) settings_.bodies[b].meshAngle = s_.meshAngles[b];
  buildConditions();
  gradient_ = std::make_unique<Gradient>(m, settings_.gradient, gradientVariants(m, conditions_));
  pattern_ = std::make_unique<MatrixPattern>(m);
  pressureMatrix_ = SparseMatrixRM();
  classifyWallCells(gradient_->stencil(interiorPressure));
  const int nb = m.nBoundaryFaces();
  ub_ = VectorField::Zero(nb, 3);
  pb_ = Eigen::VectorXd::Zero(nb);
  gradP_ = GradField::Zero(m.nCells(), 3);
  meshPhi_.resize(0);
  s_.volume.clear();
  s_.volumeOld.clear();
  s_.swept.clear();
  s_.sweptOld.clear();
  buildPressureMatrix();
  if (pressure) {
    pressureSolver_->setMatrix(pressureMatrix_);
    s_.pressureSetupPoints = s_.reference;
  }
  motion_ = std::move(motion);
  if (!motion_ && settings_.motion.method != "none") {
    std::vector<PatchMotion> patchMotion(m.patches().size());
    for (std::size_t pi = 0; pi < m.patches().size(); ++pi)
      if (conditions_[pi]->nodesSlideWithin() > 0.0) {
        patchMotion[pi].constraint = NodeConstraint::Slide;
        patchMotion[pi].slideWithin = conditions_[pi]->nodesSlideWithin();
        if (const auto axis = conditions_[pi]->nodesSlideAxis())
          patchMotion[pi].revolution = HingeAxis{axis->first, axis->second};
      }
    for (std::size_t b = 0; b < settings_.bodies.size(); ++b) {
      PatchMotion& pm = patchMotion[static_cast<std::size_t>(patchIndex(settings_.bodies[b].patch))];
      pm = PatchMotion{};
      pm.constraint = NodeConstraint::Body;
      pm.body = static_cast<int>(b);
    }
    motion_ = makeMeshMotion(settings_.motion, m, settings_.bodies, patchMotion);
  }
  s_.motion = motion_;
  if (motion_) {
    FSI_CHECK(m.findInvertedCell() < 0, "fv: the mesh has a cell whose decomposition into tetrahedra about its ",
              "centre is inverted (cell ", m.findInvertedCell(), "); a moving mesh needs every one positive");
  }
  for (std::size_t b = 0; b < bodyWalls_.size(); ++b) bodyWalls_[b]->setOmega(s_.bodies[b].omega);
}

FvSolver::~FvSolver() = default;

std::map<std::string, std::vector<double>> FvSolver::patchStates() const {
  std::map<std::string, std::vector<double>> states;
  for (std::size_t pi = 0; pi < conditions_.size(); ++pi) {
    std::vector<double> s = conditions_[pi]->state();
    if (!s.empty()) states[conditionPatches_[pi]] = std::move(s);
  }
  return states;
}

void FvSolver::setPatchStates(const std::map<std::string, std::vector<double>>& states) {
  for (const auto& [name, s] : states) conditions_[static_cast<std::size_t>(patchIndex(name))]->setState(s);
}

void FvSolver::buildConditions() {
  const Mesh& m = *mesh_;
  // the conditions' own states carry over to a new mesh (the patches keep their names)
  const std::map<std::string, std::vector<double>> carried = patchStates();
  conditionPatches_.clear();
  for (const Patch& patch : m.patches()) conditionPatches_.push_back(patch.name);
  // with a moving mesh the bodies' walls move with them; otherwise they are walls at rest
  std::vector<int> bodyOfPatch(m.patches().size(), -1);
  bodyWalls_.clear();
  conditions_.clear();
  emptyNormal_.reset();
  hasFixedPressure_ = false;
  if (settings_.motion.method != "none") {
    bodyWalls_.assign(settings_.bodies.size(), nullptr);
    for (std::size_t b = 0; b < settings_.bodies.size(); ++b)
      bodyOfPatch[static_cast<std::size_t>(patchIndex(settings_.bodies[b].patch))] = static_cast<int>(b);
  }
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    const Patch& patch = m.patches()[pi];
    auto it = settings_.patches.find(patch.name);
    FSI_CHECK(it != settings_.patches.end(), "mesh patch '", patch.name, "' has no boundary condition");
    const PatchSpec& spec = it->second;
    if (bodyOfPatch[pi] >= 0) {
      FSI_CHECK(spec.type == PatchType::Wall, "body patch '", patch.name, "' is not a wall");
      auto wall = std::make_unique<MovingWallCondition>(settings_.bodies[bodyOfPatch[pi]].axis);
      bodyWalls_[bodyOfPatch[pi]] = wall.get();
      conditions_.push_back(std::move(wall));
    } else {
      conditions_.push_back(makePatchCondition(spec, settings_.density));
    }
    if (spec.fixesPressure() && patch.size > 0) hasFixedPressure_ = true;
    if (spec.type == PatchType::Empty) {
      for (int f = patch.start; f < patch.end(); ++f) {
        const Vec3 n = m.faceAreas()[f] / m.faceAreaMag(f);
        if (!emptyNormal_) emptyNormal_ = n;
        FSI_CHECK(std::abs(std::abs(n.dot(*emptyNormal_)) - 1.0) < 1e-6, "empty patch '", patch.name,
                  "' is not planar and parallel to the other empty faces (2-D slabs only)");
      }
    }
  }
  setPatchStates(carried);
}

int FvSolver::patchIndex(const std::string& name) const {
  const int i = mesh_->findPatch(name);
  FSI_CHECK(i >= 0, "no mesh patch named '", name, "'");
  return i;
}

BoundaryFace FvSolver::boundaryFace(int f, double meshFlux) const {
  const Mesh& m = *mesh_;
  BoundaryFace bf;
  bf.face = f;
  bf.cell = m.owner()[f];
  bf.centre = m.faceCentres()[f];
  bf.area = m.faceAreas()[f];
  bf.normal = bf.area / m.faceAreaMag(f);
  bf.deltaCoeffArea = m.deltaCoeffArea()[f];
  bf.meshFlux = meshFlux;
  bf.wholeDifference = wholeDifference_[f - m.nInternalFaces()] != 0;
  return bf;
}

void FvSolver::buildPressureMatrix() {
  const Mesh& m = *mesh_;
  FvMatrix a = fvm::laplacian(m, 1.0, 1);
  const auto& dca = m.deltaCoeffArea();
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    if (!conditions_[pi]->fixesPressure()) continue;
    const Patch& pa = m.patches()[pi];
    for (int f = pa.start; f < pa.end(); ++f) a.diag[m.owner()[f]] += dca[f];
  }
  if (!hasFixedPressure_) a.diag[0] *= 2.0; // reference cell: correction pinned to zero there
  pattern_->fill(a, pressureMatrix_);
}

void FvSolver::classifyWallCells(const std::vector<BoundaryStencil>& stencil) {
  const Mesh& m = *mesh_;
  const int nif = m.nInternalFaces();
  wallFreeCells_.clear();
  wholeDifference_.assign(static_cast<std::size_t>(m.nBoundaryFaces()), 1);
  if (settings_.gradient != GradientScheme::LeastSquares) return;
  const int fullRank = emptyNormal_ ? 2 : 3;
  std::vector<char> flagged(m.nCells(), 0), empty(m.nBoundaryFaces(), 0);
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    const PatchCondition& bc = *conditions_[pi];
    const Patch& pa = m.patches()[pi];
    for (int f = pa.start; f < pa.end(); ++f) {
      if (bc.fixesVelocity()) flagged[m.owner()[f]] = 1;
      if (bc.type() == PatchType::Empty) empty[f - nif] = 1;
    }
  }
  std::vector<char> wallFree(m.nCells(), 0);
  for (int c = 0; c < m.nCells(); ++c) {
    if (!flagged[c]) continue;
    // the faces the extrapolation fit keeps (empty faces only fix the out-of-plane component)
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    int rows = 0;
    for (int f : m.cellFaces()[c]) {
      if (f >= nif && (stencil[f - nif] == BoundaryStencil::Skip || empty[f - nif])) continue;
      const Vec3 d = m.delta(f);
      a += d * d.transpose() / d.squaredNorm();
      ++rows;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(a, Eigen::EigenvaluesOnly);
    const Vec3 ev = es.eigenvalues();
    int rank = 0;
    for (int k = 0; k < 3; ++k) rank += ev[k] >= 0.05 * ev[2] ? 1 : 0;
    if (rank == fullRank && rows > rank) {
      wallFreeCells_.push_back(c);
      wallFree[c] = 1;
    }
  }
  // Wall faces of the cells with a zero-gradient wall pressure keep the viscous flux of the whole
  // velocity difference: there the first-order errors of the two-point u.n flux and of the
  // zero-gradient pressure partly cancel, and removing only the first made the pressure drag worse
  // (DFG 2D-1 on triangular prisms, 11k cells: c_D +0.07 % -> +0.37 %, dp -1.7 % -> +0.6 %;
  // DFG 3D-1Z on 87k tetrahedra: c_D +2.8 % -> +3.4 %).
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    if (conditions_[pi]->type() != PatchType::Wall) continue;
    const Patch& pa = m.patches()[pi];
    for (int f = pa.start; f < pa.end(); ++f)
      if (wallFree[m.owner()[f]]) wholeDifference_[f - nif] = 0;
  }
}

void FvSolver::updateBoundaryVelocity(double t) {
  const Mesh& m = *mesh_;
  const int nif = m.nInternalFaces();
  const bool mv = meshPhi_.size() > 0;
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    const Patch& pa = m.patches()[pi];
    const PatchCondition& bc = *conditions_[pi];
    for (int f = pa.start; f < pa.end(); ++f) {
      const BoundaryFace bf = boundaryFace(f, mv ? meshPhi_[f] : 0.0);
      ub_.row(f - nif) = bc.velocity(bf, s_.u.row(bf.cell).transpose(), t).transpose();
    }
  }
}

void FvSolver::updatePressureGradient(double t) {
  const Mesh& m = *mesh_;
  const int nif = m.nInternalFaces();
  const auto& own = m.owner();
  // The gradient sees the fixed pressure on pressure patches and zero gradient elsewhere (the
  // boundary condition of the pressure correction), except in the wall cells whose interior
  // neighbours over-determine the fit (wallFreeCells_): there the fit leaves the wall faces out,
  // as the wall-normal pressure gradient of a viscous flow is not zero (DFG 2D-1 on quadrilaterals:
  // zero gradient there kept the pressure drop 0.8-1.3 % low on every mesh). A tetrahedron, or a
  // triangular prism of a slab, has no neighbour to spare: leaving its wall face out reduces the
  // fit to its internal neighbours and lets a near-wall pressure mode bias the gradient that
  // drives the momentum (Poiseuille pipe on tetrahedra: wall-cell dp/dx 2.4x the pressure slope,
  // wall shear 23 % high, first-order pressure drop).
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    const Patch& pa = m.patches()[pi];
    const PatchCondition& bc = *conditions_[pi];
    for (int f = pa.start; f < pa.end(); ++f)
      pb_[f - nif] = bc.fixesPressure() ? bc.facePressure(boundaryFace(f, 0.0), ub_.row(f - nif).transpose(), t)
                                        : s_.p[own[f]];
  }
  gradP_ = (*gradient_)(s_.p, pb_, wallPressure);
  // face pressures (loads, patch means): extrapolated from the cell with the gradient of the
  // interior values (no zero-gradient assumption at the wall)
  const GradField g = extrapolationGradient();
  for (int c : wallFreeCells_) gradP_.row(c) = g.row(c);
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    const Patch& pa = m.patches()[pi];
    const PatchCondition& bc = *conditions_[pi];
    if (bc.fixesPressure() || bc.type() == PatchType::Empty) continue;
    for (int f = pa.start; f < pa.end(); ++f) pb_[f - nif] = s_.p[own[f]] + g.row(own[f]).dot(m.delta(f));
  }
}

GradField FvSolver::extrapolationGradient() const {
  if (settings_.gradient != GradientScheme::LeastSquares) return gradP_;
  const Mesh& m = *mesh_;
  const int nif = m.nInternalFaces();
  Eigen::VectorXd pg(m.nBoundaryFaces());
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    const Patch& pa = m.patches()[pi];
    const bool keep = conditions_[pi]->fixesPressure();
    for (int f = pa.start; f < pa.end(); ++f) pg[f - nif] = keep ? pb_[f - nif] : s_.p[m.owner()[f]];
  }
  return (*gradient_)(s_.p, pg, interiorPressure);
}

std::array<GradField, 3> FvSolver::velocityGradient() const { return gradient_->vector(s_.u, ub_, outletVelocity); }

void FvSolver::setVelocity(const VectorField& u) {
  const Mesh& m = *mesh_;
  FSI_CHECK(u.rows() == m.nCells(), "setVelocity: ", u.rows(), " rows for ", m.nCells(), " cells");
  s_.u = u;
  updateBoundaryVelocity(s_.time);
  s_.phi = velocityFlux(s_.u);
  s_.phiOld = s_.phi;
  s_.rhieChow.setZero(m.nFaces());
  s_.rhieChowOld.setZero(m.nFaces());
  s_.uOld = s_.u;
}

void FvSolver::setTime(double t) {
  s_.time = t;
  updatePressureGradient(s_.time);
}

void FvSolver::setPressure(const Eigen::VectorXd& p) {
  FSI_CHECK(p.size() == mesh_->nCells(), "setPressure: wrong size");
  s_.p = p;
  updatePressureGradient(s_.time);
}

// ---------------------------------------------------------------------------------------------
// Mesh motion

MotionQuality FvSolver::moveBodies(const std::vector<BodyState>& bodies, const RemeshSpec* limits) {
  FSI_CHECK(bodies.size() == settings_.bodies.size(), "fv: ", bodies.size(), " body states for ",
            settings_.bodies.size(), " bodies");
  bool turned = false;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    FSI_CHECK(std::isfinite(bodies[b].angle) && std::isfinite(bodies[b].omega), "fv: body '",
              settings_.bodies[b].name, "' has a non-finite angle or angular velocity");
    turned = turned || bodies[b].angle != s_.bodies[b].angle;
  }
  MotionQuality q;
  if (motion_ && turned) {
    std::vector<double> angles;
    for (const BodyState& b : bodies) angles.push_back(b.angle);
    std::vector<Vec3> points;
    {
      const ScopedTimer timer(timings_.motion);
      points = motion_->points(angles);
    }
    const std::vector<BodyState> before = s_.bodies;
    s_.bodies = bodies; // named in the error of an inverting motion
    try {
      q = movePoints(points, limits);
    } catch (const MotionRejected&) {
      s_.bodies = before;
      throw;
    }
    if (!q.accepted) {
      s_.bodies = before;
      return q;
    }
  }
  s_.bodies = bodies;
  for (std::size_t b = 0; b < bodyWalls_.size(); ++b) bodyWalls_[b]->setOmega(bodies[b].omega);
  return q;
}

MotionQuality FvSolver::movePoints(const std::vector<Vec3>& points, const RemeshSpec* limits) {
  const ScopedTimer timer(timings_.geometry);
  Mesh& m = *mesh_;
  std::vector<double> swept = m.sweptVolumes(points);
  const std::vector<Vec3> old = m.points(); // restored when the motion is refused
  std::vector<double> volumesBefore; // the first motion: every earlier time level had these
  if (!moving()) volumesBefore = m.cellVolumes();
  m.setPoints(points);
  MotionQuality q;
  q.invertedCell = m.findInvertedCell();
  if (limits) {
    q.minVolumeRatio = 1e300;
    int worst = 0;
    for (int c = 0; c < m.nCells(); ++c) {
      const double ratio = m.cellVolumes()[c] / referenceVolumes_[c];
      if (ratio < q.minVolumeRatio) {
        q.minVolumeRatio = ratio;
        worst = c;
      }
    }
    q.worstAt = m.cellCentres()[q.invertedCell >= 0 ? q.invertedCell : worst];
    q.maxNonOrthogonality = m.quality().maxNonOrthogonality;
    q.maxSkewness = m.quality().maxSkewness;
    q.accepted = q.invertedCell < 0 && q.minVolumeRatio >= limits->minVolumeRatio &&
                 q.maxNonOrthogonality <= limits->maxNonOrthogonality && q.maxSkewness <= limits->maxSkewness;
    if (!q.accepted) {
      m.setPoints(old); // the geometry is a function of the points: as it was
      return q;
    }
  } else if (q.invertedCell >= 0) {
    const Vec3 x = m.cellCentres()[q.invertedCell];
    std::string angles;
    for (std::size_t b = 0; b < settings_.bodies.size(); ++b)
      angles += common::concat(b ? ", " : "", settings_.bodies[b].name, " ", s_.bodies[b].angle * rad2deg, " deg");
    m.setPoints(old);
    throw MotionRejected(common::concat("fv: the mesh motion inverts cell ", q.invertedCell, " near (", pointText(x),
                                        ") in step ", s_.steps + 1, " (to t = ", s_.time,
                                        " s + dt) with the bodies at ",
                                        angles.empty() ? std::string("the given points") : angles,
                                        "; the rotation is larger than the mesh can follow without remeshing"));
  }
  if (!moving()) {
    s_.volume = volumesBefore;
    s_.volumeOld = std::move(volumesBefore);
    s_.swept.assign(static_cast<std::size_t>(m.nFaces()), 0.0);
    s_.sweptOld = s_.swept;
  }
  for (std::size_t f = 0; f < swept.size(); ++f) s_.swept[f] += swept[f];
  geometryChanged();
  return q;
}

void FvSolver::geometryChanged() {
  gradient_->update();
  buildPressureMatrix();
  const int setups = pressureSolver_->setups();
  pressureSolver_->matrixChanged();
  if (pressureSolver_->setups() != setups) s_.pressureSetupPoints = std::make_shared<const std::vector<Vec3>>(mesh_->points());
  updatePressureGradient(s_.time);
}

// ---------------------------------------------------------------------------------------------
// Time step

TimeCoefficients FvSolver::timeCoefficients(double dt) const {
  const bool second = settings_.bdf2 && s_.dtOld > 0.0;
  return second ? TimeCoefficients::bdf2(dt, s_.dtOld) : TimeCoefficients::euler(dt);
}

StepReport FvSolver::step(double dt) {
  FSI_CHECK(dt > 0.0, "time step must be positive");
  const ScopedTimer timer(timings_.flow);
  const double t1 = s_.time + dt;
  const TimeCoefficients tc = timeCoefficients(dt);
  Eigen::VectorXd convFlux = beginStep(tc);
  updateBoundaryVelocity(t1);
  // The predictor sees the old pressure, boundary values included; the change of an imposed
  // pressure enters through the boundary value of the correction. (Imposing the new boundary
  // pressure next to the old cell pressures instead makes the predictor's gradient inconsistent in
  // the boundary cells: Womersley pipe at R/6, 80 steps per period, first-harmonic velocity
  // error 2.0 % instead of 0.8 %.) gradP_ and pb_ are those of time() already: every change of
  // p, of the time or of the geometry updates them.
  StepReport rep;
  const bool blended = settings_.convectionUpwindCourant[1] > 0.0 || settings_.rhieChowCarryCourant[1] > 0.0;
  for (int outer = 0; outer < settings_.outerCorrectors; ++outer) {
    if (outer > 0) convFlux = relativeFlux();
    const Eigen::VectorXd courant = blended ? fvc::courantNumbers(*mesh_, convFlux, tc.dt) : Eigen::VectorXd();
    const Eigen::VectorXd momentumDiag = predictMomentum(tc, convFlux, courant, t1, rep);
    correctPressure(tc, courant, momentumDiag, t1, rep);
  }
  endStep(dt, rep);
  return rep;
}

Eigen::VectorXd FvSolver::beginStep(const TimeCoefficients& tc) {
  uOldOld_ = s_.uOld;
  s_.uOld = s_.u;
  if (moving()) { // BDF mesh flux: c0 V^{n+1} + c1 V^n + c2 V^{n-1} = c0 dV^{n+1} - c2 dV^n, face by face
    const Eigen::Map<const Eigen::VectorXd> swept(s_.swept.data(), static_cast<Eigen::Index>(s_.swept.size()));
    const Eigen::Map<const Eigen::VectorXd> sweptOld(s_.sweptOld.data(),
                                                     static_cast<Eigen::Index>(s_.sweptOld.size()));
    meshPhi_ = tc.c0 * swept - tc.c2 * sweptOld;
  }
  const bool extrapolate = tc.secondOrder() && settings_.convectingFlux == ConvectingFlux::Extrapolated;
  Eigen::VectorXd convFlux = extrapolate ? Eigen::VectorXd(2.0 * s_.phi - s_.phiOld) : s_.phi;
  if (meshPhi_.size() > 0) convFlux -= meshPhi_;
  s_.phiOld = s_.phi;
  return convFlux;
}

void FvSolver::removeEmptyComponent(VectorField& u) const {
  if (!emptyNormal_) return;
  const Vec3 en = *emptyNormal_;
  for (int c = 0; c < u.rows(); ++c) u.row(c) -= u.row(c).dot(en.transpose()) * en.transpose();
}

Eigen::VectorXd FvSolver::predictMomentum(const TimeCoefficients& tc, const Eigen::VectorXd& convFlux,
                                          const Eigen::VectorXd& courant, double t1, StepReport& rep) {
  const int n = mesh_->nCells();
  rep.momentum = SolveStatus{};
  const FvMatrix mom = assembleMomentum(tc, convFlux, courant);
  pattern_->fill(mom, momentumValues_);
  const CsrView momentum{n, pressureMatrix_.outerIndexPtr(), pressureMatrix_.innerIndexPtr(),
                         momentumValues_.data()}; // same pattern as the pressure matrix
  for (int k = 0; k < 3; ++k) {
    if (emptyNormal_ && std::abs((*emptyNormal_)[k]) > 1.0 - 1e-12) {
      s_.u.col(k).setZero();
      continue;
    }
    Eigen::Ref<Eigen::VectorXd> x = s_.u.col(k);
    const SolveStatus st =
        solveBiCGStab(momentum, mom.source.col(k), x, settings_.momentumTolerance, settings_.momentumMaxIterations);
    if (!st.converged) rep.converged = false;
    if (st.finalResidual >= rep.momentum.finalResidual) rep.momentum = st;
  }
  removeEmptyComponent(s_.u);
  updateBoundaryVelocity(t1);
  return mom.diag;
}

FvMatrix FvSolver::assembleMomentum(const TimeCoefficients& tc, const Eigen::VectorXd& convFlux,
                                    const Eigen::VectorXd& courant) const {
  const Mesh& mesh = *mesh_;
  const bool mv = moving(); // static mesh: every time level has the current volumes
  FvMatrix m = fvm::ddt(mesh, tc, s_.uOld, uOldOld_, mv ? s_.volume : mesh.cellVolumes(),
                        mv ? s_.volumeOld : mesh.cellVolumes());
  fvm::addDiv(mesh, convFlux, m);
  fvm::addLaplacian(mesh, nu_, m);
  const int nif = mesh.nInternalFaces();
  const bool hasMeshFlux = meshPhi_.size() > 0;
  const bool second = tc.secondOrder(); // the owner's velocity extrapolated in time as the convecting flux is
  for (std::size_t pi = 0; pi < mesh.patches().size(); ++pi) {
    const Patch& pa = mesh.patches()[pi];
    const PatchCondition& bc = *conditions_[pi];
    for (int f = pa.start; f < pa.end(); ++f) {
      const BoundaryFace bf = boundaryFace(f, hasMeshFlux ? meshPhi_[f] : 0.0);
      const Vec3 uP = second ? Vec3(2.0 * s_.u.row(bf.cell).transpose() - uOldOld_.row(bf.cell).transpose())
                             : Vec3(s_.u.row(bf.cell).transpose());
      const MomentumCoefficients mc = bc.momentum(bf, uP, ub_.row(f - nif).transpose(), convFlux[f], nu_);
      m.diag[bf.cell] += mc.diag;
      for (int k = 0; k < 3; ++k) m.source(bf.cell, k) += mc.source[k];
    }
  }
  const auto& vol = mesh.cellVolumes();
  const double rho = settings_.density;
  for (int c = 0; c < mesh.nCells(); ++c)
    for (int k = 0; k < 3; ++k) m.source(c, k) -= vol[c] * gradP_(c, k) / rho;
  const auto [blendFrom, blendTo] = settings_.convectionUpwindCourant;
  const Eigen::VectorXd blend =
      blendTo > 0.0 ? fvc::courantBlendWeights(mesh, courant, blendFrom, blendTo) : Eigen::VectorXd();
  for (int k = 0; k < 3; ++k) { // one component at a time: one gradient field alive
    const GradField gradU = (*gradient_)(s_.u.col(k), ub_.col(k), outletVelocity);
    m.source.col(k) += fvc::convectionCorrection(mesh, convFlux, s_.u.col(k), gradU, settings_.convection,
                                                 blend.size() > 0 ? &blend : nullptr);
    if (settings_.nonOrthCorrectors > 0) {
      const Eigen::VectorXd uk = s_.u.col(k);
      m.source.col(k) += fvc::laplacianCorrection(mesh, nu_, gradU, nonOrthLimit(uk));
    }
  }
  return m;
}

fvc::NonOrthLimit FvSolver::nonOrthLimit(const Eigen::VectorXd& values) const {
  const double psi = settings_.nonOrthLimit;
  if (psi >= 1.0) return {};
  return {&values, psi / (1.0 - psi)};
}

Eigen::VectorXd FvSolver::velocityFlux(const VectorField& u) const {
  // Linear interpolation between the cell centres gives the value where the line between them
  // crosses the face, not at its centre: on tetrahedra the flux of a smooth field then has an O(1)
  // discrete divergence (R |div| / max|u| 0.56 for the Womersley profile at R/4 to R/12), and the
  // projection turns it into a first-order velocity error that grows as the time step shrinks.
  // With the least-squares gradients this correction lets a cell-to-cell velocity mode grow at
  // small steps, where viscosity damps little per step (DFG 3D-1Z on 87k tetrahedra diverges at
  // dt = 0.0125 s); skewness_gradient = "corrected_gauss" (Gradient::correctedGauss) keeps those
  // runs steady. Boundary faces extrapolate with the cell gradients either way.
  const Mesh& m = *mesh_;
  const int nif = m.nInternalFaces();
  const auto& own = m.owner();
  const auto& nei = m.neighbour();
  const auto& w = m.weights();
  const auto& S = m.faceAreas();
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(m.nFaces());
  VectorField uExtrapolated(m.nBoundaryFaces(), 3); // cell value moved along the boundary face
  for (int k = 0; k < 3; ++k) { // one component at a time: its gradient fields only
    const GradField g = (*gradient_)(u.col(k), ub_.col(k), outletVelocity);
    const GradField gCorrected = settings_.skewnessGradient == SkewnessGradient::CorrectedGauss
                                     ? gradient_->correctedGauss(u.col(k), ub_.col(k),
                                                                 gradient_->scheme() == GradientScheme::Gauss ? &g : nullptr)
                                     : GradField();
    const GradField& gs = gCorrected.rows() > 0 ? gCorrected : g;
#pragma omp parallel for schedule(static)
    for (int f = 0; f < nif; ++f) {
      const int a = own[f], b = nei[f];
      const Vec3 skew = m.skewVector(f);
      const double uf = w[f] * (u(a, k) + gs.row(a).dot(skew.transpose())) +
                        (1.0 - w[f]) * (u(b, k) + gs.row(b).dot(skew.transpose()));
      phi[f] += uf * S[f][k];
    }
    for (int f = nif; f < m.nFaces(); ++f) {
      const Vec3 n = S[f].normalized();
      const Vec3 d = m.delta(f);
      const Vec3 along = d - d.dot(n) * n;
      uExtrapolated(f - nif, k) = u(own[f], k) + g.row(own[f]).dot(along.transpose());
    }
  }
  const bool hasMeshFlux = meshPhi_.size() > 0;
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    const Patch& pa = m.patches()[pi];
    const PatchCondition& bc = *conditions_[pi];
    for (int f = pa.start; f < pa.end(); ++f)
      phi[f] = bc.flux(boundaryFace(f, hasMeshFlux ? meshPhi_[f] : 0.0), ub_.row(f - nif).transpose(),
                       uExtrapolated.row(f - nif).transpose());
  }
  return phi;
}

Eigen::VectorXd FvSolver::predictedFlux(const TimeCoefficients& tc, const Eigen::VectorXd& courant,
                                        const Eigen::VectorXd& momentumDiag) const {
  const Mesh& m = *mesh_;
  const int nif = m.nInternalFaces();
  const auto& own = m.owner();
  const auto& nei = m.neighbour();
  const auto& w = m.weights();
  const auto& dca = m.deltaCoeffArea();
  const auto& vol = m.cellVolumes();
  const double tau = 1.0 / tc.c0;
  const double k = tau / settings_.density;
  Eigen::VectorXd phi = velocityFlux(s_.u);
  // The Rhie-Chow part of the old fluxes, phi - velocityFlux(u), carried over as the time
  // derivative carries the velocity, weighted by beta = 1 / (1 + tau a'_P / V) (a'_P: momentum
  // diagonal without the time term). Without it the flux follows the interpolated cell gradient,
  // and with the skewness correction of velocityFlux the pressure update from step to step is
  // unstable at small time steps (Womersley pipe at R/4: growing from about 1000 steps per period on).
  const double c1 = -tau * tc.c1, c2 = -tau * tc.c2;
  Eigen::VectorXd rate(m.nCells());
  for (int c = 0; c < m.nCells(); ++c) rate[c] = std::max(momentumDiag[c] - tc.c0 * vol[c], 0.0) / vol[c];
  const Eigen::VectorXd& p = s_.p;
  const Eigen::VectorXd& e = s_.rhieChow;
  const Eigen::VectorXd& eOld = s_.rhieChowOld;
  // Where the Courant number is high the carried flux can grow from step to step (the coarse
  // sjm27_3d, strong coupling at dt = 0.16 ms): rhie_chow_carry_courant fades it out there.
  const auto [carryFrom, carryTo] = settings_.rhieChowCarryCourant;
  const Eigen::VectorXd carry =
      carryTo > 0.0 ? fvc::courantBlendWeights(m, courant, carryFrom, carryTo) : Eigen::VectorXd();
  const auto carried = [&](int f, double beta) {
    return (carry.size() > 0 ? carry[f] : 1.0) * beta * (c1 * e[f] + c2 * eOld[f]);
  };
#pragma omp parallel for schedule(static)
  for (int f = 0; f < nif; ++f) {
    const int a = own[f], b = nei[f];
    const Vec3 gbar = (w[f] * gradP_.row(a) + (1.0 - w[f]) * gradP_.row(b)).transpose();
    const double beta = 1.0 / (1.0 + tau * (w[f] * rate[a] + (1.0 - w[f]) * rate[b]));
    phi[f] += k * dca[f] * (gbar.dot(m.delta(f)) - (p[b] - p[a])) + carried(f, beta);
  }
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    const Patch& pa = m.patches()[pi];
    if (!conditions_[pi]->fixesPressure()) continue;
    for (int f = pa.start; f < pa.end(); ++f) {
      const int bf = f - nif;
      const int c = own[f];
      const double beta = 1.0 / (1.0 + tau * rate[c]);
      phi[f] += k * dca[f] * (gradP_.row(c).dot(m.delta(f).transpose()) - (pb_[bf] - p[c])) + carried(f, beta);
    }
  }
  return phi;
}

void FvSolver::correctPressure(const TimeCoefficients& tc, const Eigen::VectorXd& courant,
                               const Eigen::VectorXd& momentumDiag, double t1, StepReport& rep) {
  // pressure correction psi = tau p' / rho
  const Mesh& m = *mesh_;
  const int n = m.nCells();
  const int nif = m.nInternalFaces();
  const auto& own = m.owner();
  const auto& nei = m.neighbour();
  const auto& dca = m.deltaCoeffArea();
  const double tau = 1.0 / tc.c0;
  const Eigen::VectorXd phiStar = predictedFlux(tc, courant, momentumDiag);
  const Eigen::VectorXd divStar = fvc::div(m, phiStar);
  Eigen::VectorXd psi = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd psiB = Eigen::VectorXd::Zero(m.nBoundaryFaces());
  Eigen::VectorXd psiFixed = Eigen::VectorXd::Zero(m.nBoundaryFaces()); // imposed increment
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    if (!conditions_[pi]->fixesPressure()) continue;
    const Patch& pa = m.patches()[pi];
    for (int f = pa.start; f < pa.end(); ++f) {
      const double pNew = conditions_[pi]->facePressure(boundaryFace(f, 0.0), ub_.row(f - nif).transpose(), t1);
      psiFixed[f - nif] = tau / settings_.density * (pNew - pb_[f - nif]);
    }
  }
  Eigen::VectorXd kflux = Eigen::VectorXd::Zero(m.nFaces());
  GradField gpsi;
  for (int corr = 0; corr <= settings_.nonOrthCorrectors; ++corr) {
    Eigen::VectorXd rhs = -divStar;
    for (int f = nif; f < m.nFaces(); ++f) rhs[own[f]] += dca[f] * psiFixed[f - nif];
    if (corr > 0) rhs += fvc::nonOrthFlux(m, gpsi, &kflux, nonOrthLimit(psi));
    // with pressure_relative_tolerance the solves before the last corrector are inexact; the
    // last one solves the whole equation from there
    const bool last = corr == settings_.nonOrthCorrectors;
    const SolveStatus st = last || settings_.pressureRelativeTolerance <= 0.0
                               ? pressureSolver_->solve(rhs, psi)
                               : pressureSolver_->solveReduced(rhs, psi, settings_.pressureRelativeTolerance);
    rep.pressure = st;
    if (!st.converged) rep.converged = false;
    for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
      const Patch& pa = m.patches()[pi];
      const bool fixed = conditions_[pi]->fixesPressure();
      for (int f = pa.start; f < pa.end(); ++f) psiB[f - nif] = fixed ? psiFixed[f - nif] : psi[own[f]];
    }
    gpsi = (*gradient_)(psi, psiB, wallPressure);
  }
  s_.phi = phiStar;
  for (int f = 0; f < nif; ++f) s_.phi[f] -= (psi[nei[f]] - psi[own[f]]) * dca[f] + kflux[f];
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    if (!conditions_[pi]->fixesPressure()) continue;
    const Patch& pa = m.patches()[pi];
    for (int f = pa.start; f < pa.end(); ++f) s_.phi[f] += (psi[own[f]] - psiFixed[f - nif]) * dca[f];
  }
  s_.u -= gpsi;
  removeEmptyComponent(s_.u);
  s_.p += (settings_.density / tau) * psi;
  updateBoundaryVelocity(t1);
  updatePressureGradient(t1);
}

void FvSolver::endStep(double dt, StepReport& rep) {
  const Mesh& m = *mesh_;
  const int n = m.nCells();
  const double t1 = s_.time + dt;
  s_.rhieChowOld = s_.rhieChow;
  s_.rhieChow = s_.phi - velocityFlux(s_.u);
  // diagnostics
  const Eigen::VectorXd divPhi = fvc::div(m, s_.phi);
  const Eigen::VectorXd courants = fvc::courantNumbers(m, relativeFlux(), dt);
  for (int c = 0; c < n; ++c) {
    const double v = m.cellVolumes()[c];
    const double courant = courants[c];
    if (std::isnan(courant) ? !std::isnan(rep.courant) : courant > rep.courant) { // the first NaN cell wins
      rep.courant = courant;
      rep.courantAt = m.cellCentres()[c];
    }
    rep.continuityError = std::max(rep.continuityError, std::abs(divPhi[c]) * dt / v);
  }
  if (!rep.converged)
    common::logWarning("fv: linear solve not converged at t = ", t1, " (momentum residual ",
                       rep.momentum.finalResidual, ", pressure residual ", rep.pressure.finalResidual, ")");
  if (!(s_.u.allFinite() && s_.p.allFinite())) {
    const std::string advice =
        rep.courant > 1.0 || !std::isfinite(rep.courant)
            ? common::concat("the largest Courant number is ", rep.courant, " (cell at ", pointText(rep.courantAt),
                             " m): reduce the time step (dt = ", dt, " s)")
            : common::concat("the Courant number is ", rep.courant, ", so the time step is not the cause: check dt = ",
                             dt, " s, density = ", settings_.density, " kg/m^3, viscosity = ", settings_.viscosity,
                             " Pa s and the boundary values against the flow's scales");
    FSI_CHECK(false, "fv: the solution became non-finite in step ", s_.steps + 1, " (t = ", t1,
              " s; last residuals: momentum ", rep.momentum.finalResidual, ", pressure ", rep.pressure.finalResidual,
              "); ", advice);
  }
  if (moving()) { // the time levels move on
    s_.volumeOld = s_.volume;
    s_.volume = m.cellVolumes();
    s_.sweptOld = s_.swept;
    std::fill(s_.swept.begin(), s_.swept.end(), 0.0);
  }
  bool stateful = false; // the patches' outflows, to conditions with a state
  for (std::size_t pi = 0; pi < conditions_.size(); ++pi) {
    if (!conditions_[pi]->fixesPressure()) continue;
    double outflow = 0.0;
    for (int f = m.patches()[pi].start; f < m.patches()[pi].end(); ++f) outflow += s_.phi[f];
    conditions_[pi]->endStep(outflow, t1, dt);
    stateful = stateful || !conditions_[pi]->state().empty();
  }
  s_.time = t1;
  s_.dtOld = dt;
  ++s_.steps;
  rep.time = t1;
  if (stateful) updatePressureGradient(t1); // their pressure at t1 moved on with their state
}

// ---------------------------------------------------------------------------------------------
// Repeating a window

FvSolver::State FvSolver::saveState() const {
  State s = s_;
  s.patchStates = patchStates();
  if (motion_ || moving()) s.points = mesh_->points();
  s.pressureSolver = pressureSolver_->snapshot();
  return s;
}

void FvSolver::restoreState(const State& state) {
  const bool otherMesh = state.mesh != mesh_;
  const bool geometry = !state.points.empty();
  s_ = state;
  s_.points.clear();
  s_.pressureSolver = {};
  if (otherMesh) { // back across a mesh replacement: set the mesh up as it was made, then move it
    mesh_ = state.mesh;
    mesh_->setPoints(*state.reference);
    setUpMesh(state.motion, false);
    s_ = state;
    s_.points.clear();
    s_.pressureSolver = {};
    s_.motion = motion_; // the one set up here when the state had none
  }
  for (std::size_t b = 0; b < bodyWalls_.size(); ++b) bodyWalls_[b]->setOmega(s_.bodies[b].omega);
  setPatchStates(state.patchStates);
  s_.patchStates.clear();
  if (geometry) {
    mesh_->setPoints(state.points);
    gradient_->update();
    buildPressureMatrix();
  }
  meshPhi_.resize(0); // recomputed by the next step from the restored swept volumes
  if (geometry || otherMesh) pressureSolver_->restore(state.pressureSolver);
  updateBoundaryVelocity(s_.time);
  updatePressureGradient(s_.time);
}

void FvSolver::restoreCheckpoint(const State& state) {
  restoreState(state);
  if (!motion_ && !moving()) return; // a static mesh: the factor set up on it is the run's
  // the factor or hierarchy in use was set up at pressureSetupPoints; the present points follow
  const std::vector<Vec3> present = mesh_->points();
  const auto& setupPoints = s_.pressureSetupPoints ? *s_.pressureSetupPoints : *s_.reference;
  if (setupPoints != present) {
    mesh_->setPoints(setupPoints);
    buildPressureMatrix();
  }
  pressureSolver_->setMatrix(pressureMatrix_);
  if (setupPoints != present) {
    mesh_->setPoints(present);
    buildPressureMatrix();
  }
  PressureSolver::Snapshot snapshot = pressureSolver_->snapshot();
  snapshot.stale = state.pressureSolver.stale;
  snapshot.baseline = state.pressureSolver.baseline;
  snapshot.last = state.pressureSolver.last;
  pressureSolver_->restore(snapshot);
  if (!s_.pressureSetupPoints) s_.pressureSetupPoints = s_.reference;
}

// ---------------------------------------------------------------------------------------------
// Mesh replacement

RemeshReport FvSolver::replaceMesh(std::unique_ptr<Mesh> mesh, const MeshFields& fields, double dt,
                                   const std::vector<double>& meshAngles) {
  FSI_CHECK(fields.u.rows() == mesh->nCells() && fields.p.size() == mesh->nCells(), "fv: transferred fields of ",
            fields.u.rows(), " cells for a mesh of ", mesh->nCells());
  assert(meshAngles.empty() || meshAngles.size() == s_.bodies.size());
  const ScopedTimer timer(timings_.geometry);
  mesh_ = std::move(mesh);
  for (std::size_t b = 0; b < s_.bodies.size(); ++b)
    s_.meshAngles[b] = meshAngles.empty() ? s_.bodies[b].angle : meshAngles[b];
  setUpMesh();
  const Mesh& m = *mesh_;
  const int nif = m.nInternalFaces();
  s_.u = fields.u;
  s_.p = fields.p;
  updateBoundaryVelocity(s_.time);
  // projection: phi = F(u) - flux(psi) with div phi = 0, u -= grad psi. The walls carry the flux
  // of their velocity: the mesh flux a moving wall will have once the new mesh moves (a just-made
  // mesh has none yet, and a zero wall flux would take the body's normal velocity out of the flow)
  Eigen::VectorXd phi = velocityFlux(s_.u);
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    if (!conditions_[pi]->fixesVelocity()) continue;
    const Patch& pa = m.patches()[pi];
    for (int f = pa.start; f < pa.end(); ++f) phi[f] = ub_.row(f - nif).dot(m.faceAreas()[f].transpose());
  }
  const Eigen::VectorXd div = fvc::div(m, phi);
  RemeshReport rep;
  for (int c = 0; c < m.nCells(); ++c)
    rep.divergenceBefore = std::max(rep.divergenceBefore, std::abs(div[c]) * dt / m.cellVolumes()[c]);
  Eigen::VectorXd psi = Eigen::VectorXd::Zero(m.nCells());
  rep.projection = pressureSolver_->solve(-div, psi, projectionTolerance);
  const auto& own = m.owner();
  const auto& nei = m.neighbour();
  const auto& dca = m.deltaCoeffArea();
  for (int f = 0; f < nif; ++f) phi[f] -= (psi[nei[f]] - psi[own[f]]) * dca[f];
  Eigen::VectorXd psiB(m.nBoundaryFaces());
  for (std::size_t pi = 0; pi < m.patches().size(); ++pi) {
    const Patch& pa = m.patches()[pi];
    const bool fixed = conditions_[pi]->fixesPressure();
    for (int f = pa.start; f < pa.end(); ++f) {
      if (fixed) phi[f] += psi[own[f]] * dca[f];
      psiB[f - nif] = fixed ? 0.0 : psi[own[f]];
    }
  }
  s_.u -= (*gradient_)(psi, psiB, wallPressure);
  removeEmptyComponent(s_.u);
  const Eigen::VectorXd divAfter = fvc::div(m, phi);
  for (int c = 0; c < m.nCells(); ++c)
    rep.divergenceAfter = std::max(rep.divergenceAfter, std::abs(divAfter[c]) * dt / m.cellVolumes()[c]);
  s_.phi = phi;
  s_.phiOld = phi;
  s_.uOld = s_.u;
  updateBoundaryVelocity(s_.time);
  s_.rhieChow = s_.phi - velocityFlux(s_.u);
  s_.rhieChowOld = s_.rhieChow;
  s_.dtOld = 0.0; // the next step is first order
  updatePressureGradient(s_.time);
  return rep;
}

} // namespace fsi::fluid::fv
