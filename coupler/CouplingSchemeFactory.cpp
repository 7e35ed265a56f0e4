#include "common/Config.hpp"
#include "common/Error.hpp"
#include "common/checkpoint/ByteReader.hpp"
#include "common/checkpoint/ByteWriter.hpp"
#include "coupler/CouplingScheme.hpp"
#include "coupler/StrongCouplingScheme.hpp"
#include "coupler/WeakCouplingScheme.hpp"

namespace fsi::coupler {

void writeLoads(common::ByteWriter& out, const std::vector<transport::BodyLoads>& loads) {
  out.u64(loads.size());
  for (const auto& l : loads) {
    out.text(l.body);
    out.f64(l.momentPressure);
    out.f64(l.momentViscous);
    for (double f : l.force) out.f64(f);
  }
}

std::vector<transport::BodyLoads> readLoads(common::ByteReader& in) {
  std::vector<transport::BodyLoads> loads(in.count(in.left() / 48, "number of loads"));
  for (auto& l : loads) {
    l.body = in.text(256);
    l.momentPressure = in.f64();
    l.momentViscous = in.f64();
    for (double& f : l.force) f = in.f64();
  }
  return loads;
}

void writeKinematics(common::ByteWriter& out, const std::vector<transport::BodyKinematics>& kinematics) {
  out.u64(kinematics.size());
  for (const auto& k : kinematics) {
    out.text(k.body);
    out.f64(k.theta);
    out.f64(k.omega);
    out.f64(k.alpha);
    out.boolean(k.atStop);
  }
}

std::vector<transport::BodyKinematics> readKinematics(common::ByteReader& in) {
  std::vector<transport::BodyKinematics> kinematics(in.count(in.left() / 33, "number of kinematics"));
  for (auto& k : kinematics) {
    k.body = in.text(256);
    k.theta = in.f64();
    k.omega = in.f64();
    k.alpha = in.f64();
    k.atStop = in.boolean();
  }
  return kinematics;
}

std::unique_ptr<CouplingScheme> makeCouplingScheme(const common::Config& config, SolverLink& link) {
  const CouplingSettings settings = readCouplingSettings(config);
  if (settings.scheme == "weak") return std::make_unique<WeakCouplingScheme>(link, settings);
  return std::make_unique<StrongCouplingScheme>(link, settings);
}

} // namespace fsi::coupler
