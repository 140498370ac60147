#include "solvers/admm/anderson.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>

#include <omp.h>

#include "core/error.h"

namespace wm {

AndersonAcceleration::AndersonAcceleration(Eigen::Index dim, int memory, int threads)
    : dim_(dim), memory_(memory), threads_(threads > 0 ? threads : omp_get_max_threads()) {
  if (memory < 1 || memory > kMaxMemory)
    throw WireMeshError(ErrorKind::Usage, "optimize: the Anderson memory must lie in [1, " + std::to_string(kMaxMemory) + "]");
  // Written now, not at the first steps that fill them: where the solver is
  // built on another thread while the coarse levels run (admm_backend.cpp),
  // its pages are faulted in there (about 8 µs a page on the machines of
  // docs/performance.md: 2.8k pages, 22 ms, for the 15k sphere's history).
  dG_.assign(memory_, Eigen::VectorXf::Zero(dim_));
  dF_.assign(memory_, Eigen::VectorXf::Zero(dim_));
  prevG_.setZero(dim_);
  prevF_.setZero(dim_);
  current_.setZero(dim_);
  gram_ = Eigen::MatrixXd::Zero(memory_, memory_);
}

void AndersonAcceleration::restart(const Eigen::VectorXd& s) {
  current_ = s;
  havePrev_ = false;
  stored_ = 0;
  head_ = 0;
}

void AndersonAcceleration::overwriteCurrent(Eigen::Index offset, const double* values, Eigen::Index count) {
  std::copy(values, values + count, current_.data() + offset);
}

AndersonAcceleration::Step AndersonAcceleration::step(Eigen::VectorXd& g, double refuseAbove) {
  double* gp = g.data();
  double* sp = current_.data();
  double* pg = prevG_.data();
  double* pf = prevF_.data();
  Step out;
  if (!havePrev_) {
    double residual = 0;
#pragma omp parallel for schedule(static) num_threads(threads_) reduction(+ : residual)
    for (Eigen::Index i = 0; i < dim_; ++i) {
      const double f = gp[i] - sp[i];
      residual += f * f;
      pf[i] = f;
      pg[i] = gp[i];
      sp[i] = gp[i];
    }
    havePrev_ = true;
    out.residual = residual;
    return out;
  }
  // One fused pass: the residual, the new differences into slot `head`, the
  // new f into prevF_, and the dot products the Gram row and ΔFᵀf need. The
  // new G goes into prevG_ only in the extrapolation's pass, so a refused
  // state still has G(s_{k−1}) to go back to.
  const int head = head_;
  const int stored = std::min(stored_ + 1, memory_);
  std::array<float*, kMaxMemory> dfp{}, dgp{};
  for (int j = 0; j < memory_; ++j) dfp[j] = dF_[j].data(), dgp[j] = dG_[j].data();
  double gramRow[kMaxMemory] = {}, dtf[kMaxMemory] = {}, residual = 0;
#pragma omp parallel for schedule(static) num_threads(threads_) reduction(+ : gramRow[:kMaxMemory], dtf[:kMaxMemory], residual)
  for (Eigen::Index i = 0; i < dim_; ++i) {
    const double f = gp[i] - sp[i];
    residual += f * f;
    // The differences are kept in float (half the history's memory and
    // traffic); the Gram matrix is made of the stored values, so the
    // least-squares problem is the one the extrapolation uses.
    dfp[head][i] = static_cast<float>(f - pf[i]);
    dgp[head][i] = static_cast<float>(gp[i] - pg[i]);
    const double df = dfp[head][i];
    pf[i] = f;
    for (int j = 0; j < stored; ++j) {
      const double dfj = dfp[j][i];  // slot head holds df by now
      gramRow[j] += df * dfj;
      dtf[j] += dfj * f;
    }
  }
  out.residual = residual;
  if (residual > refuseAbove) {
    g = prevG_;
    restart(g);
    out.refused = true;
    return out;
  }
  for (int j = 0; j < stored; ++j) gram_(head, j) = gram_(j, head) = gramRow[j];
  stored_ = stored;
  head_ = (head + 1) % memory_;

  Eigen::MatrixXd G = gram_.topLeftCorner(stored, stored);
  G.diagonal().array() += 1e-10 * std::max(1e-300, G.diagonal().maxCoeff());
  const Eigen::VectorXd theta = G.ldlt().solve(Eigen::Map<const Eigen::VectorXd>(dtf, stored));
  if (!theta.allFinite()) {
    prevG_ = g;
    current_ = g;
    return out;
  }
  std::array<double, kMaxMemory> th{};
  for (int j = 0; j < stored; ++j) th[j] = theta[j];
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (Eigen::Index i = 0; i < dim_; ++i) {
    double v = gp[i];
    pg[i] = v;
    for (int j = 0; j < stored; ++j) v -= th[j] * dgp[j][i];
    gp[i] = v;
    sp[i] = v;
  }
  out.extrapolated = true;
  return out;
}

}  // namespace wm
