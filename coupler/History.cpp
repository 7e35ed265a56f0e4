#include "coupler/History.hpp"

namespace fsi::coupler {

void History::add(double time, std::uint32_t window, const WindowResult& r, double wallTime) {
  if (!csv_) {
    std::vector<std::string> columns{"time", "window", "iterations", "residual", "converged"};
    for (const auto& k : r.kinematics)
      for (const char* q : {"theta_", "omega_", "alpha_", "moment_"}) columns.push_back(q + k.body);
    columns.insert(columns.end(), {"flow_rate", "pressure_drop", "wall_time"});
    csv_ = std::make_unique<common::CsvWriter>(file_, columns);
  }
  std::vector<double> row{time, static_cast<double>(window), static_cast<double>(r.iterations), r.residual,
                          r.converged ? 1.0 : 0.0};
  for (std::size_t i = 0; i < r.kinematics.size(); ++i) {
    const auto& k = r.kinematics[i];
    const double moment = i < r.loads.bodies.size() ? r.loads.bodies[i].moment() : 0.0;
    row.insert(row.end(), {k.theta, k.omega, k.alpha, moment});
  }
  row.insert(row.end(), {r.loads.flowRate, r.loads.pressureDrop, wallTime});
  csv_->row(row);
}

} // namespace fsi::coupler
