// Recipes replay design operations through the document; every shipped recipe
// runs, and a bad recipe names the operation and the field.

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <sstream>

#include "document/document.h"
#include "document/project_file.h"
#include "operations/recipe.h"
#include "solvers/problem/net_metrics.h"
#include "test_support.h"

using namespace wm;

class TestRecipe : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  void expectRecipeError(const QByteArray& json, ErrorKind kind, std::initializer_list<std::string> needles) {
    const std::string p = test::writeText(dir_, "bad.json", json.toStdString());
    Document doc;
    std::ostringstream log;
    const std::string msg = test::expectError([&] { runRecipeFile(doc, QString::fromStdString(p), log); }, kind, needles);
    QVERIFY2(msg.rfind("<", 0) != 0, msg.c_str());
  }

 private slots:
  void shippedRecipesBuildExactNets_data() {
    QTest::addColumn<QString>("recipe");
    QTest::addColumn<QString>("topology");
    QTest::newRow("cap") << "cap" << "disk";
    QTest::newRow("saddle") << "saddle" << "disk";
    QTest::newRow("vase") << "vase" << "cylinder";
    QTest::newRow("facade") << "facade" << "disk";
    // Phase II on top: cut, the translational surface tool, strict reflection, paint.
    QTest::newRow("cap-phase-two") << "cap-phase-two" << "disk";
  }
  void shippedRecipesBuildExactNets() {
    QFETCH(QString, recipe);
    QFETCH(QString, topology);
    Document doc;
    std::ostringstream log;
    const QString out = dir_.filePath(recipe + ".wmd");
    const QString saved = runRecipeFile(doc, QString(WM_TEST_DATA_DIR) + "/recipes/" + recipe + ".json", log, {out});
    QCOMPARE(QFileInfo(saved).absoluteFilePath(), QFileInfo(out).absoluteFilePath());
    const DocumentState s = loadProject(out);
    QCOMPARE(s.nets.size(), size_t(1));
    const ChebyshevNet& net = s.nets[0].net;
    QCOMPARE(QString(net.topology() == NetTopology::Cylinder ? "cylinder" : "disk"), topology);
    QVERIFY(net.cellCount() > 100);
    const NetMetrics m = computeNetMetrics(net, s.settings.shearLimit);
    QVERIFY(m.maxEdgeError < 1e-9);
    QCOMPARE(m.cornersOverLimit, 0);  // the recipes respect the shear limit
    QVERIFY(log.str().find("integrate") != std::string::npos);
  }

  // Issue 14 item 18: a recipe from someone else writes only projects inside
  // its own folder and replaces only projects there; what the user says (-o,
  // --force) goes.
  void aRecipeWritesOnlyProjectsInItsOwnFolder() {
    const QString folder = dir_.filePath("shared");
    QDir().mkpath(folder);
    auto recipe = [&](const QString& output) {
      return test::writeText(dir_, "shared/r.json",
                             (R"({"format": "wiremesh-recipe", "version": 1, "output": ")" + output +
                              R"(", "operations": [{"op": "example", "name": "saddle"}]})")
                                 .toStdString());
    };
    std::ostringstream log;
    auto run = [&](const QString& output, const RecipeOptions& options = {}) {
      Document doc;
      return runRecipeFile(doc, QString::fromStdString(recipe(output)), log, options);
    };
    WM_EXPECT_ERROR(run("../outside.wmd"), ErrorKind::Usage, "'../outside.wmd'", "outside the recipe's folder");
    WM_EXPECT_ERROR(run(dir_.filePath("abs.wmd")), ErrorKind::Usage, "relative to its folder");
    WM_EXPECT_ERROR(run("notes.txt"), ErrorKind::Usage, "saves projects (.wmd) only");
    const std::string victim = test::writeText(dir_, "shared/victim.wmd", "not a project, someone's notes\n");
    WM_EXPECT_ERROR(run("victim.wmd"), ErrorKind::Usage, "exists and is not a WireMesh project", "--force");
    {
      QFile f(QString::fromStdString(victim));
      QVERIFY(f.open(QIODevice::ReadOnly));
      QCOMPARE(f.readAll(), QByteArray("not a project, someone's notes\n"));
    }
    QVERIFY(QFileInfo::exists(QFileInfo(run("victim.wmd", {{}, true})).filePath()));  // --force: replaced
    QVERIFY(loadProject(QString::fromStdString(victim)).guide != nullptr);
    QVERIFY(!run("victim.wmd").isEmpty());  // a project may be replaced (the recipe run again)
    QVERIFY(!run("sub/../again.wmd").isEmpty());
    // -o is the user's: anywhere.
    QCOMPARE(run("../outside.wmd", {dir_.filePath("elsewhere.wmd")}), QFileInfo(dir_.filePath("elsewhere.wmd")).absoluteFilePath());
    QVERIFY(!QFileInfo::exists(dir_.filePath("outside.wmd")));
  }

  void badRecipesNameTheOperationAndField() {
    expectRecipeError("not json", ErrorKind::Parse, {"bad.json", "not a valid JSON recipe"});
    expectRecipeError(R"({"format":"something","version":1,"operations":[]})", ErrorKind::Parse, {"not a recipe"});
    expectRecipeError(R"({"format":"wiremesh-recipe","version":1,"operations":[{"op":"teleport"}]})", ErrorKind::Parse,
                      {"operations[0] (teleport)", "unknown operation"});
    expectRecipeError(R"({"format":"wiremesh-recipe","version":1,"operations":[{"op":"example","name":"cap"},
        {"op":"curve","plane":{"origin":[0,0],"normal":[0,1,0]}}]})",
                      ErrorKind::Parse, {"operations[1] (curve).plane.origin", "3 numbers"});
    expectRecipeError(R"({"format":"wiremesh-recipe","version":1,"operations":[{"op":"example","name":"cap"},
        {"op":"integrate","method":"cauchy","curves":["a","b"]}]})",
                      ErrorKind::Parse, {"operations[1] (integrate).curves[0]", "no curve named 'a'"});
    expectRecipeError(R"({"format":"wiremesh-recipe","version":1,"operations":[{"op":"example","name":"cap"},
        {"op":"integrate","method":"spiral","curve":"a"}]})",
                      ErrorKind::Parse, {"operations[1] (integrate).method"});
    expectRecipeError(R"({"format":"wiremesh-recipe","version":1,"operations":[{"op":"example","name":"teapot"}]})",
                      ErrorKind::Usage, {"operations[0] (example)", "teapot"});
    expectRecipeError(R"({"format":"wiremesh-recipe","version":1,"operations":[{"op":"curve","plane":{"origin":[0,0,0],"normal":[0,1,0]}}]})",
                      ErrorKind::Usage, {"operations[0] (curve)", "no guide"});
    expectRecipeError(R"({"format":"wiremesh-recipe","version":1,"operations":[{"op":"example","name":"cap"},
        {"op":"settings","shearLimitDeg":120}]})",
                      ErrorKind::Usage, {"operations[1] (settings)", "shear limit"});
  }
};

QTEST_GUILESS_MAIN(TestRecipe)
#include "test_recipe.moc"
