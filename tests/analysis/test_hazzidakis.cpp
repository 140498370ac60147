// The Hazzidakis check (§3.1, Eq. 2) and its exact discrete identity
// (docs/analysis.md): on random translation nets (planar rhombi) Eq. 2 holds
// to rounding; on integrated nets (skew rhombi) on a sphere and a saddle the
// identity with its skew term holds to rounding; on the sphere a rectangle's
// ∫K equals its area / R² to discretization error; verdicts follow the 2π
// and 4γmax budgets.

#include <QRandomGenerator>

#include "analysis/hazzidakis.h"
#include "design/curve_tools.h"
#include "design/example_guides.h"
#include "design/integration.h"
#include "spatial/guide_queries.h"
#include "test_support.h"

#include <map>

using namespace wm;

namespace {

Vec3 randomUnit(QRandomGenerator& rng) {
  for (;;) {
    const Vec3 v(rng.generateDouble() * 2 - 1, rng.generateDouble() * 2 - 1, rng.generateDouble() * 2 - 1);
    if (v.norm() > 0.2 && v.norm() < 1) return v.normalized();
  }
}

// A discrete translation surface x(i, j) = Σ_{k<i} a_k + Σ_{l<j} b_l with
// random unit steps: every cell is a planar rhombus (§3.3, the translation step).
ChebyshevNet randomTranslationNet(int m, int n, double ell, quint32 seed) {
  QRandomGenerator rng(seed);
  std::vector<Vec3> a(m), b(n);
  // Random directions kept away from parallel, so no cell degenerates.
  const Vec3 base = randomUnit(rng);
  for (Vec3& s : a) s = ell * (base + 0.6 * randomUnit(rng)).normalized();
  const Vec3 side = base.unitOrthogonal();
  for (Vec3& s : b) s = ell * (side + 0.6 * randomUnit(rng)).normalized();
  ChebyshevNet net(ell);
  std::vector<std::vector<int>> id(m + 1, std::vector<int>(n + 1));
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j <= n; ++j) {
      Vec3 p = Vec3::Zero();
      for (int k = 0; k < i; ++k) p += a[k];
      for (int l = 0; l < j; ++l) p += b[l];
      id[i][j] = net.addVertex(p, i, j);
    }
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) net.addCell({id[i][j], id[i + 1][j], id[i + 1][j + 1], id[i][j + 1]}, i, j);
  return net;
}

// The cells of a net whose coordinates span [i0, i1) × [j0, j1).
ParamRect fullRect(const ChebyshevNet& net) {
  ParamRect r{INT_MAX, INT_MAX, INT_MIN, INT_MIN};
  for (const NetCell& c : net.cells()) {
    r.i0 = std::min(r.i0, c.i), r.j0 = std::min(r.j0, c.j);
    r.i1 = std::max(r.i1, c.i + 1), r.j1 = std::max(r.j1, c.j + 1);
  }
  return r;
}

// Area of the image of a rectangle (the cells' two triangles each); with
// `dual`, of the dual rectangle between the corner cells' centres: the first
// and last cells along each direction count half.
double imageArea(const ChebyshevNet& net, const ParamRect& r, bool dual) {
  auto w = [&](int k, int k0, int k1) { return !dual ? 1.0 : (k == k0 || k == k1 - 1 ? 0.5 : 1.0); };
  double area = 0;
  for (const NetCell& c : net.cells()) {
    if (c.i < r.i0 || c.i >= r.i1 || c.j < r.j0 || c.j >= r.j1) continue;
    const Vec3 p0 = net.position(c.v[0]), p1 = net.position(c.v[1]), p2 = net.position(c.v[2]), p3 = net.position(c.v[3]);
    area += w(c.i, r.i0, r.i1) * w(c.j, r.j0, r.j1) * 0.5 * ((p1 - p0).cross(p2 - p0).norm() + (p2 - p0).cross(p3 - p0).norm());
  }
  return area;
}

// The exact area of the geodesic quad (a, b, c, d) on the unit sphere, by two
// spherical triangles.
double sphericalQuadArea(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 p = a.normalized(), q = b.normalized(), r = c.normalized(), t = d.normalized();
  return std::abs(test::sphericalTriangleArea(p, q, r) + test::sphericalTriangleArea(p, r, t));
}

// The block of cells of `r`, pushed onto the unit sphere: the geodesic
// polygon through its boundary vertices (cell by cell). The dual rectangle:
// the geodesic polygon through the boundary cells' centres, tiled by the quads
// of the four cell centres around each interior vertex.
double exactBlockArea(const ChebyshevNet& net, const ParamRect& r) {
  double a = 0;
  for (const NetCell& c : net.cells())
    if (c.live && c.i >= r.i0 && c.i < r.i1 && c.j >= r.j0 && c.j < r.j1)
      a += sphericalQuadArea(net.position(c.v[0]), net.position(c.v[1]), net.position(c.v[2]), net.position(c.v[3]));
  return a;
}
double exactDualArea(const ChebyshevNet& net, const ParamRect& r) {
  std::map<std::pair<int, int>, Vec3> centre;
  for (const NetCell& c : net.cells())
    if (c.live) centre[{c.i, c.j}] = 0.25 * (net.position(c.v[0]) + net.position(c.v[1]) + net.position(c.v[2]) + net.position(c.v[3]));
  double a = 0;
  for (int i = r.i0 + 1; i < r.i1; ++i)
    for (int j = r.j0 + 1; j < r.j1; ++j)
      a += sphericalQuadArea(centre.at({i - 1, j - 1}), centre.at({i, j - 1}), centre.at({i, j}), centre.at({i - 1, j}));
  return a;
}

struct IntegratedNet {
  GuideSurface guide;
  ChebyshevNet net;
};

IntegratedNet sphereNet(double ell, int guideResolution = 128) {
  IntegratedNet out{makeExampleGuide("sphere", guideResolution), ChebyshevNet()};
  const GuideQueries q(out.guide);
  const double R = kExampleSphereRadius;
  const GuideCurve a = planeSectionNear(out.guide, Vec3::Zero(), Vec3(0, 1, 0), Vec3(0, 0, R));
  const GuideCurve b = planeSectionNear(out.guide, Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 0, R));
  IntegrationOptions o;
  o.edgeLength = ell;
  o.respectShearLimit = false;
  o.maxExtent = static_cast<int>(2 * 50 / ell);
  out.net = integrateCauchy(q, a, b, o).net;
  return out;
}

IntegratedNet saddleNet(double ell) {
  IntegratedNet out{makeExampleGuide("saddle", 60), ChebyshevNet()};
  const GuideQueries q(out.guide);
  const GuideCurve a = planeSectionNear(out.guide, Vec3::Zero(), Vec3(1, -1, 0), Vec3::Zero());
  const GuideCurve b = planeSectionNear(out.guide, Vec3::Zero(), Vec3(1, 1, 0), Vec3::Zero());
  IntegrationOptions o;
  o.edgeLength = ell;
  out.net = integrateCauchy(q, a, b, o).net;
  return out;
}

}  // namespace

class TestHazzidakis : public QObject {
  Q_OBJECT
 private slots:
  void hazzidakisHoldsExactlyOnRandomTranslationNets() {
    for (quint32 seed = 1; seed <= 20; ++seed) {
      const ChebyshevNet net = randomTranslationNet(3 + seed % 5, 2 + seed % 4, 1.0 + 0.1 * seed, seed);
      const HazzidakisCheck h = checkHazzidakis(net, fullRect(net), kPi / 4);
      QVERIFY2(std::abs(h.skewTerm) < 1e-9, qPrintable(QString::number(h.skewTerm)));  // planar rhombi
      QVERIFY2(std::abs(h.netCurvature - h.hazzidakis) < 1e-9,
               qPrintable(QString("seed %1: Σ K_v %2, 2π − Σα %3").arg(seed).arg(h.netCurvature).arg(h.hazzidakis)));
      QVERIFY(std::abs(h.identityResidual) < 1e-9);
      QVERIFY(h.maxOppositeAngleGap < 1e-9);
    }
  }

  void theIdentityHoldsOnSubrectanglesToo() {
    const ChebyshevNet net = randomTranslationNet(7, 6, 2.0, 99);
    for (const ParamRect& r : {ParamRect{1, 1, 4, 5}, ParamRect{2, 0, 7, 3}, ParamRect{0, 2, 1, 6}, ParamRect{3, 3, 4, 4}}) {
      const HazzidakisCheck h = checkHazzidakis(net, r, kPi / 4);
      QVERIFY2(std::abs(h.netCurvature - h.hazzidakis) < 1e-9, qPrintable(QString::number(h.netCurvature - h.hazzidakis)));
    }
    // A single cell has no interior vertex: 2π − Σα is the planar cell's 0.
    QVERIFY(std::abs(checkHazzidakis(net, {3, 3, 4, 4}, kPi / 4).hazzidakis) < 1e-9);
  }

  void theSkewIdentityHoldsOnIntegratedSphereAndSaddleNets() {
    for (const IntegratedNet& n : {sphereNet(8), saddleNet(8)}) {
      const ParamRect r = fullRect(n.net);
      // Cauchy nets grow a full rectangle of cells around the seed; take the
      // largest block of live cells in it.
      int checked = 0;
      for (const ParamRect& sub : {ParamRect{r.i0 + 1, r.j0 + 1, r.i1 - 1, r.j1 - 1}, ParamRect{0, 0, 4, 3},
                                   ParamRect{-3, -2, 2, 3}}) {
        HazzidakisCheck h;
        try {
          h = checkHazzidakis(n.net, sub, kPi / 4);
        } catch (const WireMeshError&) {
          continue;  // not every cell exists on this net
        }
        qInfo("%s [%d,%d)×[%d,%d): Σ K_v %.6g, 2π − Σα %.6g, skew %.3g, residual %.2g", n.guide.sourceName().c_str(), sub.i0,
              sub.i1, sub.j0, sub.j1, h.netCurvature, h.hazzidakis, h.skewTerm, h.identityResidual);
        QVERIFY2(std::abs(h.identityResidual) < 1e-9, qPrintable(QString::number(h.identityResidual)));
        QVERIFY(std::abs(h.skewTerm) > 1e-8);  // the cells are skew: the term matters
        ++checked;
      }
      QVERIFY2(checked >= 2, qPrintable(QString("%1 rectangles checked on %2").arg(checked).arg(n.guide.sourceName().c_str())));
    }
  }

  // On the sphere of radius R, ∫_D K dA = area / R². Eq. 2's 2π − Σα measures
  // the dual rectangle between the corner cells' centres (docs/analysis.md)
  // and equals its area / R² to the guide's polyhedral error (2·10⁻⁴ here, at
  // both ℓ); the guide's angle defects under it agree within 5%, and under
  // the whole block of cells they give the block's.
  void sphereRectangleCurvatureIsItsAreaOverRSquared() {
    const double R = kExampleSphereRadius;
    for (double ell : {12.0, 6.0}) {
      const IntegratedNet n = sphereNet(ell, 160);
      const int m = static_cast<int>(std::lround(36 / ell));
      const ParamRect r{0, 0, m, m};
      const HazzidakisCheck h = checkHazzidakis(n.net, r, kPi / 4, &n.guide);
      const double dual = imageArea(n.net, r, true) / (R * R), block = imageArea(n.net, r, false) / (R * R);
      const double err = std::abs(h.hazzidakis - dual) / dual;
      qInfo("ℓ = %g: dual area/R² %.5f, 2π − Σα %.5f, guide (dual) %.5f; block area/R² %.5f, guide (cells) %.5f", ell, dual,
            h.hazzidakis, *h.guideCurvatureDual, block, *h.guideCurvatureCells);
      QVERIFY2(err < 1e-3, qPrintable(QString::number(err)));
      QVERIFY2(std::abs(*h.guideCurvatureDual - dual) < 0.05 * dual, qPrintable(QString::number(*h.guideCurvatureDual)));
      QVERIFY2(std::abs(*h.guideCurvatureCells - block) < 0.05 * block, qPrintable(QString::number(*h.guideCurvatureCells)));
      QVERIFY(std::abs(h.guideResidual - (*h.guideCurvatureDual - h.hazzidakis)) < 1e-15);
    }
  }

  // Both regions, against exact spherical polygon areas on the sphere of
  // radius R (∫K dA = area / R²): the block the user selected and the dual
  // rectangle Eq. 2 measures. The check's flat areas agree to the chords'
  // O(ℓ²/R²); the block's covered curvature is Gauss–Bonnet of its boundary
  // and agrees to rounding; the guide's under each, to its vertex assignment;
  // and the verdict is about the block.
  void bothRegionsAgreeWithExactSphericalAreas() {
    const double R = kExampleSphereRadius;
    for (double ell : {12.0, 6.0}) {
      const IntegratedNet n = sphereNet(ell, 160);
      const int m = static_cast<int>(std::lround(36 / ell));
      const ParamRect r{-m / 2, -m / 2, m, m - 1};
      const HazzidakisCheck h = checkHazzidakis(n.net, r, kPi / 4, &n.guide);
      const double block = exactBlockArea(n.net, r), dual = exactDualArea(n.net, r);
      qInfo("ℓ = %g: block %.6f (flat %.6f, covered %.6f, guide %.6f), dual %.6f (flat %.6f, 2π − Σα %.6f, guide %.6f)", ell,
            block, h.blockArea / (R * R), h.blockNetCurvature, *h.guideCurvatureCells, dual, h.dualArea / (R * R), h.hazzidakis,
            *h.guideCurvatureDual);
      QVERIFY(dual < 0.9 * block);  // two different regions
      QVERIFY2(std::abs(h.blockArea / (R * R) - block) < 1e-2 * block, "block area");
      QVERIFY2(std::abs(h.dualArea / (R * R) - dual) < 1e-2 * dual, "dual area");
      QVERIFY2(std::abs(h.blockNetCurvature - block) < 1e-6 * block, "the block's covered curvature");
      QVERIFY2(std::abs(h.hazzidakis - dual) < 1e-2 * dual, "2π − Σα");
      QVERIFY2(std::abs(*h.guideCurvatureCells - block) < 0.05 * block, "the guide under the block");
      QVERIFY2(std::abs(*h.guideCurvatureDual - dual) < 0.05 * dual, "the guide under the dual rectangle");
      QCOMPARE(h.curvatureUsed, *h.guideCurvatureCells);
      QVERIFY(QString::fromStdString(h.verdict).contains(QString("selected %1 × %2 cells").arg(r.width()).arg(r.height())));
      // Without a guide the verdict judges Eq. 2's dual rectangle, and says so.
      const HazzidakisCheck bare = checkHazzidakis(n.net, r, kPi / 4);
      QCOMPARE(bare.curvatureUsed, bare.hazzidakis);
      QVERIFY(QString::fromStdString(bare.verdict).contains("dual rectangle"));
    }
  }

  void verdictsFollowTheTwoBudgets() {
    // Planar: no curvature at all, realizable within any shear limit.
    const ChebyshevNet flat = makePlanarRhombicNet(5, 4, 1.0, kPi / 2 - 0.2);
    HazzidakisCheck h = checkHazzidakis(flat, {0, 0, 5, 4}, kPi / 4);
    QVERIFY(h.realizable && h.realizableWithinShearLimit);
    QVERIFY(std::abs(h.hazzidakis) < 1e-12);
    QVERIFY(QString::fromStdString(h.verdict).contains("within the shear limit"));
    // A large rectangle on the sphere: its curvature exceeds 4γmax for a small γmax.
    const IntegratedNet n = sphereNet(8);
    h = checkHazzidakis(n.net, {0, 0, 5, 5}, 0.01);
    QVERIFY2(h.realizable && !h.realizableWithinShearLimit, h.verdict.c_str());
    QVERIFY(QString::fromStdString(h.verdict).contains("not within the shear limit"));
    QVERIFY(!h.contradictedByTheNet);  // the net's corners are far beyond 0.01
  }

  // A net whose every corner over a block is within γmax is a construction:
  // its corner angles keep Eq. 2's dual rectangle within 4γmax (the
  // discrete identity), but the guide under the whole block holds the
  // half-cell strip more. Where that tips the block over 4γmax, the verdict
  // must not stand alone against the net in front of the user.
  void aVerdictTheNetContradictsSaysSo() {
    const IntegratedNet n = sphereNet(8);
    const ParamRect r{-4, -4, 4, 4};  // 8 × 8 cells round the seed, shear up to 4.5° at the corners
    const double g = checkHazzidakis(n.net, r, kPi / 4, &n.guide).blockMaxShear;
    QVERIFY(g > 0.05);
    // γmax = the net's own largest shear over the block: it meets γmax there.
    const HazzidakisCheck met = checkHazzidakis(n.net, r, g, &n.guide);
    QVERIFY2(std::abs(met.hazzidakis) <= 4 * g + 1e-12, met.verdict.c_str());
    QVERIFY2(*met.guideCurvatureCells > 4 * g, met.verdict.c_str());  // the block's strip tips it over
    QVERIFY(!met.realizableWithinShearLimit && met.contradictedByTheNet);
    QVERIFY2(QString::fromStdString(met.verdict).contains("yet this net covers the block with every corner within γmax"),
             met.verdict.c_str());
    // A γmax the net breaks by more than the tolerance: no contradiction, the verdict stands.
    const HazzidakisCheck broken = checkHazzidakis(n.net, r, g - 0.01, &n.guide);
    QVERIFY(!broken.realizableWithinShearLimit && !broken.contradictedByTheNet);
    QVERIFY(!QString::fromStdString(broken.verdict).contains("yet this net"));
  }

  void aRectangleWithMissingOrCutCellsIsRefusedByName() {
    ChebyshevNet net = makePlanarRhombicNet(4, 4, 1.0, kPi / 2);
    WM_EXPECT_ERROR(checkHazzidakis(net, {0, 0, 5, 4}, kPi / 4), ErrorKind::Usage, "cell (4, 0)");
    for (int c = 0; c < net.cellCount(); ++c)
      if (net.cell(c).i == 1 && net.cell(c).j == 2) net.setCellLive(c, false);
    WM_EXPECT_ERROR(checkHazzidakis(net, {0, 0, 4, 4}, kPi / 4), ErrorKind::Usage, "cell (1, 2)", "missing or cut");
    WM_EXPECT_ERROR(checkHazzidakis(net, {2, 2, 2, 4}, kPi / 4), ErrorKind::Usage, "no cells");
  }

  // With no rectangle chosen the check starts from the whole net, or, when a
  // cell of its bounds is missing or cut, from the largest live rectangle
  // around the cell nearest (0, 0) — one the check accepts.
  void theDefaultRectangleIsTheWholeNetOrTheLargestLiveOne() {
    ChebyshevNet net = makePlanarRhombicNet(8, 6, 1.0, kPi / 2);  // cells (0..7, 0..5)
    const auto whole = defaultCheckRectangle(net);
    QVERIFY(whole && whole->i0 == 0 && whole->j0 == 0 && whole->i1 == 8 && whole->j1 == 6);
    for (int c = 0; c < net.cellCount(); ++c)
      if (net.cell(c).i == 4 && net.cell(c).j == 2) net.setCellLive(c, false);
    const auto part = defaultCheckRectangle(net);
    QVERIFY(part.has_value());
    QVERIFY(part->i0 <= 0 && part->j0 <= 0 && part->i1 > 0 && part->j1 > 0);  // holds the seed cell (0, 0)
    QVERIFY(!(part->i0 <= 4 && 4 < part->i1 && part->j0 <= 2 && 2 < part->j1));  // not the cut cell
    QVERIFY(part->width() * part->height() >= 4 * 6);  // columns 0..3 are all live
    checkHazzidakis(net, *part, kPi / 4);              // accepted: no throw
    for (int c = 0; c < net.cellCount(); ++c) net.setCellLive(c, false);
    QVERIFY(!defaultCheckRectangle(net).has_value());
  }

  void theLargestRealizableRectangleStaysWithinTheBudget() {
    const IntegratedNet n = sphereNet(8);
    const double gammaMax = 0.1;
    const auto r = largestRealizableRectangle(n.net, 0, 0, gammaMax);
    QVERIFY(r.has_value());
    const HazzidakisCheck h = checkHazzidakis(n.net, *r, gammaMax);
    QVERIFY(std::abs(h.hazzidakis) <= 4 * gammaMax);
    QVERIFY(r->width() * r->height() > 1);
    // No side can grow without leaving the budget or the live cells.
    for (const ParamRect& g : {ParamRect{r->i0 - 1, r->j0, r->i1, r->j1}, ParamRect{r->i0, r->j0, r->i1 + 1, r->j1},
                               ParamRect{r->i0, r->j0 - 1, r->i1, r->j1}, ParamRect{r->i0, r->j0, r->i1, r->j1 + 1}}) {
      try {
        QVERIFY(std::abs(checkHazzidakis(n.net, g, gammaMax).hazzidakis) > 4 * gammaMax);
      } catch (const WireMeshError&) {
      }
    }
  }

  // Summed over a domain's cells, Eq. 2 telescopes to the domain's corners
  // (∫K = Σ c(v) γ(v)): 4 for a rectangle, 6 for an L, 8 round a hole, 2 at
  // a vertex where two cells touch diagonally, none along a straight rim —
  // so a whole band round an (n, 0) cylinder has no corners at all, and a
  // notch in its rim gives it four.
  void theDomainsCornersAreWhereHazzidakisTelescopes() {
    auto corners = [](const ChebyshevNet& net) { return parameterDomainCorners(net); };
    auto without = [](int ni, int nj, std::initializer_list<std::pair<int, int>> cut) {
      ChebyshevNet net = makePlanarRhombicNet(ni, nj, 1.0, 1.2);
      for (int c = 0; c < net.cellCount(); ++c)
        for (const auto& [i, j] : cut)
          if (net.cell(c).i == i && net.cell(c).j == j) net.setCellLive(c, false);
      return net;
    };
    const ParameterDomainCorners rect = corners(makePlanarRhombicNet(7, 4, 1.0, 1.2));
    QCOMPARE(rect.corners, 4LL);
    QVERIFY(rect.rectangle);
    QCOMPARE(corners(without(2, 2, {{1, 1}})).corners, 6LL);          // an L
    QCOMPARE(corners(without(3, 3, {{1, 1}})).corners, 8LL);          // a hole
    const ParameterDomainCorners touching = corners(without(2, 2, {{1, 0}, {0, 1}}));
    QCOMPARE(touching.corners, 8LL);  // 6 convex corners and the shared vertex twice
    QVERIFY(!touching.rectangle);
    QVERIFY(!corners(without(3, 3, {{1, 1}})).rectangle);
    QVERIFY(!corners(without(3, 3, {{2, 2}})).rectangle);
    // A cell laid twice over the same coordinates (a parametric overlap) counts twice.
    ChebyshevNet twice = makePlanarRhombicNet(1, 1, 1.0, 1.2);
    twice.addCell(twice.cell(0).v, 0, 0);
    QCOMPARE(corners(twice).corners, 8LL);
    QVERIFY(!corners(twice).rectangle);
    // The cylinder's rims are straight lines of the lattice once (n, j) is (0, j).
    ChebyshevNet tube = test::squareCylinder(12, 5);
    const ParameterDomainCorners band = corners(tube);
    QCOMPARE(band.corners, 0LL);
    QVERIFY(!band.rectangle);
    for (int c = 0; c < tube.cellCount(); ++c)
      if (tube.cell(c).i == 11 && tube.cell(c).j == 0) tube.setCellLive(c, false);
    QCOMPARE(corners(tube).corners, 4LL);
    // A zig-zag net from a closed loop (period (n, n)): its rims are staircases.
    const GuideSurface cyl = makeExampleGuide("sphere", 48);
    const GuideQueries q(cyl);
    IntegrationOptions o;
    o.edgeLength = 10;
    const double R = kExampleSphereRadius;
    const GuideCurve loop = planeSectionNear(cyl, Vec3::Zero(), Vec3(0, 0, 1), Vec3(R, 0, 0));
    const ChebyshevNet zigzag = integrateZigZag(q, loop, o).net;
    QCOMPARE(zigzag.topology(), NetTopology::Cylinder);
    QVERIFY(corners(zigzag).corners > 2 * zigzag.period()[0]);
  }

  // On the saddle the skew cells hold the curvature and Σ K_v reads ≈ 0 over
  // any rectangle; the scan judges Eq. 2's corner angles, so a small γmax
  // stops it well inside the net.
  void theScanStopsOnTheSaddleToo() {
    const IntegratedNet n = saddleNet(8);
    const double gammaMax = 0.02;
    const auto r = largestRealizableRectangle(n.net, 0, 0, gammaMax);
    QVERIFY(r.has_value());
    const HazzidakisCheck h = checkHazzidakis(n.net, *r, gammaMax, &n.guide);
    QVERIFY(std::abs(h.hazzidakis) <= 4 * gammaMax);
    QVERIFY2(r->width() * r->height() < n.net.liveCellCount() / 4,
             qPrintable(QString("%1 of %2 cells").arg(r->width() * r->height()).arg(n.net.liveCellCount())));
    QVERIFY(std::abs(*h.guideCurvatureDual) < 2 * 4 * gammaMax);  // the guide agrees it is near the budget
  }
};

QTEST_APPLESS_MAIN(TestHazzidakis)
#include "test_hazzidakis.moc"
