#pragma once
/// \file FvSettings.hpp
/// Every setting of the finite-volume fluid model, and its reading from the `[fluid]` section.

#include "fluid/fv/motion/BodyMotion.hpp"
#include "fluid/fv/patch/PatchSpec.hpp"

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fsi::common {
class Config;
}

namespace fsi::fluid::fv {

/// Convection discretisation.
enum class ConvectionScheme {
  Upwind,             ///< first-order upwind
  LinearUpwind,       ///< second-order upwind-biased extrapolation (OpenFOAM linearUpwind)
  LimitedLinearUpwind ///< linear upwind with the face value bounded by its two cell values
};

/// Face flux that convects the momentum of a step's first outer corrector.
enum class ConvectingFlux {
  Extrapolated, ///< 2 phi^n - phi^{n-1} with BDF2 (second order), phi^n with implicit Euler
  Old           ///< phi^n (first order in time with BDF2)
};

/// Cell-gradient reconstruction.
enum class GradientScheme { LeastSquares, Gauss };

/// Gradient that moves a face velocity from where the line between the cell centres crosses the
/// face to the face centre (skewness correction of the flux).
enum class SkewnessGradient {
  Cell,          ///< the cell gradients of the gradient scheme
  CorrectedGauss ///< Gauss, its face values corrected once for skewness (Gradient::correctedGauss)
};

/// A named sampling point.
struct ProbeSpec {
  std::string name; ///< probe name (column prefix)
  Vec3 point;       ///< location [m]
};

/// Pressure difference across a body near a point of its surface
/// (`[fluid.bodies.<body>.pressure_difference.<name>]`): the mean pressure on the body's outer
/// surface minus that on its inner surface, over the faces near the point.
struct PressureDifferenceSpec {
  std::string body;   ///< body name
  std::string name;   ///< name (column `<body>_<name>_dp` of pressure_difference.csv)
  Vec3 point = Vec3::Zero();       ///< a point of the body at its mesh angle, such as the mid-point of an edge [m]
  Vec3 outerNormal = Vec3::UnitX(); ///< unit normal of the outer surface there at the mesh angle, pointing into the fluid
  double radius = 0.0;    ///< faces whose centre lies within this distance of the point along the surface [m]
  double meshAngle = 0.0; ///< the body's angle the point and normal are given at (its `mesh_angle_deg`) [rad]
};

/// When and how the mesh is made anew (`[fluid.remesh]`).
struct RemeshSpec {
  bool enabled = false;              ///< remake the mesh from its geometry script at the bodies' angles
  double maxNonOrthogonality = 75.0; ///< limit on the mesh after the next motion [deg]
  double maxSkewness = 6.0;          ///< limit [-]
  double minVolumeRatio = 0.1;       ///< limit on the smallest cell volume / its volume as made [-]
};

/// Numerical and physical settings of the solver.
struct FvSettings {
  double density = 1060.0;                 ///< fluid density [kg/m^3]
  double viscosity = 3.5e-3;               ///< dynamic viscosity [Pa s]
  std::map<std::string, PatchSpec> patches; ///< condition of every mesh patch, by name
  std::vector<BodySpec> bodies;            ///< hinged rigid bodies: their wall patches turn with them
  MotionSpec motion;                       ///< how the mesh follows the bodies
  ConvectionScheme convection = ConvectionScheme::LimitedLinearUpwind; ///< convection scheme
  /// Courant numbers between which the convection correction fades to upwind (both 0: never)
  std::array<double, 2> convectionUpwindCourant{0.0, 0.0};
  /// Courant numbers between which the carried-over Rhie-Chow flux fades out (both 0: never)
  std::array<double, 2> rhieChowCarryCourant{0.0, 0.0};
  ConvectingFlux convectingFlux = ConvectingFlux::Extrapolated; ///< flux of the first outer corrector
  GradientScheme gradient = GradientScheme::LeastSquares; ///< gradient scheme
  SkewnessGradient skewnessGradient = SkewnessGradient::Cell; ///< gradient of the flux's skewness correction
  bool bdf2 = true;                        ///< BDF2 in time (false: implicit Euler)
  int outerCorrectors = 1;                 ///< momentum/pressure outer iterations per step
  int nonOrthCorrectors = 1;               ///< extra pressure solves for the non-orthogonal correction
  double nonOrthLimit = 1.0;               ///< psi of the limited non-orthogonal correction (1: not limited, 0: none)
  double momentumTolerance = 1e-8;         ///< BiCGSTAB relative tolerance
  int momentumMaxIterations = 200;         ///< BiCGSTAB iteration limit
  std::string pressureSolver = "auto";     ///< "cholmod", "pcg", "amg" or "auto" (cholmod up to cholmodMaxCells, else amg)
  int cholmodMaxCells = 150000;            ///< auto: largest mesh factorised directly
  double pressureTolerance = 1e-8;         ///< PCG relative tolerance
  double pressureRelativeTolerance = 0.0;  ///< pressure solves before the last non-orthogonal corrector stop at this fraction of their initial residual (0: at pressureTolerance)
  bool pressureReuse = true;               ///< moving mesh: keep the factor or AMG hierarchy of an earlier matrix while it pays
  int pressureMaxIterations = 1000;        ///< PCG iteration limit
  Vec3 initialVelocity = Vec3::Zero();     ///< initial velocity [m/s]
  double initialPressure = 0.0;            ///< initial pressure [Pa]
};

/// Output and monitoring settings of the model.
struct FvOutputSettings {
  std::filesystem::path mesh;              ///< mesh file (.msh 2.2 or 4.1, .fsimesh, or a .geo script)
  std::map<std::string, double> meshParameters; ///< numbers of a .geo script (`[fluid.mesh_parameters]`)
  RemeshSpec remesh;                       ///< remeshing
  std::vector<ProbeSpec> probes;           ///< sampling points
  std::vector<std::string> forcePatches;   ///< patches in forces.csv (default: every wall)
  Vec3 momentPoint = Vec3::Zero();         ///< reference point of the moment vectors in forces.csv [m]
  std::string flowRatePatch;               ///< patch whose inflow is FluidResult::flowRate ("" = none)
  std::string upstreamPatch;               ///< pressure drop = mean p(upstream) - mean p(downstream)
  std::string downstreamPatch;             ///< see upstreamPatch
  int vtkInterval = 0;                     ///< steps between VTK files (0: only the last)
  std::vector<double> vtkAngles;           ///< a VTK file when a body passes one of these angles [rad]
  std::vector<PressureDifferenceSpec> pressureDifferences; ///< rows of pressure_difference.csv
  int forcesInterval = 1;                  ///< steps between rows of forces.csv/probes.csv
};

/// Reads and checks every `[fluid]` key of model "fv" (file paths resolved against the case).
/// Throws fsi::Error naming the key on any invalid or missing value.
void readFvSettings(const common::Config& config, FvSettings& settings, FvOutputSettings& output);

/// The `[fluid]` keys of how model "fv" solves, not of what it solves: schemes, correctors,
/// tolerances, linear solvers and the remesh limits. A resumed run may change them.
std::vector<std::string> numericsKeys();

/// Checks the settings against a mesh: every mesh patch has a condition, every condition and
/// body names an existing patch, a body's patch is a wall of its own, empty patches are planar
/// slabs. Throws fsi::Error otherwise.
void checkAgainstMesh(const FvSettings& settings, const FvOutputSettings& output, const Mesh& mesh);

/// The checks of checkAgainstMesh on the mesh's patch names alone (a case checked before its mesh is made).
void checkAgainstPatches(const FvSettings& settings, const FvOutputSettings& output,
                         const std::vector<std::string>& patchNames);

} // namespace fsi::fluid::fv
