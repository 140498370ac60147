#pragma once
// DissectedCholesky: M = Pᵀ L Lᵀ P for the optimizer's global step (§4.2.4),
// with P one level of nested dissection and AMD inside each part
// (linear/ordering.h), solved for three right-hand sides at once.
//
// The factor L (CSC, diagonal first in each column) comes from Eigen's
// simplicial LLT over that ordering and is kept in plain arrays for a
// blocked solve of all three coordinates in one pass over L (Eigen's solve
// streams the factor once per column). The two dissection parts A and B are
// independent, so each triangular solve runs them on two threads. SuiteSparse
// CHOLMOD supernodal was measured on the 15k standard problem and was no
// faster (the fill, not the kernel, is the cost; docs/performance.md).

#include <Eigen/SparseCore>

#include <vector>

namespace wm {

class DissectedCholesky {
 public:
  // Factors the symmetric positive definite M (its lower triangle is read);
  // key[a] is the coordinate the dissection splits at (a parameter direction
  // of the net). Throws WireMeshError(Numerical) when M is not positive definite.
  DissectedCholesky(const Eigen::SparseMatrix<double>& M, const std::vector<double>& key);

  // Solves M x = b in place for an n × 3 right-hand side (row-major), on one
  // or two threads; the result does not depend on the thread count.
  void solveInPlace(double* rhs, int threads) const;

  int size() const { return n_; }
  size_t nonZeros() const { return lValues_.size(); }

 private:
  int n_ = 0;
  std::vector<int> lOuter_, lInner_;
  std::vector<double> lValues_;
  std::vector<int> perm_;        // perm_[variable] = its row in L
  int splitA_ = 0, splitB_ = 0;  // ends of the dissection parts A and B
};

}  // namespace wm
