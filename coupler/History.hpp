#pragma once
/// \file History.hpp
/// history.csv: one row per accepted window.

#include "common/CsvWriter.hpp"
#include "coupler/CouplingScheme.hpp"

#include <filesystem>
#include <memory>

namespace fsi::coupler {

/// Writes history.csv with columns time, window, iterations, residual, converged, then per body
/// theta_<b>, omega_<b>, alpha_<b>, moment_<b> (rad, rad/s, rad/s^2, N m), then flow_rate (m^3/s),
/// pressure_drop (Pa) and wall_time (s spent on the window).
class History {
public:
  /// The file is created when the first window arrives (its bodies name the columns).
  explicit History(std::filesystem::path file) : file_(std::move(file)) {}
  /// Appends the row of an accepted window ending at `time` [s].
  void add(double time, std::uint32_t window, const WindowResult& result, double wallTime);

private:
  std::filesystem::path file_;
  std::unique_ptr<common::CsvWriter> csv_;
};

} // namespace fsi::coupler
