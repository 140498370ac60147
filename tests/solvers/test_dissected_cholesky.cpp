// The optimizer's linear algebra (solvers/linear/): the dissection ordering
// leaves its two parts uncoupled, and the blocked three-column solve answers
// M x = b to rounding, identically on one thread and two.

#include <QRandomGenerator>
#include <QTest>

#include <Eigen/Dense>

#include <algorithm>

#include "solvers/linear/dissected_cholesky.h"
#include "solvers/linear/ordering.h"

using namespace wm;

namespace {

// A wire-net-like SPD matrix: the 5-point Laplacian of an nx × ny grid, with a
// positive diagonal (closeness) and random positive edge weights.
Eigen::SparseMatrix<double> gridMatrix(int nx, int ny, quint32 seed, std::vector<double>* key) {
  QRandomGenerator rng(seed);
  std::vector<Eigen::Triplet<double>> t;
  const int n = nx * ny;
  auto id = [nx](int i, int j) { return j * nx + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      t.emplace_back(id(i, j), id(i, j), 0.1 + rng.generateDouble());
      for (auto [di, dj] : {std::pair{1, 0}, std::pair{0, 1}}) {
        if (i + di >= nx || j + dj >= ny) continue;
        const double w = 1 + 9 * rng.generateDouble();
        const int a = id(i, j), b = id(i + di, j + dj);
        t.emplace_back(a, a, w), t.emplace_back(b, b, w), t.emplace_back(a, b, -w), t.emplace_back(b, a, -w);
      }
    }
  Eigen::SparseMatrix<double> M(n, n);
  M.setFromTriplets(t.begin(), t.end());
  key->resize(n);
  for (int a = 0; a < n; ++a) (*key)[a] = a % nx + 1e-6 * (a / nx);  // split along i
  return M;
}

}  // namespace

class TestDissectedCholesky : public QObject {
  Q_OBJECT

 private slots:
  void theDissectionLeavesItsTwoPartsUncoupled() {
    std::vector<double> key;
    const Eigen::SparseMatrix<double> M = gridMatrix(40, 30, 1, &key);
    int endA = 0, endB = 0;
    const std::vector<int> newIndex = bisectionOrdering(M, key, &endA, &endB);
    std::vector<int> sorted = newIndex;
    std::sort(sorted.begin(), sorted.end());
    for (int k = 0; k < static_cast<int>(sorted.size()); ++k) QCOMPARE(sorted[k], k);  // a permutation
    QVERIFY(endA > 0 && endB > endA && endB < M.rows());                                 // three parts
    for (int c = 0; c < M.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(M, c); it; ++it) {
        const int a = newIndex[it.row()], b = newIndex[it.col()];
        const bool inA = a < endA, inB = b >= endA && b < endB;
        QVERIFY2(!(inA && inB), "an entry couples part A and part B");
      }
  }

  void solvesThreeRightHandSidesToRoundingOnAnyThreadCount_data() {
    QTest::addColumn<int>("nx");
    QTest::addColumn<int>("ny");
    QTest::newRow("small: one part") << 9 << 7;
    QTest::newRow("dissected") << 60 << 45;
  }
  void solvesThreeRightHandSidesToRoundingOnAnyThreadCount() {
    QFETCH(int, nx);
    QFETCH(int, ny);
    std::vector<double> key;
    const Eigen::SparseMatrix<double> M = gridMatrix(nx, ny, 2, &key);
    const DissectedCholesky factor(M, key);
    QCOMPARE(factor.size(), nx * ny);
    Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> b = Eigen::MatrixXd::Random(nx * ny, 3);
    auto x1 = b, x2 = b;
    factor.solveInPlace(x1.data(), 1);
    factor.solveInPlace(x2.data(), 2);
    QVERIFY(x1 == x2);  // fixed summation order: bit-identical
    const double residual = (M * Eigen::MatrixXd(x1) - Eigen::MatrixXd(b)).norm() / Eigen::MatrixXd(b).norm();
    QVERIFY2(residual < 1e-12, qPrintable(QString::number(residual)));
  }
};

QTEST_GUILESS_MAIN(TestDissectedCholesky)
#include "test_dissected_cholesky.moc"
