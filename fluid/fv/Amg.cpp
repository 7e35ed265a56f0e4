#include "fluid/fv/Amg.hpp"

#include "common/Error.hpp"
#include "fluid/fv/Parallel.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>

namespace fsi::fluid::fv {

namespace {

constexpr int coarsestSize = 1500;  // direct solve below this many unknowns
constexpr int maxLevels = 20;
constexpr double chebyshevRatio = 20.0; // smoothing interval [lambdaMax / ratio, lambdaMax]

Eigen::VectorXd inverseDiagonal(const SparseMatrixRM& a) {
  Eigen::VectorXd d(a.rows());
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* v = a.valuePtr();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < static_cast<int>(a.rows()); ++i) {
    double di = 0.0;
    for (int k = outer[i]; k < outer[i + 1]; ++k)
      if (inner[k] == i) di = v[k];
    FSI_CHECK(di > 0.0, "AMG: non-positive diagonal entry in row ", i);
    d[i] = 1.0 / di;
  }
  return d;
}

/// Largest eigenvalue of D^-1 A by power iteration (slightly enlarged: used as an upper bound).
double estimateLambdaMax(const SparseMatrixRM& a, const Eigen::VectorXd& invDiag) {
  const int n = static_cast<int>(a.rows());
  Eigen::VectorXd x(n), y(n);
  for (int i = 0; i < n; ++i) x[i] = 1.0 + 0.37 * std::sin(1.3 * i + 0.1); // deterministic, rich in modes
  x.normalize();
  double lambda = 1.0;
  for (int it = 0; it < 12; ++it) {
    multiply(a, x, y);
    y.array() *= invDiag.array();
    lambda = y.norm();
    if (lambda == 0.0) return 1.0;
    x = y / lambda;
  }
  return 1.1 * lambda;
}

/// Greedy aggregation of strongly connected unknowns; returns the aggregate of every row.
std::vector<int> aggregate(const SparseMatrixRM& a, double theta, int& nAggregates) {
  const int n = static_cast<int>(a.rows());
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* v = a.valuePtr();
  std::vector<double> diag(n);
  for (int i = 0; i < n; ++i)
    for (int k = outer[i]; k < outer[i + 1]; ++k)
      if (inner[k] == i) diag[i] = std::abs(v[k]);
  auto strong = [&](int i, int k) {
    const int j = inner[k];
    return j != i && std::abs(v[k]) >= theta * std::sqrt(diag[i] * diag[j]);
  };
  std::vector<int> agg(n, -1);
  int na = 0;
  // 1: roots whose strong neighbourhood is still free
  for (int i = 0; i < n; ++i) {
    if (agg[i] != -1) continue;
    bool free = true, any = false;
    for (int k = outer[i]; k < outer[i + 1] && free; ++k)
      if (strong(i, k)) {
        any = true;
        if (agg[inner[k]] != -1) free = false;
      }
    if (!free) continue;
    if (!any) { // isolated: its own aggregate
      agg[i] = na++;
      continue;
    }
    agg[i] = na;
    for (int k = outer[i]; k < outer[i + 1]; ++k)
      if (strong(i, k)) agg[inner[k]] = na;
    ++na;
  }
  // 2: the rest joins the most strongly connected aggregate from pass 1
  const std::vector<int> first = agg;
  for (int i = 0; i < n; ++i) {
    if (first[i] != -1) continue;
    double best = -1.0;
    for (int k = outer[i]; k < outer[i + 1]; ++k)
      if (strong(i, k) && first[inner[k]] != -1 && std::abs(v[k]) > best) {
        best = std::abs(v[k]);
        agg[i] = first[inner[k]];
      }
  }
  // 3: anything left forms new aggregates with its free strong neighbours
  for (int i = 0; i < n; ++i) {
    if (agg[i] != -1) continue;
    agg[i] = na;
    for (int k = outer[i]; k < outer[i + 1]; ++k)
      if (strong(i, k) && agg[inner[k]] == -1) agg[inner[k]] = na;
    ++na;
  }
  nAggregates = na;
  return agg;
}

} // namespace

void multiply(const CsrView& a, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& y) {
  const int n = a.rows;
  if (y.size() != n) y.resize(n);
  const int* outer = a.outer;
  const int* inner = a.inner;
  const double* v = a.values;
  const double* xp = x.data();
  double* yp = y.data();
#pragma omp parallel for schedule(static) if (n > parallelLoopSize)
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int k = outer[i]; k < outer[i + 1]; ++k) s += v[k] * xp[inner[k]];
    yp[i] = s;
  }
}

namespace {

/// Smoothed prolongation P = (I - w D^-1 A) P0, P0 the piecewise-constant aggregate prolongation,
/// built row by row (row i of P has the aggregates of i's neighbours).
SparseMatrixRM smoothedProlongation(const SparseMatrixRM& a, const Eigen::VectorXd& invDiag,
                                    const std::vector<int>& agg, int nc, double w) {
  const int n = static_cast<int>(a.rows());
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* v = a.valuePtr();
  std::vector<int> count(static_cast<std::size_t>(n) + 1, 0);
  std::vector<std::pair<int, double>> row;
  auto build = [&](int i) { // row i into `row`, sorted by column, zeros dropped
    row.clear();
    row.emplace_back(agg[i], 1.0);
    for (int k = outer[i]; k < outer[i + 1]; ++k) row.emplace_back(agg[inner[k]], -w * invDiag[i] * v[k]);
    std::sort(row.begin(), row.end());
    std::size_t m = 0;
    for (std::size_t r = 0; r < row.size(); ++r) {
      if (m > 0 && row[m - 1].first == row[r].first)
        row[m - 1].second += row[r].second;
      else
        row[m++] = row[r];
    }
    row.resize(m);
    row.erase(std::remove_if(row.begin(), row.end(), [](const auto& e) { return e.second == 0.0; }), row.end());
  };
  for (int i = 0; i < n; ++i) {
    build(i);
    count[i + 1] = count[i] + static_cast<int>(row.size());
  }
  SparseMatrixRM p(n, nc);
  p.resizeNonZeros(count[n]);
  std::copy(count.begin(), count.end(), p.outerIndexPtr());
  for (int i = 0; i < n; ++i) {
    build(i);
    int k = count[i];
    for (const auto& [c, x] : row) {
      p.innerIndexPtr()[k] = c;
      p.valuePtr()[k++] = x;
    }
  }
  return p;
}

/// Galerkin coarse operator P^T A P, row by row through R = P^T (no A P product is stored).
SparseMatrixRM galerkinProduct(const SparseMatrixRM& a, const SparseMatrixRM& p) {
  const int nc = static_cast<int>(p.cols());
  const SparseMatrixRM r = p.transpose();
  const int *ro = r.outerIndexPtr(), *ri = r.innerIndexPtr();
  const double* rv = r.valuePtr();
  const int *ao = a.outerIndexPtr(), *ai = a.innerIndexPtr();
  const double* av = a.valuePtr();
  const int *po = p.outerIndexPtr(), *pi = p.innerIndexPtr();
  const double* pv = p.valuePtr();
  std::vector<std::vector<int>> cols(static_cast<std::size_t>(nc));
  std::vector<std::vector<double>> vals(static_cast<std::size_t>(nc));
#pragma omp parallel
  {
    std::vector<double> acc(static_cast<std::size_t>(nc), 0.0);
    std::vector<char> used(static_cast<std::size_t>(nc), 0);
    std::vector<int> touched;
#pragma omp for schedule(dynamic, 256)
    for (int I = 0; I < nc; ++I) {
      touched.clear();
      for (int k = ro[I]; k < ro[I + 1]; ++k) {
        const int i = ri[k];
        const double rIi = rv[k];
        for (int l = ao[i]; l < ao[i + 1]; ++l) {
          const int j = ai[l];
          const double c = rIi * av[l];
          for (int m = po[j]; m < po[j + 1]; ++m) {
            const int J = pi[m];
            if (!used[J]) {
              used[J] = 1;
              touched.push_back(J);
            }
            acc[J] += c * pv[m];
          }
        }
      }
      std::sort(touched.begin(), touched.end());
      auto& cI = cols[I];
      auto& vI = vals[I];
      for (int J : touched) {
        if (acc[J] != 0.0) { // exact zeros only: the pattern stays symmetric
          cI.push_back(J);
          vI.push_back(acc[J]);
        }
        acc[J] = 0.0;
        used[J] = 0;
      }
    }
  }
  SparseMatrixRM out(nc, nc);
  std::size_t nnz = 0;
  for (const auto& c : cols) nnz += c.size();
  out.resizeNonZeros(static_cast<Eigen::Index>(nnz));
  int k = 0;
  out.outerIndexPtr()[0] = 0;
  for (int I = 0; I < nc; ++I) {
    std::copy(cols[I].begin(), cols[I].end(), out.innerIndexPtr() + k);
    std::copy(vals[I].begin(), vals[I].end(), out.valuePtr() + k);
    k += static_cast<int>(cols[I].size());
    out.outerIndexPtr()[I + 1] = k;
    cols[I] = {};
    vals[I] = {};
  }
  return out;
}

} // namespace

void multiplyTransposed(const SparseMatrixRM& a, const Eigen::VectorXd& x, Eigen::VectorXd& y,
                        std::vector<Eigen::VectorXd>& buffers) {
  const int n = static_cast<int>(a.rows());
  const int m = static_cast<int>(a.cols());
  if (y.size() != m) y.resize(m);
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* v = a.valuePtr();
  const int requested = n > parallelLoopSize ? omp_get_max_threads() : 1;
  if (static_cast<int>(buffers.size()) < requested) buffers.resize(static_cast<std::size_t>(requested));
  int team = 1; // OpenMP may give fewer threads than requested
#pragma omp parallel num_threads(requested)
  {
    const int t = omp_get_thread_num();
#pragma omp single
    team = omp_get_num_threads();
    Eigen::VectorXd& yt = t == 0 ? y : buffers[static_cast<std::size_t>(t)];
    yt.setZero(m);
    // the same static split of the rows on every call: the sum order is fixed for a team size
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i)
      for (int k = outer[i]; k < outer[i + 1]; ++k) yt[inner[k]] += v[k] * x[i];
  }
  for (int t = 1; t < team; ++t) y += buffers[static_cast<std::size_t>(t)];
}

AmgPreconditioner::AmgPreconditioner(const SparseMatrixRM& a) : fine_(&a) {
  FSI_CHECK(a.rows() == a.cols() && a.isCompressed(), "AMG: square compressed matrix expected");
  levels_.reserve(maxLevels); // no reallocation: a level's matrices are never copied
  levels_.emplace_back();
  double theta = 0.08;
  for (;;) {
    const std::size_t l = levels_.size() - 1;
    const SparseMatrixRM& al = matrix(l);
    const int n = static_cast<int>(al.rows());
    Level& lev = levels_[l];
    if (l > 0) { // the finest level works in the caller's vectors
      lev.x.setZero(n);
      lev.b.setZero(n);
    }
    lev.t.setZero(n);
    lev.u.setZero(n);
    if (n <= coarsestSize || static_cast<int>(levels_.size()) >= maxLevels) break;
    lev.invDiag = inverseDiagonal(al);
    lev.lambdaMax = estimateLambdaMax(al, lev.invDiag);
    int nc = 0;
    const std::vector<int> agg = aggregate(al, theta, nc);
    if (nc >= n * 0.9) break; // aggregation stalls: solve this level directly
    Level next;
    next.p = smoothedProlongation(al, lev.invDiag, agg, nc, 4.0 / (3.0 * lev.lambdaMax));
    next.a = galerkinProduct(al, next.p);
    levels_.push_back(std::move(next));
    theta *= 0.5;
  }
  Eigen::SparseMatrix<double> coarse = matrix(levels_.size() - 1);
  coarse_.compute(coarse);
  FSI_CHECK(coarse_.info() == Eigen::Success, "AMG: coarsest-level factorisation failed");
}

AmgPreconditioner::~AmgPreconditioner() = default;

void AmgPreconditioner::refreshFinest() {
  if (levels_.size() < 2) { // a direct solve of the whole matrix
    Eigen::SparseMatrix<double> a = *fine_;
    coarse_.factorize(a);
    FSI_CHECK(coarse_.info() == Eigen::Success, "AMG: coarsest-level factorisation failed");
    return;
  }
  // the eigenvalue bound of D^-1 A is kept (with its 10 % margin it still bounds the spectrum of
  // a slightly changed matrix; a smoother that no longer does shows as more CG iterations, which
  // make the solver build a new hierarchy)
  levels_[0].invDiag = inverseDiagonal(*fine_);
}

double AmgPreconditioner::operatorComplexity() const {
  double nnz = 0.0;
  for (std::size_t l = 0; l < levels_.size(); ++l) nnz += static_cast<double>(matrix(l).nonZeros());
  return nnz / static_cast<double>(fine_->nonZeros());
}

std::size_t AmgPreconditioner::memoryBytes() const {
  std::size_t bytes = 0;
  for (const auto& l : levels_) {
    for (const SparseMatrixRM* m : {&l.a, &l.p})
      bytes += static_cast<std::size_t>(m->nonZeros()) * 12 + static_cast<std::size_t>(m->rows() + 1) * 4;
    bytes += static_cast<std::size_t>(l.x.size() + l.b.size() + l.t.size() + l.u.size() + l.invDiag.size()) * 8;
  }
  return bytes;
}

void AmgPreconditioner::smooth(std::size_t level, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                               bool zeroGuess) const {
  // Chebyshev polynomial of degree 2 in D^-1 A on [lambdaMax / ratio, lambdaMax]
  const Level& lev = levels_[level];
  const SparseMatrixRM& a = matrix(level);
  const int n = static_cast<int>(a.rows());
  const double upper = lev.lambdaMax, lower = upper / chebyshevRatio;
  const double theta = 0.5 * (upper + lower), delta = 0.5 * (upper - lower);
  const double sigma = theta / delta;
  double rho = 1.0 / sigma;
  Eigen::VectorXd& d = lev.u;
  Eigen::VectorXd& r = lev.t;
  const double* id = lev.invDiag.data();
  if (zeroGuess) {
#pragma omp parallel for schedule(static) if (n > parallelLoopSize)
    for (int i = 0; i < n; ++i) {
      d[i] = id[i] * b[i] / theta;
      x[i] = d[i];
    }
  } else {
    multiply(a, x, r);
#pragma omp parallel for schedule(static) if (n > parallelLoopSize)
    for (int i = 0; i < n; ++i) {
      d[i] = id[i] * (b[i] - r[i]) / theta;
      x[i] += d[i];
    }
  }
  // second term
  const double rhoNew = 1.0 / (2.0 * sigma - rho);
  multiply(a, x, r);
  const double c1 = rhoNew * rho, c2 = 2.0 * rhoNew / delta;
#pragma omp parallel for schedule(static) if (n > parallelLoopSize)
  for (int i = 0; i < n; ++i) {
    d[i] = c1 * d[i] + c2 * id[i] * (b[i] - r[i]);
    x[i] += d[i];
  }
  rho = rhoNew;
}

void AmgPreconditioner::cycle(std::size_t level, const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  const Level& lev = levels_[level];
  if (level + 1 == levels_.size()) {
    x = coarse_.solve(b);
    return;
  }
  const SparseMatrixRM& a = matrix(level);
  const int n = static_cast<int>(a.rows());
  if (x.size() != n) x.resize(n);
  smooth(level, b, x, true);
  multiply(a, x, lev.t);
#pragma omp parallel for schedule(static) if (n > parallelLoopSize)
  for (int i = 0; i < n; ++i) lev.t[i] = b[i] - lev.t[i];
  const Level& next = levels_[level + 1];
  multiplyTransposed(next.p, lev.t, next.b, restrictBuffer_);
  cycle(level + 1, next.b, next.x);
  multiply(next.p, next.x, lev.t);
#pragma omp parallel for schedule(static) if (n > parallelLoopSize)
  for (int i = 0; i < n; ++i) x[i] += lev.t[i];
  smooth(level, b, x, false);
}

void AmgPreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
  if (levels_.size() == 1) {
    z = coarse_.solve(r);
    return;
  }
  cycle(0, r, z);
}

CgResult amgCg(const SparseMatrixRM& a, const AmgPreconditioner& m, const Eigen::VectorXd& b, Eigen::VectorXd& x,
               double tolerance, int maxIterations) {
  return preconditionedCg(
      a, [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { m.apply(r, z); }, b, x, tolerance, maxIterations);
}

CgResult preconditionedCg(const SparseMatrixRM& a,
                          const std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>& precondition,
                          const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance, int maxIterations) {
  const int n = static_cast<int>(a.rows());
  CgResult res;
  const double nb = b.norm();
  if (nb == 0.0) {
    x.setZero();
    res.converged = true;
    return res;
  }
  Eigen::VectorXd r(n), z(n), p(n), q(n);
  multiply(a, x, q);
  r = b - q;
  double rr = r.squaredNorm();
  res.finalResidual = std::sqrt(rr) / nb;
  if (res.finalResidual <= tolerance) {
    res.converged = true;
    return res;
  }
  precondition(r, z);
  p = z;
  double rz = r.dot(z);
  for (int it = 1; it <= maxIterations; ++it) {
    multiply(a, p, q);
    double pq = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : pq) if (n > parallelLoopSize)
    for (int i = 0; i < n; ++i) pq += p[i] * q[i];
    const double alpha = rz / pq;
    rr = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : rr) if (n > parallelLoopSize)
    for (int i = 0; i < n; ++i) {
      x[i] += alpha * p[i];
      r[i] -= alpha * q[i];
      rr += r[i] * r[i];
    }
    res.iterations = it;
    res.finalResidual = std::sqrt(rr) / nb;
    if (res.finalResidual <= tolerance) {
      res.converged = true;
      return res;
    }
    precondition(r, z);
    double rzNew = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : rzNew) if (n > parallelLoopSize)
    for (int i = 0; i < n; ++i) rzNew += r[i] * z[i];
    const double beta = rzNew / rz;
    rz = rzNew;
#pragma omp parallel for schedule(static) if (n > parallelLoopSize)
    for (int i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
  }
  return res;
}

} // namespace fsi::fluid::fv
