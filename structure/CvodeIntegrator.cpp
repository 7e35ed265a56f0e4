#include "structure/CvodeIntegrator.hpp"

#include "common/Error.hpp"
#include "structure/HingeSystem.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>

namespace fsi::structure {

namespace {

/// Most stop events within a single step before the step is refused.
constexpr int maxEventsPerStep = 10000;

} // namespace

/// CVODE memory and the per-body modes (held or free) seen by the right-hand side.
struct CvodeIntegrator::Impl {
  CvodeOptions options;
  HingeSystem* system = nullptr;
  std::vector<StopSide> held;   // stop each body is held at during the current CVODE segment
  std::vector<double> origin;   // angle of each body at the start of the segment [rad]
  std::string lastError;

  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* cvode = nullptr;

  ~Impl() { release(); }

  void release() {
    if (cvode) CVodeFree(&cvode);
    if (solver) SUNLinSolFree(solver);
    if (matrix) SUNMatDestroy(matrix);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
    cvode = nullptr;
    solver = nullptr;
    matrix = nullptr;
    y = nullptr;
    context = nullptr;
  }

  void check(int flag, const char* what) const {
    FSI_CHECK(flag >= 0, "CVODE ", what, " failed (flag ", flag, ")", lastError.empty() ? "" : ": ", lastError);
  }

  static int rhs(sunrealtype t, N_Vector yv, N_Vector ydot, void* data) {
    const auto& self = *static_cast<Impl*>(data);
    const sunrealtype* in = N_VGetArrayPointer(yv);
    sunrealtype* out = N_VGetArrayPointer(ydot);
    for (std::size_t i = 0; i < self.held.size(); ++i) {
      if (self.held[i] != StopSide::None) {
        out[2 * i] = 0.0;
        out[2 * i + 1] = 0.0;
      } else {
        out[2 * i] = in[2 * i + 1];
        out[2 * i + 1] = self.system->acceleration(i, t, self.origin[i] + in[2 * i], in[2 * i + 1]);
      }
    }
    return 0;
  }

  static int jacobian(sunrealtype, N_Vector, N_Vector, SUNMatrix jac, void* data, N_Vector, N_Vector, N_Vector) {
    const auto& self = *static_cast<Impl*>(data);
    SUNMatZero(jac);
    for (std::size_t i = 0; i < self.held.size(); ++i) {
      if (self.held[i] != StopSide::None) continue;
      const HingeBody& b = self.system->body(i);
      const auto r = static_cast<sunindextype>(2 * i);
      SM_ELEMENT_D(jac, r, r + 1) = 1.0;
      SM_ELEMENT_D(jac, r + 1, r) = -b.spring / b.inertia;
      SM_ELEMENT_D(jac, r + 1, r + 1) = -b.damping / b.inertia;
    }
    return 0;
  }

  /// Two roots per body, both crossing from positive to negative: θ − θ_closed and θ_open − θ
  /// (constant 1 for a held body).
  static int roots(sunrealtype, N_Vector yv, sunrealtype* g, void* data) {
    const auto& self = *static_cast<Impl*>(data);
    const sunrealtype* in = N_VGetArrayPointer(yv);
    for (std::size_t i = 0; i < self.held.size(); ++i) {
      if (self.held[i] != StopSide::None) {
        g[2 * i] = 1.0;
        g[2 * i + 1] = 1.0;
      } else {
        const HingeBody& b = self.system->body(i);
        g[2 * i] = (self.origin[i] - b.closedAngle) + in[2 * i];
        g[2 * i + 1] = (b.openAngle - self.origin[i]) - in[2 * i];
      }
    }
    return 0;
  }

  static void errorHandler(int, const char* module, const char* function, char* msg, void* data) {
    static_cast<Impl*>(data)->lastError = common::concat(module, "/", function, ": ", msg);
  }

  /// CVODE cannot see a root of a function that starts at zero and turns negative at once, so a
  /// free body lying exactly on a stop that does not clearly leave it is put on the stop here:
  /// when its velocity points into the stop, or the net moment does not push it away and it
  /// would be back on the stop within a negligible time (zero velocity, or 2|ω|/|α| below
  /// max(1e-9 h, 1000 ε t)). Impact law applied at t with the returning velocity.
  BodyState settleAtStop(std::size_t i, const BodyState& s, double t, double h) const {
    HingeSystem& sys = *system;
    for (StopSide side : {StopSide::Closed, StopSide::Open}) {
      if (s.theta != sys.stopAngle(i, side)) continue;
      const double away = side == StopSide::Closed ? 1.0 : -1.0;
      const double w = away * s.omega; // > 0: leaving the stop
      if (w < 0.0) return sys.impact(i, side, t, s.omega);
      if (sys.pushedAway(i, side, t)) return s;
      const double a = std::abs(sys.acceleration(i, t, s.theta, s.omega));
      const double negligible =
          std::max(1e-9 * h, 1e3 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t), h));
      if (w == 0.0 || 2.0 * w <= a * negligible) return sys.impact(i, side, t, -s.omega);
    }
    return s;
  }

  void create() {
    release();
    const std::size_t n = system->size();
    const auto size = static_cast<sunindextype>(2 * n);
    check(SUNContext_Create(nullptr, &context), "context creation");
    y = N_VNew_Serial(size, context);
    FSI_CHECK(y != nullptr, "CVODE: cannot allocate the state vector");
    N_VConst(0.0, y);
    cvode = CVodeCreate(options.method == CvodeMethod::Bdf ? CV_BDF : CV_ADAMS, context);
    FSI_CHECK(cvode != nullptr, "CVODE: cannot create the integrator");
    check(CVodeSetErrHandlerFn(cvode, &Impl::errorHandler, this), "error handler");
    check(CVodeInit(cvode, &Impl::rhs, 0.0, y), "initialisation");
    check(CVodeSetUserData(cvode, this), "user data");
    check(CVodeSStolerances(cvode, options.relTol, options.absTol), "tolerances");
    check(CVodeSetMaxNumSteps(cvode, options.maxSteps), "step limit");
    matrix = SUNDenseMatrix(size, size, context);
    FSI_CHECK(matrix != nullptr, "CVODE: cannot allocate the Jacobian");
    solver = SUNLinSol_Dense(y, matrix, context);
    FSI_CHECK(solver != nullptr, "CVODE: cannot create the dense linear solver");
    check(CVodeSetLinearSolver(cvode, solver, matrix), "linear solver");
    check(CVodeSetJacFn(cvode, &Impl::jacobian), "Jacobian");
    check(CVodeRootInit(cvode, static_cast<int>(2 * n), &Impl::roots), "root finding");
    std::vector<int> direction(2 * n, -1);
    check(CVodeSetRootDirection(cvode, direction.data()), "root direction");
    check(CVodeSetNoInactiveRootWarn(cvode), "root warning");
    held.assign(n, StopSide::None);
    origin.assign(n, 0.0);
  }
};

CvodeIntegrator::CvodeIntegrator(const CvodeOptions& options) : impl_(std::make_unique<Impl>()) {
  FSI_CHECK(std::isfinite(options.relTol) && options.relTol > 0.0, "CVODE rtol = ", options.relTol, " must be > 0");
  FSI_CHECK(std::isfinite(options.absTol) && options.absTol > 0.0, "CVODE atol = ", options.absTol, " must be > 0");
  FSI_CHECK(options.maxSteps >= 1, "CVODE maximum number of steps = ", options.maxSteps, " must be >= 1");
  impl_->options = options;
}

CvodeIntegrator::~CvodeIntegrator() = default;

const CvodeOptions& CvodeIntegrator::options() const { return impl_->options; }

std::string CvodeIntegrator::name() const {
  const auto& o = impl_->options;
  return common::concat("cvode(", o.method == CvodeMethod::Bdf ? "bdf" : "adams", ", rtol=", o.relTol,
                        ", atol=", o.absTol, ")");
}

void CvodeIntegrator::init(HingeSystem& system) {
  impl_->system = &system;
  impl_->create();
}

void CvodeIntegrator::step(std::vector<BodyState>& x, double& t, double dt) {
  Impl& m = *impl_;
  FSI_CHECK(m.system != nullptr, "CvodeIntegrator::step() before init()");
  HingeSystem& sys = *m.system;
  const std::size_t n = sys.size();
  FSI_CHECK(x.size() == n, "expected the states of ", n, " bodies, got ", x.size());
  FSI_CHECK(std::isfinite(dt) && dt > 0.0, "the time step must be > 0, got ", dt, " s");
  constexpr double never = std::numeric_limits<double>::infinity();
  const double tEnd = t + dt;
  double tc = t;
  std::vector<BodyState> s = x;
  std::vector<double> releaseAt(n, never);
  std::vector<int> found(2 * n, 0);
  sunrealtype* y = N_VGetArrayPointer(m.y);

  for (int events = 0;; ++events) {
    FSI_CHECK(events < maxEventsPerStep, "more than ", maxEventsPerStep, " stop events within one step from t = ", t,
              " s");
    for (std::size_t i = 0; i < n; ++i)
      if (s[i].stop == StopSide::None) s[i] = m.settleAtStop(i, s[i], tc, tEnd - tc);
    // Next release of a held body: CVODE stops there.
    double target = tEnd;
    bool anyFree = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (s[i].stop == StopSide::None) {
        anyFree = true;
        releaseAt[i] = never;
      } else {
        releaseAt[i] = sys.releaseTime(i, s[i].stop, tc, tEnd);
        target = std::min(target, releaseAt[i]);
      }
    }
    if (anyFree && target > tc) {
      for (std::size_t i = 0; i < n; ++i) {
        m.held[i] = s[i].stop;
        m.origin[i] = s[i].theta;
        y[2 * i] = 0.0;
        y[2 * i + 1] = s[i].stop == StopSide::None ? s[i].omega : 0.0;
      }
      m.lastError.clear();
      m.check(CVodeReInit(m.cvode, tc, m.y), "reinitialisation");
      m.check(CVodeSetStopTime(m.cvode, target), "stop time");
      sunrealtype tret = tc;
      const int flag = CVode(m.cvode, target, m.y, &tret, CV_NORMAL);
      FSI_CHECK(flag >= 0, "CVODE failed between t = ", tc, " s and t = ", target, " s (flag ", flag, ")",
                m.lastError.empty() ? "" : ": ", m.lastError);
      for (std::size_t i = 0; i < n; ++i) {
        if (s[i].stop != StopSide::None) continue;
        const HingeBody& b = sys.body(i);
        s[i].theta = std::clamp(m.origin[i] + static_cast<double>(y[2 * i]), b.closedAngle, b.openAngle);
        s[i].omega = y[2 * i + 1];
      }
      if (flag == CV_ROOT_RETURN) {
        tc = std::min(static_cast<double>(tret), target);
        m.check(CVodeGetRootInfo(m.cvode, found.data()), "root information");
        for (std::size_t i = 0; i < n; ++i) {
          if (s[i].stop != StopSide::None) continue;
          if (found[2 * i] != 0) s[i] = sys.impact(i, StopSide::Closed, tc, s[i].omega);
          else if (found[2 * i + 1] != 0) s[i] = sys.impact(i, StopSide::Open, tc, s[i].omega);
        }
      } else {
        tc = target;
      }
    } else {
      tc = target;
    }
    if (!(tc < tEnd)) break;
    // Releases at tc (a body released at the very end of the step leaves in the next one).
    for (std::size_t i = 0; i < n; ++i)
      if (s[i].stop != StopSide::None && releaseAt[i] <= tc && sys.pushedAway(i, s[i].stop, tc))
        s[i] = sys.release(i, s[i].stop, tc);
  }

  for (std::size_t i = 0; i < n; ++i) {
    if (s[i].stop != StopSide::None) {
      s[i].theta = sys.stopAngle(i, s[i].stop);
      s[i].omega = 0.0;
      s[i].alpha = 0.0;
    } else {
      s[i].alpha = sys.acceleration(i, tEnd, s[i].theta, s[i].omega);
    }
  }
  x = std::move(s);
  t = tEnd;
}

} // namespace fsi::structure
