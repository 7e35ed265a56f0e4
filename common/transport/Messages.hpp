#pragma once
/// \file Messages.hpp
/// Plain C++ value types of the coupling messages defined in idl/Fsi.idl.
/// The transport layer converts them to and from the IDL-generated C types;
/// no other component sees DDS types.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fsi::transport {

/// Sender or addressee of a message.
enum class Role : std::uint8_t { Coupler, Fluid, Structure };
/// What a solver is asked to do (see idl/Fsi.idl).
enum class Action : std::uint8_t { Advance, Repeat, Accept, Stop, Checkpoint };
/// Life-cycle state reported in the heartbeat.
enum class State : std::uint8_t { Starting, Ready, Running, Finished, Failed };

/// Process name of a participant ("fsi-coupler", "fsi-fluid", "fsi-structure").
const char* processName(Role p);
/// Short name of a participant ("coupler", "fluid", "structure"): its checkpoint part and log file.
const char* roleKey(Role p);
/// Lower-case name of an action.
const char* actionName(Action a);

/// Run, window and iteration a sample belongs to.
struct Header {
  std::string runId;          ///< run identifier chosen by the launcher
  std::uint32_t window = 0;   ///< time-window index
  std::uint32_t iteration = 0;///< coupling iteration inside the window
  /// True when both headers name the same run, window and iteration.
  bool sameStep(const Header& o) const { return runId == o.runId && window == o.window && iteration == o.iteration; }
};

/// Most iteration numbers a solver's consecutive repeats of one window may skip (a coupler's
/// fluid solves that retry refused kinematics take numbers the structure never sees).
constexpr std::uint32_t maxIterationSkip = 16;

/// Kinematics of one rigid body.
struct BodyKinematics {
  std::string body;       ///< body name
  double theta = 0.0;     ///< angle [rad]
  double omega = 0.0;     ///< angular velocity [rad/s]
  double alpha = 0.0;     ///< angular acceleration [rad/s^2]
  bool atStop = false;    ///< resting against a stop
};

/// Fluid loads on one rigid body.
struct BodyLoads {
  std::string body;                       ///< body name
  double momentPressure = 0.0;            ///< pressure moment about the hinge axis [N m]
  double momentViscous = 0.0;             ///< viscous moment about the hinge axis [N m]
  std::array<double, 3> force{0, 0, 0};   ///< total fluid force [N]
  /// Total moment about the hinge axis [N m].
  double moment() const { return momentPressure + momentViscous; }
};

/// Coupler instruction to one solver, with that solver's input.
struct Command {
  Header header;                               ///< run, window, iteration
  Role target = Role::Fluid;     ///< solver that is to act
  Action action = Action::Advance;             ///< what to do
  double t = 0.0;                              ///< window start [s]
  double dt = 0.0;                             ///< window length [s]
  std::vector<BodyKinematics> kinematics;      ///< input of the fluid
  std::vector<BodyLoads> loads;                ///< input of the structure
  bool kinematicsFromStructure = false;        ///< fluid: input is the structure's Kinematics of this header
};

/// Structure output at the end of the window.
struct Kinematics {
  Header header;                       ///< run, window, iteration
  std::vector<BodyKinematics> bodies;  ///< one entry per body
  double longOperationSeconds = 0.0;   ///< the sender's total time in long operations [s]
};

/// Fluid output at the end of the window.
struct Loads {
  Header header;                  ///< run, window, iteration
  std::vector<BodyLoads> bodies;  ///< one entry per body
  double flowRate = 0.0;          ///< volume flow rate through the valve [m^3/s]
  double pressureDrop = 0.0;      ///< transvalvular pressure difference [Pa]
  double longOperationSeconds = 0.0; ///< the sender's total time in long operations [s]
  std::string rejected;           ///< why the fluid could not take the kinematics ("" when it solved the window)
};

/// A solver's answer to a Checkpoint command.
struct CheckpointReport {
  Header header;               ///< header of the command answered
  Role sender = Role::Fluid;   ///< solver that wrote its part
  std::string file;            ///< part file name inside the checkpoint folder ("" on failure)
  std::uint64_t bytes = 0;     ///< its size [bytes]
  std::uint32_t crc = 0;       ///< its CRC-32
  std::string error;           ///< why it was not written ("" on success)
};

/// Heartbeat / life-cycle report.
struct Status {
  Role sender = Role::Coupler; ///< sending process
  std::string runId;                         ///< run identifier
  State state = State::Starting;             ///< life-cycle state
  std::uint32_t window = 0;                  ///< last window done
  std::uint32_t iteration = 0;               ///< last iteration done
  std::string error;                         ///< error text when failed
  std::string activity;                      ///< a long operation under way ("remeshing"), or ""
  double activitySeconds = 0.0;              ///< total time in long operations, the current one included [s]
  double activityElapsed = 0.0;              ///< how long the long operation under way has lasted [s]
};

} // namespace fsi::transport
