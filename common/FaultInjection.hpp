#pragma once
/// \file FaultInjection.hpp
/// Faults a test can ask a process for through the environment, to show how the run copes:
///   FSI_FAULT="<process>:<fault>@<window>[,<process>:<fault>@<window>...]"
/// with <process> one of coupler, fluid, structure and <fault> one of
///   hang             the solve of that window never returns (the heartbeat thread goes on),
///   pause-checkpoint the process stops halfway through writing its checkpoint of that window,
///   long-operation   the solve of that window first spends longOperationFaultSeconds in a long
///                    operation ("remeshing"),
///   refuse           (fluid) the first solve of that window's iteration 1 answers that the
///                    kinematics are refused, as a mesh that cannot take the motion does.
/// Without FSI_FAULT nothing changes.

#include <cstdint>
#include <string>

namespace fsi::common {

/// Seconds the long-operation fault spends in its long operation.
inline constexpr double longOperationFaultSeconds = 3.0;

/// True when FSI_FAULT asks `process` for `fault` at `window`.
bool faultRequested(const std::string& process, const std::string& fault, std::uint32_t window);

/// Logs `what` as a requested fault and blocks the calling thread for good.
[[noreturn]] void blockForever(const std::string& what);

/// Logs `what` as a requested fault and spends `seconds` in a LongOperation named "remeshing".
void holdLongOperation(const std::string& what, double seconds);

} // namespace fsi::common
