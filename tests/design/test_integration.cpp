// Phase I integration (§3.3) against theory: exact lattices on a plane, exact
// translation surfaces, the Hazzidakis formula on the sphere, constant shear on
// the cylinder, and every failure mode produced on purpose.

#include <map>

#include "analysis/curvature.h"
#include "core/guide_surface.h"
#include "design/curve_tools.h"
#include "design/example_guides.h"
#include "design/integration.h"
#include "operations/design_tools.h"
#include "solvers/problem/net_metrics.h"
#include "spatial/guide_queries.h"
#include "test_support.h"

using namespace wm;

namespace {

// A triangulated patch of a parametric surface over [u0,u1]×[v0,v1].
GuideSurface patch(const std::function<Vec3(double, double)>& f, double u0, double u1, double v0, double v1, int n,
                   const std::string& name) {
  TriangleSoup s;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.vertices.push_back(f(u0 + (u1 - u0) * i / n, v0 + (v1 - v0) * j / n));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      s.faces.push_back({a, b, d});
      s.faces.push_back({a, d, c});
    }
  return GuideSurface::fromSoup(s, name);
}

// The open side of a regular prism about the z axis (radius R, height H,
// `sides` faces around, 40 rows up): a cylinder when `sides` is large.
GuideSurface prism(double R, double H, int sides, const std::string& name) {
  TriangleSoup s;
  const int nv = 40;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < sides; ++i) {
      const double t = 2 * kPi * i / sides;
      s.vertices.push_back(Vec3(R * std::cos(t), R * std::sin(t), H * j / nv));
    }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < sides; ++i) {
      const int a = j * sides + i, b = j * sides + (i + 1) % sides, c = a + sides, d = b + sides;
      s.faces.push_back({a, b, d});
      s.faces.push_back({a, d, c});
    }
  return GuideSurface::fromSoup(s, name);
}

void checkOnGuideWithExactEdges(const GuideQueries& q, const ChebyshevNet& net) {
  const double diag = q.guide().boundingBox().diagonal();
  for (int v = 0; v < net.vertexCount(); ++v) QVERIFY(q.closestPoint(net.position(v)).distance <= 1e-9 * diag);
  for (const WireEdge& e : net.wireEdges()) QVERIFY(std::abs(net.edgeLengthError(e)) < 1e-9);
}

int countStops(const IntegrationResult& r, FrontStop s) {
  int n = 0;
  for (const auto& m : r.markers) n += m.reason == s;
  return n;
}

// Area of a cell split into two triangles.
double cellArea(const ChebyshevNet& net, int c) {
  const auto v = net.cellCorners(c);
  const Vec3 a = net.position(v[0]), b = net.position(v[1]), cc = net.position(v[2]), d = net.position(v[3]);
  return 0.5 * ((b - a).cross(cc - a).norm() + (cc - a).cross(d - a).norm());
}

// Area from the origin to the centre of cell (u−1, v−1) in the quadrant with
// signs (si, sj): full cells inside, half cells on the far row and column, a
// quarter of the far cell. −1 if a cell is missing.
double centredRectangleArea(const ChebyshevNet& net, int si, int sj, int u, int v = -1) {
  if (v < 0) v = u;
  std::map<std::pair<int, int>, int> at;
  for (int c = 0; c < net.cellCount(); ++c) at[{net.cell(c).i, net.cell(c).j}] = c;
  double area = 0;
  for (int a = 0; a < u; ++a)
    for (int b = 0; b < v; ++b) {
      auto it = at.find({si > 0 ? a : -1 - a, sj > 0 ? b : -1 - b});
      if (it == at.end()) return -1;
      const double w = (a == u - 1 ? 0.5 : 1.0) * (b == v - 1 ? 0.5 : 1.0);
      area += w * cellArea(net, it->second);
    }
  return area;
}

}  // namespace

class TestIntegration : public QObject {
  Q_OBJECT
 private slots:
  void planeWithTwoLinesGivesTheExactRhombicLattice() {
    const GuideSurface g = patch([](double u, double v) { return Vec3(u, v, 0); }, -50, 50, -50, 50, 20, "plane");
    const GuideQueries q(g);
    const double alpha = 1.2, ell = 4.0;
    GuideCurve a, b;
    a.points = {Vec3(-45, 0, 0), Vec3(45, 0, 0)};
    b.points = {-40 * Vec3(std::cos(alpha), std::sin(alpha), 0), 40 * Vec3(std::cos(alpha), std::sin(alpha), 0)};
    IntegrationOptions o;
    o.edgeLength = ell;
    o.respectShearLimit = false;
    const IntegrationResult r = integrateCauchy(q, a, b, o);
    QVERIFY(r.cellCount() > 200);
    checkOnGuideWithExactEdges(q, r.net);
    for (int c = 0; c < r.net.cellCount(); ++c)
      for (double gamma : r.net.cornerShear(c)) {
        const double angle = kPi / 2 - gamma;
        QVERIFY2(std::abs(angle - alpha) < 1e-9 || std::abs(angle - (kPi - alpha)) < 1e-9, qPrintable(QString::number(angle)));
      }
    // Lattice positions: vertex (i, j) = i·ℓ·e_a + j·ℓ·e_b.
    const Vec3 ea(1, 0, 0), eb(std::cos(alpha), std::sin(alpha), 0);
    for (const NetVertex& v : r.net.vertices()) QVERIFY((v.position - ell * (v.i * ea + v.j * eb)).norm() < 1e-8);
    QVERIFY(countStops(r, FrontStop::GuideBoundary) > 0);  // the square ends
  }

  void translationIntegrationReproducesTheTranslationSurface() {
    // r(u, v) = a(u) + b(v) with polylines a, b sampled at chord ℓ from a common origin.
    const double ell = 3.0;
    GuideCurve a, b;
    Vec3 pa(0, 0, 0), pb(0, 0, 0);
    a.points.push_back(pa);
    b.points.push_back(pb);
    for (int k = 1; k <= 20; ++k) {
      pa += ell * Vec3(std::cos(0.1 * k), 0.2 * std::sin(0.3 * k), std::sin(0.1 * k)).normalized();
      pb += ell * Vec3(0.1 * std::cos(0.2 * k), 1.0, 0.4 * std::cos(0.25 * k)).normalized();
      a.points.push_back(pa);
      b.points.push_back(pb);
    }
    IntegrationOptions o;
    o.edgeLength = ell;
    o.respectShearLimit = false;
    const IntegrationResult r = integrateTranslation(a, b, o);
    QCOMPARE(r.cellCount(), 20 * 20);
    for (const NetVertex& v : r.net.vertices())
      QVERIFY2((v.position - (a.points[v.i] + b.points[v.j])).norm() < 1e-9, qPrintable(QString("%1 %2").arg(v.i).arg(v.j)));
    for (const WireEdge& e : r.net.wireEdges()) QVERIFY(std::abs(r.net.edgeLengthError(e)) < 1e-9);
  }

  void interpolationOnFinerTriangulationsConvergesToTheTranslationSurface() {
    // Smooth translation surface r(u, v) = (u, v, f(u) + h(v)).
    auto r = [](double u, double v) { return Vec3(u, v, 8 * std::sin(u / 15) + 6 * std::cos(v / 12)); };
    const double ell = 5.0;
    // Exact Chebyshev net of the smooth surface: a(u_i) + b(v_j) with chord ℓ along the profile curves.
    auto profile = [&](bool alongU) {
      GuideCurve c;
      for (int k = -400; k <= 400; ++k) {
        const double t = 60.0 * k / 400;
        c.points.push_back(alongU ? r(t, 0) : r(0, t));
      }
      return c;
    };
    const GuideCurve cu = profile(true), cv = profile(false);
    IntegrationOptions o;
    o.edgeLength = ell;
    o.respectShearLimit = false;
    double previous = 1e9;
    for (int n : {30, 60, 120}) {
      const GuideSurface g = patch(r, -60, 60, -60, 60, n, "translation surface");
      const GuideQueries q(g);
      // Curves on this triangulation: plane sections through the axes.
      const GuideCurve a = planeSectionNear(g, Vec3::Zero(), Vec3(0, 1, 0), Vec3::Zero());
      const GuideCurve b = planeSectionNear(g, Vec3::Zero(), Vec3(1, 0, 0), Vec3::Zero());
      const IntegrationResult res = integrateCauchy(q, a, b, o);
      const IntegrationResult exact = integrateTranslation(cu, cv, o);
      // Compare vertex (i, j) in the central region |i|, |j| ≤ 6.
      double err = 0;
      for (const NetVertex& v : res.net.vertices()) {
        if (std::abs(v.i) > 6 || std::abs(v.j) > 6) continue;
        for (const NetVertex& w : exact.net.vertices())
          if (w.i == v.i && w.j == v.j) err = std::max(err, (v.position - w.position).norm());
      }
      QVERIFY2(err < previous, qPrintable(QString("n=%1 err=%2 prev=%3").arg(n).arg(err).arg(previous)));
      previous = err;
    }
    QVERIFY(previous < 0.5);
  }

  // Hazzidakis (Eq. 2) on a sphere: the image of [0,u]×[0,v] from Cauchy data
  // on orthogonal great circles has area R²·|γ| at its far corner.
  void sphereRectanglesObeyHazzidakis() {
    const GuideSurface g = makeExampleGuide("sphere", 256);  // fine, so the polyhedral error stays below ℓ's
    const GuideQueries q(g);
    const double R = kExampleSphereRadius;
    const GuideCurve a = planeSectionNear(g, Vec3::Zero(), Vec3(0, 1, 0), Vec3(0, 0, R));
    const GuideCurve b = planeSectionNear(g, Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 0, R));
    double previous = 1e9;
    for (double ell : {16.0, 8.0}) {
      IntegrationOptions o;
      o.edgeLength = ell;
      o.respectShearLimit = false;
      o.maxExtent = static_cast<int>(2 * 60 / ell);
      // Start at the north pole: rotate the curves' first point there by sampling from it.
      const IntegrationResult r = integrateCauchy(q, a, b, o);
      checkOnGuideWithExactEdges(q, r.net);
      // The shear of cell (m−1, m−1) is the shear at the cell's centre, so the
      // rectangle it closes runs from the origin to that centre: full cells
      // inside, half cells along its far edges, a quarter of the corner cell.
      const int m = static_cast<int>(std::lround(48 / ell));
      const double area = centredRectangleArea(r.net, 1, 1, m);
      int farCell = -1;
      for (int c = 0; c < r.net.cellCount(); ++c)
        if (r.net.cell(c).i == m - 1 && r.net.cell(c).j == m - 1) farCell = c;
      QVERIFY(farCell >= 0);
      QVERIFY(area > 0);
      const double gamma = r.net.cornerShear(farCell)[2];
      const double err = std::abs(area - R * R * std::abs(gamma)) / (R * R * std::abs(gamma));
      qInfo("Hazzidakis on the sphere: ℓ = %g, area %g, R²|γ| %g, relative error %g", ell, area, R * R * std::abs(gamma), err);
      QVERIFY2(err < previous, qPrintable(QString("ℓ=%1 rel err %2").arg(ell).arg(err)));
      previous = err;
    }
    QVERIFY(previous < 0.02);
  }

  // Two great circles cross twice (the poles). The net starts at the first
  // crossing along curve A, whatever rounding makes of the two closest
  // pairs, or at the one nearest the point given; either way the notes list
  // both crossings.
  void curvesThatCrossTwiceStartWhereTheRuleOrThePointSays() {
    const GuideSurface g = makeExampleGuide("sphere", 64);
    const GuideQueries q(g);
    const double R = kExampleSphereRadius;
    const GuideCurve a = planeSectionNear(g, Vec3::Zero(), Vec3(0, 1, 0), Vec3(0, 0, R));
    const GuideCurve b = planeSectionNear(g, Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 0, R));
    const Vec3 north(0, 0, R), south(0, 0, -R);
    auto arc = [&](const Vec3& x) {
      const PolylinePosition p = closestPosition(a, x);
      return p.segment + p.t;
    };
    const Vec3 first = arc(north) < arc(south) ? north : south, second = arc(north) < arc(south) ? south : north;
    auto origin = [](const IntegrationResult& r) {
      for (const NetVertex& v : r.net.vertices())
        if (v.i == 0 && v.j == 0) return v.position;
      return Vec3(Vec3::Constant(1e300));
    };
    auto listsBoth = [](const IntegrationResult& r) {
      for (const std::string& n : r.notes)
        if (n.find("the curves cross 2 times") != std::string::npos) return true;
      return false;
    };
    IntegrationOptions o;
    o.edgeLength = 10;
    o.maxExtent = 4;
    const double tolerance = 0.02 * R;  // the poles of a faceted sphere, and the curves' samples
    const IntegrationResult byRule = integrateCauchy(q, a, b, o);
    QVERIFY2((origin(byRule) - first).norm() < tolerance, qPrintable(QString::number((origin(byRule) - first).norm())));
    QVERIFY(listsBoth(byRule));
    o.cauchyAt = second + Vec3(0.1 * R, 0, 0);
    const IntegrationResult byPoint = integrateCauchy(q, a, b, o);
    QVERIFY2((origin(byPoint) - second).norm() < tolerance, qPrintable(QString::number((origin(byPoint) - second).norm())));
    QVERIFY(listsBoth(byPoint));
    // Curves that cross once (an arc of curve B's circle over the north
    // pole) say nothing of it.
    std::vector<Vec3> picks;
    for (int k = -3; k <= 6; ++k) picks.push_back(R * Vec3(0, std::sin(0.1 * k), std::cos(0.1 * k)));
    const GuideCurve quarter = projectPolyline(q, picks, false, 5);
    o.cauchyAt.reset();
    const IntegrationResult once = integrateCauchy(q, a, quarter, o);
    QVERIFY((origin(once) - north).norm() < tolerance);
    for (const std::string& n : once.notes) QVERIFY2(n.find("cross") == std::string::npos, n.c_str());
  }

  // With |γ| ≤ π/4 at every corner, a quadrant's rectangle [0,u]×[0,v] has
  // area R²(2π − Σα) ≤ R²·γmax = πR²/4 — exactly in the smooth limit. The
  // discrete net's shear along the geodesic axes is O(ℓ) instead of 0, so the
  // excess over πR²/4 must be small and shrink with ℓ.
  void shearBoundLimitsEachQuadrantToAQuarterOfPiRSquared() {
    for (double ell : {10.0, 5.0}) {
      const double excess = largestRectangleExcess(ell);
      qInfo("ℓ = %g: largest complete rectangle / (πR²/4) = %g", ell, 1 + excess);
      QVERIFY(excess < 0.01);
    }
  }

 private:
  double largestRectangleExcess(double ell) {
    const GuideSurface g = makeExampleGuide("sphere", 64);
    const GuideQueries q(g);
    const double R = kExampleSphereRadius;
    const GuideCurve a = planeSectionNear(g, Vec3::Zero(), Vec3(0, 1, 0), Vec3(0, 0, R));
    const GuideCurve b = planeSectionNear(g, Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 0, R));
    IntegrationOptions o;
    o.edgeLength = ell;
    o.respectShearLimit = true;
    const IntegrationResult r = integrateCauchy(q, a, b, o);
    if (countStops(r, FrontStop::ShearLimit) == 0) return 1e9;  // (ii) must be produced on purpose
    if (computeNetMetrics(r.net, kPi / 4).cornersOverLimit != 0) return 1e9;
    // Every complete centred rectangle of a quadrant (origin to the centre of
    // cell (u−1, v−1), all cells present) has area R²|γ| ≤ R²·γmax = πR²/4.
    int checked = 0;
    double largest = 0;
    for (int si : {1, -1})
      for (int sj : {1, -1})
        for (int u = 1; u < 80; ++u)
          for (int v = 1; v < 80; ++v) {
            const double area = centredRectangleArea(r.net, si, sj, u, v);
            if (area < 0) break;
            ++checked;
            largest = std::max(largest, area);
          }
    if (checked < 100) qWarning("only %d rectangles checked", checked);
    return largest / (kPi * R * R / 4) - 1;
  }

 private slots:

  // The guide's spatial structures are built once per guide, even when no
  // caller holds them between operations (a brush stroke, a recipe), and
  // built again for another guide.
  void theGuideContextIsBuiltOncePerGuide() {
    DocumentState state;
    state.guide = std::make_shared<GuideSurface>(makeExampleGuide("cap"));
    const std::weak_ptr<GuideContext> first = guideContext(state.guide);  // nobody holds it
    QVERIFY(!first.expired());
    QCOMPARE(guideContext(state.guide), first.lock());
    DocumentState other;
    other.guide = std::make_shared<GuideSurface>(makeExampleGuide("saddle"));
    QVERIFY(&guideContext(other.guide)->queries->guide() == other.guide.get());
    QVERIFY(&guideContext(state.guide)->queries->guide() == state.guide.get());
  }

  void closedDiagonalLoopOnACylinderGivesConstantShear() {
    const double R = 40, H = 120;
    const GuideSurface g = prism(R, H, 96, "cylinder");
    const GuideQueries q(g);
    const GuideCurve loop = planeSectionNear(g, Vec3(0, 0, H / 2), Vec3(0, 0, 1), Vec3(R, 0, H / 2));
    QVERIFY(loop.closed);
    IntegrationOptions o;
    o.edgeLength = 8;
    o.angle = 1.3;  // 74.5°: shear 15.5°
    const IntegrationResult r = integrateZigZag(q, loop, o);
    QCOMPARE(r.net.topology(), NetTopology::Cylinder);
    QVERIFY(!r.notes.empty());
    checkOnGuideWithExactEdges(q, r.net);
    // A periodic band: every live cell's shear equals the first one's, over the whole height.
    const double g0 = std::abs(r.net.cornerShear(0)[0]);
    double zmin = 1e9, zmax = -1e9;
    for (int c = 0; c < r.net.cellCount(); ++c)
      for (double gamma : r.net.cornerShear(c)) QVERIFY2(std::abs(std::abs(gamma) - g0) < 0.02, qPrintable(QString::number(gamma)));
    for (const NetVertex& v : r.net.vertices()) {
      zmin = std::min(zmin, v.position.z());
      zmax = std::max(zmax, v.position.z());
    }
    QVERIFY(zmax - zmin > 0.8 * H);
    QVERIFY(countStops(r, FrontStop::GuideBoundary) > 0);
    // Around the loop the net closes: no boundary edges except the two rims.
    for (const WireEdge& e : r.net.boundaryEdges()) {
      const double z = 0.5 * (r.net.position(e.a).z() + r.net.position(e.b).z());
      QVERIFY(z < 0.25 * H || z > 0.75 * H);
    }
  }

  // A plane section of a coarsely faceted guide has segments longer than a
  // diagonal chord d = 2ℓ·sin(θ/2). The n chords must still close the loop
  // exactly (the chord walk passes the start within a segment, and the
  // scale that closes it is where it passes the start, not where the walk
  // runs out), or the last rhombus cannot be made and the cylindrical net
  // is a strip with a gap: χ = 1 and one boundary loop instead of two rims.
  void closedDiagonalLoopClosesWhereTheSectionsSegmentsAreLongerThanAChord() {
    const double R = 40, H = 120;
    const GuideSurface g = prism(R, H, 12, "prism");  // sides 20.7 long
    const GuideQueries q(g);
    const double z = H / 2 + 1;  // between two rows of the prism's vertices
    const GuideCurve loop = planeSectionNear(g, Vec3(0, 0, z), Vec3(0, 0, 1), Vec3(R, 0, z));
    QVERIFY(loop.closed);
    IntegrationOptions o;
    o.edgeLength = 6;
    o.angle = 1.3;
    // The section's segments (the sides, split where they cross a triangle's
    // diagonal) are longer than a chord (7.26) on average.
    const double chord = 2 * o.edgeLength * std::sin(o.angle / 2);
    QVERIFY(loop.length() / static_cast<double>(loop.points.size()) > 1.3 * chord);
    const IntegrationResult r = integrateZigZag(q, loop, o);
    QCOMPARE(r.net.topology(), NetTopology::Cylinder);
    checkOnGuideWithExactEdges(q, r.net);
    // The diagonal's n vertices close: every one of them is in four cells.
    const int n = r.net.period()[0];
    QVERIFY(n > 20);
    std::vector<int> cellsAt(r.net.vertexCount(), 0);
    for (const NetCell& c : r.net.cells())
      for (int corner : c.v) ++cellsAt[corner];
    int diagonal = 0;
    for (int v = 0; v < r.net.vertexCount(); ++v) {
      if (r.net.vertex(v).i != r.net.vertex(v).j) continue;
      ++diagonal;
      QVERIFY2(cellsAt[v] == 4, qPrintable(QString("diagonal vertex %1 is in %2 cells").arg(r.net.vertex(v).i).arg(cellsAt[v])));
    }
    QCOMPARE(diagonal, n);
    // The n diagonals of the rhombi around the loop have one length: the
    // chords closed the loop exactly.
    std::vector<Vec3> q0(n);
    for (const NetVertex& v : r.net.vertices())
      if (v.i == v.j && v.i >= 0 && v.i < n) q0[v.i] = v.position;
    const double d0 = (q0[1] - q0[0]).norm();
    for (int k = 0; k < n; ++k)
      QVERIFY2(std::abs((q0[(k + 1) % n] - q0[k]).norm() - d0) < 1e-9 * o.edgeLength,
               qPrintable(QString("diagonal %1: %2 against %3").arg(k).arg((q0[(k + 1) % n] - q0[k]).norm()).arg(d0)));
    const NetShape shape = netShape(r.net);
    QCOMPARE(shape.eulerCharacteristic, 0);
    QCOMPARE(shape.boundaryLoops, 2);
  }

  void extentLimitStopsTheFronts() {
    const GuideSurface g = makeExampleGuide("saddle", 30);
    const GuideQueries q(g);
    const GuideCurve a = planeSectionNear(g, Vec3::Zero(), Vec3(0, 1, 0), Vec3::Zero());
    const GuideCurve b = planeSectionNear(g, Vec3::Zero(), Vec3(1, 0, 0), Vec3::Zero());
    IntegrationOptions o;
    o.edgeLength = 8;
    o.maxExtent = 3;
    const IntegrationResult r = integrateCauchy(q, a, b, o);
    QVERIFY(countStops(r, FrontStop::ExtentReached) > 0);
    QVERIFY(r.summary().find("parametric extent reached") != std::string::npos);
  }

  // (i): the guide goes on, but out of the circles' reach. A square sheet
  // ends at x = 10; a vertical wall stands at x = 10.75. With square cells
  // along ±45° a circle reaches at most ℓ/√2 ≈ 0.707 past its centre (inside
  // the sheet), so it never meets the wall; predictions past x = 10.375 lie
  // nearer the wall than the sheet's edge and are reported as "no second
  // intersection", the others as "guide boundary".
  void circleMissingTheGuideIsReportedAsSuch() {
    TriangleSoup s;
    auto grid = [&](const std::function<Vec3(double, double)>& f, int n) {
      const int base = static_cast<int>(s.vertices.size());
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) s.vertices.push_back(f(double(i) / n, double(j) / n));
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const int a = base + j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
          s.faces.push_back({a, b, d});
          s.faces.push_back({a, d, c});
        }
    };
    grid([](double u, double v) { return Vec3(-10 + 20 * u, -10 + 20 * v, 0); }, 40);
    grid([](double u, double v) { return Vec3(10.75, -12 + 24 * u, -3 + 6 * v); }, 24);
    const GuideSurface g = GuideSurface::fromSoup(s, "sheet and wall");
    const GuideQueries q(g);
    const GuideCurve a = planeSectionNear(g, Vec3::Zero(), Vec3(1, -1, 0), Vec3::Zero());
    const GuideCurve b = planeSectionNear(g, Vec3::Zero(), Vec3(1, 1, 0), Vec3::Zero());
    IntegrationOptions o;
    o.edgeLength = 1.0;
    o.respectShearLimit = false;
    const IntegrationResult r = integrateCauchy(q, a, b, o);
    QVERIFY2(countStops(r, FrontStop::NoIntersection) > 0, r.summary().c_str());
    QVERIFY(countStops(r, FrontStop::GuideBoundary) > 0);
    for (const auto& m : r.markers)
      if (m.reason == FrontStop::NoIntersection) QVERIFY(m.position.x() > 10.375);
    for (const NetVertex& v : r.net.vertices()) QVERIFY(std::abs(v.position.z()) < 1e-12);
    QVERIFY(r.summary().find("no second intersection") != std::string::npos);
  }

  void openZigZagMakesTwoSidesAndReportsBoth() {
    const GuideSurface g = makeExampleGuide("facade", 40);
    const GuideQueries q(g);
    const GuideCurve diag = planeSectionNear(g, Vec3(200, 125, 0), Vec3(1, -1, 0), Vec3(200, 125, 0));
    IntegrationOptions o;
    o.edgeLength = 12;
    o.angle = kPi / 2;
    const IntegrationResult r = integrateZigZag(q, diag, o);
    QCOMPARE(r.fronts.size(), size_t(2));
    QVERIFY(r.fronts[0].cells > 10);
    QVERIFY(r.fronts[1].cells > 10);
    checkOnGuideWithExactEdges(q, r.net);
    // Each diagonal's rhombus has the prescribed angle at its side corners.
    for (int c = 0; c < r.net.cellCount(); ++c) {
      const NetCell& cell = r.net.cell(c);
      if (cell.i != cell.j) continue;
      const auto v = cell.v;
      const double at1 = angleBetween(r.net.position(v[0]) - r.net.position(v[1]), r.net.position(v[2]) - r.net.position(v[1]));
      QVERIFY(std::abs(at1 - o.angle) < 1e-9);
    }
  }

  void badParametersAreRejected() {
    const GuideSurface g = makeExampleGuide("cap", 10);
    const GuideQueries q(g);
    GuideCurve a, b;
    a.points = {Vec3(0, 0, 100), Vec3(10, 0, 99)};
    b.points = {Vec3(50, 50, 0), Vec3(60, 50, 0)};
    IntegrationOptions o;
    WM_EXPECT_ERROR(integrateCauchy(q, a, b, o), ErrorKind::Usage, "do not cross");
    // … and says where they come nearest: a's end and b's start, 117.9 apart.
    WM_EXPECT_ERROR(integrateCauchy(q, a, b, o), ErrorKind::Usage, "no nearer than 117.9 model units, from (10, 0, 99) on the first to (50, 50, 0) on the second");
    o.edgeLength = -1;
    WM_EXPECT_ERROR(integrateCauchy(q, a, a, o), ErrorKind::Usage, "edge length");
    o = IntegrationOptions{};
    o.angle = 0.2;  // 11°: shear 79° > 45°
    WM_EXPECT_ERROR(integrateZigZag(q, a, o), ErrorKind::Usage, "shear limit");
  }
};

QTEST_GUILESS_MAIN(TestIntegration)
#include "test_integration.moc"
