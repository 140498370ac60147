#pragma once
// Fill-reducing orderings for the optimizer's sparse Cholesky factor.

#include <Eigen/SparseCore>

#include <vector>

namespace wm {

// AMD order of the variables `block` within the pattern of M: block[k] in the
// order AMD eliminates them.
std::vector<int> amdOrder(const Eigen::SparseMatrix<double>& M, const std::vector<int>& block);

// One level of nested dissection: the variables split at the median of `key`
// (a parameter coordinate); the separator S is the left half's variables with
// a neighbour on the right. Ordered [A, B, S], each part by AMD, no fill can
// couple A and B, so the forward and backward solves over A and over B are
// independent. Returns the new index of each variable; *endA = |A|,
// *endB = |A| + |B|. Small systems (< 256 variables) are one part (S).
std::vector<int> bisectionOrdering(const Eigen::SparseMatrix<double>& M, const std::vector<double>& key, int* endA, int* endB);

}  // namespace wm
