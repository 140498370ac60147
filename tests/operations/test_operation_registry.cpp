// The operation registry (operations/operation.h): every operation declared
// once, its fields checked against the declaration before it runs, and the
// declaration printed as help.

#include <QElapsedTimer>
#include <QJsonDocument>
#include <QUndoStack>

#include <set>
#include <sstream>

#include "core/error.h"
#include "document/commands.h"
#include "document/document.h"
#include "operations/operation.h"
#include "operations/recipe.h"
#include "test_support.h"

using namespace wm;

namespace {

QJsonObject recipeWith(const char* operations) {
  return QJsonDocument::fromJson(QByteArray(R"({"format": "wiremesh-recipe", "version": 1, "operations": [)") + operations + "]}")
      .object();
}

}  // namespace

class TestOperationRegistry : public QObject {
  Q_OBJECT

 private slots:
  // The paper's loop is all there, once each, with well-formed declarations.
  void everyToolOfTheDesignLoopIsDeclaredOnce() {
    std::set<std::string> names;
    for (const Operation& op : operationRegistry()) {
      QVERIFY2(names.insert(op.name).second, op.name.c_str());
      QVERIFY2(!op.summary.empty() && op.run, op.name.c_str());
      std::set<std::string> fields;
      for (const OperationParameter& q : op.parameters) {
        QVERIFY2(fields.insert(q.name).second, (op.name + "." + q.name).c_str());
        QVERIFY2(q.name != "op", op.name.c_str());
        QVERIFY2(!q.help.empty(), (op.name + "." + q.name).c_str());
        QVERIFY2(!(q.isRequired && !q.defaultText.empty()), (op.name + "." + q.name + ": required with a default").c_str());
        QVERIFY2(q.choices.empty() || q.type == OperationParameter::Type::String, (op.name + "." + q.name).c_str());
        QVERIFY2(q.minimum <= q.maximum, (op.name + "." + q.name).c_str());
      }
    }
    for (const char* tool : {"example", "open-guide", "open", "settings", "curve", "integrate", "reflect", "translate", "cut",
                             "subdivide", "paint", "optimize", "save"})
      QVERIFY2(findOperation(tool), tool);
    QVERIFY(findOperation("teleport") == nullptr);
  }

  // A misspelt field is refused, not ignored: the recipe would otherwise run
  // with the default the user meant to change.
  void aMisspeltFieldIsRefusedWithTheCloseMatch() {
    Document doc;
    std::ostringstream log;
    WM_EXPECT_ERROR(runRecipe(doc, recipeWith(R"({"op": "example", "name": "cap"}, {"op": "settings", "edgelength": 5})"), "r.json", log),
                    ErrorKind::Parse, "r.json: operations[1] (settings).edgelength", "did you mean 'edgeLength'",
                    "its fields: edgeLength");
    // Nothing of the refused operation ran.
    QVERIFY(doc.settings().edgeLength != 5);
    // A field in another script (the paper's symbol, as a user may type it) is
    // refused the same way, with the fields listed.
    WM_EXPECT_ERROR(runRecipe(doc, recipeWith(R"({"op": "settings", "γmax": 40})"), "r.json", log), ErrorKind::Parse,
                    "operations[0] (settings).γmax", "has no field", "its fields: edgeLength, shearLimitDeg");
  }

  void fieldsAreCheckedForTypeRangeChoiceAndPresence() {
    Document doc;
    std::ostringstream log;
    WM_EXPECT_ERROR(runRecipe(doc, recipeWith(R"({"op": "example", "name": 7})"), "r.json", log), ErrorKind::Parse,
                    "operations[0] (example).name", "expected text");
    WM_EXPECT_ERROR(runRecipe(doc, recipeWith(R"({"op": "example", "name": "cap"}, {"op": "subdivide", "net": 0.5})"), "r.json", log),
                    ErrorKind::Parse, "operations[1] (subdivide).net", "expected integer");
    WM_EXPECT_ERROR(runRecipe(doc, recipeWith(R"({"op": "example", "name": "cap"}, {"op": "cut", "net": -1})"), "r.json", log),
                    ErrorKind::Usage, "operations[1] (cut).net", "at least 0", "got -1");
    WM_EXPECT_ERROR(runRecipe(doc, recipeWith(R"({"op": "example", "name": "cap"}, {"op": "paint", "points": [[0, 0, 0]], "radius": 1, "mode": "blur"})"),
                              "r.json", log),
                    ErrorKind::Parse, "operations[1] (paint).mode", R"(expected "add", "subtract" or "smooth", got 'blur')");
    WM_EXPECT_ERROR(runRecipe(doc, recipeWith(R"({"op": "example", "name": "cap"}, {"op": "paint", "radius": 1})"), "r.json", log),
                    ErrorKind::Parse, "operations[1] (paint)", "missing field 'points'");
    WM_EXPECT_ERROR(runRecipe(doc, recipeWith(R"({"op": "example", "name": "cap"}, {"op": "paint", "points": [[0, 0, 0], [1, 2]], "radius": 1})"),
                              "r.json", log),
                    ErrorKind::Parse, "operations[1] (paint).points[1]", "expected [x, y, z]");
  }

  // What the checks let through runs: every declared field reaches the tool.
  void aValidOperationRunsAsOneUndoStep() {
    Document doc;
    std::ostringstream log;
    runRecipe(doc, recipeWith(R"({"op": "example", "name": "saddle"},
                                 {"op": "settings", "edgeLength": 10, "shearLimitDeg": 40, "relaxFraction": 0.2},
                                 {"op": "curve", "name": "a", "plane": {"origin": [0, 0, 0], "normal": [1, -1, 0]}},
                                 {"op": "curve", "name": "b", "plane": {"origin": [0, 0, 0], "normal": [1, 1, 0]}},
                                 {"op": "integrate", "curves": ["a", "b"], "maxExtent": 4, "name": "small"})"),
              "r.json", log);
    QCOMPARE(doc.settings().edgeLength, 10.0);
    QCOMPARE(doc.settings().relaxFraction, 0.2);
    QCOMPARE(doc.nets().size(), size_t(1));
    QCOMPARE(doc.nets()[0].name, std::string("small"));
    const int steps = doc.undoStack()->count();
    runRecipe(doc, recipeWith(R"({"op": "subdivide"})"), "r.json", log);
    QCOMPARE(doc.undoStack()->count(), steps + 1);
    QCOMPARE(doc.nets()[0].net.edgeLength(), 5.0);
  }

  // Hostile sizes (issue 14, items 11–13 and 15): an operation that would fill
  // the machine is refused before it allocates, saying its estimate and what
  // to change; each answer comes at once.
  void sizesThatWouldFillTheMachineAreRefusedWithTheEstimate() {
    Document doc;
    std::ostringstream log;
    runRecipe(doc, recipeWith(R"({"op": "example", "name": "cap"},
                                 {"op": "curve", "name": "u", "plane": {"origin": [0, 0, 0], "normal": [0, 1, 0]}},
                                 {"op": "curve", "name": "v", "plane": {"origin": [0, 0, 0], "normal": [1, 0, 0]}})"),
              "r.json", log);
    const int steps = doc.undoStack()->index();
    QElapsedTimer clock;
    clock.start();
    // 13: ℓ = 0.001 on the cap would be millions of cells.
    WM_EXPECT_ERROR(runRecipe(doc, recipeWith(R"({"op": "integrate", "curves": ["u", "v"], "edgeLength": 0.001})"), "r.json", log),
                    ErrorKind::Usage, "could make up to", "more than the limit of 1000000", "use ℓ ≥");
    // 11: a polyline point 1e8 away, and one that would be sampled millions of times.
    WM_EXPECT_ERROR(runRecipe(doc, recipeWith(R"({"op": "curve", "polyline": {"points": [[0, 0, 0], [1e8, 0, 0]]}})"), "r.json", log),
                    ErrorKind::Usage, "point 1 at (1e+08, 0, 0) lies more than 1000 guide diagonals");
    runRecipe(doc, recipeWith(R"({"op": "settings", "edgeLength": 0.0001})"), "r.json", log);
    WM_EXPECT_ERROR(
        runRecipe(doc, recipeWith(R"({"op": "curve", "polyline": {"points": [[-100, 0, 0], [100, 0, 0], [-100, 0, 0], [100, 0, 0]]}})"),
                  "r.json", log),
        ErrorKind::Usage, "would make 24000000 samples", "more than 1000000");
    doc.undoStack()->undo();
    // 12: a stroke to 1e9, and one of a million dabs.
    WM_EXPECT_ERROR(
        runRecipe(doc, recipeWith(R"({"op": "paint", "points": [[0, 0, 0], [1e9, 0, 0]], "radius": 5})"), "r.json", log),
        ErrorKind::Usage, "point 1 at (1e+09, 0, 0) lies more than");
    WM_EXPECT_ERROR(
        runRecipe(doc, recipeWith(R"({"op": "paint", "points": [[-100, 0, 0], [100, 0, 0]], "radius": 0.0001})"), "r.json", log),
        ErrorKind::Usage, "the stroke would make", "dabs", "more than 100000");
    // 15: an ℓ longer than the guide, and a second curve of one name.
    WM_EXPECT_ERROR(runRecipe(doc, recipeWith(R"({"op": "settings", "edgeLength": 1e308})"), "r.json", log), ErrorKind::Usage,
                    "ℓ = 1e+308 is longer than the guide's diagonal");
    WM_EXPECT_ERROR(
        runRecipe(doc, recipeWith(R"({"op": "curve", "name": "u", "plane": {"origin": [0, 0, 0], "normal": [1, 1, 0]}})"), "r.json", log),
        ErrorKind::Usage, "a curve named 'u' exists already");
    QVERIFY2(clock.elapsed() < 3000, qPrintable(QString::number(clock.elapsed()) + " ms"));
    QCOMPARE(doc.undoStack()->index(), steps);  // nothing of it reached the design (the ℓ change was undone)
    // A default name skips the names that are taken.
    doc.push(new RenameLayerCommand(&doc, LayerKind::Curve, 0, "curve 3"));
    runRecipe(doc, recipeWith(R"({"op": "curve", "plane": {"origin": [0, 0, 0], "normal": [1, 1, 0]}})"), "r.json", log);
    QCOMPARE(doc.curves().back().name, std::string("curve 4"));
  }

  // The help is the declaration: every field, its type, range and default.
  void helpPrintsEveryFieldOfTheDeclaration() {
    for (const Operation& op : operationRegistry()) {
      const std::string help = operationHelp(op);
      QVERIFY2(help.rfind(op.name + ": " + op.summary, 0) == 0, help.c_str());
      for (const OperationParameter& q : op.parameters) {
        QVERIFY2(help.find("  " + q.name + " (" + operationParameterTypeName(q.type)) != std::string::npos, help.c_str());
        if (!q.defaultText.empty()) QVERIFY2(help.find("default " + q.defaultText) != std::string::npos, help.c_str());
        for (const std::string& c : q.choices) QVERIFY2(help.find(c) != std::string::npos, help.c_str());
      }
    }
    const std::string cut = operationHelp(*findOperation("cut"));
    QVERIFY2(cut.find("net (integer, 0 to …, default 0)") != std::string::npos, cut.c_str());
  }
};

QTEST_GUILESS_MAIN(TestOperationRegistry)
#include "test_operation_registry.moc"
