#include "solvers/linear/dissected_cholesky.h"

#include <Eigen/SparseCholesky>

#include <algorithm>

#include "core/error.h"
#include "solvers/linear/ordering.h"

namespace wm {

DissectedCholesky::DissectedCholesky(const Eigen::SparseMatrix<double>& M, const std::vector<double>& key)
    : n_(static_cast<int>(M.rows())) {
  perm_ = bisectionOrdering(M, key, &splitA_, &splitB_);
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P(n_);
  for (int a = 0; a < n_; ++a) P.indices()[a] = perm_[a];
  Eigen::SparseMatrix<double> permuted(n_, n_);
  permuted = M.twistedBy(P);
  // The factor is copied into our own arrays for the blocked solve; Eigen's
  // copy goes out of scope here (at 230k vertices it was 110 MB).
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> llt(permuted);
  if (llt.info() != Eigen::Success)
    throw WireMeshError(ErrorKind::Numerical, "optimize: the system matrix could not be factored (is every vertex tied to the guide?)");
  const auto& L = llt.matrixL().nestedExpression();
  lOuter_.assign(L.outerIndexPtr(), L.outerIndexPtr() + n_ + 1);
  lInner_.assign(L.innerIndexPtr(), L.innerIndexPtr() + L.nonZeros());
  lValues_.assign(L.valuePtr(), L.valuePtr() + L.nonZeros());
}

void DissectedCholesky::solveInPlace(double* rhs, int threads) const {
  // M = Pᵀ L Lᵀ P: y = P b; L w = y; Lᵀ v = w; x = Pᵀ v. Three coordinates at
  // a time, so the factor is read once per triangular solve. The columns of
  // the two dissection parts A and B run on two threads; their updates of the
  // separator rows go to one buffer per part, added in a fixed order, so the
  // result does not depend on the thread count.
  const int endA = splitA_, endB = splitB_, nS = n_ - splitB_;
  std::vector<double> y(3 * static_cast<size_t>(n_));
  for (int a = 0; a < n_; ++a)
    for (int d = 0; d < 3; ++d) y[3 * perm_[a] + d] = rhs[3 * a + d];
  std::vector<double> sepUpdate(2 * 3 * static_cast<size_t>(nS), 0.0);
  auto forward = [&](int jBegin, int jEnd, double* sep) {
    for (int j = jBegin; j < jEnd; ++j) {  // column j of L, diagonal first
      const int begin = lOuter_[j], end = lOuter_[j + 1];
      const double inv = 1.0 / lValues_[begin];
      double* yj = &y[3 * j];
      yj[0] *= inv;
      yj[1] *= inv;
      yj[2] *= inv;
      for (int k = begin + 1; k < end; ++k) {
        const int row = lInner_[k];
        double* yi = row < endB || !sep ? &y[3 * row] : &sep[3 * (row - endB)];
        const double l = lValues_[k];
        yi[0] -= l * yj[0];
        yi[1] -= l * yj[1];
        yi[2] -= l * yj[2];
      }
    }
  };
  auto backward = [&](int jBegin, int jEnd) {
    for (int j = jEnd - 1; j >= jBegin; --j) {  // Lᵀ: a dot product down column j
      const int begin = lOuter_[j], end = lOuter_[j + 1];
      double s0 = y[3 * j], s1 = y[3 * j + 1], s2 = y[3 * j + 2];
      for (int k = begin + 1; k < end; ++k) {
        const double* xi = &y[3 * lInner_[k]];
        const double l = lValues_[k];
        s0 -= l * xi[0];
        s1 -= l * xi[1];
        s2 -= l * xi[2];
      }
      const double inv = 1.0 / lValues_[begin];
      y[3 * j] = s0 * inv;
      y[3 * j + 1] = s1 * inv;
      y[3 * j + 2] = s2 * inv;
    }
  };
  threads = std::clamp(threads, 1, 2);
#pragma omp parallel for schedule(static, 1) num_threads(threads)
  for (int part = 0; part < 2; ++part)
    forward(part == 0 ? 0 : endA, part == 0 ? endA : endB, &sepUpdate[3 * static_cast<size_t>(nS) * part]);
  for (int k = 0; k < 3 * nS; ++k) y[3 * static_cast<size_t>(endB) + k] += sepUpdate[k] + sepUpdate[3 * static_cast<size_t>(nS) + k];
  forward(endB, n_, nullptr);
  backward(endB, n_);
#pragma omp parallel for schedule(static, 1) num_threads(threads)
  for (int part = 0; part < 2; ++part) backward(part == 0 ? 0 : endA, part == 0 ? endA : endB);
  for (int a = 0; a < n_; ++a)
    for (int d = 0; d < 3; ++d) rhs[3 * a + d] = y[3 * perm_[a] + d];
}

}  // namespace wm
