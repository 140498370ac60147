// Curves on the guide (§4.1) and equidistant resampling (§3.3).

#include "core/guide_surface.h"
#include "design/curve_tools.h"
#include "design/example_guides.h"
#include "spatial/guide_queries.h"
#include "core/triangle_soup.h"
#include "test_support.h"

using namespace wm;

class TestCurveTools : public QObject {
  Q_OBJECT
 private slots:
  void planeThroughTheSphereCentreGivesAGreatCircle() {
    const GuideSurface g = makeExampleGuide("sphere", 32);
    const GuideQueries q(g);
    const auto sections = planeSections(g, Vec3::Zero(), Vec3(0.3, -0.2, 1));
    QCOMPARE(sections.size(), size_t(1));
    const GuideCurve& c = sections[0];
    QVERIFY(c.closed);
    QCOMPARE(c.kind, CurveKind::PlaneSection);
    const Vec3 n = Vec3(0.3, -0.2, 1).normalized();
    for (const Vec3& p : c.points) {
      QVERIFY(std::abs(p.dot(n)) < 1e-9);                                   // in the plane
      QVERIFY(q.closestPoint(p).distance < 1e-9 * g.boundingBox().diagonal());  // on the mesh
      QVERIFY(p.norm() <= kExampleSphereRadius + 1e-9);
    }
    QVERIFY(std::abs(c.length() - 2 * kPi * kExampleSphereRadius) < 0.01 * 2 * kPi * kExampleSphereRadius);
  }

  void torusSectionHasTwoLoopsAndTheNearestIsChosen() {
    const GuideSurface g = makeExampleGuide("torus", 24);
    const auto sections = planeSections(g, Vec3::Zero(), Vec3(0, 0, 1));
    QCOMPARE(sections.size(), size_t(2));
    for (const auto& s : sections) QVERIFY(s.closed);
    const GuideCurve outer = planeSectionNear(g, Vec3::Zero(), Vec3(0, 0, 1), Vec3(200, 0, 0));
    const GuideCurve inner = planeSectionNear(g, Vec3::Zero(), Vec3(0, 0, 1), Vec3(10, 0, 0));
    QVERIFY(outer.length() > inner.length());
    WM_EXPECT_ERROR(planeSectionNear(g, Vec3(0, 0, 500), Vec3(0, 0, 1), Vec3::Zero()), ErrorKind::Usage, "does not cut");
  }

  void openGuidesGiveOpenSections() {
    const GuideSurface g = makeExampleGuide("saddle", 20);
    const GuideQueries q(g);
    const auto sections = planeSections(g, Vec3::Zero(), Vec3(1, 0, 0));
    QCOMPARE(sections.size(), size_t(1));
    QVERIFY(!sections[0].closed);
    QVERIFY(q.onBoundary(q.closestPoint(sections[0].points.front()), 1e-6));
    QVERIFY(q.onBoundary(q.closestPoint(sections[0].points.back()), 1e-6));
  }

  void geodesicOnAPlaneIsAStraightSegment() {
    const GuideSurface g = makeExampleGuide("facade", 20);
    TriangleSoup flat = g.toSoup();
    for (Vec3& p : flat.vertices) p.z() = 0;
    const GuideSurface plane = GuideSurface::fromSoup(flat, "flat facade");
    const GuideQueries q(plane);
    const Vec3 start(100, 100, 0), dir = Vec3(1, 0.5, 0).normalized();
    const GuideCurve c = traceGeodesic(q, start, dir, 150);
    QVERIFY(std::abs(c.length() - 150) < 1e-9);
    for (const Vec3& p : c.points) QVERIFY(((p - start) - (p - start).dot(dir) * dir).norm() < 1e-9);
  }

  void geodesicOnTheSphereFollowsAGreatCircle() {
    const GuideSurface g = makeExampleGuide("sphere", 48);
    const GuideQueries q(g);
    const Vec3 start(0, 0, 100), dir(1, 1, 0);
    const GuideCurve c = traceGeodesic(q, start, dir, 200);
    QVERIFY(std::abs(c.length() - 200) < 1e-6);
    const Vec3 n = Vec3(1, -1, 0).normalized();  // the great circle's plane
    for (const Vec3& p : c.points) QVERIFY2(std::abs(p.dot(n)) < 0.5, qPrintable(QString::number(p.dot(n))));
    for (const Vec3& p : c.points) QVERIFY(q.closestPoint(p).distance < 1e-9);
  }

  void geodesicThroughVerticesKeepsItsLength() {
    // Along the saddle grid's diagonal the path passes vertex after vertex.
    const GuideSurface g = makeExampleGuide("saddle", 20);
    const GuideQueries q(g);
    const GuideCurve c = traceGeodesic(q, Vec3(0, 0, 0), Vec3(1, 1, 0), 120);
    QVERIFY2(std::abs(c.length() - 120) < 1e-6, qPrintable(QString::number(c.length())));
  }

  void geodesicStopsAtTheBoundary() {
    const GuideSurface g = makeExampleGuide("saddle", 20);
    const GuideQueries q(g);
    const GuideCurve c = traceGeodesic(q, Vec3(0, 0, 0), Vec3(1, 0, 0), 1000);
    QVERIFY(c.length() < 200);
    QVERIFY(q.onBoundary(q.closestPoint(c.points.back()), 1e-6));
  }

  void projectedPolylinesLieOnTheGuide() {
    const GuideSurface g = makeExampleGuide("cap", 24);
    const GuideQueries q(g);
    const GuideCurve c = projectPolyline(q, {Vec3(-50, 0, 200), Vec3(0, 10, 200), Vec3(50, 0, 200)}, false, 5.0);
    QVERIFY(c.points.size() > 20);
    for (const Vec3& p : c.points) QVERIFY(q.closestPoint(p).distance < 1e-9);
  }

  // A drape's start curve (KinDrape-style): a polyline of picks one ℓ apart
  // along a great circle of a hemisphere, projected onto the guide and
  // sampled at ℓ from its first pick. Every sample lies on the guide, every
  // chord is ℓ, and the samples reach the curve's end: its last pick.
  void polylineSamplesLieOnTheGuideAndReachTheEnd() {
    const GuideSurface g = makeExampleGuide("sphere", 64);
    const GuideQueries q(g);
    const double R = kExampleSphereRadius, ell = R / 20;
    for (int n : {12, 24}) {
      for (const Vec3& axis : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0)}) {
        std::vector<Vec3> picks;
        const double step = 2 * std::asin(ell / (2 * R));  // chord ℓ on the sphere of radius R
        for (int k = 0; k <= n; ++k) picks.push_back(R * (std::cos(k * step) * Vec3(0, 0, 1) + std::sin(k * step) * axis));
        const GuideCurve c = projectPolyline(q, picks, false, 0.25 * ell);
        const auto samples = sampleByChords(c, {0, 0.0}, true, {ell}, 100000, &q);
        double offGuide = 0, chordError = 0;
        for (size_t k = 0; k < samples.size(); ++k) {
          offGuide = std::max(offGuide, q.closestPoint(samples[k]).distance);
          if (k > 0) chordError = std::max(chordError, std::abs((samples[k] - samples[k - 1]).norm() - ell));
        }
        const double end = (samples.back() - c.points.back()).norm();
        QVERIFY2(samples.size() == static_cast<size_t>(n + 1), qPrintable(QString("%1 samples of %2").arg(samples.size()).arg(n + 1)));
        QVERIFY2(end < 0.05 * ell, qPrintable(QString("the last sample %1 ℓ from the end").arg(end / ell)));
        QVERIFY2(offGuide < 1e-12 * ell, qPrintable(QString("off the guide by %1 ℓ").arg(offGuide / ell)));
        QVERIFY2(chordError < 1e-9 * ell, qPrintable(QString("chord error %1 ℓ").arg(chordError / ell)));
        // Without the guide: one sample short, the old behaviour the guide mends.
        QCOMPARE(sampleByChords(c, {0, 0.0}, true, {ell}).size(), static_cast<size_t>(n));
      }
    }
    // Picks 4ℓ apart and not subdivided: the polyline's chords cut inside the
    // sphere, and so did its samples; with the guide they lie on it.
    std::vector<Vec3> picks;
    for (int k = 0; k <= 6; ++k) picks.push_back(R * (std::cos(0.2 * k) * Vec3(0, 0, 1) + std::sin(0.2 * k) * Vec3(1, 0, 0)));
    const GuideCurve coarse = projectPolyline(q, picks, false);
    auto worst = [&](const std::vector<Vec3>& samples) {
      double off = 0;
      for (const Vec3& p : samples) off = std::max(off, q.closestPoint(p).distance);
      return off;
    };
    QVERIFY(worst(sampleByChords(coarse, {0, 0.0}, true, {ell})) > 1e-3 * ell);
    const auto onGuide = sampleByChords(coarse, {0, 0.0}, true, {ell}, 100000, &q);
    QVERIFY2(worst(onGuide) < 1e-12 * ell, qPrintable(QString::number(worst(onGuide) / ell)));
    for (size_t k = 1; k < onGuide.size(); ++k) QVERIFY(std::abs((onGuide[k] - onGuide[k - 1]).norm() - ell) < 1e-9 * ell);
  }

  // At an open guide's boundary the curve's end gets no extra sample past
  // it: the guide stops there, and a short chord would break the net. A flat
  // 100 × 100 square, a straight curve from its centre to its edge 2% short
  // of a whole number of chords: the end is within 5%, and past it is no
  // guide.
  void noSampleIsAddedBeyondAnOpenGuidesBoundary() {
    TriangleSoup soup;
    soup.vertices = {Vec3(-50, -50, 0), Vec3(50, -50, 0), Vec3(50, 50, 0), Vec3(-50, 50, 0)};
    soup.faces = {{0, 1, 2}, {0, 2, 3}};
    const GuideSurface g = GuideSurface::fromSoup(soup, "square");
    const GuideQueries q(g);
    const double ell = 50.0 / (5 - 0.02);  // 4.98 chords from the centre to the edge x = 50
    GuideCurve c;
    c.kind = CurveKind::Polyline;
    for (int k = 0; k <= 10; ++k) c.points.push_back(Vec3(5.0 * k, 0, 0));
    const auto samples = sampleByChords(c, {0, 0.0}, true, {ell}, 100000, &q);
    QCOMPARE(samples.size(), size_t(5));  // the centre and four chords; no fifth past the edge
    for (size_t i = 1; i < samples.size(); ++i) QVERIFY(std::abs((samples[i] - samples[i - 1]).norm() - ell) < 1e-9 * ell);
  }

  void chordSamplingHasExactChords() {
    const GuideSurface g = makeExampleGuide("sphere", 32);
    const GuideCurve c = planeSections(g, Vec3(0, 0, 30), Vec3(0, 0, 1))[0];
    const double ell = 7.5;
    const auto fwd = sampleByChords(c, {0, 0.0}, true, {ell});
    const auto bwd = sampleByChords(c, {0, 0.0}, false, {ell});
    QVERIFY(fwd.size() > 20);
    for (size_t k = 1; k < fwd.size(); ++k) QVERIFY(std::abs((fwd[k] - fwd[k - 1]).norm() - ell) < 1e-12 * ell);
    for (size_t k = 1; k < bwd.size(); ++k) QVERIFY(std::abs((bwd[k] - bwd[k - 1]).norm() - ell) < 1e-12 * ell);
    // A loop is not walked twice: the samples cover it about once.
    QVERIFY(std::abs(double(fwd.size() - 1) * ell - c.length()) < 2 * ell);
    // Opposite directions leave the start on opposite sides.
    QVERIFY((fwd[1] - bwd[1]).norm() > ell);
  }

  void varyingChordsFollowTheGivenSequence() {
    GuideCurve line;
    line.points = {Vec3(0, 0, 0), Vec3(100, 0, 0)};
    const auto s = sampleByChords(line, {0, 0.0}, true, {1.0, 2.0, 3.0});
    QVERIFY(s.size() > 5);
    QVERIFY(std::abs(s[1].x() - 1) < 1e-12);
    QVERIFY(std::abs(s[2].x() - 3) < 1e-12);
    QVERIFY(std::abs(s[3].x() - 6) < 1e-12);
    QVERIFY(std::abs(s[4].x() - 9) < 1e-12);  // the last length repeats
    QCOMPARE(int(s.size()), 1 + 2 + 32);       // 1, 2, then 3s up to 99
    // How far along the line each sample lies: here its x.
    std::vector<double> along;
    QCOMPARE(sampleByChords(line, {0, 0.0}, true, {1.0, 2.0, 3.0}, 100000, nullptr, &along).size(), s.size());
    QCOMPARE(along.size(), s.size());
    for (size_t k = 0; k < s.size(); ++k) QVERIFY(std::abs(along[k] - s[k].x()) < 1e-12);
    // On a closed polygon the walk goes on past the start: a square of side
    // 4 from a corner, chords of 3 (along the sides: 3, then 4 + √(9 − 1)…),
    // ends beyond its length 16, and `along` keeps counting.
    GuideCurve square;
    square.closed = true;
    square.points = {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(4, 4, 0), Vec3(0, 4, 0)};
    const auto round = sampleByChords(square, {0, 0.0}, true, {3.0}, 100000, nullptr, &along);
    QCOMPARE(along.size(), round.size());
    QVERIFY(std::abs(along[1] - 3) < 1e-12);
    QVERIFY(std::abs(along[2] - (4 + std::sqrt(8.0))) < 1e-12);
    for (size_t k = 1; k < along.size(); ++k) QVERIFY(along[k] > along[k - 1]);
    QVERIFY(along.back() > 16);
  }
};

QTEST_GUILESS_MAIN(TestCurveTools)
#include "test_curve_tools.moc"
