#pragma once
/// \file TimeIntegrator.hpp
/// Interface of a time integrator of a HingeSystem (the shape of MFEM's ODESolver: init, then step).

#include "structure/StructureModel.hpp"

#include <string>
#include <vector>

namespace fsi::structure {

class HingeSystem;

/// Advances the states of all bodies of a HingeSystem, locating every impact on a stop and every
/// release from a stop inside the step and applying the system's stop law there.
class TimeIntegrator {
public:
  virtual ~TimeIntegrator() = default;

  /// Associates the integrator with `system`, which it borrows: the system must outlive it and
  /// keep its number of bodies. Its window moments may change between steps.
  virtual void init(HingeSystem& system) = 0;

  /// Advances from t to t + dt [s]; [t, t + dt] must lie within the system's current window.
  /// - x: in, the state of every body at t (alpha: the acceleration there, used by the methods that
  ///   carry it, such as generalized-alpha; the others recompute it from the equation of motion);
  ///   out, the state at t + dt, alpha being the acceleration there (0 when held).
  /// - t: in, the start time; out, t + dt.
  /// - dt: the step [s], > 0, taken in full.
  /// Impacts and releases inside the step are recorded in the system (HingeSystem::takeEvents()).
  /// The result depends only on (x, t, dt) and the system's window, so a repeated step is
  /// bit-identical. Throws fsi::Error when the integration fails.
  virtual void step(std::vector<BodyState>& x, double& t, double dt) = 0;

  /// Short name of the method, for logs (e.g. "newmark(beta=0.25, gamma=0.5)").
  virtual std::string name() const = 0;
};

} // namespace fsi::structure
