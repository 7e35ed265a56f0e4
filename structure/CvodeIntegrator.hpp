#pragma once
/// \file CvodeIntegrator.hpp
/// Integration of hinged bodies with SUNDIALS CVODE (BDF or Adams) and root finding for stop contacts.

#include "structure/TimeIntegrator.hpp"

#include <memory>

namespace fsi::structure {

/// Linear multistep method used by CVODE.
enum class CvodeMethod { Bdf, Adams };

/// Settings of CvodeIntegrator.
struct CvodeOptions {
  CvodeMethod method = CvodeMethod::Bdf; ///< BDF (stiff, orders 1–5) or Adams–Moulton (orders 1–12)
  double relTol = 1e-8;                  ///< relative tolerance [-] on the angle travelled and on ω
  double absTol = 1e-10;                 ///< absolute tolerance on the angle travelled [rad] and on ω [rad/s]
  long maxSteps = 100000;                ///< most internal steps between two stop events or step ends
};

/// Integrates the first-order system (θ' = ω, ω' = α(t, θ, ω)) of all free bodies with CVODE
/// (Newton iteration, dense linear solver, analytic Jacobian). The unknowns are the angles
/// travelled since the start of the CVODE segment (step start or last stop event) and the angular
/// velocities, so the tolerances bound the motion itself rather than the angle from the orifice
/// plane, whose origin is arbitrary. Root functions θ − θ_closed and
/// θ_open − θ locate the instant a body reaches a stop inside the step; the stop law is applied
/// there and CVODE is reinitialised. Held bodies are frozen and released at the analytic instant
/// the moment reverses (a stop time for CVODE). CVODE is reinitialised from x at the start of
/// every step, so repeating a step from the same state is bit-identical.
class CvodeIntegrator final : public TimeIntegrator {
public:
  /// Creates the integrator; throws fsi::Error on tolerances that are not > 0 or maxSteps < 1.
  explicit CvodeIntegrator(const CvodeOptions& options = {});
  /// Frees the CVODE memory.
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// The settings in use.
  const CvodeOptions& options() const;

  /// Borrows the system and allocates CVODE for its bodies (see TimeIntegrator::init()).
  void init(HingeSystem& system) override;
  /// Integrates from t to t + dt [s] through the stop events (see TimeIntegrator::step()).
  void step(std::vector<BodyState>& x, double& t, double dt) override;
  /// "cvode(bdf|adams, rtol=…, atol=…)".
  std::string name() const override;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace fsi::structure
