// The seed explorer against what a user would otherwise do by hand: the
// README's cap recipe places its seed at the apex; the sweep's sample at the
// apex reproduces that net exactly, and the best sample of a grid covers at
// least as much. Shards merged equal the single run row for row, whatever
// the thread count, and a picked sample is the design the row describes.

#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

#include <sstream>

#include "core/error.h"
#include "design/example_guides.h"
#include "document/commands.h"
#include "operations/document_actions.h"
#include "operations/recipe.h"
#include "operations/seed_sweep.h"
#include "test_support.h"

using namespace wm;

namespace {

std::string plan(const QTemporaryDir& dir, const std::string& body) {
  return test::writeText(dir, "plan.json", "{\"project\": \"cap.wmd\", " + body + "}");
}

// Runs a shipped recipe, saving its design into `dir` as `output`.
DocumentState shippedRecipe(const QTemporaryDir& dir, const char* recipe, const char* output) {
  Document doc;
  std::ostringstream log;
  RecipeOptions o;
  o.output = dir.filePath(output);
  runRecipeFile(doc, QString(WM_TEST_DATA_DIR) + "/recipes/" + recipe, log, o);
  return doc.state();
}

}  // namespace

class TestSeedSweep : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  ChebyshevNet handPlaced_;

 private slots:
  void initTestCase() { handPlaced_ = shippedRecipe(dir_, "cap.json", "cap.wmd").nets.at(0).net; }

  // Ground covered twice counts once: a strip of square cells whose second
  // half is laid back over its first (a net wrapping round a closed part)
  // covers the first half's ground, and each of its cells counts ½; a strip
  // that is not folded counts whole, and neither do a sheet's own
  // neighbours halve each other.
  void groundCoveredTwiceCountsOnce() {
    const double ell = 2.0;
    ChebyshevNet strip = makePlanarRhombicNet(20, 4, ell, kPi / 2);
    std::vector<int> all;
    for (int c = 0; c < strip.cellCount(); ++c) all.push_back(c);
    for (double share : singleCoverShares(strip, all)) QCOMPARE(share, 1.0);
    // Fold: vertices past the middle column go back over the first half, a
    // hair above it.
    ChebyshevNet folded = strip;
    for (int v = 0; v < folded.vertexCount(); ++v) {
      const Vec3 p = folded.position(v);
      const double x0 = strip.position(0).x();
      if (p.x() - x0 > 10 * ell + 1e-9) folded.setPosition(v, Vec3(x0 + 20 * ell - (p.x() - x0), p.y(), p.z() + 0.01 * ell));
    }
    const std::vector<double> shares = singleCoverShares(folded, all);
    double sum = 0;
    int halved = 0;
    for (double share : shares) sum += share, halved += share < 1;
    // Every cell but those at the fold has the other layer over it.
    QVERIFY2(halved >= static_cast<int>(all.size()) - 2 * 4 * 3, qPrintable(QString("%1 of %2 halved").arg(halved).arg(all.size())));
    QVERIFY2(sum <= 0.5 * all.size() + 4 * 3, qPrintable(QString::number(sum)));
  }

  void theSampleAtTheRecipesSeedIsTheRecipesNet() {
    const SweepPlan p = readSweepPlan(QString::fromStdString(plan(dir_, "\"seeds\": {\"points\": [[0, 0, 100]]}, \"angles\": [0]")));
    QCOMPARE(p.sampleCount(), 1);
    const std::vector<SweepSample> rows = runSweep(p);
    QCOMPARE(rows[0].status, std::string("ok"));
    QCOMPARE(rows[0].liveCells, handPlaced_.liveCellCount());
    const DocumentState d = sampleDesign(p, 0);
    QCOMPARE(d.curves.size(), size_t(2));
    QCOMPARE(d.nets.back().net.liveCellCount(), handPlaced_.liveCellCount());
    QVERIFY(rows[0].peakShearDeg <= 45 + 1e-9);
    QVERIFY(rows[0].targetFraction > 0 && rows[0].targetFraction <= 1);
  }

  void theBestSeedOfAGridCoversAtLeastTheHandPlacedOne() {
    const SweepPlan apex = readSweepPlan(QString::fromStdString(plan(dir_, "\"seeds\": {\"points\": [[0, 0, 100]]}, \"angles\": [0]")));
    const double hand = runSweep(apex)[0].coveredArea;
    const SweepPlan grid =
        readSweepPlan(QString::fromStdString(plan(dir_, "\"seeds\": {\"grid\": [5, 5]}, \"angles\": {\"from\": 0, \"to\": 45, \"count\": 4}")));
    QVERIFY(grid.sampleCount() >= 60);
    const std::vector<SweepSample> rows = runSweep(grid);
    const int best = bestSample(rows);
    QVERIFY(best >= 0);
    QVERIFY2(rows[best].coveredArea >= hand * (1 - 1e-12), qPrintable(QString("%1 < %2").arg(rows[best].coveredArea).arg(hand)));
    // The best row's design covers what the row says.
    const SweepPlan one = grid;
    const DocumentState d = sampleDesign(one, rows[best].index);
    QCOMPARE(d.nets.back().net.liveCellCount(), rows[best].liveCells);
  }

  // A target region: the share is of the guide's area inside the box, and a
  // net's cells outside the box do not count towards it. The cap's net at
  // the apex covers the centre, so a box round the apex is covered more
  // fully than the whole guide, and a box far from any net not at all.
  void theTargetShareCountsOnlyTheTargetRegion() {
    const std::string seed = "\"seeds\": {\"points\": [[0, 0, 100]]}, \"angles\": [0]";
    const SweepSample whole = runSweep(readSweepPlan(QString::fromStdString(plan(dir_, seed))))[0];
    const SweepSample centre =
        runSweep(readSweepPlan(QString::fromStdString(plan(dir_, seed + ", \"target\": [-30, -30, 0, 30, 30, 200]"))))[0];
    const SweepSample away =
        runSweep(readSweepPlan(QString::fromStdString(plan(dir_, seed + ", \"target\": [500, 500, 0, 600, 600, 200]"))))[0];
    QCOMPARE(centre.coveredArea, whole.coveredArea);  // the area covered does not depend on the target
    QVERIFY2(centre.targetFraction > whole.targetFraction, qPrintable(QString("%1 vs %2").arg(centre.targetFraction).arg(whole.targetFraction)));
    QVERIFY(centre.targetFraction > 0.9 && centre.targetFraction <= 1);
    QCOMPARE(away.targetFraction, 0.0);
  }

  void shardsMergedEqualTheSingleRunWhateverTheThreads() {
    const SweepPlan p =
        readSweepPlan(QString::fromStdString(plan(dir_, "\"seeds\": {\"grid\": [3, 3]}, \"angles\": {\"from\": 0, \"to\": 60, \"count\": 3}")));
    const std::vector<SweepSample> rows = runSweep(p, 1, 1, 1);
    const std::string single = sweepCsv(rows);
    // The map: one entry per seed, its best share over the angles.
    const auto shares = seedShares(rows);
    QCOMPARE(shares.size(), p.seeds.size());
    for (const auto& [seed, share] : shares) {
      double best = 0;
      for (const SweepSample& r : rows)
        if (r.seed == seed && r.status == "ok") best = std::max(best, r.targetFraction);
      QCOMPARE(share, best);
    }
    std::vector<std::vector<SweepSample>> parts;
    for (int k = 1; k <= 3; ++k) parts.push_back(parseSweepCsv(sweepCsv(runSweep(p, k, 3, 2)), "part"));
    QCOMPARE(sweepCsv(mergeSweeps(parts)), single);
    QCOMPARE(sweepCsv(runSweep(p, 1, 1, 2)), single);
    parts.push_back(parts[0]);
    WM_EXPECT_ERROR(mergeSweeps(parts), ErrorKind::Validation, "in two parts");
  }

  void theZigZagToolSweepsLoopsRoundTheVase() {
    shippedRecipe(dir_, "vase.json", "vase.wmd");
    const std::string path = test::writeText(dir_, "vase-plan.json",
                                             "{\"project\": \"vase.wmd\", \"tool\": \"zigzag\", \"axis\": [0, 0, 1],"
                                             " \"seeds\": {\"grid\": [3, 1], \"from\": \"-y\"}, \"angles\": [0, 10]}");
    const std::vector<SweepSample> rows = runSweep(readSweepPlan(QString::fromStdString(path)));
    QVERIFY(!rows.empty());
    QVERIFY(bestSample(rows) >= 0);
    QVERIFY(rows[bestSample(rows)].liveCells > 50);
  }

  // The default ℓ of a new design (examples: diagonal / 20; imported
  // meshes: diagonal / 60) makes a real net — at least 100 cells — from
  // some seed of a small grid, on every example and on the seven real
  // meshes of data/meshes/cgal (unit-size scans, closed and open, genus 0–2).
  void theDefaultEdgeLengthMakesANetOnEveryExampleAndRealMesh() {
    std::vector<std::pair<std::string, DocumentState>> designs;
    for (const auto& e : exampleGuides()) {
      Document doc;
      newDocumentWithExample(doc, e.name);
      designs.emplace_back(e.name, doc.state());
    }
    const QDir meshes(QString(WM_TEST_DATA_DIR) + "/meshes/cgal");
    const QStringList files = meshes.entryList({"*.off"});
    QCOMPARE(files.size(), 7);
    for (const QString& f : files) {
      Document doc;
      importGuide(doc, meshes.filePath(f).toStdString());
      DesignSettings s = doc.settings();
      s.edgeLength = suggestedEdgeLength(*doc.guide());  // what `new --guide` sets
      doc.push(new SetSettingsCommand(&doc, s));
      designs.emplace_back(f.toStdString(), doc.state());
    }
    for (auto& [name, design] : designs) {
      SweepPlan p;
      p.design = design;
      p.seeds = sweepGridSeeds(design.guide, 3, 3, "+z");
      p.anglesDeg = {0, 45};
      const std::vector<SweepSample> rows = runSweep(p);
      const int best = bestSample(rows);
      QVERIFY2(best >= 0 && rows[best].liveCells >= 100,
               qPrintable(QString::fromStdString(name) + ": " + QString::number(best >= 0 ? rows[best].liveCells : 0) + " cells at ℓ = " +
                          QString::number(design.settings.edgeLength)));
    }
  }

  void badPlansNameTheFileAndTheField() {
    WM_EXPECT_ERROR(readSweepPlan(QString::fromStdString(plan(dir_, "\"angles\": [0]"))), ErrorKind::Parse, "plan.json", "seeds");
    WM_EXPECT_ERROR(readSweepPlan(QString::fromStdString(plan(dir_, "\"tool\": \"spiral\", \"seeds\": {\"points\": [[0,0,100]]}"))),
                    ErrorKind::Parse, "tool", "spiral");
    WM_EXPECT_ERROR(readSweepPlan(QString::fromStdString(plan(dir_, "\"seeds\": {\"grid\": [0, 3]}"))), ErrorKind::Parse, "seeds.grid");
    WM_EXPECT_ERROR(readSweepPlan(QString::fromStdString(plan(dir_, "\"seeds\": {\"grid\": [3, 3], \"from\": \"up\"}"))), ErrorKind::Parse,
                    "seeds.from");
    const SweepPlan p = readSweepPlan(QString::fromStdString(plan(dir_, "\"seeds\": {\"points\": [[0, 0, 100]]}")));
    WM_EXPECT_ERROR(runSweep(p, 4, 3), ErrorKind::Usage, "shard 4/3");
    WM_EXPECT_ERROR(sampleDesign(p, 7), ErrorKind::Usage, "no sample 7");
    WM_EXPECT_ERROR(parseSweepCsv("index,x\n", "r.csv"), ErrorKind::Parse, "r.csv", "line 1");
  }
};

QTEST_GUILESS_MAIN(TestSeedSweep)
#include "test_seed_sweep.moc"
