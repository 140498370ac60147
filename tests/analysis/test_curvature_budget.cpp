// The curvature budget: the guide's totals over the whole guide and under the
// net obey Gauss–Bonnet where they should, the net's own K is zero for a
// planar net, and the budgets are 2π and 4γmax.

#include "analysis/curvature_budget.h"
#include "design/curve_tools.h"
#include "design/example_guides.h"
#include "design/integration.h"
#include "spatial/guide_bvh.h"
#include "spatial/guide_queries.h"
#include "test_support.h"

#include <functional>

using namespace wm;

namespace {

// The oracle on a sphere of radius R: ∫K dA over the region the net's cells
// span is its area / R², the area of the geodesic polygon through the net's
// vertices pushed onto the sphere — computed cell by cell, exactly.
double sphericalAreaOfCells(const ChebyshevNet& net) {
  double area = 0;
  for (const NetCell& c : net.cells()) {
    if (!c.live) continue;
    Vec3 p[4];
    for (int k = 0; k < 4; ++k) p[k] = net.position(c.v[k]).normalized();
    area += std::abs(test::sphericalTriangleArea(p[0], p[1], p[2]) + test::sphericalTriangleArea(p[0], p[2], p[3]));
  }
  return area;
}

// The oracle on the saddle z = (x² − y²)/(2r): K dA = −r² / (r² + x² + y²)² · r / sqrt(r² + x² + y²)… written
// as K·√(1 + |∇z|²) dx dy and integrated over the cells' projections to the xy
// plane (two triangles each, seven-point Gauss rule: exact to degree 5).
double saddleCurvatureOfCells(const ChebyshevNet& net, double r) {
  auto density = [r](double x, double y) {
    const double g = 1 + (x * x + y * y) / (r * r);
    return -1 / (r * r * g * g) * std::sqrt(g);
  };
  static const double w[7] = {0.225, 0.132394152788506, 0.132394152788506, 0.132394152788506,
                              0.125939180544827, 0.125939180544827, 0.125939180544827};
  static const double l[7][3] = {{1 / 3., 1 / 3., 1 / 3.},
                                 {0.059715871789770, 0.470142064105115, 0.470142064105115},
                                 {0.470142064105115, 0.059715871789770, 0.470142064105115},
                                 {0.470142064105115, 0.470142064105115, 0.059715871789770},
                                 {0.797426985353087, 0.101286507323456, 0.101286507323456},
                                 {0.101286507323456, 0.797426985353087, 0.101286507323456},
                                 {0.101286507323456, 0.101286507323456, 0.797426985353087}};
  auto triangle = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const double area = 0.5 * std::abs((b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y()));
    double sum = 0;
    for (int k = 0; k < 7; ++k) {
      const Vec3 q = l[k][0] * a + l[k][1] * b + l[k][2] * c;
      sum += w[k] * density(q.x(), q.y());
    }
    return area * sum;
  };
  double total = 0;
  for (const NetCell& c : net.cells()) {
    if (!c.live) continue;
    const Vec3 p0 = net.position(c.v[0]), p1 = net.position(c.v[1]), p2 = net.position(c.v[2]), p3 = net.position(c.v[3]);
    total += triangle(p0, p1, p2) + triangle(p0, p2, p3);
  }
  return total;
}

// A Cauchy net from two orthogonal plane sections through `seed`, grown
// `extent` model units (extent / ℓ generations) each way.
ChebyshevNet crossNet(const GuideSurface& g, const Vec3& seed, const Vec3& n1, const Vec3& n2, double ell, double extent) {
  const GuideQueries q(g);
  IntegrationOptions o;
  o.edgeLength = ell;
  o.respectShearLimit = false;
  o.maxExtent = static_cast<int>(std::lround(extent / ell));
  return integrateCauchy(q, planeSectionNear(g, seed, n1, seed), planeSectionNear(g, seed, n2, seed), o).net;
}

}  // namespace

class TestCurvatureBudget : public QObject {
  Q_OBJECT
 private slots:
  void budgetsAreTwoPiAndFourGammaMax() {
    const GuideSurface sphere = makeExampleGuide("sphere", 32);
    const CurvatureBudget b = curvatureBudget(sphere, nullptr, kPi / 4);
    QCOMPARE(b.hazzidakisBudget, 2 * kPi);
    QVERIFY(std::abs(b.shearBudget - kPi) < 1e-15);
    QVERIFY(std::abs(b.guide.total - 4 * kPi) < 1e-9);  // Gauss–Bonnet, genus 0
    QVERIFY(std::abs(b.fractionOfHazzidakis - 2.0) < 1e-9);
    QVERIFY(std::abs(b.fractionOfShearBudget - 4.0) < 1e-9);
    QVERIFY(!b.covered && !b.net);
  }

  void aPlanarNetHoldsNoCurvature() {
    const ChebyshevNet net = makePlanarRhombicNet(6, 5, 1.0, kPi / 2 - 0.3);
    const NetCurvature k = netCurvature(net);
    QCOMPARE(k.interiorVertices, 5 * 4);
    QVERIFY(std::abs(k.total) < 1e-12);
    QVERIFY(std::abs(k.cellDeficit) < 1e-12);
  }

  // Under an integrated sphere net: the covered guide curvature is the
  // covered area / R² (to the polyhedral error), less than the whole 4π.
  void underANetOnTheSphereTheCurvatureIsTheCoveredShare() {
    const GuideSurface g = makeExampleGuide("sphere", 96);
    const GuideQueries q(g);
    const double R = kExampleSphereRadius;
    IntegrationOptions o;
    o.edgeLength = 10;
    o.respectShearLimit = false;
    o.maxExtent = 8;
    const ChebyshevNet net = integrateCauchy(q, planeSectionNear(g, Vec3::Zero(), Vec3(0, 1, 0), Vec3(0, 0, R)),
                                             planeSectionNear(g, Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 0, R)), o)
                                 .net;
    const CurvatureBudget b = curvatureBudget(g, &net, kPi / 4);
    QVERIFY(b.covered && b.net);
    QVERIFY(b.covered->total > 0 && b.covered->total < 4 * kPi);
    QCOMPARE(b.covered->negative, 0.0);
    double area = 0;
    for (const NetCell& c : net.cells()) {
      const Vec3 p0 = net.position(c.v[0]), p1 = net.position(c.v[1]), p2 = net.position(c.v[2]), p3 = net.position(c.v[3]);
      area += 0.5 * ((p1 - p0).cross(p2 - p0).norm() + (p2 - p0).cross(p3 - p0).norm());
    }
    // Guide vertices up to 0.1 ℓ past the net's edge still count.
    QVERIFY2(std::abs(b.covered->total - area / (R * R)) < 0.1 * area / (R * R),
             qPrintable(QString("%1 vs %2").arg(b.covered->total).arg(area / (R * R))));
    QVERIFY(std::abs(b.fractionOfShearBudget - b.covered->total / kPi) < 1e-12);
  }

  // 4γmax binds one axis-aligned rectangle (§3.1), not every net: a zig-zag
  // sleeve round the sphere's equator exists within γmax and covers far
  // more than π, which its domain's corners allow. The budget must not call
  // that net "over"; a Cauchy net that is one whole rectangle keeps 4γmax.
  void aNetIsJudgedAgainstItsOwnDomainsBound() {
    const GuideSurface g = makeExampleGuide("sphere", 96);
    const GuideQueries q(g);
    const double R = kExampleSphereRadius;
    IntegrationOptions o;
    o.edgeLength = R / 8;
    const GuideCurve equator = planeSectionNear(g, Vec3::Zero(), Vec3(0, 0, 1), Vec3(R, 0, 0));
    const ChebyshevNet sleeve = integrateZigZag(q, equator, o).net;
    QCOMPARE(sleeve.topology(), NetTopology::Cylinder);
    for (int c = 0; c < sleeve.cellCount(); ++c)
      for (double gamma : sleeve.cornerShear(c)) QVERIFY(std::abs(gamma) <= kPi / 4 + 1e-9);
    const CurvatureBudget b = curvatureBudget(g, &sleeve, kPi / 4);
    QVERIFY2(b.fractionOfShearBudget > 1.5, qPrintable(QString::number(b.fractionOfShearBudget)));  // one rectangle could not
    QVERIFY(b.domainCorners && !b.domainIsRectangle);
    QCOMPARE(b.domainShearBound, static_cast<double>(*b.domainCorners) * kPi / 4);
    QCOMPARE(b.domainHazzidakisBound, static_cast<double>(*b.domainCorners) * kPi / 2);
    QVERIFY(b.fractionOfDomainBound && !b.overDomainBound());
    QVERIFY(std::abs(*b.fractionOfDomainBound - b.fractionOfShearBudget * 4 / static_cast<double>(*b.domainCorners)) < 1e-12);

    // A Cauchy net grown 4 cells each way is a staircase diamond (28 corners);
    // cut to its cells with |i|, |j| < 2 it is one rectangle.
    ChebyshevNet patch = crossNet(g, Vec3(0, 0, R), Vec3(0, 1, 0), Vec3(1, 0, 0), R / 8, R / 2);
    QCOMPARE(*curvatureBudget(g, &patch, kPi / 4).domainCorners, 28LL);
    for (int c = 0; c < patch.cellCount(); ++c)
      if (std::abs(patch.cell(c).i + 0.5) > 2 || std::abs(patch.cell(c).j + 0.5) > 2) patch.setCellLive(c, false);
    QCOMPARE(patch.liveCellCount(), 16);
    const CurvatureBudget p = curvatureBudget(g, &patch, kPi / 4);
    QVERIFY2(p.domainIsRectangle, qPrintable(QString("%1 corners, %2 cells live of %3").arg(*p.domainCorners).arg(patch.liveCellCount()).arg(patch.cellCount())));
    QCOMPARE(*p.domainCorners, 4LL);
    QCOMPARE(*p.fractionOfDomainBound, p.fractionOfShearBudget);
    // A small γmax puts the same rectangle over its bound.
    const CurvatureBudget tight = curvatureBudget(g, &patch, 0.05);
    QVERIFY(tight.overDomainBound());
    // Without a net there is no domain: the rectangle's fraction is all.
    QVERIFY(!curvatureBudget(g, nullptr, kPi / 4).domainCorners);
  }

  // The curvature the net covers (Σ K_v − Σ D_c with the boundary angles in
  // the tangent plane) converges to the guide's ∫K dA over the net's cells as
  // ℓ halves three times, at first order at least, to within 10⁻³; the
  // vertex-defect sum alone does not on the saddle, where the skew cells hold
  // the curvature. Oracles: the exact spherical area, the saddle's K dA
  // integrated by quadrature.
  void theCurvatureTheNetCoversConvergesToTheGuides() {
    struct Case {
      const char* name;
      GuideSurface guide;
      Vec3 seed, n1, n2;
      std::function<double(const ChebyshevNet&)> exact;
    };
    const double R = kExampleSphereRadius;
    std::vector<Case> cases;
    cases.push_back({"sphere", makeExampleGuide("sphere", 256), Vec3(0, 0, R), Vec3(0, 1, 0), Vec3(1, 0, 0),
                     [R](const ChebyshevNet& n) { return sphericalAreaOfCells(n) * (R * R) / (R * R); }});
    cases.push_back({"saddle", makeExampleGuide("saddle", 240), Vec3::Zero(), Vec3(1, -1, 0), Vec3(1, 1, 0),
                     [](const ChebyshevNet& n) { return saddleCurvatureOfCells(n, 150.0); }});
    for (const Case& c : cases) {
      double previous = -1;
      for (const double ell : {16.0, 8.0, 4.0, 2.0}) {
        const ChebyshevNet net = crossNet(c.guide, c.seed, c.n1, c.n2, ell, 64);
        const GuideBvh bvh(c.guide);
        const NetCurvature k = netCurvature(net, guideNormalField(c.guide, bvh));
        const NetCurvature k3 = netCurvature(net);
        const double exact = c.exact(net);
        const double error = std::abs(k.covered - exact);
        qInfo("%s ℓ = %g: covered %.6f (3D angles %.6f), vertex defects %.6f, exact %.6f, error %.2e (3D %.2e)", c.name, ell,
              k.covered, k3.covered, k.total, exact, error, std::abs(k3.covered - exact));
        QVERIFY2(std::abs(k3.covered - (k3.total - k3.cellDeficit)) < 1e-12, c.name);
        // Each halving at least halves the error, down to the oracle's own
        // floor (the guide is a polyhedron: 10⁻³ of the value).
        const double floor = 1e-3 * std::abs(exact);
        if (previous >= 0)
          QVERIFY2(error <= std::max(0.55 * previous, floor), qPrintable(QString("%1 at ℓ = %2").arg(c.name).arg(ell)));
        previous = error;
        if (ell == 2.0) QVERIFY2(error <= floor, c.name);
        // The paper's vertex-defect K is no estimate on the saddle: the skew
        // cells hold the curvature.
        if (std::string(c.name) == "saddle") QVERIFY(std::abs(k.total - exact) > 0.5 * std::abs(exact));
      }
    }
  }

  void aRegionMaskCountsItsVertices() {
    const GuideSurface g = makeExampleGuide("sphere", 32);
    // The cap z > R/2, half-angle 60°: 2π(1 − cos 60°) = π, to the mesh's resolution.
    std::vector<char> cap(g.vertexCount(), 0);
    for (int v = 0; v < g.vertexCount(); ++v) cap[v] = g.position(v).z() > 0.5 * kExampleSphereRadius;
    const CurvatureBudget b = curvatureBudget(g, nullptr, kPi / 4, cap);
    QVERIFY(b.region);
    QVERIFY2(std::abs(b.region->total - kPi) < 0.1 * kPi, qPrintable(QString::number(b.region->total)));
  }
};

QTEST_APPLESS_MAIN(TestCurvatureBudget)
#include "test_curvature_budget.moc"
