// LayerModel: the document seen through Qt's model/view — structure follows the
// document, checking toggles visibility (view state), renaming is undoable.

#include <QAbstractItemModelTester>

#include "document/commands.h"
#include "operations/document_actions.h"
#include "test_support.h"
#include "ui/models/layer_model.h"

using namespace wm;
using namespace wm::ui;

class TestLayerModel : public QObject {
  Q_OBJECT
 private slots:
  void modelFollowsTheDocument() {
    Document doc;
    newDocumentWithExample(doc, "cap");
    LayerModel model(&doc);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(model.rowCount(), 3);
    QCOMPARE(model.rowCount(model.groupIndex(LayerModel::NetsGroup)), 0);
    QCOMPARE(model.rowCount(model.groupIndex(LayerModel::GuideGroup)), 1);  // weights
    doc.push(new AddNetCommand(&doc, {"first", makePlanarRhombicNet(2, 2, 1, 1.2), true}));
    doc.push(new AddNetCommand(&doc, {"second", makePlanarRhombicNet(3, 1, 1, 1.2), true}));
    QCOMPARE(model.rowCount(model.groupIndex(LayerModel::NetsGroup)), 2);
    const QModelIndex second = model.layerIndex(LayerKind::Net, 1);
    QCOMPARE(model.data(second).toString(), QString("second"));
    QVERIFY(model.data(model.index(1, 1, model.groupIndex(LayerModel::NetsGroup))).toString().contains("8 vertices"));
    QCOMPARE(model.parent(second), model.groupIndex(LayerModel::NetsGroup));
    // The tooltip says what a cut made of the net, not only its domain's kind.
    QCOMPARE(model.data(second, Qt::ToolTipRole).toString(), QString("disk, 10 wire edges"));
    ChebyshevNet holed = makePlanarRhombicNet(3, 3, 1, 1.2);
    holed.setCellLive(4, false);
    doc.push(new AddNetCommand(&doc, {"holed", holed, true}));
    QCOMPARE(model.data(model.layerIndex(LayerKind::Net, 2), Qt::ToolTipRole).toString(), QString("disk with 1 hole, 24 wire edges"));
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(model.rowCount(model.groupIndex(LayerModel::NetsGroup)), 1);
  }

  void checkingTogglesVisibilityWithoutAnUndoStep() {
    Document doc;
    newDocumentWithExample(doc, "cap");
    doc.push(new AddNetCommand(&doc, {"n", makePlanarRhombicNet(2, 2, 1, 1.2), true}));
    LayerModel model(&doc);
    const int steps = doc.undoStack()->count();
    QVERIFY(model.setData(model.layerIndex(LayerKind::Net, 0), Qt::Unchecked, Qt::CheckStateRole));
    QVERIFY(!doc.layerVisible(LayerKind::Net, 0));
    QVERIFY(model.setData(model.groupIndex(LayerModel::GuideGroup), Qt::Unchecked, Qt::CheckStateRole));
    QVERIFY(!doc.layerVisible(LayerKind::Guide));
    QCOMPARE(model.data(model.groupIndex(LayerModel::GuideGroup), Qt::CheckStateRole).toInt(), int(Qt::Unchecked));
    QCOMPARE(doc.undoStack()->count(), steps);
  }

  void renamingIsAnUndoableCommand() {
    Document doc;
    newDocumentWithExample(doc, "cap");
    doc.push(new AddNetCommand(&doc, {"old", makePlanarRhombicNet(1, 1, 1, 1.2), true}));
    LayerModel model(&doc);
    const QModelIndex idx = model.layerIndex(LayerKind::Net, 0);
    QVERIFY(model.flags(idx) & Qt::ItemIsEditable);
    QVERIFY(model.setData(idx, "new name", Qt::EditRole));
    QCOMPARE(doc.nets()[0].name, std::string("new name"));
    QVERIFY(!model.setData(idx, "   ", Qt::EditRole));  // empty names are refused
    doc.undoStack()->undo();
    QCOMPARE(model.data(model.layerIndex(LayerKind::Net, 0)).toString(), QString("old"));
  }
};

QTEST_MAIN(TestLayerModel)
#include "test_layer_model.moc"
