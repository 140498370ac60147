// wiremesh-cli end to end: each subcommand, its help, and distinct exit codes
// for distinct failures.

#include <QJsonDocument>
#include <QJsonArray>
#include <QJsonObject>
#include <QImage>
#include <QElapsedTimer>
#include <QProcess>
#include <algorithm>
#include <QStandardPaths>

#include <cstring>
#include <QRegularExpression>
#include <QXmlStreamReader>

#include "design/example_guides.h"
#include "document/commands.h"
#include "document/project_file.h"
#include "io/mesh_io.h"
#include <QSet>
#include "test_support.h"

using namespace wm;

namespace {
struct Run {
  int code;
  QString out, err;
};
Run cli(const QStringList& args, const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment()) {
  QProcess p;
  p.setProcessEnvironment(env);
  p.start(WM_CLI_PATH, args);
  p.waitForFinished(120000);
  return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}
// The same, in at most 2 GiB of address space (`ulimit -v`): an input that
// makes the program allocate what a header claims fails here.
Run boundedCli(const QStringList& args) {
  QProcess p;
  QStringList quoted;
  for (const QString& a : args) quoted << "'" + QString(a).replace("'", "'\\''") + "'";
  p.start("bash", {"-c", "ulimit -v 2097152; exec '" WM_CLI_PATH "' " + quoted.join(' ')});
  p.waitForFinished(120000);
  return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}
}  // namespace

class TestCli : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString path(const QString& n) { return dir_.filePath(n); }

 private slots:
  // Issue 14, through the command line as a user meets it: every hostile
  // input is answered with its own exit code and a message naming the file
  // and the problem, within a second and 2 GiB — never a signal, a hang or
  // an allocation the input asked for.
  void hostileInputsAreAnsweredQuicklyInBoundedMemory() {
    QCOMPARE(cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", "-o", path("h.wmd")}).code, 0);
    auto file = [&](const char* name, const QByteArray& bytes) {
      QFile f(path(name));
      f.open(QIODevice::WriteOnly);
      f.write(bytes);
      return path(name);
    };
    auto recipe = [&](const char* name, const char* operations) {
      return file(name, QByteArray(R"({"format": "wiremesh-recipe", "version": 1, "operations": [{"op": "example", "name": "cap"}, )") +
                            operations + "]}");
    };
    // 4 and 7: a project whose net has a vertex at 1e308 (optimize with paint, analyze).
    {
      QFile f(path("h.wmd"));
      QVERIFY(f.open(QIODevice::ReadOnly));
      QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
      QJsonArray nets = o["nets"].toArray();
      QJsonObject n = nets[0].toObject();
      QJsonArray positions = n["positions"].toArray();
      positions[3] = -1e308;
      positions[5] = 1e300;
      n["positions"] = positions;
      nets[0] = n;
      o["nets"] = nets;
      file("far.wmd", QJsonDocument(o).toJson());
    }
    QByteArray stl(84, '\0');
    const quint32 million = 1000000;
    std::memcpy(stl.data() + 80, &million, 4);
    const struct {
      const char* item;
      QStringList args;
      int code;
      const char* says;
    } cases[] = {
        {"1", {"optimize", path("h.wmd"), "--iterations", "0", "-o", path("h0.wmd")}, 0, "no iterations requested"},
        {"2", {"optimize", path("h.wmd"), "--threads", "100000", "-o", path("hx.wmd")}, 2, "--threads"},
        {"4", {"optimize", path("far.wmd"), "-o", path("hx.wmd")}, 5, "vertex 1 at (-1e+308"},
        {"7", {"analyze", path("far.wmd")}, 5, "the project is damaged"},
        {"3", {"apply", "cut", "--on", path("h.wmd"), "--rect", "[-2000000000, 0, 2000000000, 5]", "-o", path("hx.wmd")}, 4, "at most 10^8 cells"},
        {"5", {"info", file("p5.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n")}, 4, "a property before any element"},
        {"6", {"info", file("p6.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf /1\n")}, 4, "'/1' is not a vertex index"},
        {"8", {"info", file("p8.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n")}, 4, "announces 1000000000 corners"},
        {"9", {"info", file("p9.ply", "ply\nformat ascii 1.0\n")}, 4, "the header never ends"},
        {"10", {"info", file("p10.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                                         "end_header\nx 0 0\n")}, 4, "'x' is not a number"},
        {"11", {"curve", path("h.wmd"), "--polyline", "0 0 100 100000000 0 0", "-o", path("hx.wmd")}, 2, "lies more than 1000 guide diagonals"},
        {"12", {"apply", "paint", "--on", path("h.wmd"), "--points", "[[0, 0, 100], [1e9, 0, 0]]", "--radius", "5", "-o", path("hx.wmd")},
         2, "lies more than 1000 guide diagonals"},
        {"13", {"run", recipe("r13.json", R"({"op": "settings", "edgeLength": 0.001}, {"op": "curve", "name": "u", "plane": {"origin": [0, 0, 0], "normal": [0, 1, 0]}},
                                             {"op": "curve", "name": "v", "plane": {"origin": [0, 0, 0], "normal": [1, 0, 0]}},
                                             {"op": "integrate", "curves": ["u", "v"]})"), "-o", path("hx.wmd")},
         2, "could make up to"},
        {"14 NaN", {"info", file("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n")}, 5, "'nan' is not a finite coordinate"},
        {"14 word", {"info", file("letters.off", "OFF\n3 1 0\n0 0 0\nzero 0 0\n0 1 0\n3 0 1 2\n")}, 4, "'zero' is not a number"},
        {"14 STL", {"info", file("short.stl", stl)}, 4, "announces 1000000 triangles"},
        {"15 time", {"optimize", path("h.wmd"), "--time-limit", "-1", "-o", path("hx.wmd")}, 2, "--time-limit"},
        {"15 ℓ", {"apply", "settings", "--on", path("h.wmd"), "--edgeLength", "1e308", "-o", path("hx.wmd")}, 2, "longer than the guide"},
        {"16", {"export", path("h.wmd"), "-o", path("no/such/dir/p.svg")}, 3, "No such file or directory"},
        {"18", {"run", file("r18.json", R"({"format": "wiremesh-recipe", "version": 1, "output": "../../x.wmd", "operations": []})")}, 2,
         "outside the recipe's folder"},
    };
    for (const auto& c : cases) {
      QElapsedTimer clock;
      clock.start();
      const Run r = boundedCli(c.args);
      const QString what = QString("item %1: exit %2, %3").arg(c.item).arg(r.code).arg(r.err + r.out);
      QVERIFY2(r.code == c.code, qPrintable(what));
      QVERIFY2((r.err + r.out).contains(QString::fromUtf8(c.says)), qPrintable(what));
      QVERIFY2(clock.elapsed() < 3000, qPrintable(what + QString(" — %1 ms").arg(clock.elapsed())));  // a hang guard
    }
  }

  void helpForEveryCommand() {
    for (const char* c : {"info", "new", "convert", "demo", "curve", "integrate", "run", "optimize", "backends", "compare", "analyze", "report", "export",
                          "apply", "operations"}) {
      const Run r = cli({c, "--help"});
      QCOMPARE(r.code, 0);
      QVERIFY(r.out.contains("usage: wiremesh-cli"));
    }
    QCOMPARE(cli({"--help"}).code, 0);
    QCOMPARE(cli({}).code, 2);
    QVERIFY(cli({"frobnicate"}).err.contains("unknown command"));
  }

  void infoReportsTotalCurvature() {
    const std::string mesh = path("sphere.off").toStdString();
    writeGuideFile(makeExampleGuide("sphere", 16), mesh);
    const Run r = cli({"info", QString::fromStdString(mesh), "--json"});
    QCOMPARE(r.code, 0);
    const QJsonObject g = QJsonDocument::fromJson(r.out.toUtf8()).object()["guide"].toObject();
    QVERIFY(std::abs(g["totalGaussianCurvature"].toDouble() - 4 * kPi) < 1e-9);
    QCOMPARE(g["boundaryLoops"].toInt(), 0);
    QCOMPARE(g["vertices"].toInt(), makeExampleGuide("sphere", 16).vertexCount());
    // The northern half of the sphere carries half of 4π (to the equator band's share).
    const Run half = cli({"info", QString::fromStdString(mesh), "--json", "--box", "-200 -200 1 200 200 200"});
    const double north = QJsonDocument::fromJson(half.out.toUtf8()).object()["region"].toObject()["totalGaussianCurvature"].toDouble();
    QVERIFY2(north > 1.6 * kPi && north < 2.0 * kPi, qPrintable(QString::number(north)));
    const Run text = cli({"info", QString::fromStdString(mesh)});
    QVERIFY(text.out.contains("total Gaussian curvature"));
    QVERIFY(text.out.contains("4 π"));
  }

  void newThenInfoOnTheProject() {
    const Run r = cli({"new", "--example", "saddle", "-o", path("s.wmd"), "--edge-length", "12.5"});
    QCOMPARE(r.code, 0);
    const Run info = cli({"info", path("s.wmd"), "--json"});
    QCOMPARE(info.code, 0);
    const QJsonObject o = QJsonDocument::fromJson(info.out.toUtf8()).object();
    QCOMPARE(o["edgeLength"].toDouble(), 12.5);
    QVERIFY(o["guide"].toObject()["totalGaussianCurvature"].toDouble() < 0);  // a saddle
  }

  void newFromAGuideFileReferencesIt() {
    const std::string mesh = path("cap.ply").toStdString();
    writeGuideFile(makeExampleGuide("cap", 8), mesh);
    QCOMPARE(cli({"new", "--guide", QString::fromStdString(mesh), "-o", path("c.wmd")}).code, 0);
    QFile f(path("c.wmd"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(QJsonDocument::fromJson(f.readAll()).object()["guide"].toObject()["path"].toString(), QString("cap.ply"));
  }

  void convertBetweenFormats() {
    const std::string mesh = path("t.obj").toStdString();
    writeGuideFile(makeExampleGuide("torus", 8), mesh);
    QCOMPARE(cli({"convert", QString::fromStdString(mesh), path("t.stl")}).code, 0);
    const Run r = cli({"info", path("t.stl"), "--json"});
    QCOMPARE(QJsonDocument::fromJson(r.out.toUtf8()).object()["guide"].toObject()["eulerCharacteristic"].toInt(), 0);
  }

  void demoWritesItsOutputAndSaysWhere() {
    const Run r = cli({"demo", "-o", path("demo")});
    QCOMPARE(r.code, 0);
    QVERIFY(r.out.contains("demo output written to"));
    QVERIFY(QFile::exists(path("demo/cap.wmd")));
    QVERIFY(QFile::exists(path("demo/cap.obj")));
    QVERIFY(QFile::exists(path("demo/cap-info.txt")));
  }

  void curveThenIntegrateThroughTheCommandLine() {
    QCOMPARE(cli({"new", "--example", "saddle", "-o", path("p0.wmd"), "--edge-length", "10"}).code, 0);
    Run r = cli({"curve", path("p0.wmd"), "--plane", "0 0 0 1 -1 0", "--name", "a", "-o", path("p1.wmd")});
    QCOMPARE(r.code, 0);
    QVERIFY(r.out.contains("plane-section"));
    r = cli({"curve", path("p1.wmd"), "--geodesic", "0 0 0 1 -1 0 120", "--name", "b", "-o", path("p2.wmd")});
    QCOMPARE(r.code, 0);
    QVERIFY(r.out.contains("geodesic"));
    r = cli({"integrate", path("p2.wmd"), "--cauchy", "0", "1", "-o", path("p3.wmd")});
    QCOMPARE(r.code, 0);
    QVERIFY(r.out.contains("quadrant I"));
    QVERIFY(r.out.contains("stopped"));
    const Run info = cli({"info", path("p3.wmd"), "--json"});
    const QJsonObject o = QJsonDocument::fromJson(info.out.toUtf8()).object();
    QCOMPARE(o["nets"].toArray().size(), 1);
    QVERIFY(o["nets"].toArray()[0].toObject()["maxEdgeError"].toDouble() < 1e-9);
    QCOMPARE(cli({"integrate", path("p2.wmd"), "--cauchy", "0", "7", "-o", path("x.wmd")}).code, 2);  // no curve 7
    QCOMPARE(cli({"curve", path("p0.wmd"), "--plane", "0 0 1e6 0 0 1", "-o", path("x.wmd")}).code, 2);  // misses
  }

  // Two great circles cross at both poles: --at says where the net starts
  // (its vertex (0, 0) there), and the output lists both crossings.
  void integrateStartsAtTheCrossingNearestTheGivenPoint() {
    QCOMPARE(cli({"new", "--example", "sphere", "-o", path("s0.wmd"), "--edge-length", "10"}).code, 0);
    QCOMPARE(cli({"curve", path("s0.wmd"), "--plane", "0 0 0 0 1 0", "--near", "0 0 100", "-o", path("s1.wmd")}).code, 0);
    QCOMPARE(cli({"curve", path("s1.wmd"), "--plane", "0 0 0 1 0 0", "--near", "0 0 100", "-o", path("s2.wmd")}).code, 0);
    for (const double z : {100.0, -100.0}) {
      const Run r = cli({"integrate", path("s2.wmd"), "--cauchy", "0", "1", "--max-extent", "3", "--at",
                         QString("5 0 %1").arg(z), "-o", path("s3.wmd")});
      QCOMPARE(r.code, 0);
      QVERIFY2(r.out.contains("the curves cross 2 times") && r.out.contains("the crossing nearest the point given"), qPrintable(r.out));
      const DocumentState s = loadProject(path("s3.wmd"));
      bool found = false;
      for (const NetVertex& v : s.nets[0].net.vertices())
        if (v.i == 0 && v.j == 0) found = std::abs(v.position.z() - z) < 2;
      QVERIFY2(found, qPrintable(QString("no vertex (0, 0) at z = %1").arg(z)));
    }
    QCOMPARE(cli({"integrate", path("s2.wmd"), "--cauchy", "0", "1", "--at", "5 0", "-o", path("x.wmd")}).code, 2);
  }

  // `apply` runs any registry operation — the recipe's — on a project: here a
  // Phase I and II loop (example, settings, curve, integrate, cut, subdivide).
  void applyRunsRegistryOperationsOnAProject() {
    Run r = cli({"apply", "example", "--name", "saddle", "-o", path("a0.wmd")});
    QCOMPARE(r.code, 0);
    r = cli({"apply", "settings", "--on", path("a0.wmd"), "--edgeLength", "10", "-o", path("a1.wmd")});
    QCOMPARE(r.code, 0);
    r = cli({"apply", "curve", "--on", path("a1.wmd"), "--name", "a", "--plane", R"({"origin": [0, 0, 0], "normal": [1, -1, 0]})",
             "-o", path("a2.wmd")});
    QCOMPARE(r.code, 0);
    r = cli({"apply", "curve", "--on", path("a2.wmd"), "--name", "b", "--plane", R"({"origin": [0, 0, 0], "normal": [1, 1, 0]})",
             "-o", path("a3.wmd")});
    QCOMPARE(r.code, 0);
    r = cli({"apply", "integrate", "--on", path("a3.wmd"), "--curves", R"(["a", "b"])", "--maxExtent", "6", "-o", path("a4.wmd")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("integrate (cauchy)"), qPrintable(r.out));
    r = cli({"apply", "cut", "--on", path("a4.wmd"), "--rect", "[0, 0, 2, 2]", "-o", path("a5.wmd")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("cut 4 of 4 cells"), qPrintable(r.out));
    r = cli({"info", path("a5.wmd")});  // a hole, not just "disk"
    QVERIFY2(r.out.contains("' (disk with 1 hole): "), qPrintable(r.out));
    // The vertices counted are those of live cells; the cut's inner vertex
    // (1, 1) leaves them and joins the Cauchy curves' samples beyond the
    // net's extent, which the net stores but no wire uses.
    auto counts = [&](const QString& file) {
      const QJsonObject net = QJsonDocument::fromJson(cli({"info", file, "--json"}).out.toUtf8()).object()["nets"].toArray()[0].toObject();
      return std::pair<int, int>(net["liveVertices"].toInt(), net["vertices"].toInt());
    };
    const auto [liveBefore, allBefore] = counts(path("a4.wmd"));
    const auto [liveAfter, allAfter] = counts(path("a5.wmd"));
    QCOMPARE(allAfter, allBefore);
    QCOMPARE(liveAfter, liveBefore - 1);
    QVERIFY(allBefore > liveBefore);  // the curves reach past maxExtent
    const QString expected = QString("%1 vertices (and %2 outside any live cell), 80/84 live cells").arg(liveAfter).arg(allAfter - liveAfter);
    QVERIFY2(r.out.contains(expected), qPrintable(r.out + "\nexpected: " + expected));
    r = cli({"apply", "subdivide", "--on", path("a5.wmd"), "--net", "0", "-o", path("a6.wmd")});
    QCOMPARE(r.code, 0);
    const DocumentState s = loadProject(path("a6.wmd"));
    QCOMPARE(s.nets.size(), size_t(1));
    QCOMPARE(s.nets[0].net.edgeLength(), 5.0);  // ℓ = 10 halved
    // Every live cell of the cut net became four (§4.2.5), and the cut stayed cut.
    const DocumentState cut = loadProject(path("a5.wmd"));
    QCOMPARE(s.nets[0].net.liveCellCount(), 4 * cut.nets[0].net.liveCellCount());
    QVERIFY(cut.nets[0].net.liveCellCount() < cut.nets[0].net.cellCount());
    // Refusals name the field, with the exit code of a usage or parse error.
    r = cli({"apply", "subdivide", "--on", path("a5.wmd"), "--nett", "0", "-o", path("x.wmd")});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("--nett") && r.err.contains("--net"), qPrintable(r.err));
    r = cli({"apply", "cut", "--on", path("a5.wmd"), "--net", "-1", "-o", path("x.wmd")});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("cut.net") && r.err.contains("at least 0"), qPrintable(r.err));
    r = cli({"apply", "cut", "--on", path("a5.wmd"), "--cells", "[[0]]", "-o", path("x.wmd")});
    QCOMPARE(r.code, 4);
    QVERIFY2(r.err.contains("cut.cells[0]") && r.err.contains("[i, j]"), qPrintable(r.err));
    r = cli({"apply", "teleport", "-o", path("x.wmd")});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("subdivide"), qPrintable(r.err));  // the list of operations
    QVERIFY(!QFile::exists(path("x.wmd")));
    // `operations` and `apply NAME --help` print the declarations the refusals come from.
    r = cli({"apply", "paint", "--help"});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("usage: wiremesh-cli apply paint") && r.out.contains("radius (number, required"), qPrintable(r.out));
    r = cli({"operations", "cut"});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("rect ([n, …]") && r.out.contains("net (integer, 0 to …, default 0)"), qPrintable(r.out));
  }

  void optimizeWritesTheNetAndAConvergenceLog() {
    QCOMPARE(cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", "-o", path("cap.wmd")}).code, 0);
    const Run r = cli({"optimize", path("cap.wmd"), "--iterations", "200", "--log", path("conv.csv"), "-o", path("capo.wmd")});
    QCOMPARE(r.code, 0);
    QVERIFY(r.out.contains("optimized net 0"));
    QFile log(path("conv.csv"));
    QVERIFY(log.open(QIODevice::ReadOnly));
    const QStringList lines = QString(log.readAll()).split('\n', Qt::SkipEmptyParts);
    QVERIFY(lines.size() >= 2);
    QVERIFY(lines[0].startsWith("iteration,seconds,max_edge_error"));
    QVERIFY(lines[0].endsWith(",stage"));
    QVERIFY(lines[1].endsWith(",iterations"));
    QVERIFY2(lines.last().endsWith(",newton") || lines.last().endsWith(",basin hop"), qPrintable(lines.last()));
    QCOMPARE(cli({"optimize", path("cap.wmd"), "--net", "3", "-o", path("x.wmd")}).code, 2);
    QCOMPARE(cli({"optimize", path("cap.wmd"), "--shear-limit", "95", "-o", path("x.wmd")}).code, 2);
  }

  // On a terminal the progress bar goes on into the Newton steps that follow
  // the iteration budget and says which stage it is in (the basin hop's
  // constraints are soft on purpose). It had drawn a bar wider than itself
  // there and ended in "unexpected error" without writing the result.
  // `script` (util-linux) gives the command a terminal.
  void onATerminalTheProgressGoesOnThroughTheNewtonSteps() {
    const QString script = QStandardPaths::findExecutable("script");
    if (script.isEmpty()) QSKIP("no script(1) to give the command a terminal");
    QCOMPARE(cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", "-o", path("capt.wmd")}).code, 0);
    QProcess p;
    p.start(script, {"-q", "-e", "-c",
                     QString("'%1' optimize '%2' --iterations 20 -o '%3'").arg(WM_CLI_PATH, path("capt.wmd"), path("capto.wmd")),
                     "/dev/null"});
    QVERIFY(p.waitForFinished(120000));
    const QString out = QString::fromUtf8(p.readAllStandardOutput());
    QVERIFY2(p.exitCode() == 0, qPrintable(out.right(400)));
    QVERIFY2(out.contains("Newton step"), qPrintable(out.right(400)));
    QVERIFY(out.contains("optimized net 0"));
    QVERIFY(QFileInfo::exists(path("capto.wmd")));
  }

  // Bad settings are answered, never a signal: --iterations 0 measures the
  // start; thread counts, time limits and iteration counts out of range are
  // usage errors that name the setting.
  void optimizeAnswersEverySetting() {
    QCOMPARE(cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", "-o", path("cap0.wmd")}).code, 0);
    const Run zero = cli({"optimize", path("cap0.wmd"), "--iterations", "0", "-o", path("cap0o.wmd")});
    QVERIFY2(zero.code == 0, qPrintable(zero.err));
    QVERIFY(zero.out.contains("0 iterations") && zero.out.contains("no iterations requested"));
    const struct {
      QStringList args;
      const char* says;
    } bad[] = {{{"--threads", "100000"}, "--threads: expected within 0…1024 (the solver’s thread count"},
               {{"--time-limit", "-1"}, "--time-limit: expected at least 0 (the time limit"},
               {{"--time-limit", "nan"}, "--time-limit: expected number, got 'nan'"},
               {{"--iterations", "-3"}, "--iterations: expected within 0…1e+07 (the iteration count"},
               {{"--wfair", "-1"}, "--wfair: expected at least 0 (w_fair, the fairness weight"},
               {{"--clearance", "-0.1"}, "clearance"},
               {{"--clearance", "2"}, "clearance"},
               {{"--shear-tolerance", "0"}, "shear tolerance"}};
    for (const auto& b : bad) {
      const Run r = cli(QStringList{"optimize", path("cap0.wmd"), "-o", path("bad.wmd")} + b.args);
      QVERIFY2(r.code == 2, qPrintable(b.args.join(' ') + ": " + QString::number(r.code) + " " + r.err));
      QVERIFY2(r.err.contains(b.says), qPrintable(r.err));
    }
  }

  // Feasible or told: a run that ends outside the tolerances still writes its
  // result, says what failed by how much, and exits 10 (0 with
  // --accept-infeasible, with the same warning).
  void anInfeasibleResultExitsWithItsOwnCode() {
    QCOMPARE(cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", "-o", path("cap1.wmd")}).code, 0);
    // γmax = 1°: the cap's corners shear far more, and two iterations cannot
    // straighten them.
    const Run r = cli({"optimize", path("cap1.wmd"), "--iterations", "2", "--shear-limit", "1", "-o", path("cap1o.wmd")});
    QCOMPARE(r.code, 10);
    QVERIFY2(r.err.contains("infeasible") && r.err.contains("beyond γmax") && r.err.contains("°"), qPrintable(r.err));
    QVERIFY(QFileInfo::exists(path("cap1o.wmd")));
    const Run accepted = cli({"optimize", path("cap1.wmd"), "--iterations", "2", "--shear-limit", "1", "--accept-infeasible",
                              "-o", path("cap1a.wmd")});
    QCOMPARE(accepted.code, 0);
    QVERIFY(accepted.err.contains("warning") && accepted.err.contains("infeasible"));
  }

#ifdef WM_HAVE_CERES_PLUGIN
  // The comparison report: a table on stdout, and files that exist, decode
  // and hold both backends.
  void compareWritesTheTableDataAndPlots() {
    QCOMPARE(cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", "-o", path("cmp0.wmd")}).code, 0);
    // A hole cut round (0, 0): its inner vertex stays stored, outside any live cell.
    QCOMPARE(cli({"apply", "cut", "--on", path("cmp0.wmd"), "--rect", "[0, 0, 2, 2]", "-o", path("cmp.wmd")}).code, 0);
    // Headless, without a login session's runtime directory (CI, ssh): Qt's
    // warning about it says nothing about the user's work and is not shown.
    QProcessEnvironment headless = QProcessEnvironment::systemEnvironment();
    headless.remove("XDG_RUNTIME_DIR");
    const Run r = cli({"compare", path("cmp.wmd"), "--solvers", "admm,ceres", "--iterations", "300", "--report", path("rep")}, headless);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(!r.err.contains("XDG_RUNTIME_DIR"), qPrintable(r.err));
    QVERIFY(r.out.contains("admm") && r.out.contains("ceres") && r.out.contains("distance admm - ceres"));
    // The lengths are in the guide's unit (the cap example's: mm), and the
    // report says so: table, data and the distance plot's axis.
    QVERIFY2(r.out.contains("l = 8 mm (deviations and distances in mm)"), qPrintable(r.out));
    // The net's size as the backends see it: its live cells' vertices, as info counts them.
    const QJsonObject net =
        QJsonDocument::fromJson(cli({"info", path("cmp.wmd"), "--json"}).out.toUtf8()).object()["nets"].toArray()[0].toObject();
    QCOMPARE(net["liveVertices"].toInt(), net["vertices"].toInt() - 1);
    const QString size = QString(": %1 vertices, l = ").arg(net["liveVertices"].toInt());
    QVERIFY2(r.out.contains(size), qPrintable(r.out + "\nexpected: " + size));
    const QDir rep(path("rep"));
    for (const char* f : {"summary.txt", "summary.csv", "distances.csv", "history.csv", "comparison.json"})
      QVERIFY2(rep.exists(f), f);
    for (const char* stem : {"convergence_by_iteration", "convergence_by_time"}) {
      const QImage png(rep.filePath(QString(stem) + ".png"));
      QCOMPARE(png.size(), QSize(1600, 1200));
      int coloured = 0;  // not blank: the plotted lines are coloured, the page white and grey
      for (int y = 0; y < png.height(); y += 2)
        for (int x = 0; x < png.width(); x += 2) {
          const QColor c = png.pixelColor(x, y);
          coloured += std::abs(c.red() - c.blue()) > 60;
        }
      QVERIFY2(coloured > 200, qPrintable(QString("%1: %2 coloured pixels").arg(stem).arg(coloured)));
      QFile svg(rep.filePath(QString(stem) + ".svg"));
      QVERIFY(svg.open(QIODevice::ReadOnly));
      QXmlStreamReader xml(&svg);
      int elements = 0;
      while (!xml.atEnd())
        if (xml.readNext() == QXmlStreamReader::StartElement) ++elements;
      QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
      QVERIFY(elements > 20);
      svg.seek(0);
      QVERIFY2(svg.readAll().contains("mm (log"), "the distance axis names the guide's unit");
    }
    QFile json(rep.filePath("comparison.json"));
    QVERIFY(json.open(QIODevice::ReadOnly));
    const QJsonObject root = QJsonDocument::fromJson(json.readAll()).object();
    const QJsonArray runs = root["runs"].toArray();
    QCOMPARE(runs.size(), 2);
    QCOMPARE(runs[0].toObject()["backend"].toString(), QString("admm"));
    QCOMPARE(runs[1].toObject()["backend"].toString(), QString("ceres"));
    // The KKT residual of each run says what held it (corners, wire
    // contacts) and where it is largest: a net vertex (i, j).
    for (const auto& run : runs) {
      const QJsonObject o = run.toObject();
      QVERIFY(o["unbalancedForceRelative"].isDouble() && o["heldContacts"].isDouble());
      // … and at how many vertices the crossing guard refused steps, with the residual
      // measured again with them pinned only where there are any.
      QVERIFY(o["guardHeldVertices"].isDouble());
      QCOMPARE(o["unbalancedWithGuardHeldPinned"].isDouble(), o["guardHeldVertices"].toInt() > 0);
      const QJsonArray worst = o["worstVertexIJ"].toArray();
      QCOMPARE(worst.size(), 2);
    }
    // Every iteration is in the history, and after them ADMM's Newton steps,
    // named by their stage and counting on (a plot against time shows the
    // whole run); a run of two paths has two such sequences.
    for (const auto& run : runs) {
      const QJsonObject o = run.toObject();
      const QJsonArray history = o["history"].toArray();
      int iterations = 0, steps = 0, pathSteps = 0, previous = -1, paths = 1;  // steps: of every path
      for (const auto& entry : history) {
        const QJsonObject e = entry.toObject();
        const QString stage = e["stage"].toString();
        QVERIFY2(stage == "iterations" || stage == "newton" || stage == "basin hop", qPrintable(stage));
        if (stage == "iterations") {
          if (pathSteps > 0 && paths == 1 && o["stopReason"].toString().contains("two paths")) paths = 2, pathSteps = 0;
          QCOMPARE(pathSteps, 0);  // no iteration after a step, but on a second path
          ++iterations;
        } else {
          ++steps;
          ++pathSteps;
        }
        QVERIFY(e["iteration"].toInt() > previous);
        previous = e["iteration"].toInt();
      }
      QCOMPARE(iterations, o["iterations"].toInt());
      if (o["backend"].toString() == "admm") QVERIFY2(steps > 0, "the Newton stage ends every ADMM run on a net");
      else QCOMPARE(steps, 0);
      // The hop's points, where the constraints are soft, are marked on the plots.
      const bool hopped = std::any_of(history.begin(), history.end(),
                                      [](const auto& e) { return e.toObject()["stage"].toString() == "basin hop"; });
      QFile plot(rep.filePath("convergence_by_time.svg"));
      QVERIFY(plot.open(QIODevice::ReadOnly));
      QCOMPARE(plot.readAll().contains(QString(o["backend"].toString() + ": basin hop (soft constraints)").toUtf8()), hopped);
      QVERIFY(o["final"].toObject()["maxEdgeError"].toDouble() < 0.01);
    }
    QFile historyCsv(rep.filePath("history.csv"));
    QVERIFY(historyCsv.open(QIODevice::ReadOnly));
    QVERIFY(historyCsv.readLine().trimmed().endsWith(",stage"));
    QCOMPARE(root["distances"].toArray().size(), 1);
    QCOMPARE(root["unit"].toString(), QString("mm"));
  }

  // The solvers' threads wait passively unless the user chose otherwise
  // (spinning barriers slowed a run 1.35× beside one busy process).
  void solverThreadsWaitPassivelyUnlessTheUserChoseOtherwise() {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("OMP_WAIT_POLICY");
    Run r = cli({"backends"}, env);
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("OpenMP wait policy PASSIVE"), qPrintable(r.out));
    env.insert("OMP_WAIT_POLICY", "ACTIVE");
    r = cli({"backends"}, env);
    QVERIFY2(r.out.contains("OpenMP wait policy ACTIVE"), qPrintable(r.out));
  }

  void withoutThePluginPathAdmmWorksAndTheMissingPluginIsSaid() {
    QCOMPARE(cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", "-o", path("np.wmd")}).code, 0);
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("WIREMESH_PLUGIN_PATH", "");
    Run r = cli({"backends"}, env);
    QCOMPARE(r.code, 0);
    QVERIFY(r.out.contains("admm") && !r.out.contains("ceres  Ceres"));
    QVERIFY2(r.err.contains("ceres backend: not found"), qPrintable(r.err));
    r = cli({"optimize", path("np.wmd"), "--backend", "ceres", "-o", path("np2.wmd")}, env);
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("no solver backend 'ceres' (available: admm)"), qPrintable(r.err));
    r = cli({"optimize", path("np.wmd"), "--iterations", "50", "-o", path("np3.wmd")}, env);
    QCOMPARE(r.code, 0);
    r = cli({"compare", path("np.wmd"), "--solvers", "admm,simplex", "--report", path("x")});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("no solver backend 'simplex' (available: admm, ceres)"), qPrintable(r.err));
  }
#endif

  void analyzeReportsTheBudgetAndTheHazzidakisCheck() {
    QCOMPARE(cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", "-o", path("an.wmd")}).code, 0);
    Run r = cli({"analyze", path("an.wmd"), "--rect", "0 0 5 5", "--scan", "0 0"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.out.contains("curvature budget") && r.out.contains("Hazzidakis check") && r.out.contains("verdict:"));
    // How near an optimum the recipe's (unoptimized) net is, and where not.
    QVERIFY2(r.out.contains("optimality:         unbalanced force") && r.out.contains("largest at net vertex"), qPrintable(r.out));
    r = cli({"analyze", path("an.wmd"), "--rect", "0 0 5 5", "--json"});
    QCOMPARE(r.code, 0);
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    const QJsonObject st = o["stationarity"].toObject();
    QVERIFY(st["unbalancedForceRelative"].toDouble() > 1e-3 && st["worstVertexIJ"].toArray().size() == 2);
    QVERIFY(!st["mostUnbalancedVertices"].toArray().isEmpty());
    const QJsonObject h = o["hazzidakis"].toObject();
    // The exact discrete identity, and the budget's 4γmax for γmax = 45°.
    QVERIFY(std::abs(h["identityResidual"].toDouble()) < 1e-9);
    QVERIFY(std::abs(h["netVertexDefects"].toDouble() - h["dualRectangle"].toObject()["twoPiMinusSumAlpha"].toDouble() -
                     h["skewTerm"].toDouble()) < 1e-9);
    // One versioned schema, the design it is about named in it.
    QCOMPARE(o["format"].toString(), QString("wiremesh-analysis"));
    QCOMPARE(o["version"].toInt(), 2);
    QCOMPARE(o["design"].toObject()["net"].toObject()["index"].toInt(), 0);
    QVERIFY(o["design"].toObject()["edgeLength"].toDouble() > 0);
    // The verdict judges the block the user selected, the guide's curvature under it.
    QCOMPARE(h["curvatureUsed"].toDouble(), h["block"].toObject()["guideCurvature"].toDouble());
    QVERIFY(h["block"].toObject()["area"].toDouble() > h["dualRectangle"].toObject()["area"].toDouble());
    QVERIFY(std::abs(o["curvatureBudget"].toObject()["shearBudget"].toDouble() - kPi) < 1e-12);
    QVERIFY(h["realizableWithinShearLimit"].toBool());
    // And the bound of the net's own domain: C·γmax for its C corners (§3.1).
    const QJsonObject domain = o["curvatureBudget"].toObject()["netDomain"].toObject();
    const double corners = domain["corners"].toDouble();
    QVERIFY(corners >= 4 && std::fmod(corners, 2) == 0);
    QVERIFY(std::abs(domain["shearBound"].toDouble() - corners * kPi / 4) < 1e-12);
    QVERIFY(std::abs(domain["fractionUsed"].toDouble() * domain["shearBound"].toDouble() -
                     o["curvatureBudget"].toObject()["fractionOfShearBudget"].toDouble() * kPi) < 1e-9);
    QVERIFY(cli({"analyze", path("an.wmd")}).out.contains("the net's domain: "));
    // A box around everything holds the whole guide's curvature.
    const QJsonObject boxed = QJsonDocument::fromJson(
        cli({"analyze", path("an.wmd"), "--box", "-1e4 -1e4 -1e4 1e4 1e4 1e4", "--json"}).out.toUtf8()).object()["curvatureBudget"].toObject();
    QVERIFY(std::abs(boxed["region"].toObject()["total"].toDouble() - boxed["guide"].toObject()["total"].toDouble()) < 1e-12);
    // Histograms count every live vertex; Table 1 states the same vertex count.
    const QJsonObject shear = o["distributions"].toObject()["shearDeg"].toObject();
    int sum = 0;
    for (const auto& c : shear["counts"].toArray()) sum += c.toInt();
    QCOMPARE(sum, shear["total"].toInt());
    QCOMPARE(sum, o["table1"].toObject()["vertices"].toInt());
    QCOMPARE(o["parametricOverlapCells"].toInt(), 0);  // a Cauchy net on a cap does not overlap itself
    // A rectangle reaching past the net is refused by name, with the usage exit code.
    r = cli({"analyze", path("an.wmd"), "--rect", "0 0 500 5"});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("missing or cut"), qPrintable(r.err));
    // Coordinates that are no integers (or too large for one) are usage errors, not undefined casts.
    for (const char* bad : {"0 0 1e12 5", "0 0 2.5 5"}) {
      r = cli({"analyze", path("an.wmd"), "--rect", bad});
      QCOMPARE(r.code, 2);
      QVERIFY2(r.err.contains("expects whole numbers"), qPrintable(r.err));
    }
    QCOMPARE(cli({"optimize", path("an.wmd"), "--iterations", "1e300", "-o", path("x.wmd")}).code, 2);
  }

#ifdef WM_HAVE_CERES_PLUGIN
  // The realizability report: files exist, PNGs decode to the stated size and
  // are not blank, SVGs parse as XML, the PDF has a page per figure, and the
  // HTML references only files that exist.
  void reportWritesPlotsPdfHtmlAndData() {
    QCOMPARE(cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/saddle.json", "-o", path("rep.wmd")}).code, 0);
    const Run r = cli({"report", path("rep.wmd"), "--rect", "-3 -3 3 3", "-o", path("report")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QDir d(path("report"));
    const QStringList figures = {"curvature_budget", "shear_histogram", "deviation_histogram"};
    for (const QString& f : figures) {
      const QImage png(d.filePath(f + ".png"));
      QCOMPARE(png.size(), QSize(1200, 800));
      int coloured = 0;
      for (int y = 0; y < png.height(); y += 4)
        for (int x = 0; x < png.width(); x += 4) {
          const QColor c = png.pixelColor(x, y);
          coloured += std::abs(c.red() - c.blue()) > 60;
        }
      QVERIFY2(coloured > 100, qPrintable(f));
      QFile svg(d.filePath(f + ".svg"));
      QVERIFY(svg.open(QIODevice::ReadOnly));
      QXmlStreamReader xml(&svg);
      while (!xml.atEnd()) xml.readNext();
      QVERIFY2(!xml.hasError(), qPrintable(f + ": " + xml.errorString()));
      QVERIFY(d.exists(f == "curvature_budget" ? "curvature_budget.csv" : f + ".csv"));
    }
    QFile pdf(d.filePath("report.pdf"));
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    const QByteArray bytes = pdf.readAll();
    QVERIFY(bytes.startsWith("%PDF-"));
    // A title page with the design and its pictures, a page of tables, a page per figure.
    QCOMPARE(bytes.count("/Type /Page\n") + bytes.count("/Type /Page\r") + bytes.count("/Type /Page "), qsizetype(figures.size() + 2));
    for (const char* picture : {"net.png", "pattern.png"}) QVERIFY2(!QImage(d.filePath(picture)).isNull(), picture);
    QFile html(d.filePath("report.html"));
    QVERIFY(html.open(QIODevice::ReadOnly));
    const QString page = QString::fromUtf8(html.readAll());
    QVERIFY(page.contains("Hazzidakis check") && page.contains("Table 1"));
    const QRegularExpression ref("(?:src|href)=\"([^\"]+)\"");
    int refs = 0;
    for (auto it = ref.globalMatch(page); it.hasNext(); ++refs) {
      const QString target = it.next().captured(1);
      QVERIFY2(!target.contains('/') && d.exists(target), qPrintable(target));
    }
    QVERIFY(refs >= 5);
    QFile json(d.filePath("analysis.json"));
    QVERIFY(json.open(QIODevice::ReadOnly));
    QJsonObject o = QJsonDocument::fromJson(json.readAll()).object();
    QVERIFY(std::abs(o["hazzidakis"].toObject()["identityResidual"].toDouble()) < 1e-9);
    // The report's analysis.json is what `analyze --json` writes, but for the time it was made.
    const Run a = cli({"analyze", path("rep.wmd"), "--rect", "-3 -3 3 3", "--json"});
    QJsonObject fromAnalyze = QJsonDocument::fromJson(a.out.toUtf8()).object();
    for (QJsonObject* j : {&o, &fromAnalyze}) {
      QJsonObject design = (*j)["design"].toObject();
      QVERIFY(!design["generated"].toString().isEmpty());
      design.remove("generated");
      (*j)["design"] = design;
    }
    QCOMPARE(o, fromAnalyze);
  }
#endif

#ifdef WM_HAVE_CERES_PLUGIN
  // The flattened net at true scale: the sheet is (i-extent × j-extent)·ℓ mm
  // plus a 10 mm margin on each side, in the SVG's width/height and the PDF's
  // page (points).
  void exportWritesTheFlattenedNetAtTrueScale() {
    QCOMPARE(cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", "-o", path("pat.wmd")}).code, 0);
    Run r = cli({"export", path("pat.wmd"), "-o", path("pattern.svg")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("sheet 192 × 192 mm"), qPrintable(r.out));  // 24 cells of ℓ = 8 each way
    QFile svg(path("pattern.svg"));
    QVERIFY(svg.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&svg);
    QString width, height;
    while (!xml.atEnd())
      if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("svg")) {
        width = xml.attributes().value("width").toString();
        height = xml.attributes().value("height").toString();
      }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QCOMPARE(width, QString("212mm"));
    QCOMPARE(height, QString("212mm"));
    r = cli({"export", path("pat.wmd"), "-o", path("pattern.pdf")});
    QCOMPARE(r.code, 0);
    QFile pdf(path("pattern.pdf"));
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    const QByteArray bytes = pdf.readAll();
    const QRegularExpression box("/MediaBox \\[0 0 ([0-9.]+) ([0-9.]+)\\]");
    const auto m = box.match(QString::fromLatin1(bytes));
    QVERIFY(m.hasMatch());
    QVERIFY(std::abs(m.captured(1).toDouble() - 212 * 72 / 25.4) < 1.0);
    QCOMPARE(cli({"export", path("pat.wmd"), "-o", path("pattern.png")}).code, 2);
    // --shear shades the cells: the cap's cells differ in shear, so the
    // shaded SVG holds many fill colours where the plain one holds one.
    r = cli({"export", path("pat.wmd"), "-o", path("shaded.svg"), "--shear"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    auto fills = [](const QString& file) {
      QFile f(file);
      f.open(QIODevice::ReadOnly);
      QSet<QString> colours;
      const QRegularExpression fill("fill=\"(#[0-9a-fA-F]{6})\"");
      for (auto it = fill.globalMatch(QString::fromUtf8(f.readAll())); it.hasNext();) colours.insert(it.next().captured(1));
      return colours.size();
    };
    QVERIFY2(fills(path("shaded.svg")) > fills(path("pattern.svg")) + 5,
             qPrintable(QString("%1 against %2").arg(fills(path("shaded.svg"))).arg(fills(path("pattern.svg")))));
  }

  // Units end to end: the cap design converted to metres exports the same
  // physical sheet — the SVG's page is still 212 mm, the DXF says metres and
  // its sheet is 0.192 m — and the CLI's lines say the unit.
  void aDesignInMetresExportsTheSameSheetInMetres() {
    QCOMPARE(cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", "-o", path("mm.wmd")}).code, 0);
    Run r = cli({"apply", "scale", "--on", path("mm.wmd"), "--to", "m", "-o", path("m.wmd")});
    QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
    r = cli({"export", path("m.wmd"), "-o", path("m.svg")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("sheet 0.192 × 0.192 m,"), qPrintable(r.out));
    QFile svg(path("m.svg"));
    QVERIFY(svg.open(QIODevice::ReadOnly));
    QVERIFY(QString::fromUtf8(svg.readAll()).contains("width=\"212mm\""));
    r = cli({"export", path("m.wmd"), "-o", path("m.dxf")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("sheet 0.192 × 0.192 m ($INSUNITS 6)"), qPrintable(r.out));
    const Run info = cli({"info", path("m.wmd"), "--json"});
    const QJsonObject o = QJsonDocument::fromJson(info.out.toUtf8()).object();
    QCOMPARE(o["guide"].toObject()["unit"].toString(), QString("m"));
    QVERIFY(std::abs(o["edgeLength"].toDouble() - 0.008) < 1e-15);
    // A unit-less scan imported as metres and converted to millimetres.
    TriangleSoup soup = makeExampleGuide("cap", 8).toSoup();
    for (Vec3& p : soup.vertices) p /= 1000;
    soup.unit.reset();
    writeTriangleSoup(path("scan.obj").toStdString(), soup);
    r = cli({"new", "--guide", path("scan.obj"), "--unit", "m", "--to", "mm", "-o", path("scan.wmd")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("note: ℓ = ") && r.out.contains(" mm, about the diagonal"), qPrintable(r.out));
    QCOMPARE(cli({"new", "--guide", path("scan.obj"), "--unit", "parsec", "-o", path("x.wmd")}).code, 2);
    r = cli({"new", "--guide", path("scan.obj"), "-o", path("assumed.wmd")});
    QVERIFY2(r.err.contains("does not declare its unit"), qPrintable(r.err));
  }

  // The roll: the cap's 192 mm sheet fits a 200 mm roll whole; on a 100 mm
  // roll it is cut along wires into sheets no wider than the roll.
  void sheetsFitsTheNetOnARoll() {
    QCOMPARE(cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", "-o", path("roll.wmd")}).code, 0);
    Run r = cli({"sheets", path("roll.wmd"), "--roll-width", "200"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("fits across the roll as one sheet"), qPrintable(r.out));
    r = cli({"sheets", path("roll.wmd"), "--roll-width", "10cm", "--json", "-o", path("roll.svg")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QCOMPARE(o["rollWidth"].toDouble(), 100.0);
    QVERIFY(!o["fitsWhole"].toBool());
    QVERIFY(o["sheets"].toArray().size() >= 2);
    for (const QJsonValue& v : o["sheets"].toArray()) QVERIFY(v.toObject()["across"].toDouble() <= 100 + 1e-9);
    QVERIFY(o["seamLength"].toDouble() > 0);
    QVERIFY(o["rollLengthUsed"].toDouble() * 100 >= o["netArea"].toDouble());
    QVERIFY(QFileInfo(path("roll.svg")).size() > 1000);
    QCOMPARE(cli({"sheets", path("roll.wmd"), "--roll-width", "5"}).code, 2);  // narrower than ℓ = 8
    QCOMPARE(cli({"sheets", path("roll.wmd"), "--roll-width", "wide"}).code, 2);
  }

  // A sweep that outgrows one machine: one plan as 3 shards run by GNU
  // parallel (as a Slurm array would run them), merged, equals the single
  // run row for row; the best row becomes a design with one command.
  void aSweepRunsAsShardsUnderGnuParallelAndMergesToTheSingleRun() {
    QCOMPARE(cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", "-o", path("sweep.wmd")}).code, 0);
    QFile plan(path("plan.json"));
    QVERIFY(plan.open(QIODevice::WriteOnly));
    plan.write(R"({"project": "sweep.wmd", "tool": "cauchy", "seeds": {"grid": [3, 3]}, "angles": {"from": 0, "to": 60, "count": 3}})");
    plan.close();
    Run r = cli({"sweep", path("plan.json"), "-o", path("single.csv"), "--threads", "2", "--map", path("map.png")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    // The map: the guide with the seeds coloured by their share (blue to yellow).
    const QImage map(path("map.png"));
    QCOMPARE(map.size(), QSize(1600, 1200));
    int coloured = 0;
    for (int y = 0; y < map.height(); y += 4)
      for (int x = 0; x < map.width(); x += 4) coloured += QColor(map.pixel(x, y)).saturation() > 150;
    QVERIFY2(coloured > 50, qPrintable(QString::number(coloured)));
    QVERIFY2(r.out.contains("samples/s") && r.out.contains("best: sample"), qPrintable(r.out));
    QProcess parallel;
    parallel.start("parallel", {"--will-cite", "-j", "2", WM_CLI_PATH, "sweep", path("plan.json"), "--threads", "1", "--shard", "{}/3", "-o",
                                path("part{}.csv"), ":::", "1", "2", "3"});
    QVERIFY(parallel.waitForFinished(120000));
    QVERIFY2(parallel.exitStatus() == QProcess::NormalExit && parallel.exitCode() == 0,
             qPrintable("GNU parallel (scripts/install-deps.sh installs it): " + parallel.readAllStandardError()));
    r = cli({"sweep", "merge", path("part1.csv"), path("part2.csv"), path("part3.csv"), "-o", path("merged.csv")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    auto slurp = [](const QString& f) {
      QFile file(f);
      return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
    };
    QVERIFY(!slurp(path("single.csv")).isEmpty());
    QCOMPARE(slurp(path("merged.csv")), slurp(path("single.csv")));
    // docs/sweep-slurm.sh as a Slurm array's three tasks would run it.
    for (int task = 1; task <= 3; ++task) {
      QProcess slurm;
      QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
      env.insert("PATH", QFileInfo(WM_CLI_PATH).absolutePath() + ":" + env.value("PATH"));
      env.insert("SLURM_ARRAY_TASK_COUNT", "3");
      env.insert("SLURM_ARRAY_TASK_ID", QString::number(task));
      env.insert("SLURM_ARRAY_TASK_MIN", "1");
      slurm.setProcessEnvironment(env);
      slurm.setWorkingDirectory(dir_.path());
      slurm.start("bash", {QString(WM_TEST_DATA_DIR) + "/../docs/sweep-slurm.sh", path("plan.json")});
      QVERIFY(slurm.waitForFinished(60000));
      QVERIFY2(slurm.exitCode() == 0, qPrintable(slurm.readAllStandardError()));
    }
    r = cli({"sweep", "merge", path("sweep-part-1.csv"), path("sweep-part-2.csv"), path("sweep-part-3.csv"), "-o", path("slurm.csv")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QCOMPARE(slurp(path("slurm.csv")), slurp(path("single.csv")));
    r = cli({"sweep", "pick", path("plan.json"), "--best", path("merged.csv"), "-o", path("best.wmd")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const Run info = cli({"info", path("best.wmd"), "--json"});
    // The plan's project keeps its own net; the sample's is added beside it.
    const QJsonArray nets = QJsonDocument::fromJson(info.out.toUtf8()).object()["nets"].toArray();
    QCOMPARE(nets.size(), 2);
    QVERIFY(nets[1].toObject()["name"].toString().startsWith("sample "));
    QCOMPARE(cli({"sweep", path("plan.json"), "--shard", "3/2", "-o", path("x.csv")}).code, 2);
    QCOMPARE(cli({"sweep", path("plan.json"), "--shard", "two", "-o", path("x.csv")}).code, 2);
    QCOMPARE(cli({"sweep", "merge", path("part1.csv"), path("part1.csv"), "-o", path("x.csv")}).code, 5);
  }

  // The FE hand-off from the command line: each format names its counts
  // and the unit; the .vtp brings the guide along.
  void exportWritesTheNetForFe() {
    QCOMPARE(cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", "-o", path("fe.wmd")}).code, 0);
    for (const char* ext : {"vtu", "inp"}) {
      const Run r = cli({"export", path("fe.wmd"), "-o", path(QString("fe.") + ext)});
      QVERIFY2(r.code == 0, qPrintable(r.err));
      QVERIFY2(r.out.contains(" nodes, ") && r.out.contains("quad elements") && r.out.contains("(mm)"), qPrintable(r.out));
    }
    const Run r = cli({"export", path("fe.wmd"), "-o", path("fe.vtp")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(QFile::exists(path("fe-guide.vtp")));
    QVERIFY2(r.out.contains("fe-guide.vtp: the guide with its W"), qPrintable(r.out));
  }

  // §4.2.3: a design with parametric overlaps exports with the overlapping
  // cells crossed and a warning, and the CLI says so.
  void exportWarnsOfParametricOverlaps() {
    Document doc;
    doc.push(new SetGuideCommand(&doc, std::make_shared<GuideSurface>(makeExampleGuide("cap")), GuideSource{{}, "cap", true}));
    ChebyshevNet net = makePlanarRhombicNet(3, 2, 10.0, kPi / 2);
    // A second cell on (1, 0), 5 mm above the first: material that came round onto itself.
    const int a = net.addVertex(Vec3(10, 0, 5), 1, 0), b = net.addVertex(Vec3(20, 0, 5), 2, 0),
              c = net.addVertex(Vec3(20, 10, 5), 2, 1), d = net.addVertex(Vec3(10, 10, 5), 1, 1);
    net.addCell({a, b, c, d}, 1, 0);
    doc.push(new AddNetCommand(&doc, NetLayer{"folded", net, true}));
    saveDocument(doc, path("folded.wmd"));
    Run r = cli({"export", path("folded.wmd"), "-o", path("folded.svg")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("warning: 2 cells overlap in the parameter domain"), qPrintable(r.out));
    QFile svg(path("folded.svg"));
    QVERIFY(svg.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(svg.readAll());
    QVERIFY(text.contains("stroke=\"#c80000\""));  // the red crosses
    r = cli({"analyze", path("folded.wmd")});
    QVERIFY2(r.out.contains("overlaps:           2 live cells"), qPrintable(r.out));
    // Without overlaps: no warning, no red.
    doc.undoStack()->undo();
    doc.push(new AddNetCommand(&doc, NetLayer{"flat", makePlanarRhombicNet(3, 2, 10.0, kPi / 2), true}));
    saveDocument(doc, path("flat.wmd"));
    r = cli({"export", path("flat.wmd"), "-o", path("flat.svg")});
    QVERIFY(r.code == 0 && !r.out.contains("warning"));
  }
#endif

  // §4.2.4 Fig. 15: where a net passes through itself, analyze says how
  // often and where — here one tilted cell pierces the middle of a flat 3 × 3
  // net, so it crosses exactly the cell (1, 1) it stands in.
  void analyzeListsSelfIntersectionsWithTheirPlace() {
    Document doc;
    doc.push(new SetGuideCommand(&doc, std::make_shared<GuideSurface>(makeExampleGuide("cap")), GuideSource{{}, "cap", true}));
    ChebyshevNet net = makePlanarRhombicNet(4, 4, 10.0, kPi / 2);  // 3 × 3 cells on [0, 30]²
    const int a = net.addVertex(Vec3(13, 15, -4), 10, 10), b = net.addVertex(Vec3(17, 15, -4), 11, 10),
              c = net.addVertex(Vec3(17, 15, 4), 11, 11), d = net.addVertex(Vec3(13, 15, 4), 10, 11);
    net.addCell({a, b, c, d}, 10, 10);
    doc.push(new AddNetCommand(&doc, NetLayer{"pierced", net, true}));
    saveDocument(doc, path("pierced.wmd"));
    Run r = cli({"analyze", path("pierced.wmd")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("self-intersections: 1 crossing cell pairs (2 cells); (1, 1)×(10, 10) at (15 15 0)"), qPrintable(r.out));
    r = cli({"analyze", path("pierced.wmd"), "--json"});
    const QJsonObject si = QJsonDocument::fromJson(r.out.toUtf8()).object()["selfIntersections"].toObject();
    QCOMPARE(si["pairs"].toInt(), 1);
    const QJsonArray at = si["list"].toArray()[0].toObject()["at"].toArray();
    QVERIFY(std::abs(at[0].toDouble() - 15) < 1e-9 && std::abs(at[1].toDouble() - 15) < 1e-9 && std::abs(at[2].toDouble()) < 1e-9);
  }

  // Phase II from the command line on an existing design: `run --on`.
  void runAppliesPhaseTwoOperationsToASavedProject() {
    QCOMPARE(cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", "-o", path("base.wmd")}).code, 0);
    QFile recipe(path("edit.json"));
    QVERIFY(recipe.open(QIODevice::WriteOnly));
    recipe.write(R"({"format": "wiremesh-recipe", "version": 1, "operations": [
        {"op": "cut", "rect": [-30, 6, 30, 30]},
        {"op": "translate", "curve": "meridian y", "side": "+j", "rows": 2},
        {"op": "paint", "points": [[0, 0, 100]], "radius": 30, "strength": 1, "mode": "add"}]})");
    recipe.close();
    Run r = cli({"run", path("edit.json"), "--on", path("base.wmd"), "-o", path("edited.wmd")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("opened") && r.out.contains("translate net 0 from +j side") && r.out.contains("paint (add"),
             qPrintable(r.out));
    const DocumentState before = loadProject(path("base.wmd")), after = loadProject(path("edited.wmd"));
    QVERIFY(after.nets[0].net != before.nets[0].net);
    QVERIFY(after.weights.isPainted() && !before.weights.isPainted());
    QCOMPARE(cli({"run", path("edit.json"), "--on", path("missing.wmd")}).code, 3);
  }

  void runReplaysARecipe() {
    const Run r = cli({"run", QString(WM_TEST_DATA_DIR) + "/recipes/vase.json", "-o", path("vase.wmd")});
    QCOMPARE(r.code, 0);
    QVERIFY(r.out.contains("closed the loop"));
    QVERIFY(QFile::exists(path("vase.wmd")));
  }

  void failuresHaveDistinctExitCodesAndNameTheFile() {
    Run r = cli({"info", path("missing.obj")});
    QCOMPARE(r.code, 3);
    QVERIFY(r.err.contains("missing.obj"));
    const std::string bad = test::writeText(dir_, "bad.off", "OFF\n3 1 0\n0 0 0\n");
    r = cli({"info", QString::fromStdString(bad)});
    QCOMPARE(r.code, 4);
    QVERIFY(r.err.contains("bad.off"));
    const std::string nan = test::writeNanPly(dir_, "nan.ply");
    QCOMPARE(cli({"info", QString::fromStdString(nan)}).code, 5);
    test::writeText(dir_, "newer.wmd", "{\"format\":\"wiremesh-project\",\"version\":42}");
    r = cli({"info", path("newer.wmd")});
    QCOMPARE(r.code, 6);
    QVERIFY(r.err.contains("newer"));
    QCOMPARE(cli({"new", "--example", "cap"}).code, 2);  // no -o
    QCOMPARE(cli({"new", "--example", "cap", "-o", path("x.wmd"), "--shear-limit", "abc"}).code, 2);
    QCOMPARE(cli({"info", "--bogus", "x"}).code, 2);
  }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
