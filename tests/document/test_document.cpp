// Document and commands: every edit is undoable, undo restores the identical
// state (compared through the full project serialization), paint dabs of a
// stroke merge into one step.

#include <QJsonDocument>
#include <QSignalSpy>

#include "design/example_guides.h"
#include "document/commands.h"
#include "document/project_file.h"
#include "operations/document_actions.h"
#include "test_support.h"

using namespace wm;

namespace {
QByteArray snapshot(const Document& d) { return QJsonDocument(projectToJson(d.state(), "/tmp")).toJson(); }

NetLayer sampleNet(const std::string& name) { return NetLayer{name, makePlanarRhombicNet(3, 2, 5.0, 1.2), true}; }

CurveLayer sampleCurve() {
  CurveLayer c;
  c.name = "diagonal";
  c.curve.points = {Vec3(0, 0, 0), Vec3(1, 2, 3), Vec3(4, 5, 6)};
  c.curve.angles = {1.0, 1.1};
  return c;
}
}  // namespace

class TestDocument : public QObject {
  Q_OBJECT

  // Pushes `cmd`, checks undo → identical to before, redo → identical to after.
  void checkUndoRedo(Document& doc, QUndoCommand* cmd) {
    const QByteArray before = snapshot(doc);
    doc.push(cmd);
    const QByteArray after = snapshot(doc);
    QVERIFY(after != before);
    doc.undoStack()->undo();
    QCOMPARE(snapshot(doc), before);
    doc.undoStack()->redo();
    QCOMPARE(snapshot(doc), after);
  }

 private slots:
  void everyCommandUndoesToTheIdenticalState() {
    Document doc;
    newDocumentWithExample(doc, "saddle");
    QVERIFY(!doc.isModified());
    checkUndoRedo(doc, new SetGuideCommand(&doc, std::make_shared<GuideSurface>(makeExampleGuide("cap", 6)),
                                           GuideSource{"", "cap", true}));
    checkUndoRedo(doc, new AddNetCommand(&doc, sampleNet("a")));
    checkUndoRedo(doc, new AddNetCommand(&doc, sampleNet("b"), 0));
    ChebyshevNet edited = doc.nets()[1].net;
    edited.setCellLive(2, false);
    edited.setPosition(0, Vec3(9, 9, 9));
    checkUndoRedo(doc, new ReplaceNetCommand(&doc, 1, edited, "Cut"));
    checkUndoRedo(doc, new RenameLayerCommand(&doc, LayerKind::Net, 0, "renamed"));
    checkUndoRedo(doc, new AddCurveCommand(&doc, sampleCurve()));
    checkUndoRedo(doc, new RenameLayerCommand(&doc, LayerKind::Curve, 0, "c2"));
    checkUndoRedo(doc, new PaintWeightsCommand(&doc, 1, {{0, 3.0}, {5, 0.5}}));
    DesignSettings s = doc.settings();
    s.edgeLength = 3.25;
    s.shearLimit = 0.5;
    checkUndoRedo(doc, new SetSettingsCommand(&doc, s));
    checkUndoRedo(doc, new RemoveCurveCommand(&doc, 0));
    checkUndoRedo(doc, new RemoveNetCommand(&doc, 0));
    QVERIFY(doc.isModified());

    // Unwinding the whole stack returns to the clean initial document.
    const int n = doc.undoStack()->count();
    QVERIFY(n >= 11);
    Document fresh;
    newDocumentWithExample(fresh, "saddle");
    while (doc.undoStack()->canUndo()) doc.undoStack()->undo();
    QCOMPARE(snapshot(doc), snapshot(fresh));
    QVERIFY(!doc.isModified());
  }

  void dabsOfOneStrokeMergeIntoOneUndoStep() {
    Document doc;
    newDocumentWithExample(doc, "cap");
    const std::vector<double> original = doc.weights().values(doc.guide()->vertexCount());
    doc.push(new PaintWeightsCommand(&doc, 7, {{1, 2.0}, {2, 2.0}}));
    doc.push(new PaintWeightsCommand(&doc, 7, {{2, 4.0}, {3, 4.0}}));
    doc.push(new PaintWeightsCommand(&doc, 7, {{1, 5.0}}));
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.weights().values(doc.guide()->vertexCount())[1], 5.0);
    QCOMPARE(doc.weights().values(doc.guide()->vertexCount())[2], 4.0);
    QCOMPARE(doc.weights().values(doc.guide()->vertexCount())[3], 4.0);
    doc.push(new PaintWeightsCommand(&doc, 8, {{1, 0.0}}));  // a new stroke
    QCOMPARE(doc.undoStack()->count(), 2);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.weights().values(doc.guide()->vertexCount()), original);
  }

  void signalsTellViewsWhatChanged() {
    Document doc;
    newDocumentWithExample(doc, "cap");
    QSignalSpy nets(&doc, &Document::netsChanged), net(&doc, &Document::netChanged),
        weights(&doc, &Document::weightsChanged), guide(&doc, &Document::guideChanged);
    doc.push(new AddNetCommand(&doc, sampleNet("a")));
    doc.push(new ReplaceNetCommand(&doc, 0, makePlanarRhombicNet(1, 1, 5, 1), "edit"));
    doc.push(new PaintWeightsCommand(&doc, 1, {{0, 2.0}}));
    useExampleGuide(doc, "saddle", 4);
    QCOMPARE(nets.count(), 1);
    QCOMPARE(net.count(), 1);
    QCOMPARE(net.at(0).at(0).toInt(), 0);
    // The new guide starts unpainted: its weights changed with it.
    QCOMPARE(weights.count(), 2);
    QCOMPARE(guide.count(), 1);
    QVERIFY(!doc.weights().isPainted());
    // Undoing the guide brings back the old guide's painted W.
    doc.undoStack()->undo();
    QVERIFY(doc.weights().isPainted());
    QCOMPARE(doc.weights().at(0), 2.0);
    QCOMPARE(doc.weights().values(doc.guide()->vertexCount()).size(), size_t(doc.guide()->vertexCount()));
  }

  void impossibleEditsAreRejectedBeforeTheyReachTheStack() {
    Document doc;
    newDocumentWithExample(doc, "cap");
    DesignSettings s;
    s.shearLimit = 2.0;  // > 90°
    WM_EXPECT_ERROR(SetSettingsCommand(&doc, s), ErrorKind::Usage, "shear limit");
    s = DesignSettings{};
    s.edgeLength = 0;
    WM_EXPECT_ERROR(SetSettingsCommand(&doc, s), ErrorKind::Usage, "edge length");
    WM_EXPECT_ERROR(RemoveNetCommand(&doc, 0), ErrorKind::Usage, "no net");
    WM_EXPECT_ERROR(ReplaceNetCommand(&doc, 3, ChebyshevNet(), "x"), ErrorKind::Usage, "no net");
    WM_EXPECT_ERROR(PaintWeightsCommand(&doc, 1, {{-1, 1.0}}), ErrorKind::Usage, "not on the guide");
    WM_EXPECT_ERROR(PaintWeightsCommand(&doc, 1, {{0, -1.0}}), ErrorKind::Usage, "non-negative");
    QCOMPARE(doc.undoStack()->count(), 0);
  }

  void badGuideFileLeavesTheDocumentUnchanged() {
    QTemporaryDir dir;
    Document doc;
    newDocumentWithExample(doc, "cap");
    const QByteArray before = snapshot(doc);
    const std::string bad = test::writeText(dir, "bad.obj", "v 0 0 0\nf 1 2 3\n");
    WM_EXPECT_ERROR(importGuide(doc, bad), ErrorKind::Parse, "bad.obj");
    QCOMPARE(snapshot(doc), before);
    QCOMPARE(doc.undoStack()->count(), 0);
    WM_EXPECT_ERROR(newDocumentWithExample(doc, "teapot"), ErrorKind::Usage, "teapot", "sphere");
    QCOMPARE(snapshot(doc), before);
  }

  void visibilityIsViewStateNotAnEdit() {
    Document doc;
    newDocumentWithExample(doc, "cap");
    doc.push(new AddNetCommand(&doc, sampleNet("a")));
    const int count = doc.undoStack()->count();
    doc.setLayerVisible(LayerKind::Net, 0, false);
    QVERIFY(!doc.layerVisible(LayerKind::Net, 0));
    QCOMPARE(doc.undoStack()->count(), count);
  }
};

QTEST_GUILESS_MAIN(TestDocument)
#include "test_document.moc"
