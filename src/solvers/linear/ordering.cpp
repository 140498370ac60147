#include "solvers/linear/ordering.h"

#include <Eigen/OrderingMethods>

#include <algorithm>

namespace wm {

std::vector<int> amdOrder(const Eigen::SparseMatrix<double>& M, const std::vector<int>& block) {
  if (block.size() < 2) return block;
  std::vector<int> local(M.rows(), -1);
  for (size_t k = 0; k < block.size(); ++k) local[block[k]] = static_cast<int>(k);
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < static_cast<int>(block.size()); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(M, block[k]); it; ++it)
      if (local[it.row()] >= 0) t.emplace_back(local[it.row()], k, 1.0);
  Eigen::SparseMatrix<double> sub(static_cast<Eigen::Index>(block.size()), static_cast<Eigen::Index>(block.size()));
  sub.setFromTriplets(t.begin(), t.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;
  Eigen::AMDOrdering<int>()(sub, perm);  // perm.indices()[new] = old
  std::vector<int> order(block.size());
  for (size_t k = 0; k < block.size(); ++k) order[k] = block[perm.indices()[k]];
  return order;
}

std::vector<int> bisectionOrdering(const Eigen::SparseMatrix<double>& M, const std::vector<double>& key, int* endA, int* endB) {
  const int n = static_cast<int>(M.rows());
  std::vector<int> A, B, S;
  if (n < 256) {
    S.resize(n);
    for (int a = 0; a < n; ++a) S[a] = a;
  } else {
    std::vector<int> byKey(n);
    for (int a = 0; a < n; ++a) byKey[a] = a;
    std::nth_element(byKey.begin(), byKey.begin() + n / 2, byKey.end(),
                     [&](int x, int y) { return key[x] < key[y] || (key[x] == key[y] && x < y); });
    std::vector<char> left(n, 0);
    for (int k = 0; k < n / 2; ++k) left[byKey[k]] = 1;
    for (int a = 0; a < n; ++a) {
      if (!left[a]) {
        B.push_back(a);
        continue;
      }
      bool touchesRight = false;
      for (Eigen::SparseMatrix<double>::InnerIterator it(M, a); it && !touchesRight; ++it) touchesRight = !left[it.row()];
      (touchesRight ? S : A).push_back(a);
    }
  }
  std::vector<int> order;
  order.reserve(n);
  for (const auto* part : {&A, &B, &S}) {
    const std::vector<int> o = amdOrder(M, *part);
    order.insert(order.end(), o.begin(), o.end());
  }
  std::vector<int> newIndex(n);
  for (int k = 0; k < n; ++k) newIndex[order[k]] = k;
  *endA = static_cast<int>(A.size());
  *endB = static_cast<int>(A.size() + B.size());
  return newIndex;
}

}  // namespace wm
