// Angle-defect curvature against Gauss–Bonnet and closed forms.

#include <QRandomGenerator>

#include "analysis/curvature.h"
#include "design/example_guides.h"
#include "test_support.h"

using namespace wm;

class TestCurvature : public QObject {
  Q_OBJECT
 private slots:
  // Discrete Gauss–Bonnet holds exactly (to rounding) for every mesh.
  void gaussBonnetHoldsForEveryExample_data() {
    QTest::addColumn<QString>("name");
    for (const auto& e : exampleGuides()) QTest::newRow(e.name.c_str()) << QString::fromStdString(e.name);
  }
  void gaussBonnetHoldsForEveryExample() {
    QFETCH(QString, name);
    const GuideSurface g = makeExampleGuide(name.toStdString());
    const CurvatureTotals t = curvatureTotals(g, vertexCurvature(g));
    QVERIFY2(std::abs(t.total + t.boundaryTurning - 2 * kPi * t.eulerCharacteristic) < 1e-9,
             qPrintable(QString::number(t.total + t.boundaryTurning)));
    QVERIFY(std::abs(t.positive + t.negative - t.total) < 1e-9);
    QVERIFY(t.absolute >= std::abs(t.total) - 1e-12);
  }

  void sphereHasFourPiAndTorusZero() {
    const GuideSurface s = makeExampleGuide("sphere");
    QVERIFY(std::abs(curvatureTotals(s, vertexCurvature(s)).total - 4 * kPi) < 1e-9);
    const GuideSurface t = makeExampleGuide("torus");
    const CurvatureTotals tt = curvatureTotals(t, vertexCurvature(t));
    QVERIFY(std::abs(tt.total) < 1e-9);
    QVERIFY(tt.positive > 1.0 && tt.negative < -1.0);  // both signs present, cancelling
  }

  // Gauss–Bonnet is topological: any closed genus-0 mesh, however its vertices
  // are moved, has total angle defect 4π.
  void anyClosedGenusZeroMeshHasFourPi() {
    for (quint32 seed : {1u, 2u, 3u}) {
      TriangleSoup soup = makeExampleGuide("sphere", 24).toSoup();
      QRandomGenerator rng(seed);
      for (Vec3& p : soup.vertices)
        p += 0.15 * kExampleSphereRadius * Vec3(rng.generateDouble() - 0.5, rng.generateDouble() - 0.5, rng.generateDouble() - 0.5);
      const GuideSurface g = GuideSurface::fromSoup(soup, "jittered sphere");
      QVERIFY2(std::abs(curvatureTotals(g, vertexCurvature(g)).total - 4 * kPi) < 1e-9, qPrintable(QString::number(seed)));
    }
  }

  // A cap of half-angle θ carries 2π(1 − cos θ); the error shrinks with refinement.
  void capCurvatureConvergesToTheClosedForm() {
    const double exact = 2 * kPi * (1 - std::cos(kExampleCapHalfAngle));
    double previous = 1e9;
    for (int res : {8, 16, 32}) {
      const GuideSurface g = makeExampleGuide("cap", res);
      const double err = std::abs(curvatureTotals(g, vertexCurvature(g)).total - exact);
      QVERIFY2(err < previous, qPrintable(QString("res %1 err %2").arg(res).arg(err)));
      previous = err;
    }
    QVERIFY(previous < 0.1);
  }

  void flatMeshHasNoCurvature() {
    const GuideSurface g = makeExampleGuide("facade");  // not flat…
    TriangleSoup flat = g.toSoup();
    for (Vec3& p : flat.vertices) p.z() = 0;            // …until projected
    const GuideSurface f = GuideSurface::fromSoup(flat, "flat");
    const VertexCurvature k = vertexCurvature(f);
    for (double d : k.angleDefect) QVERIFY(std::abs(d) < 1e-12);
  }

  void regionMaskSelectsVertices() {
    const GuideSurface g = makeExampleGuide("sphere", 12);
    const VertexCurvature k = vertexCurvature(g);
    std::vector<char> north(g.vertexCount(), 0);
    for (int v = 0; v < g.vertexCount(); ++v) north[v] = g.position(v).z() > 1e-9;
    const double half = curvatureTotals(g, k, north).total;
    QVERIFY(half > 0 && half < 4 * kPi);
  }
};

QTEST_GUILESS_MAIN(TestCurvature)
#include "test_curvature.moc"
