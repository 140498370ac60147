// Project files: exact round trips, referenced guides with hashes, atomic
// saves, and a clear error for every kind of corrupt or incompatible file.

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRandomGenerator>

#include "design/example_guides.h"
#include "document/commands.h"
#include "document/project_file.h"
#include "io/mesh_io.h"
#include "operations/document_actions.h"
#include "test_support.h"

#include <sys/stat.h>

using namespace wm;

namespace {
DocumentState sampleState() {
  DocumentState s;
  s.guide = std::make_shared<GuideSurface>(makeExampleGuide("saddle", 6));
  s.guideSource.exampleName = "saddle";
  std::vector<double> w(s.guide->vertexCount(), 1.0);
  w[3] = 0.125;
  w[7] = 2.0 / 3.0;
  s.weights = GuideWeights(w, s.guide->vertexCount());
  s.settings.edgeLength = 7.0 / 3.0;
  s.settings.shearLimit = 0.7;
  s.settings.respectShearLimit = false;
  // A net with awkward doubles, a deleted cell and an overlap.
  NetLayer net{"net ü", makePlanarRhombicNet(4, 3, 7.0 / 3.0, 1.234567890123), false};
  QRandomGenerator rng(42);
  for (int v = 0; v < net.net.vertexCount(); ++v)
    net.net.setPosition(v, net.net.position(v) + Vec3(rng.generateDouble(), rng.generateDouble() * 1e-9, 1e5 * rng.generateDouble()));
  net.net.setCellLive(5, false);
  net.net.addCell(net.net.cellCorners(0), 0, 0);
  net.guardHeld = {0, 7, 11};  // an optimizer's record: where its crossing guard held the net
  s.nets.push_back(net);
  s.nets.push_back({"cyl", ChebyshevNet(2.0, NetTopology::Cylinder, {12, 12}), true});
  CurveLayer c;
  c.name = "loop";
  c.curve.kind = CurveKind::PlaneSection;
  c.curve.closed = true;
  c.curve.points = {Vec3(0.1, 0.2, 0.3), Vec3(1e-300, -0.0, 5e300), Vec3(3, 2, 1)};
  c.curve.angles = {0.1, 0.2, 0.3};
  s.curves.push_back(c);
  return s;
}

void compareStates(const DocumentState& a, const DocumentState& b) {
  QCOMPARE(b.nets.size(), a.nets.size());
  for (size_t k = 0; k < a.nets.size(); ++k) QVERIFY(a.nets[k] == b.nets[k]);
  QCOMPARE(b.curves.size(), a.curves.size());
  for (size_t k = 0; k < a.curves.size(); ++k) QVERIFY(a.curves[k] == b.curves[k]);
  QVERIFY(a.settings == b.settings);
  QCOMPARE(b.guide->vertexCount(), a.guide->vertexCount());
  for (int v = 0; v < a.guide->vertexCount(); ++v) QVERIFY(a.guide->position(v) == b.guide->position(v));
  for (int f = 0; f < a.guide->faceCount(); ++f) QVERIFY(a.guide->faceVertices(f) == b.guide->faceVertices(f));
  QVERIFY(b.weights.isPainted());
  QCOMPARE(b.weights.values(b.guide->vertexCount()), a.weights.values(a.guide->vertexCount()));
  QCOMPARE(b.guide->unit(), a.guide->unit());
  QCOMPARE(b.guide->sourceName(), a.guide->sourceName());
}

QByteArray readAll(const QString& p) {
  QFile f(p);
  f.open(QIODevice::ReadOnly);
  return f.readAll();
}
}  // namespace

class TestProjectFile : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString path(const QString& n) { return dir_.filePath(n); }

  void expectLoadError(const QByteArray& content, ErrorKind kind, const std::string& needle) {
    const QString p = path("bad.wmd");
    QFile f(p);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(content);
    f.close();
    WM_EXPECT_ERROR(loadProject(p), kind, "bad.wmd", needle);
  }

  QJsonObject validJson() { return projectToJson(sampleState(), dir_.path()); }

  QByteArray edited(const std::function<void(QJsonObject&)>& edit) {
    QJsonObject o = validJson();
    edit(o);
    return QJsonDocument(o).toJson();
  }

 private slots:
  void embeddedRoundTripIsExact() {
    const DocumentState s = sampleState();
    saveProject(s, path("a.wmd"));
    const DocumentState back = loadProject(path("a.wmd"));
    compareStates(s, back);
    // Saving again yields the same bytes.
    saveProject(back, path("b.wmd"));
    QCOMPARE(readAll(path("b.wmd")), readAll(path("a.wmd")));
  }

  void randomDoublesSurviveJson() {
    QRandomGenerator rng(7);
    DocumentState s = sampleState();
    for (int k = 0; k < 2000; ++k) {
      const double x = (rng.generateDouble() - 0.5) * std::pow(10.0, rng.bounded(-30, 30));
      s.curves[0].curve.points.push_back(Vec3(x, x / 3, std::nextafter(x, 1e300)));
    }
    saveProject(s, path("r.wmd"));
    compareStates(s, loadProject(path("r.wmd")));
  }

  void referencedGuideStoresRelativePathAndHash() {
    QDir(dir_.path()).mkpath("meshes");
    const std::string mesh = path("meshes/guide.obj").toStdString();
    writeGuideFile(makeExampleGuide("cap", 6), mesh);
    Document doc;
    importGuide(doc, mesh);
    saveDocument(doc, path("ref.wmd"));
    const QJsonObject json = QJsonDocument::fromJson(readAll(path("ref.wmd"))).object();
    QCOMPARE(json["guide"].toObject()["path"].toString(), QString("meshes/guide.obj"));
    QCOMPARE(json["guide"].toObject()["sha256"].toString().size(), 64);
    QVERIFY(!json["guide"].toObject().contains("embedded"));
    const DocumentState back = loadProject(path("ref.wmd"));
    QCOMPARE(back.guide->vertexCount(), doc.guide()->vertexCount());
    QVERIFY(!back.guideSource.embed);
    // From a project in another folder the path climbs ("../meshes/…"); the
    // guide read back is named by its clean absolute path (reports show it).
    QDir(dir_.path()).mkpath("projects");
    saveDocument(doc, path("projects/ref.wmd"));
    QCOMPARE(QJsonDocument::fromJson(readAll(path("projects/ref.wmd"))).object()["guide"].toObject()["path"].toString(),
             QString("../meshes/guide.obj"));
    const DocumentState climbed = loadProject(path("projects/ref.wmd"));
    const QString clean = QFileInfo(QString::fromStdString(mesh)).absoluteFilePath();
    QCOMPARE(QString::fromStdString(climbed.guideSource.filePath), clean);
    QCOMPARE(QString::fromStdString(climbed.guide->sourceName()), clean);

    // Changing the mesh file is detected by its hash…
    writeGuideFile(makeExampleGuide("cap", 7), mesh);
    const std::string mismatch =
        test::expectError([&] { loadProject(path("ref.wmd")); }, ErrorKind::Mismatch, {"ref.wmd", "meshes/guide.obj", "changed"});
    QVERIFY2(mismatch.find(fileSha256(QString::fromStdString(mesh))) == std::string::npos,
             "the message gives away the hash of the file the project points at");
    // A path to something that is not a mesh file (a FIFO would be read forever) is refused at once.
    QFile::remove(QString::fromStdString(mesh));
    QCOMPARE(mkfifo(mesh.c_str(), 0600), 0);
    WM_EXPECT_ERROR(loadProject(path("ref.wmd")), ErrorKind::Io, "ref.wmd", "meshes/guide.obj", "not a regular file");
    // …and a missing mesh is named.
    QFile::remove(QString::fromStdString(mesh));
    WM_EXPECT_ERROR(loadProject(path("ref.wmd")), ErrorKind::Io, "ref.wmd", "meshes/guide.obj", "does not exist");
  }

  void failedSaveLeavesThePreviousFileIntact() {
    DocumentState s = sampleState();
    saveProject(s, path("keep.wmd"));
    const QByteArray before = readAll(path("keep.wmd"));
    s.nets[0].net.setPosition(0, Vec3(std::nan(""), 0, 0));
    WM_EXPECT_ERROR(saveProject(s, path("keep.wmd")), ErrorKind::Validation, "NaN");
    QCOMPARE(readAll(path("keep.wmd")), before);
    // No temporary files are left behind either.
    QCOMPARE(QDir(dir_.path()).entryList({"keep.wmd*"}, QDir::Files | QDir::Hidden).size(), 1);
    WM_EXPECT_ERROR(saveProject(sampleState(), path("missing/dir/x.wmd")), ErrorKind::Io, "x.wmd");
  }

  void openingReplacesTheDocumentAndClearsUndo() {
    saveProject(sampleState(), path("open.wmd"));
    Document doc;
    newDocumentWithExample(doc, "cap");
    doc.push(new AddNetCommand(&doc, {"x", makePlanarRhombicNet(1, 1, 1, 1), true}));
    openProject(doc, path("open.wmd"));
    QCOMPARE(doc.nets().size(), size_t(2));
    QCOMPARE(doc.undoStack()->count(), 0);
    QCOMPARE(doc.filePath(), QFileInfo(path("open.wmd")).absoluteFilePath());
    // A failed open changes nothing.
    const auto nets = doc.nets();
    WM_EXPECT_ERROR(openProject(doc, path("nope.wmd")), ErrorKind::Io, "nope.wmd");
    QCOMPARE(doc.nets().size(), nets.size());
  }

  void corruptFilesGiveClearErrors() {
    expectLoadError("", ErrorKind::Parse, "empty");
    expectLoadError("{ \"format\": \"wiremesh-project\", ", ErrorKind::Parse, "not valid JSON");
    expectLoadError("\x89PNG\r\n\x1a\n garbage", ErrorKind::Parse, "not valid JSON");
    expectLoadError("[1, 2, 3]", ErrorKind::Parse, "not a WireMesh project");
    expectLoadError("{\"format\": \"something-else\", \"version\": 1}", ErrorKind::Parse, "format");
    QByteArray full = QJsonDocument(validJson()).toJson();
    expectLoadError(full.left(full.size() / 2), ErrorKind::Parse, "not valid JSON");  // truncated
  }

  // A vertex far beyond the guide (1e308: hostile or damaged) is refused on
  // load, before any tool hashes it.
  void netsFarFromTheirGuideAreRefused() {
    expectLoadError(edited([](QJsonObject& o) {
                      QJsonArray nets = o["nets"].toArray();
                      QJsonObject n = nets[0].toObject();
                      QJsonArray positions = n["positions"].toArray();
                      positions[0] = -1e308;
                      n["positions"] = positions;
                      nets[0] = n;
                      o["nets"] = nets;
                    }),
                    ErrorKind::Validation, "nets[0]: vertex 0 at (-1e+308, ");
  }

  void newerVersionsAreRefusedByName() {
    expectLoadError(edited([](QJsonObject& o) { o["version"] = 99; }), ErrorKind::Version, "newer");
  }

  void wrongFieldsNameTheirPath() {
    expectLoadError(edited([](QJsonObject& o) { o.remove("version"); }), ErrorKind::Parse, "missing field 'version'");
    expectLoadError(edited([](QJsonObject& o) {
                      QJsonArray nets = o["nets"].toArray();
                      QJsonObject n = nets[0].toObject();
                      QJsonArray cells = n["cells"].toArray();
                      cells.removeLast();
                      n["cells"] = cells;
                      nets[0] = n;
                      o["nets"] = nets;
                    }),
                    ErrorKind::Parse, "nets[0].cells: expected a multiple of 7");
    expectLoadError(edited([](QJsonObject& o) {
                      QJsonArray nets = o["nets"].toArray();
                      QJsonObject n = nets[0].toObject();
                      QJsonArray cells = n["cells"].toArray();
                      cells[0] = 100000;
                      n["cells"] = cells;
                      nets[0] = n;
                      o["nets"] = nets;
                    }),
                    ErrorKind::Parse, "nets[0].cells[0]");
    for (const QJsonValue& held : {QJsonValue(QJsonArray{0, 100000}), QJsonValue(QJsonArray{-1}), QJsonValue("all")})
      expectLoadError(edited([&](QJsonObject& o) {
                        QJsonArray nets = o["nets"].toArray();
                        QJsonObject n = nets[0].toObject();
                        n["guardHeld"] = held;
                        nets[0] = n;
                        o["nets"] = nets;
                      }),
                      ErrorKind::Parse, "nets[0].guardHeld");
    expectLoadError(edited([](QJsonObject& o) {
                      QJsonObject g = o["guide"].toObject();
                      g["weights"] = QJsonArray{1, 2};
                      o["guide"] = g;
                    }),
                    ErrorKind::Parse, "guide.weights");
    expectLoadError(edited([](QJsonObject& o) {
                      QJsonObject s = o["settings"].toObject();
                      s["edgeLength"] = "long";
                      o["settings"] = s;
                    }),
                    ErrorKind::Parse, "settings.edgeLength: expected a number");
    expectLoadError(edited([](QJsonObject& o) {
                      QJsonObject s = o["settings"].toObject();
                      s["shearLimit"] = 3.0;
                      o["settings"] = s;
                    }),
                    ErrorKind::Parse, "shear limit");
    expectLoadError(edited([](QJsonObject& o) {
                      QJsonArray c = o["curves"].toArray();
                      QJsonObject c0 = c[0].toObject();
                      c0["kind"] = "spiral";
                      c[0] = c0;
                      o["curves"] = c;
                    }),
                    ErrorKind::Parse, "curves[0].kind");
    expectLoadError(edited([](QJsonObject& o) {
                      QJsonObject g = o["guide"].toObject();
                      QJsonObject e = g["embedded"].toObject();
                      QJsonArray f = e["faces"].toArray();
                      f[0] = 1e7;
                      e["faces"] = f;
                      g["embedded"] = e;
                      o["guide"] = g;
                    }),
                    ErrorKind::Validation, "embedded guide");
  }
};

QTEST_GUILESS_MAIN(TestProjectFile)
#include "test_project_file.moc"
