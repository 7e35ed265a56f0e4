#pragma once
/// \file LinearSolver.hpp
/// Linear solvers: BiCGSTAB for momentum; CHOLMOD, incomplete-Cholesky CG or AMG-preconditioned CG
/// for pressure.

#include "fluid/fv/FvMatrix.hpp"

#include <memory>
#include <string>

namespace fsi::fluid::fv {

/// Outcome of one linear solve; non-convergence is reported here, never thrown.
struct SolveStatus {
  bool converged = true;        ///< reached the tolerance
  int iterations = 0;           ///< iterations used (0 for a direct solve)
  double initialResidual = 0.0; ///< |b - A x0| / |b|
  double finalResidual = 0.0;   ///< |b - A x| / |b|
};

/// Solves A x = b by BiCGSTAB with a Jacobi preconditioner; x holds the initial guess on entry.
SolveStatus solveBiCGStab(const CsrView& a, const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x,
                          double tolerance, int maxIterations);

class AmgPreconditioner;
struct CholmodFactor;

/// Solver of a symmetric positive definite system whose matrix changes little (pressure).
class PressureSolver {
public:
  /// Method of the solve.
  enum class Kind { Cholmod, Pcg, Amg };
  /// Creates a solver of the given kind; `tolerance` and `maxIterations` apply to the iterative
  /// solves (PCG, AMG-CG, and CHOLMOD with an earlier factor); without `reuse` every change of
  /// the matrix factorises or builds anew.
  PressureSolver(Kind kind, double tolerance, int maxIterations, bool reuse = true);
  ~PressureSolver();
  PressureSolver(const PressureSolver&) = delete;
  PressureSolver& operator=(const PressureSolver&) = delete;

  /// Sets (and factorises or preconditions) the SPD matrix. The matrix is borrowed: it must stay
  /// alive until the next setMatrix, and matrixChanged() must follow any change of its values.
  void setMatrix(const SparseMatrixRM& a);
  /// The values of the matrix changed, its pattern did not (a moved mesh). The factor or AMG
  /// hierarchy of an earlier matrix is kept as the preconditioner of CG on the new one (AMG:
  /// with the finest level's smoother refreshed) until a solve needs more iterations than it
  /// did after the set-up by more than `cholmodStaleIterations` (CHOLMOD) or `amgRebuildGrowth`
  /// (AMG); then the next change factorises or builds anew. Incomplete Cholesky is recomputed.
  void matrixChanged();
  /// Solves for x (initial guess on entry for the iterative methods).
  SolveStatus solve(const Eigen::VectorXd& b, Eigen::VectorXd& x);
  /// Solves for x to the relative `tolerance` instead of the solver's; the solve does not count
  /// toward the reuse decisions (a one-off solve, e.g. a projection).
  SolveStatus solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance);
  /// Solves for x until the residual has fallen to `fraction` of its initial value (or to the
  /// solver's tolerance, if that comes first): an inexact solve whose error a later solve
  /// removes (OpenFOAM's relTol). It does not count toward the reuse decisions.
  SolveStatus solveReduced(const Eigen::VectorXd& b, Eigen::VectorXd& x, double fraction);
  /// The method in use.
  Kind kind() const { return kind_; }
  /// Bytes held by the factor or preconditioner (approximate).
  std::size_t memoryBytes() const;
  /// Number of factorisations (CHOLMOD) or hierarchies (AMG) set up so far.
  int setups() const { return setups_; }

  /// What later solves depend on besides the matrix: the factor or hierarchy in use and the
  /// reuse counters (for repeating a window bit for bit).
  struct Snapshot {
    std::shared_ptr<CholmodFactor> factor;  ///< CHOLMOD factor (of this or an earlier matrix)
    std::shared_ptr<AmgPreconditioner> amg; ///< AMG hierarchy (of this or an earlier matrix)
    bool stale = false;                     ///< set up for an earlier matrix
    int baseline = -1;                      ///< CG iterations of the first AMG solve after its set-up
    int last = 0;                           ///< iterations of the last solve
  };
  /// The current snapshot.
  Snapshot snapshot() const;
  /// Returns to a snapshot after the matrix values were restored to those it was taken with.
  void restore(const Snapshot& s);

  /// CG iterations with an earlier CHOLMOD factor beyond which the next change factorises anew.
  static constexpr int cholmodStaleIterations = 8;
  /// Extra CG iterations over the baseline beyond which the next change builds a new AMG hierarchy.
  static constexpr int amgRebuildGrowth = 3;

private:
  void setUp();
  SolveStatus solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance, bool counted, double fraction = 0.0);
  struct Impl;
  Kind kind_;
  double tolerance_;
  int maxIterations_;
  bool reuse_;
  int setups_ = 0;
  std::unique_ptr<Impl> impl_;
};

} // namespace fsi::fluid::fv
