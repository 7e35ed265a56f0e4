#pragma once
/// \file Parallel.hpp
/// When the fv loops run on the OpenMP threads.

namespace fsi::fluid::fv {

/// Loops over more items than this (cells, faces, rows) run on the OpenMP threads; shorter ones
/// run on one, where starting the team costs more than it saves.
inline constexpr int parallelLoopSize = 20000;

} // namespace fsi::fluid::fv
