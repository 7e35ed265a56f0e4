#include "coupler/IqnIlsAcceleration.hpp"

#include "common/Error.hpp"
#include "common/checkpoint/ByteReader.hpp"
#include "common/checkpoint/ByteWriter.hpp"

#include <vector>

namespace fsi::coupler {

IqnIlsAcceleration::IqnIlsAcceleration(double w0, int reuse, double filter, int maxColumns)
    : w0_(w0), reuse_(reuse), filter_(filter), maxColumns_(maxColumns) {}

void IqnIlsAcceleration::newWindow() {
  current_.clear();
  lastResidual_.resize(0);
  lastImage_.resize(0);
}

void IqnIlsAcceleration::windowConverged() {
  if (reuse_ > 0 && !current_.empty()) {
    previous_.push_front(current_);
    while (static_cast<int>(previous_.size()) > reuse_) previous_.pop_back();
  }
  current_.clear();
}

void IqnIlsAcceleration::forget() {
  current_.clear();
  previous_.clear();
}

Eigen::VectorXd IqnIlsAcceleration::next(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) {
  const Eigen::VectorXd r = xt - x;
  if (lastResidual_.size() == r.size()) current_.push_front({r - lastResidual_, xt - lastImage_});
  lastResidual_ = r;
  lastImage_ = xt;

  // Newest columns first: this window's, then the reused windows'.
  std::vector<const Column*> candidates;
  for (const auto& c : current_) candidates.push_back(&c);
  for (const auto& window : previous_)
    for (const auto& c : window)
      if (c.v.size() == r.size()) candidates.push_back(&c);

  // Modified Gram-Schmidt with the QR1 filter: a column is kept when its part orthogonal to the
  // columns already kept is large enough; at most one column per dimension survives.
  std::vector<const Column*> kept;
  std::vector<Eigen::VectorXd> q;
  const int limit = std::min<int>(maxColumns_, static_cast<int>(r.size()));
  for (const Column* c : candidates) {
    if (static_cast<int>(kept.size()) >= limit) break;
    const double norm = c->v.norm();
    if (!(norm > 0.0)) continue;
    Eigen::VectorXd u = c->v;
    for (const auto& qi : q) u -= qi.dot(u) * qi;
    const double rest = u.norm();
    if (rest <= filter_ * norm || rest <= 1e-14 * (1.0 + r.norm())) continue;
    q.push_back(u / rest);
    kept.push_back(c);
  }
  columnsUsed_ = static_cast<int>(kept.size());
  const int m = static_cast<int>(r.size());
  const int n = static_cast<int>(kept.size());
  Eigen::MatrixXd V(m, n), W(m, n); // copies: `kept` points into current_, trimmed below
  for (int j = 0; j < n; ++j) {
    V.col(j) = kept[j]->v;
    W.col(j) = kept[j]->w;
  }
  // Drop the oldest columns of the current window once they are not used any more.
  while (static_cast<int>(current_.size()) > maxColumns_) current_.pop_back();
  if (n == 0) return x + w0_ * r;

  const Eigen::VectorXd c = V.colPivHouseholderQr().solve(-r);
  return xt + W * c;
}

void IqnIlsAcceleration::writeCheckpoint(common::ByteWriter& out) const {
  out.section("iqn-ils");
  out.u64(previous_.size());
  for (const auto& window : previous_) {
    out.u64(window.size());
    for (const auto& c : window) {
      out.reals(c.v.data(), static_cast<std::size_t>(c.v.size()));
      out.reals(c.w.data(), static_cast<std::size_t>(c.w.size()));
    }
  }
}

void IqnIlsAcceleration::readCheckpoint(common::ByteReader& in) {
  in.section("iqn-ils");
  std::deque<std::deque<Column>> previous;
  const std::size_t windows = in.count(static_cast<std::size_t>(std::max(reuse_, 0)), "reused windows");
  for (std::size_t k = 0; k < windows; ++k) {
    std::deque<Column> window;
    const std::size_t columns = in.count(static_cast<std::size_t>(maxColumns_) + 1, "columns of a window");
    for (std::size_t j = 0; j < columns; ++j) {
      const auto v = in.reals(), w = in.reals(v.size());
      window.push_back({Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())),
                        Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()))});
    }
    previous.push_back(std::move(window));
  }
  previous_ = std::move(previous);
  current_.clear();
}

} // namespace fsi::coupler
