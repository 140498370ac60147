// "Optimize" as a document operation: one undoable command, recipes can call it,
// painted weights pull the net toward the painted region, bad requests are refused.

#include <QDir>
#include <QFile>
#include <QJsonDocument>

#include <atomic>
#include <optional>
#include <sstream>
#include <thread>

#include "document/commands.h"
#include "document/project_file.h"
#include "operations/design_tools.h"
#include "operations/document_actions.h"
#include "operations/recipe.h"
#include "solvers/problem/net_metrics.h"
#include "solvers/backend/optimize_net.h"
#include "spatial/guide_bvh.h"
#include "test_support.h"

using namespace wm;

namespace {
// The cap with a Cauchy net, as the shipped recipe builds it.
void capDesign(Document& doc) {
  std::ostringstream log;
  // Saved to a temporary folder, not next to the recipe in the source tree.
  static QTemporaryDir out;
  runRecipeFile(doc, QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", log, {out.filePath("cap.wmd")});
}

// A measured residual whose run's guard held one vertex, `pinned` left with it pinned.
Stationarity withOneGuardHeld(Stationarity s, double pinned) {
  s.guardHeld = 1;
  s.guardPinnedRelative = pinned;
  return s;
}
}  // namespace

class TestOptimizeNet : public QObject {
  Q_OBJECT
 private slots:
  // §4 coarse-to-fine, end to end as a recipe: integrate a coarse net on the
  // facade, extend it by reflection, optimize, subdivide, optimize. The final
  // net must be a Chebyshev net within the shear limit and close to the guide.
  void coarseToFineLoopOnTheFacade() {
    Document doc;
    std::ostringstream log;
    runRecipeFile(doc, QString(WM_TEST_DATA_DIR) + "/recipes/facade-coarse-to-fine.json", log, {QDir::temp().filePath("c2f.wmd")});
    qInfo("%s", log.str().c_str());
    const std::string text = log.str();
    QVERIFY(text.find("reflect (relaxed)") != std::string::npos && text.find("subdivide net 0: ℓ = 12.5") != std::string::npos);
    const ChebyshevNet& net = doc.nets()[0].net;
    QCOMPARE(net.edgeLength(), 12.5);
    const NetMetrics m = computeNetMetrics(net, doc.settings().shearLimit);
    QVERIFY2(m.maxEdgeError < 1e-3, qPrintable(QString::number(m.maxEdgeError)));              // < 0.1%
    QVERIFY2(m.maxShearViolation * 180 / kPi < 0.1, qPrintable(QString::number(m.maxShearViolation)));  // < 0.1°
    const GuideBvh bvh(*doc.guide());
    double mean = 0;
    for (const NetVertex& v : net.vertices()) mean += bvh.closestPoint(v.position).distance / net.vertexCount();
    QVERIFY2(mean < 0.03 * net.edgeLength(), qPrintable(QString::number(mean)));  // mean deviation < 3% of ℓ
    QVERIFY(net.liveCellCount() > 4 * 100);  // the coarse net grew by reflection, then quadrisected
    QFile::remove(QDir::temp().filePath("c2f.wmd"));
  }

  void anUnknownBackendIsRefusedWithTheListOfBackends() {
    Document doc;
    capDesign(doc);
    OptimizeRequest req = optimizeRequestFrom(doc.settings());
    req.backend = "gradient-descent";
    const ChebyshevNet before = doc.nets()[0].net;
    WM_EXPECT_ERROR(runOptimization(doc.state(), req), ErrorKind::Usage, "no solver backend 'gradient-descent'", "admm");
    QVERIFY(doc.nets()[0].net == before);
  }

  void optimizeIsOneUndoableCommand() {
    Document doc;
    capDesign(doc);
    ChebyshevNet noisy = doc.nets()[0].net;
    for (int v = 0; v < noisy.vertexCount(); ++v) noisy.setPosition(v, noisy.position(v) + Vec3(0.5 * std::sin(3.0 * v), 0, 0.3));
    doc.push(new ReplaceNetCommand(&doc, 0, noisy, "perturb"));
    const int steps = doc.undoStack()->count();
    OptimizeRequest req = optimizeRequestFrom(doc.settings());
    req.solver.maxIterations = 400;
    const OptimizeOutcome out = runOptimization(doc.state(), req);
    QVERIFY2(out.feasible(), out.infeasibility().c_str());
    applyOptimization(doc, 0, out);
    QCOMPARE(doc.undoStack()->count(), steps + 1);
    QVERIFY(computeNetMetrics(doc.nets()[0].net, kPi / 4).maxEdgeError <= 1e-3 + 1e-12);
    doc.undoStack()->undo();
    QVERIFY(doc.nets()[0].net == noisy);
  }

  // A saved result is measured as its run measured it: the vertices the
  // run's crossing guard held go with the net (NetLayer::guardHeld), into
  // the project and back, and any other edit drops them, its undo restores
  // them. The oracle: closeness alone pulls one lifted vertex of a planar
  // net off its plane, so with that vertex pinned no force is left.
  void aSavedResultKeepsTheVerticesItsCrossingGuardHeld() {
    TriangleSoup plane;
    plane.vertices = {Vec3(-200, -200, 0), Vec3(200, -200, 0), Vec3(200, 200, 0), Vec3(-200, 200, 0)};
    plane.faces = {{0, 1, 2}, {0, 2, 3}};
    DocumentState s;
    s.guide = std::make_shared<GuideSurface>(GuideSurface::fromSoup(plane, "plane"));
    s.settings.fairnessWeight = 0;
    ChebyshevNet net = makePlanarRhombicNet(10, 10, 5, kPi / 2 - 0.3);
    const int lifted = 5 * 11 + 5;
    net.setPosition(lifted, net.position(lifted) + Vec3(0, 0, 0.2));
    s.nets.push_back(NetLayer{"net 1", net, true});
    Document doc;
    doc.push(new ReplaceStateCommand(&doc, s, "a lifted vertex"));
    const Stationarity bare = savedNetStationarity(doc.state(), 0);
    QVERIFY2(bare.relative() > 0.1, qPrintable(QString::number(bare.relative())));
    QCOMPARE(bare.guardHeld, 0);
    // A result whose guard held that vertex, as applyOptimization pushes it:
    // the History says what the run said.
    OptimizeOutcome run{net, {}, {}, withOneGuardHeld(bare, 0.001)};
    run.result.backend = "admm";
    run.result.guardHeldVertices = {lifted};
    applyOptimization(doc, 0, run);
    QCOMPARE(doc.nets()[0].guardHeld, std::vector<int>{lifted});
    const QString entry = doc.undoStack()->text(doc.undoStack()->count() - 1);
    QVERIFY2(entry.contains("(0.1% with the crossing guard's 1 vertex pinned)"), qPrintable(entry));
    const Stationarity held = savedNetStationarity(doc.state(), 0);
    QCOMPARE(held.relative(), bare.relative());
    QCOMPARE(held.guardHeld, 1);
    QVERIFY2(held.guardPinnedRelative < 1e-12, qPrintable(QString::number(held.guardPinnedRelative)));
    // Saved and opened again.
    QTemporaryDir dir;
    saveDocument(doc, dir.filePath("held.wmd"));
    const DocumentState opened = loadProject(dir.filePath("held.wmd"));
    QCOMPARE(opened.nets[0].guardHeld, std::vector<int>{lifted});
    QCOMPARE(savedNetStationarity(opened, 0).guardHeld, 1);
    // Another tool's edit (even one that leaves the positions) has no record.
    doc.push(new ReplaceNetCommand(&doc, 0, net, "another tool"));
    QVERIFY(doc.nets()[0].guardHeld.empty());
    QCOMPARE(savedNetStationarity(doc.state(), 0).guardHeld, 0);
    doc.undoStack()->undo();
    QCOMPARE(doc.nets()[0].guardHeld, std::vector<int>{lifted});
  }

  void paintedWeightsPullTheNetTowardThePaintedRegion() {
    // Start off the guide (lifted 3 mm); optimize briefly with W = 20 on the
    // +x half and W = 0.05 elsewhere: the painted half must end nearer.
    Document doc;
    capDesign(doc);
    std::map<int, double> paint;
    for (int v = 0; v < doc.guide()->vertexCount(); ++v) paint[v] = doc.guide()->position(v).x() > 0 ? 20.0 : 0.05;
    doc.push(new PaintWeightsCommand(&doc, 1, paint));
    ChebyshevNet lifted = doc.nets()[0].net;
    for (int v = 0; v < lifted.vertexCount(); ++v) lifted.setPosition(v, lifted.position(v) * 1.03);
    doc.push(new ReplaceNetCommand(&doc, 0, lifted, "lift"));
    OptimizeRequest req = optimizeRequestFrom(doc.settings());
    req.solver.maxIterations = 40;
    req.solver.edgeTolerance = 1e-9;  // run the whole budget
    const OptimizeOutcome out = runOptimization(doc.state(), req);
    const auto ctx = guideContext(doc.state().guide);
    double painted = 0, other = 0;
    int np = 0, no = 0;
    for (const NetVertex& v : out.net.vertices()) {
      const double d = ctx->queries->closestPoint(v.position).distance;
      if (v.position.x() > 10) painted += d, ++np;
      if (v.position.x() < -10) other += d, ++no;
    }
    QVERIFY(np > 10 && no > 10);
    qInfo("mean distance: painted %g, unpainted %g", painted / np, other / no);
    QVERIFY(painted / np < 0.5 * (other / no));
  }

  // The brush paints on the UI thread while an optimization on a worker
  // reads the same guide (the tsan preset runs this test): the run sees the
  // weights of one moment, never a mix or an array being replaced, so its
  // result is that of a run with W = 1 or of one with the painted W.
  void paintingWhileAnOptimizationRunsIsSafe() {
    std::map<int, double> paint, flat;
    auto design = [&](Document& doc, bool painted) {
      capDesign(doc);
      for (int v = 0; v < doc.guide()->vertexCount(); ++v) {
        paint[v] = doc.guide()->position(v).x() > 0 ? 20.0 : 0.05;
        flat[v] = 1.0;
      }
      ChebyshevNet lifted = doc.nets()[0].net;
      for (int v = 0; v < lifted.vertexCount(); ++v) lifted.setPosition(v, lifted.position(v) * 1.03);
      doc.push(new ReplaceNetCommand(&doc, 0, lifted, "lift"));
      if (painted) doc.push(new PaintWeightsCommand(&doc, 1, paint));
    };
    Document plain, painted, doc;
    design(plain, false);
    design(painted, true);
    design(doc, false);
    OptimizeRequest req = optimizeRequestFrom(doc.settings());
    req.solver.maxIterations = 30;
    req.solver.edgeTolerance = 1e-9;  // the whole budget
    req.solver.threads = 1;
    const OptimizeOutcome withOnes = runOptimization(plain.state(), req);
    const OptimizeOutcome withPaint = runOptimization(painted.state(), req);
    QVERIFY(withOnes.result.positions != withPaint.result.positions);

    std::optional<OptimizeOutcome> during;
    std::atomic<bool> done{false};
    const DocumentState state = doc.state();  // shares the guide and the weights' storage with doc
    std::thread worker([&] {
      during = runOptimization(state, req);
      done = true;
    });
    int strokes = 0;
    while (!done) {
      doc.push(new PaintWeightsCommand(&doc, 100 + strokes, strokes % 2 ? flat : paint));
      ++strokes;
    }
    worker.join();
    QVERIFY(strokes > 0);
    QVERIFY(during.has_value());
    // The weights are a value of the state it copied: strokes made after make
    // new values and leave its copy as it was (W = 1).
    QVERIFY2(during->result.positions == withOnes.result.positions, "the run read weights painted after its state was copied");
    QVERIFY(doc.weights().isPainted() || strokes % 2 == 0);
  }

  void recipesCanOptimize() {
    QTemporaryDir dir;
    const std::string text = R"({"format":"wiremesh-recipe","version":1,"operations":[
      {"op":"example","name":"saddle"},
      {"op":"settings","edgeLength":10},
      {"op":"curve","name":"a","plane":{"origin":[0,0,0],"normal":[1,-1,0]}},
      {"op":"curve","name":"b","plane":{"origin":[0,0,0],"normal":[1,1,0]}},
      {"op":"integrate","method":"cauchy","curves":["a","b"]},
      {"op":"optimize","iterations":50,"wfair":0.5}]})";
    const std::string recipe = test::writeText(dir, "r.json", text);
    Document doc;
    std::ostringstream log;
    runRecipeFile(doc, QString::fromStdString(recipe), log);  // no front end has to add "optimize"
    QVERIFY(log.str().find("optimize net 0") != std::string::npos);
    QVERIFY(doc.undoStack()->text(doc.undoStack()->count() - 1).startsWith("Optimize"));
    // A misspelt operation is refused, and the message lists optimize among the known ones.
    std::string misspelt = text;
    misspelt.replace(misspelt.find("\"optimize\""), 10, "\"optimise\"");
    const std::string bad = test::writeText(dir, "bad.json", misspelt);
    Document other;
    std::ostringstream log2;
    WM_EXPECT_ERROR(runRecipeFile(other, QString::fromStdString(bad), log2), ErrorKind::Parse, "operations[5] (optimise)",
                    "unknown operation", "optimize");
  }

  void badRequestsAreRefused() {
    Document doc;
    capDesign(doc);
    OptimizeRequest req = optimizeRequestFrom(doc.settings(), 4);
    WM_EXPECT_ERROR(runOptimization(doc.state(), req), ErrorKind::Usage, "no net 4");
    req = optimizeRequestFrom(doc.settings());
    req.problem.shearLimit = 2.0;
    WM_EXPECT_ERROR(runOptimization(doc.state(), req), ErrorKind::Usage, "γmax");
  }
};

QTEST_GUILESS_MAIN(TestOptimizeNet)
#include "test_optimize_net.moc"
