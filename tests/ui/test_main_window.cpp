// The workbench window under Xvfb: it opens on the example and really draws
// the guide, opens and saves projects through its actions, shows errors for
// bad files without changing the design, and never loads Qt5.

#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QMenuBar>
#include <QMenu>
#include <QMap>
#include <QMessageBox>
#include <QTimer>
#include <QPainter>
#include <QProgressBar>
#include <QLineEdit>
#include <QPushButton>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSettings>
#include <QToolButton>
#include <QStatusBar>

#include "design/example_guides.h"
#include "document/commands.h"
#include "document/project_file.h"
#include "operations/operation.h"
#include "test_support.h"
#include "io/mesh_io.h"
#include "spatial/guide_bvh.h"
#include "ui/panels/analysis_panel.h"
#include "ui/panels/compare_panel.h"
#include "ui/panels/seed_explorer_panel.h"
#include "ui/views/design_scene.h"
#include "ui/views/param_domain_view.h"
#include "ui/panels/phase_one_panel.h"
#include <QLabel>
#include <QProgressBar>
#include "ui/panels/solver_panel.h"
#include <QTableWidget>
#include "design/net_edits.h"
#include "solvers/problem/net_metrics.h"
#include "ui/app/main_window.h"
#include "ui/models/autosave.h"
#include "io/net_export.h"
#include "ui/panels/settings_panel.h"
#include "document/project_file.h"

#include <vtkPolyDataReader.h>
#include <vtkCamera.h>
#include <vtkPropCollection.h>
#include <vtkPolyData.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <signal.h>
#include "ui/panels/net_choice.h"
#include "ui/models/current_net.h"
#include "ui/models/selection_model.h"
#include "ui/panels/tools_panel.h"
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineF>
#include <QSpinBox>
#include "ui/views/vtk_view.h"

using namespace wm;
using namespace wm::ui;

namespace {
// Fraction of pixels that differ clearly from the background gradient's colour
// at the same row (the background is a vertical gradient).
double foregroundFraction(const QImage& img) {
  int differing = 0;
  for (int y = 0; y < img.height(); ++y) {
    const QRgb bg = img.pixel(1, y);
    for (int x = 0; x < img.width(); ++x) {
      const QRgb p = img.pixel(x, y);
      if (std::abs(qRed(p) - qRed(bg)) + std::abs(qGreen(p) - qGreen(bg)) + std::abs(qBlue(p) - qBlue(bg)) > 30)
        ++differing;
    }
  }
  return double(differing) / (img.width() * img.height());
}
}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> w_;
  QStringList errors_;
  QString nextFile_;
  QString nextUnit_;        // the answer to a unit question ("" cancels)
  QStringList unitQuestions_;

 private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("WireMeshTest");
    QSettings().clear();
    w_ = std::make_unique<MainWindow>();
    w_->setFileChooser([this](MainWindow::FileDialog) { return nextFile_; });
    w_->setMessageSink([this](const QString&, const QString& text) { errors_ << text; });
    w_->setDiscardQuestion([] { return MainWindow::UnsavedChanges::Discard; });
    w_->setRestoreQuestion(nullptr);
    w_->setUnitQuestion([this](const QString& q, const QString&) {
      unitQuestions_ << q;
      return nextUnit_;
    });
    w_->resize(1000, 700);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
  }
  void cleanupTestCase() { w_.reset(); }

  void noQt5LibraryIsLoaded() {
    QFile maps("/proc/self/maps");
    QVERIFY(maps.open(QIODevice::ReadOnly));
    const QByteArray all = maps.readAll();
    QVERIFY2(!all.contains("libQt5"), "a Qt5 library is mapped into the process");
    QVERIFY(all.contains("libQt6Widgets"));
    QVERIFY(all.contains("libvtkRenderingOpenGL2"));
  }

  // The operation registry is the one list of design operations: every one is
  // a recipe operation, printed by `wiremesh-cli operations`, runnable by
  // `wiremesh-cli apply`, and run by a menu action or dock control here.
  void everyOperationIsInRecipesTheCliAndTheWorkbench() {
    QProcess cli;
    cli.start(WM_CLI_PATH, {"operations"});
    QVERIFY(cli.waitForFinished(30000));
    QCOMPARE(cli.exitCode(), 0);
    const QString help = QString::fromUtf8(cli.readAllStandardOutput());
    QVERIFY(!operationRegistry().empty());
    for (const Operation& op : operationRegistry()) {
      const QString name = QString::fromStdString(op.name);
      QVERIFY2(findOperation(op.name) == &op, qPrintable(name));
      QVERIFY2(help.contains("\n" + name + ": "), qPrintable("wiremesh-cli operations does not list " + name));
      for (const OperationParameter& q : op.parameters)
        QVERIFY2(help.contains("  " + QString::fromStdString(q.name) + " ("), qPrintable(name + "." + QString::fromStdString(q.name)));
      // A control that runs it: a QAction in a menu, a button, or the settings dock.
      QObject* control = nullptr;
      for (QObject* o : w_->findChildren<QObject*>())
        if (o->property("operation").toString() == name) control = o;
      QVERIFY2(control, qPrintable("no control in the workbench runs '" + name + "'"));
      if (auto* a = qobject_cast<QAction*>(control)) QVERIFY2(!a->associatedObjects().isEmpty(), qPrintable(name + ": action in no menu"));
      // It is described in the declaration's words.
      const QString tip = control->property("statusTip").toString();
      QVERIFY2(tip == QString::fromStdString(op.summary), qPrintable(name + ": status tip '" + tip + "'"));
    }
  }

  // The layout fits a 1366 × 768 laptop with every dock open, the 3D view
  // takes most of the width (as in ParaView), and View › Reset layout brings
  // that back after the user rearranged it.
  void theWindowFitsALaptopAndTheViewComesFirst() {
    MainWindow w;
    w.setDiscardQuestion([] { return MainWindow::UnsavedChanges::Discard; });
    w.setRestoreQuestion(nullptr);
    const QSize least = w.minimumSizeHint().expandedTo(w.minimumSize());
    QVERIFY2(least.width() <= 1366 && least.height() <= 768, qPrintable(QString("%1 × %2").arg(least.width()).arg(least.height())));
    w.resize(1366, 740);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    for (QDockWidget* d : w.findChildren<QDockWidget*>()) QVERIFY2(!d->isHidden(), qPrintable(d->objectName()));
    auto share = [&w] { return double(w.view()->width()) / w.width(); };
    QTRY_VERIFY2(share() >= 0.55, qPrintable(QString("the 3D view has %1 of the width").arg(share())));
    // Rearranged (a dock floated, the right column widened), then reset.
    w.findChild<QDockWidget*>("dockProperties")->setFloating(true);
    w.resizeDocks({w.findChild<QDockWidget*>("dockSolver")}, {700}, Qt::Horizontal);
    QTRY_VERIFY(share() < 0.5);
    w.action("actionResetLayout")->trigger();
    QTRY_VERIFY2(share() >= 0.55, qPrintable(QString("after reset: %1").arg(share())));
    QVERIFY(!w.findChild<QDockWidget*>("dockProperties")->isFloating());
  }

  // Every wrapped label in the docks shows all its lines, at laptop and
  // desktop sizes, once a real project (a 38k-vertex net at an ℓ of its own:
  // the Properties dock's "not the ℓ above" line) has opened into the
  // laid-out window and the Realizability dock has its result, as a user
  // sees them. Whether QFormLayout's stale rows show here depends on timing
  // (they did in the workbench's screenshots, and in this test now and then
  // without the wait), so the mechanism's own test is test_form_grid, which
  // fails with QFormLayout; this one guards every dock.
  void noWrappedLabelInADockIsCut() {
    MainWindow w;
    w.setDiscardQuestion([] { return MainWindow::UnsavedChanges::Discard; });
    w.setRestoreQuestion(nullptr);
    w.resize(1366, 740);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    // The design as a user makes it: the femur (a long path for the Guide
    // row), two plane sections and a Cauchy net of 38k vertices at an ℓ of
    // its own; the net's size is what made the cut rows show.
    QTemporaryDir dir;
    const QString project = dir.filePath("femur.wmd");
    const QStringList steps[] = {
        {"new", "--guide", QString(WM_TEST_DATA_DIR) + "/meshes/cgal/femur.off", "-o", project},
        {"curve", project, "-o", project, "--plane", "0 0 0.3 0 0 1", "--near", "0 0 0.3"},
        {"curve", project, "-o", project, "--plane", "0 0 0 1 0 0", "--near", "0.2 0.2 0.3"},
        {"integrate", project, "--cauchy", "0", "1", "--edge-length", "0.002", "-o", project}};
    for (const QStringList& args : steps) {
      QProcess cli;
      cli.start(WM_CLI_PATH, args);
      QVERIFY(cli.waitForFinished(60000));
      QVERIFY2(cli.exitCode() == 0, qPrintable(args.first() + ": " + QString::fromUtf8(cli.readAllStandardError())));
    }
    w.openFile(project);
    Document* doc = w.document();
    QTRY_VERIFY_WITH_TIMEOUT(!w.isBusy() && doc->nets().size() == 1, 30000);
    QVERIFY(doc->nets()[0].net.vertexCount() > 30000);
    auto* info = w.findChild<QLabel*>("propertiesNetInfo");
    QVERIFY(info && info->text().contains("not the ℓ above"));
    QStringList cut;
    for (const QSize size : {QSize(1366, 740), QSize(1440, 900), QSize(1900, 1000)}) {
      w.resize(size);
      for (QDockWidget* d : w.findChildren<QDockWidget*>()) {
        d->raise();
        // The Realizability dock's text comes from its background job.
        QTRY_VERIFY_WITH_TIMEOUT(!w.analysisPanel()->isBusy(), 30000);
        QTest::qWait(50);
        for (QLabel* label : d->findChildren<QLabel*>()) {
          if (!label->wordWrap() || !label->isVisible() || label->text().isEmpty()) continue;
          const int needed = label->heightForWidth(label->width());
          if (label->height() < needed - 1)
            cut << QString("%1 × %2, %3: %4 px high where its text needs %5 (\"%6…\")")
                       .arg(size.width())
                       .arg(size.height())
                       .arg(d->objectName())
                       .arg(label->height())
                       .arg(needed)
                       .arg(label->text().left(40));
        }
      }
    }
    QVERIFY2(cut.isEmpty(), qPrintable(cut.join("\n")));
  }

  // Crash recovery: a workbench that ran a recipe on a project and was
  // killed (SIGKILL, no chance to save) left an autosave; restoring it gives
  // the design the same recipe makes from the command line, unsaved, named
  // after its project.
  void anAutosaveSurvivesAKillAndRestoresTheDesign() {
    QTemporaryDir tmp;
    const QDir d(tmp.path());
    QCOMPARE(QProcess::execute(WM_CLI_PATH, {"run", QString(WM_TEST_DATA_DIR) + "/recipes/cap.json", "-o", d.filePath("base.wmd")}), 0);
    QFile recipe(d.filePath("edit.json"));
    QVERIFY(recipe.open(QIODevice::WriteOnly));
    recipe.write(R"({"format": "wiremesh-recipe", "version": 1, "operations": [
        {"op": "cut", "rect": [-30, 6, 30, 30]},
        {"op": "paint", "points": [[0, 0, 100]], "radius": 30, "strength": 1, "mode": "add"}]})");
    recipe.close();
    QCOMPARE(QProcess::execute(WM_CLI_PATH, {"run", d.filePath("edit.json"), "--on", d.filePath("base.wmd"), "-o",
                                             d.filePath("expected.wmd")}), 0);
    QProcess gui;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("WIREMESH_AUTOSAVE_SECONDS", "1");
    env.insert("XDG_DATA_HOME", d.filePath("data"));
    env.insert("XDG_CONFIG_HOME", d.filePath("config"));
    gui.setProcessEnvironment(env);
    gui.start(WM_GUI_PATH, {"--recipe", d.filePath("edit.json"), d.filePath("base.wmd")});
    QVERIFY(gui.waitForStarted(10000));
    const QString folder = d.filePath("data/WireMesh/WireMesh Workbench/autosave");
    const QString copy = QDir(folder).filePath(QString("session-%1.wmd").arg(gui.processId()));
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(copy) && QFile::exists(QDir(folder).filePath(QString("session-%1.json").arg(gui.processId()))),
                             60000);
    QTest::qWait(1500);  // a second copy may be on its way: the kill can land mid-write, the rename keeps the last whole one
    ::kill(static_cast<pid_t>(gui.processId()), SIGKILL);
    QVERIFY(gui.waitForFinished(10000));
    const auto left = Autosave::leftovers(folder);
    QCOMPARE(left.size(), size_t(1));
    QCOMPARE(left[0].project, QFileInfo(d.filePath("base.wmd")).absoluteFilePath());
    Document restored;
    QCOMPARE(Autosave::restore(restored, left[0]), QString());
    QVERIFY(restored.isModified());
    QCOMPARE(restored.filePath(), QFileInfo(d.filePath("base.wmd")).absoluteFilePath());
    const DocumentState expected = loadProject(d.filePath("expected.wmd"));
    QCOMPARE(restored.nets().size(), expected.nets.size());
    for (size_t k = 0; k < expected.nets.size(); ++k) QVERIFY(restored.nets()[k].net == expected.nets[k].net);
    QVERIFY(restored.weights() == expected.weights);
    QVERIFY(Autosave::leftovers(folder).empty());  // restored: gone
  }

  // One source of truth: γmax edited in the Optimizer dock is the design's
  // γmax, one undo step, shown by the Properties dock too; undo restores both.
  void theOptimizerAndPropertiesEditTheSameSettings() {
    Document* doc = w_->document();
    const double before = doc->settings().shearLimit;
    const int steps = doc->undoStack()->count();
    auto* optimizerShear = w_->findChild<QDoubleSpinBox*>("optimizerShearLimit");
    QVERIFY(optimizerShear);
    optimizerShear->setValue(40);
    emit optimizerShear->editingFinished();
    QVERIFY(std::abs(doc->settings().shearLimit - 40 * kPi / 180) < 1e-12);
    QCOMPARE(doc->undoStack()->count(), steps + 1);
    QVERIFY(std::abs(w_->findChild<SettingsPanel*>()->shearLimitEditor()->value() - 40) < 1e-9);
    emit optimizerShear->editingFinished();  // no change, no second command
    QCOMPARE(doc->undoStack()->count(), steps + 1);
    // And the other way: w_fair from Properties shows in the Optimizer.
    doc->undoStack()->undo();
    QCOMPARE(doc->settings().shearLimit, before);
    QVERIFY(std::abs(optimizerShear->value() - before * 180 / kPi) < 1e-9);
    DesignSettings s = doc->settings();
    s.fairnessWeight = 0.25;
    doc->push(new SetSettingsCommand(doc, s));
    QCOMPARE(w_->findChild<QDoubleSpinBox*>("optimizerFairness")->value(), 0.25);
    doc->undoStack()->undo();
  }

  // The net exported for ParaView is read back by VTK's own legacy reader:
  // every live vertex, every wire, the shear array (File › Export › Net).
  void theExportedNetIsReadByVtk() {
    const auto& nets = w_->document()->nets();
    const ChebyshevNet n =
        !nets.empty() && nets[0].net.liveCellCount() > 0 ? nets[0].net : makePlanarRhombicNet(5, 4, 3.0, kPi / 2 - 0.25);
    QTemporaryDir dir;
    nextFile_ = dir.filePath("net.vtk");
    const std::vector<char> mask = n.liveVertexMask();
    const int live = static_cast<int>(std::count(mask.begin(), mask.end(), 1));
    const NetExportInfo info = writeNetFile(n, nextFile_.toStdString());
    QCOMPARE(info.vertices, live);
    auto reader = vtkSmartPointer<vtkPolyDataReader>::New();
    reader->SetFileName(qPrintable(nextFile_));
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    QCOMPARE(static_cast<int>(poly->GetNumberOfPoints()), live);
    QCOMPARE(static_cast<int>(poly->GetNumberOfLines()), static_cast<int>(n.wireEdges().size()));
    QVERIFY(poly->GetPointData()->GetArray("shear_deg") != nullptr);
    QVERIFY(w_->action("actionExportNet") != nullptr);
  }

  // No two actions share a shortcut (Qt would run neither).
  void shortcutsAreUnambiguous() {
    QMap<QString, QString> seen;
    QStringList clashes;
    for (QAction* a : w_->findChildren<QAction*>())
      for (const QKeySequence& k : a->shortcuts()) {
        const QString key = k.toString();
        if (seen.contains(key) && seen[key] != a->objectName()) clashes << key + ": " + seen[key] + " and " + a->objectName();
        seen[key] = a->objectName();
      }
    QVERIFY2(clashes.isEmpty(), qPrintable(clashes.join("; ")));
  }

  // Every menu's entries have distinct mnemonics (Alt+letter reaches one
  // entry), and every top-level menu has one.
  void mnemonicsAreUniqueInEveryMenu() {
    auto mnemonic = [](const QString& text) -> QChar {
      for (qsizetype k = 0; k + 1 < text.size(); ++k)
        if (text[k] == '&') {
          if (text[k + 1] == '&') {
            ++k;
            continue;
          }
          return text[k + 1].toLower();
        }
      return QChar();
    };
    QStringList clashes;
    auto check = [&](const QString& where, const QList<QAction*>& actions) {
      QMap<QChar, QString> seen;
      for (QAction* a : actions) {
        if (a->isSeparator() || !a->isVisible()) continue;
        const QChar m = mnemonic(a->text());
        if (m.isNull()) continue;
        if (seen.contains(m)) clashes << QString("%1: '%2' and '%3' share %4").arg(where, seen[m], a->text(), m);
        seen[m] = a->text();
      }
    };
    check("menu bar", w_->menuBar()->actions());
    for (QAction* top : w_->menuBar()->actions()) {
      QVERIFY2(!mnemonic(top->text()).isNull(), qPrintable(top->text() + " has no mnemonic"));
      if (QMenu* m = top->menu()) {
        check(top->text(), m->actions());
        for (QMenu* sub : m->findChildren<QMenu*>()) check(top->text() + " › " + sub->title(), sub->actions());
      }
    }
    QVERIFY2(clashes.isEmpty(), qPrintable(clashes.join("\n")));
  }

  // View conventions: standard views look along the axes, the projection
  // toggles, orientation axes sit in a corner renderer, the screenshot is the
  // 3D view's frame as a PNG, and F1 lists the shortcuts.
  void standardViewsProjectionScreenshotAndShortcuts() {
    VtkView* v = w_->view();
    vtkCamera* cam = v->renderer()->GetActiveCamera();
    auto direction = [cam] {
      double d[3];
      cam->GetDirectionOfProjection(d);
      return Vec3(d[0], d[1], d[2]);
    };
    w_->action("actionViewPlusZ")->trigger();
    QVERIFY((direction() - Vec3(0, 0, -1)).norm() < 1e-9);  // from +z, looking down
    w_->action("actionViewMinusX")->trigger();
    QVERIFY((direction() - Vec3(1, 0, 0)).norm() < 1e-9);
    w_->action("actionViewIsometric")->trigger();
    QVERIFY((direction() + Vec3(1, -1, 1).normalized()).norm() < 1e-9);
    // Wires as tubes: the net's actor draws polygons instead of lines, and back
    // (on a net of our own when the design has none yet).
    Document* doc = w_->document();
    const bool added = doc->nets().empty();
    if (added) doc->push(new AddNetCommand(doc, NetLayer{"tubes", makePlanarRhombicNet(4, 4, 10.0, kPi / 2), true}));
    QVERIFY(w_->scene()->netDrawnLines(0) > 0 && w_->scene()->netDrawnPolygons(0) == 0);
    w_->action("actionWireTubes")->setChecked(true);
    QVERIFY(w_->scene()->wireTubes());
    QVERIFY(w_->scene()->netDrawnPolygons(0) > 0 && w_->scene()->netDrawnLines(0) == 0);
    w_->action("actionWireTubes")->setChecked(false);
    QVERIFY(!w_->scene()->wireTubes());
    QVERIFY(w_->scene()->netDrawnLines(0) > 0 && w_->scene()->netDrawnPolygons(0) == 0);
    if (added) doc->undoStack()->undo();
    // The shear colour range follows γmax unless set.
    QCOMPARE(w_->scene()->shearColourTop(), w_->document()->settings().shearLimit * 180 / kPi);
    QCOMPARE(w_->scene()->shearColourMapTop(), w_->document()->settings().shearLimit * 180 / kPi);
    w_->scene()->setShearColourTop(20);
    QCOMPARE(w_->scene()->shearColourTop(), 20.0);
    QCOMPARE(w_->scene()->shearColourMapTop(), 20.0);  // the lookup table itself
    w_->scene()->setShearColourTop(0);
    QCOMPARE(w_->scene()->shearColourMapTop(), w_->document()->settings().shearLimit * 180 / kPi);
    w_->action("actionParallelProjection")->setChecked(true);
    QVERIFY(v->parallelProjection());
    w_->action("actionParallelProjection")->setChecked(false);
    QVERIFY(!v->parallelProjection());
    QVERIFY(v->axesRenderer() && v->axesRenderer()->GetViewProps()->GetNumberOfItems() == 1);
    QTemporaryDir dir;
    nextFile_ = dir.filePath("view");
    w_->action("actionSaveScreenshot")->trigger();
    const QImage shot(dir.filePath("view.png"));
    QVERIFY(!shot.isNull());
    QCOMPARE(shot.size(), v->size() * v->devicePixelRatio());
    QVERIFY(foregroundFraction(shot) > 0.01);
    w_->action("actionResetCamera")->trigger();
    // The shortcut list is made from the actions: it names Undo's and a standard view's keys.
    bool listed = false;
    QTimer::singleShot(200, [&listed] {
      for (QWidget* t : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(t); box && box->objectName() == "shortcutsDialog") {
          listed = box->text().contains("Isometric") && box->text().contains("Undo") && box->text().contains("Ctrl+4");
          box->close();
        }
    });
    w_->action("actionShortcuts")->trigger();
    QVERIFY(listed);
  }

  void opensOnTheExampleAndDrawsTheGuide() {
    QVERIFY(w_->document()->guide() != nullptr);
    QCOMPARE(w_->document()->guide()->sourceName(), std::string("example:cap"));
    QVERIFY(w_->scene()->guideShown());
    QTest::qWait(200);
    const QImage frame = w_->view()->grabFramebuffer();
    QVERIFY(!frame.isNull());
    const double withGuide = foregroundFraction(frame);
    QVERIFY2(withGuide > 0.05, qPrintable(QString("only %1 of the view is drawn").arg(withGuide)));
    frame.save(dir_.filePath("with-guide.png"));

    // Hiding the guide empties the view: what we saw really was the guide.
    w_->action("actionShowGuide")->trigger();
    QTest::qWait(100);
    const double without = foregroundFraction(w_->view()->grabFramebuffer());
    QVERIFY2(without < 0.01, qPrintable(QString("%1 still drawn").arg(without)));
    w_->action("actionShowGuide")->trigger();
    QVERIFY(w_->document()->layerVisible(LayerKind::Guide));
  }

  void netsAreDrawnAsWires() {
    Document* doc = w_->document();
    // A flat net in front of the cap's apex (z = 100), large enough to see.
    ChebyshevNet net = makePlanarRhombicNet(12, 12, 12.0, 1.2);
    for (int v = 0; v < net.vertexCount(); ++v) net.setPosition(v, net.position(v) + Vec3(-90, -60, 105));
    doc->push(new AddNetCommand(doc, {"flat", net, true}));
    QCOMPARE(w_->scene()->netActorCount(), 1);
    w_->action("actionShowGuide")->trigger();  // guide off: only the net remains
    QTest::qWait(100);
    const double netOnly = foregroundFraction(w_->view()->grabFramebuffer());
    QVERIFY2(netOnly > 0.002, qPrintable(QString("net covers %1").arg(netOnly)));
    w_->action("actionShowGuide")->trigger();
    doc->undoStack()->undo();
    QCOMPARE(w_->scene()->netActorCount(), 0);
  }

  // Unsaved work is asked about with Save as the answer Enter gives: Save
  // keeps it before the new design replaces it, Cancel keeps the window as
  // it is, Discard drops it.
  void unsavedWorkIsSavedCancelledOrDiscarded() {
    w_->action("actionNewExample_cap")->trigger();
    Document* doc = w_->document();
    doc->push(new AddNetCommand(doc, {"unsaved net", makePlanarRhombicNet(2, 2, 5.0, 1.2), true}));
    QVERIFY(doc->isModified());
    w_->setDiscardQuestion([] { return MainWindow::UnsavedChanges::Cancel; });
    w_->action("actionNewExample_saddle")->trigger();
    QCOMPARE(doc->nets().size(), size_t(1));  // cancelled: the design stays
    nextFile_ = dir_.filePath("kept.wmd");
    w_->setDiscardQuestion([] { return MainWindow::UnsavedChanges::Save; });
    w_->action("actionNewExample_saddle")->trigger();
    QVERIFY(QFile::exists(nextFile_));
    QCOMPARE(loadProject(nextFile_).nets[0].name, std::string("unsaved net"));
    QCOMPARE(doc->guide()->sourceName(), std::string("example:saddle"));
    // A save that does not happen (the dialog cancelled) keeps the design too.
    doc->push(new AddNetCommand(doc, {"second", makePlanarRhombicNet(2, 2, 5.0, 1.2), true}));
    doc->setFilePath({});
    nextFile_.clear();
    w_->action("actionNewExample_cap")->trigger();
    QCOMPARE(doc->guide()->sourceName(), std::string("example:saddle"));
    w_->setDiscardQuestion([] { return MainWindow::UnsavedChanges::Discard; });
    w_->action("actionNewExample_cap")->trigger();
    QCOMPARE(doc->guide()->sourceName(), std::string("example:cap"));
  }

  void savesAndOpensThroughTheRealActions() {
    Document* doc = w_->document();
    doc->push(new AddNetCommand(doc, {"saved net", makePlanarRhombicNet(3, 3, 5.0, 1.3), true}));
    QVERIFY(doc->isModified());
    nextFile_ = dir_.filePath("design.wmd");
    w_->action("actionSaveAs")->trigger();
    QVERIFY(errors_.isEmpty());
    QVERIFY(QFile::exists(nextFile_));
    QVERIFY(!doc->isModified());
    QVERIFY(w_->windowTitle().contains("design.wmd"));
    const DocumentState saved = loadProject(nextFile_);
    QCOMPARE(saved.nets.size(), size_t(1));

    // Start over, then open the saved file through File › Open.
    w_->action("actionNewExample_saddle")->trigger();
    QCOMPARE(doc->nets().size(), size_t(0));
    w_->action("actionOpen")->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(!w_->isBusy(), 20000);
    QTRY_COMPARE(doc->nets().size(), size_t(1));
    QCOMPARE(doc->nets()[0].name, std::string("saved net"));
    QVERIFY(doc->nets()[0].net == saved.nets[0].net);
    QCOMPARE(w_->scene()->netActorCount(), 1);
    QVERIFY(w_->recentFiles().contains(QFileInfo(nextFile_).absoluteFilePath()));
  }

  void importsAGuideUndoably() {
    Document* doc = w_->document();
    const std::string mesh = dir_.filePath("torus.off").toStdString();
    writeGuideFile(makeExampleGuide("torus", 10), mesh);
    nextFile_ = QString::fromStdString(mesh);
    const int steps = doc->undoStack()->count();
    w_->action("actionImportGuide")->trigger();
    // While it loads, the status bar shows how far and offers to stop.
    auto* cancel = w_->findChild<QToolButton*>("loadCancelButton");
    auto* progress = w_->findChild<QProgressBar*>("loadProgress");
    QVERIFY(cancel && progress);
    // They are shown before the read starts and hidden only when its result
    // is taken on this thread, so they are up here however fast the read is.
    QVERIFY(cancel->isVisible() && progress->isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(!w_->isBusy(), 20000);
    QTRY_COMPARE(doc->undoStack()->count(), steps + 1);
    QVERIFY(!cancel->isVisible() && !progress->isVisible());
    QCOMPARE(doc->guide()->boundaryLoopCount(), 0);
    doc->undoStack()->undo();
    QCOMPARE(doc->guide()->boundaryLoopCount(), 1);  // back to the cap
  }

  // The seed explorer runs off the UI thread, draws its map on the guide and
  // turns the best sample into curves and a net, one undo step.
  void theSeedExplorerMapsSeedsAndUsesTheBest() {
    Document* doc = w_->document();
    QVERIFY(doc->guide());
    SeedExplorerPanel* p = w_->seedExplorer();
    p->setGrid(3, 3);
    p->setAngles(0, 45, 2);
    p->run();
    QVERIFY(p->isRunning() || !p->samples().empty());
    // The job ends on its thread before its result reaches the panel on this one.
    QTRY_VERIFY_WITH_TIMEOUT(!p->isRunning() && !p->samples().empty(), 60000);
    QVERIFY(w_->scene()->seedMapCount() > 0);
    // … and the same map as a report figure, drawn off the UI thread.
    QTemporaryDir dir;
    w_->setFileChooser([&](MainWindow::FileDialog kind) { return kind == MainWindow::FileDialog::ExportSeedMap ? dir.filePath("seeds") : QString(); });
    w_->action("actionExportSeedMap")->trigger();
    QTRY_VERIFY(!w_->exportRunning() && QFile::exists(dir.filePath("seeds.png")));
    QCOMPARE(QImage(dir.filePath("seeds.png")).size(), QSize(1600, 1200));
    w_->setFileChooser([this](MainWindow::FileDialog) { return nextFile_; });  // the suite's own again
    const int index = doc->undoStack()->index();
    const size_t nets = doc->nets().size(), curves = doc->curves().size();
    QVERIFY2(p->useSelected(), qPrintable(p->lastMessage()));
    // The net is made off the UI thread and pushed by the job's end, which
    // this thread handles only in its event loop: nothing has changed yet.
    QCOMPARE(doc->nets().size(), nets);
    QTRY_VERIFY_WITH_TIMEOUT(!p->isUsing() && doc->nets().size() == nets + 1, 30000);
    QVERIFY2(p->lastMessage().startsWith("Added"), qPrintable(p->lastMessage()));
    QCOMPARE(doc->nets().size(), nets + 1);
    QCOMPARE(doc->curves().size(), curves + 2);
    QCOMPARE(doc->undoStack()->index(), index + 1);
    doc->undoStack()->undo();
    QCOMPARE(doc->nets().size(), nets);
    QCOMPARE(doc->curves().size(), curves);
  }

  // A mesh that does not say its unit is asked about (as CAD importers
  // ask); the answer becomes the guide's unit, a cancel imports nothing.
  // Edit › Convert units then keeps the part's physical size.
  void aGuideWithoutAUnitIsAskedAboutAndConvertsUndoably() {
    Document* doc = w_->document();
    TriangleSoup soup = makeExampleGuide("torus", 10).toSoup();
    for (Vec3& p : soup.vertices) p /= 1000;  // a torus of 0.2 m
    soup.unit.reset();
    const std::string mesh = dir_.filePath("unitless.obj").toStdString();
    writeTriangleSoup(mesh, soup);
    const int steps = doc->undoStack()->index();
    unitQuestions_.clear();
    nextUnit_.clear();  // cancel
    w_->openFile(QString::fromStdString(mesh));
    QTRY_VERIFY_WITH_TIMEOUT(!w_->isBusy(), 20000);
    QTRY_COMPARE(unitQuestions_.size(), 1);
    QVERIFY(unitQuestions_[0].contains("unitless.obj"));
    QCOMPARE(doc->undoStack()->index(), steps);
    nextUnit_ = "m";
    w_->openFile(QString::fromStdString(mesh));
    QTRY_VERIFY_WITH_TIMEOUT(!w_->isBusy(), 20000);
    QTRY_COMPARE(doc->undoStack()->index(), steps + 1);
    QCOMPARE(doc->guide()->unit(), std::string("m"));
    const double diagonal = doc->guide()->boundingBox().diagonal(), ell = doc->settings().edgeLength;
    QVERIFY2(ell < diagonal / 10 && ell > diagonal / 200, qPrintable(QString::number(ell)));  // fitted, in metres
    nextUnit_ = "mm";
    w_->action("actionConvertUnits")->trigger();  // off the UI thread, one command when done
    QTRY_VERIFY_WITH_TIMEOUT(!w_->isBusy(), 20000);
    QTRY_COMPARE(doc->guide()->unit(), std::string("mm"));
    QVERIFY(std::abs(doc->guide()->boundingBox().diagonal() - 1000 * diagonal) < 1e-9 * diagonal * 1000);
    QVERIFY(std::abs(doc->settings().edgeLength - 1000 * ell) < 1e-9 * ell * 1000);
    doc->undoStack()->undo();
    QCOMPARE(doc->guide()->unit(), std::string("m"));
    QCOMPARE(doc->guide()->boundingBox().diagonal(), diagonal);

    // An edit made while the design is being scaled wins: the scale, made
    // from the state before it, is dropped with a message, the edit stays.
    // (The job's end is handled by the event loop, so the edit below always
    // comes first.)
    errors_.clear();
    const int before = doc->undoStack()->index();
    w_->action("actionConvertUnits")->trigger();
    QCOMPARE(doc->guide()->unit(), std::string("m"));  // pushed only when the job's end is handled
    doc->push(new AddCurveCommand(doc, {"meanwhile", GuideCurve{CurveKind::Polyline, {Vec3(0, 0, 0), Vec3(0.01, 0, 0)}, false, {}}, true}));
    QTRY_VERIFY_WITH_TIMEOUT(!w_->isBusy(), 20000);
    QTRY_COMPARE(errors_.size(), 1);
    QVERIFY2(errors_[0].contains("changed while it was being scaled"), qPrintable(errors_[0]));
    QCOMPARE(doc->guide()->unit(), std::string("m"));
    QCOMPARE(doc->undoStack()->index(), before + 1);
    QCOMPARE(doc->curves().back().name, std::string("meanwhile"));
    doc->undoStack()->undo();
    doc->undoStack()->undo();
  }

  void badFilesShowAnErrorAndChangeNothing() {
    Document* doc = w_->document();
    const QByteArray before = QJsonDocument(projectToJson(doc->state(), dir_.path())).toJson();
    const std::string bad = test::writeText(dir_, "broken.ply", "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2");
    errors_.clear();
    w_->openFile(QString::fromStdString(bad));
    QTRY_VERIFY_WITH_TIMEOUT(!w_->isBusy(), 20000);
    QTRY_COMPARE(errors_.size(), 1);
    QVERIFY(errors_[0].contains("broken.ply"));
    test::writeText(dir_, "corrupt.wmd", "{ not json");
    w_->openFile(dir_.filePath("corrupt.wmd"));
    QTRY_VERIFY_WITH_TIMEOUT(!w_->isBusy(), 20000);
    QTRY_COMPARE(errors_.size(), 2);
    QVERIFY(errors_[1].contains("corrupt.wmd"));
    QCOMPARE(QJsonDocument(projectToJson(doc->state(), dir_.path())).toJson(), before);
  }

  void undoAndRedoActionsDriveTheStack() {
    Document* doc = w_->document();
    doc->push(new AddCurveCommand(doc, {"c", GuideCurve{CurveKind::Polyline, {Vec3(0, 0, 100), Vec3(10, 0, 99)}, false, {}}, true}));
    QCOMPARE(doc->curves().size(), size_t(1));
    QCOMPARE(w_->scene()->curveActorCount(), 1);
    w_->action("actionUndo")->trigger();
    QCOMPARE(doc->curves().size(), size_t(0));
    w_->action("actionRedo")->trigger();
    QCOMPARE(doc->curves().size(), size_t(1));
  }

  void phaseOnePanelDrawsCurvesAndIntegratesANet() {
    w_->action("actionNewExample_cap")->trigger();
    Document* doc = w_->document();
    PhaseOnePanel* panel = w_->phaseOnePanel();
    QVERIFY(panel);
    panel->setCurveKind(CurveRequest::Kind::PlaneSection);
    panel->setPointText("0 0 100");
    panel->setVectorText("0 1 0");
    panel->addCurve();
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isBusy(), 20000);
    QTRY_COMPARE(doc->curves().size(), size_t(1));
    panel->setVectorText("1 0 0");
    panel->addCurve();
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isBusy(), 20000);
    QTRY_COMPARE(doc->curves().size(), size_t(2));
    const int steps = doc->undoStack()->count();
    panel->setMethod(IntegrationMethod::Cauchy);
    panel->setCurves(0, 1);
    panel->integrate();
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isBusy(), 20000);
    QTRY_COMPARE(doc->nets().size(), size_t(1));
    QCOMPARE(doc->undoStack()->count(), steps + 1);  // one undoable command
    QVERIFY(doc->nets()[0].net.cellCount() > 100);
    QVERIFY(w_->scene()->stopMarkerCount() > 0);
    QVERIFY(panel->lastMessage().contains("guide boundary"));
    QVERIFY(w_->statusBar()->currentMessage().contains("cells"));
    doc->undoStack()->undo();
    QCOMPARE(doc->nets().size(), size_t(0));
  }

  void planeWidgetPlacesThePlaneSection() {
    PhaseOnePanel* panel = w_->phaseOnePanel();
    Document* doc = w_->document();
    panel->setPlaneWidgetVisible(true);
    QVERIFY(panel->planeWidgetVisible());
    QTest::qWait(100);
    panel->setWidgetPlane(Vec3(0, 20, 0), Vec3(0, 1, 0));  // as a drag of the widget would
    const size_t before = doc->curves().size();
    panel->addCurve();
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isBusy(), 20000);
    QTRY_COMPARE(doc->curves().size(), before + 1);
    for (const Vec3& p : doc->curves().back().curve.points) QVERIFY(std::abs(p.y() - 20) < 1e-9);
    panel->setPlaneWidgetVisible(false);
    QVERIFY(!panel->planeWidgetVisible());
  }

  void optimizerRunsInTheBackgroundAndIsOneUndoStep() {
    Document* doc = w_->document();
    PhaseOnePanel* phase = w_->phaseOnePanel();
    phase->setMethod(IntegrationMethod::Cauchy);
    phase->setCurves(0, 1);
    phase->integrate();
    QTRY_VERIFY_WITH_TIMEOUT(!phase->isBusy(), 20000);
    QTRY_VERIFY(!doc->nets().empty());
    const int netIndex = static_cast<int>(doc->nets().size()) - 1;
    // Perturb the net so there is something to optimize.
    ChebyshevNet noisy = doc->nets()[netIndex].net;
    for (int v = 0; v < noisy.vertexCount(); ++v) noisy.setPosition(v, noisy.position(v) + Vec3(0.3 * std::sin(v), 0.3 * std::cos(v), 0.2));
    doc->push(new ReplaceNetCommand(doc, netIndex, noisy, "perturb"));
    const ChebyshevNet before = doc->nets()[netIndex].net;
    const int steps = doc->undoStack()->count();
    SolverPanel* solver = w_->solverPanel();
    solver->setIterations(300);
    solver->run();
    QVERIFY(solver->isRunning() || doc->undoStack()->count() == steps + 1);
    QTRY_VERIFY_WITH_TIMEOUT(!solver->isRunning(), 60000);
    QTRY_COMPARE(doc->undoStack()->count(), steps + 1);
    QVERIFY(doc->nets()[netIndex].net != before);
    QVERIFY(solver->plottedPoints() > 0);
    // A hop that was kept took steps, and every one of them is marked on the
    // plot (its constraints are soft on purpose); none of ADMM's is.
    if (solver->lastMessage().contains("basin hop")) QVERIFY(solver->plottedHopPoints() > 0);
    QVERIFY(solver->plottedHopPoints() < solver->plottedPoints());
    QVERIFY(solver->plotGoesForward());  // the Newton steps count on, and the kept result comes last
    QVERIFY2(solver->lastMessage().contains("Optimized"), qPrintable(solver->lastMessage()));
    QVERIFY(solver->lastMessage().contains("self-intersection"));
    QVERIFY2(solver->lastMessage().contains("unbalanced force"), qPrintable(solver->lastMessage()));  // how stationary
    QCOMPARE(solver->lastSelfIntersections(), 0);  // a cap does not fold
    // Where the residual is largest is marked in 3D when the text names it.
    QCOMPARE(solver->lastUnbalancedMarks() > 0, solver->lastMessage().contains("largest at net vertex"));
    QCOMPARE(w_->scene()->stopMarkerCount(), solver->lastUnbalancedMarks());
    QVERIFY(computeNetMetrics(doc->nets()[netIndex].net, kPi / 4).maxEdgeError < 0.01);
    doc->undoStack()->undo();
    QVERIFY(doc->nets()[netIndex].net == before);
  }

  // Feasible or told, in the workbench: a run stopped far outside the
  // tolerances (one iteration from a shaken net, no polish) is kept as one
  // undo step but marked INFEASIBLE in the Optimizer dock and in History.
  void anInfeasibleResultIsMarkedInTheDockAndInHistory() {
    Document* doc = w_->document();
    QVERIFY2(!doc->nets().empty(), "runs after optimizerRunsInTheBackgroundAndIsOneUndoStep, which makes a net");
    const int netIndex = static_cast<int>(doc->nets().size()) - 1;
    ChebyshevNet noisy = doc->nets()[netIndex].net;
    for (int v = 0; v < noisy.vertexCount(); ++v) noisy.setPosition(v, noisy.position(v) + Vec3(0.8 * std::sin(v), 0.8 * std::cos(v), 0.5));
    doc->push(new ReplaceNetCommand(doc, netIndex, noisy, "perturb"));
    SolverPanel* solver = w_->solverPanel();
    auto* polish = solver->findChild<QCheckBox*>("optimizePolish");
    QVERIFY(polish && polish->isChecked());
    polish->setChecked(false);
    solver->setIterations(1);
    const int steps = doc->undoStack()->index();
    solver->run();
    QTRY_VERIFY_WITH_TIMEOUT(!solver->isRunning(), 60000);
    QTRY_COMPARE(doc->undoStack()->index(), steps + 1);
    QVERIFY2(solver->lastMessage().startsWith("INFEASIBLE (max edge error"), qPrintable(solver->lastMessage()));
    QVERIFY2(doc->undoStack()->text(doc->undoStack()->index() - 1).contains("INFEASIBLE"),
             qPrintable(doc->undoStack()->text(doc->undoStack()->index() - 1)));
    doc->undoStack()->undo();
    doc->undoStack()->undo();
    polish->setChecked(true);
  }

  // Switching backends keeps what both understand and says what the new one
  // cannot honour; a Ceres run is one undo step like an ADMM run.
  void switchingBackendsKeepsSharedParametersAndSaysWhatIsIgnored() {
    SolverPanel* solver = w_->solverPanel();
    QVERIFY2(solver->setBackend("ceres"), "the Ceres plugin is not registered in the workbench");
    QVERIFY(solver->setBackend("admm"));
    solver->setBackendOption("anderson", 0);
    solver->setIterations(123);
    QVERIFY(solver->setBackend("ceres"));
    QVERIFY2(solver->backendNote().contains("Anderson acceleration"), qPrintable(solver->backendNote()));
    QVERIFY(solver->findChild<QWidget*>("option_initialPenalty"));
    QVERIFY(!solver->findChild<QWidget*>("option_anderson"));
    QVERIFY(solver->setBackend("admm"));
    QCOMPARE(solver->backendOption("anderson"), 0.0);  // kept across the switch
    solver->setBackendOption("anderson", 1);

    Document* doc = w_->document();
    QVERIFY2(!doc->nets().empty(), "runs after optimizerRunsInTheBackgroundAndIsOneUndoStep, which makes a net");
    const int steps = doc->undoStack()->index();
    QVERIFY(solver->setBackend("ceres"));
    solver->setIterations(100);
    solver->run();
    QTRY_VERIFY_WITH_TIMEOUT(!solver->isRunning(), 60000);
    // finished() arrives through the event loop after the worker ends.
    QTRY_VERIFY2_WITH_TIMEOUT(solver->lastMessage().contains("Optimized with ceres"), qPrintable(solver->lastMessage()), 10000);
    QCOMPARE(doc->undoStack()->index(), steps + 1);
    doc->undoStack()->undo();
    QVERIFY(solver->setBackend("admm"));
  }

  // The comparison runs in the background, fills the table, exports the
  // report, and keeping a result is one undoable step.
  void compareBackendsPanelRunsKeepsAndExports() {
    Document* doc = w_->document();
    QVERIFY2(!doc->nets().empty(), "runs after optimizerRunsInTheBackgroundAndIsOneUndoStep, which makes a net");
    ComparePanel* cmp = w_->comparePanel();
    cmp->setBackends({"admm", "ceres"});
    cmp->setIterations(150);
    cmp->run();
    QTRY_VERIFY_WITH_TIMEOUT(!cmp->isRunning(), 60000);
    QTRY_VERIFY2_WITH_TIMEOUT(cmp->comparison(), qPrintable(cmp->lastMessage()), 10000);
    QCOMPARE(cmp->table()->rowCount(), 2);
    QCOMPARE(cmp->table()->item(1, 0)->text(), QString("ceres"));
    // The last column: each result's KKT residual, the same measure for both.
    const int last = cmp->table()->columnCount() - 1;
    QCOMPARE(cmp->table()->horizontalHeaderItem(last)->text(), QString("unbalanced %"));
    QCOMPARE(cmp->table()->item(0, last)->text(),
             QString::number(100 * cmp->comparison()->runs[0].stationarity.relative(), 'g', 3));
    const int steps = doc->undoStack()->index();
    const int net = cmp->comparison()->net;
    QVERIFY(cmp->keep("ceres"));
    QCOMPARE(doc->undoStack()->index(), steps + 1);
    QVERIFY(doc->nets()[net].net == cmp->comparison()->runs[1].net);
    doc->undoStack()->undo();
    QTemporaryDir dir;
    cmp->setFolderChooser([&] { return dir.path(); });
    QVERIFY2(cmp->exportReport(), qPrintable(cmp->lastMessage()));
    QVERIFY(QFile::exists(dir.filePath("comparison.json")));
    QVERIFY(!QImage(dir.filePath("convergence_by_time.png")).isNull());
    // A net edited after the comparison is not overwritten by a stale result.
    ChebyshevNet moved = doc->nets()[net].net;
    moved.setPosition(0, moved.position(0) + Vec3(1, 0, 0));
    doc->push(new ReplaceNetCommand(doc, net, moved, "move a vertex"));
    QVERIFY(!cmp->keep("admm"));
    doc->undoStack()->undo();
  }

  // Stopping a comparison is not an error: the backend that finished keeps
  // its row (and can be kept), the stopped one is marked, no dialog.
  void aStoppedComparisonKeepsWhatFinished() {
    ComparePanel* cmp = w_->comparePanel();
    cmp->setBackends({"admm", "ceres"});
    cmp->setIterations(100000);
    const int errorsBefore = errors_.size();
    cmp->run();
    auto* status = cmp->findChild<QLabel*>("compareStatus");
    QVERIFY(status);
    QTRY_VERIFY_WITH_TIMEOUT(status->text().startsWith("ceres:"), 60000);  // ADMM is done, Ceres runs
    cmp->stop();
    QTRY_VERIFY_WITH_TIMEOUT(!cmp->isRunning(), 60000);
    // Under load the job's end reaches the panel a moment after the job stops.
    QTRY_VERIFY2_WITH_TIMEOUT(cmp->comparison() && cmp->comparison()->cancelled, qPrintable(cmp->lastMessage()), 20000);
    QCOMPARE(cmp->table()->rowCount(), 2);
    QCOMPARE(cmp->table()->item(0, 0)->text(), QString("admm"));
    QCOMPARE(cmp->table()->item(1, 0)->text(), QString("ceres (stopped)"));
    QVERIFY(cmp->lastMessage().startsWith("Stopped during ceres"));
    QCOMPARE(errors_.size(), errorsBefore);
  }

  // The realizability dock recomputes in the background after edits: budget,
  // Hazzidakis check of the whole net, histograms of every vertex, and the
  // curvature colour map on the guide.
  void realizabilityDockFollowsTheDesign() {
    Document* doc = w_->document();
    QVERIFY2(!doc->nets().empty(), "runs after the optimizer test, which makes a net");
    AnalysisPanel* a = w_->analysisPanel();
    a->wholeNet();
    QTRY_VERIFY_WITH_TIMEOUT(!a->isBusy() && a->result(), 20000);
    const AnalysisResult* r = a->result();
    QVERIFY(r->distributions.has_value());
    const int live = r->table1->vertices;
    QCOMPARE(a->histogramCount(0), live);
    QCOMPARE(a->histogramCount(1), live);
    // A new rectangle alone does not measure the full net again.
    const int reused = a->reusedNetAnalyses();
    const ParamRect full = a->rectangle();
    a->setRectangle({full.i0, full.j0, full.i0 + std::max(1, full.width() / 2), full.j1});
    QTRY_VERIFY_WITH_TIMEOUT(!a->isBusy() && a->result() && a->result()->hazzidakis &&
                                 a->result()->hazzidakis->rect.i1 == full.i0 + std::max(1, full.width() / 2),
                             20000);
    QCOMPARE(a->reusedNetAnalyses(), reused + 1);
    a->setRectangle(full);
    QTRY_VERIFY_WITH_TIMEOUT(!a->isBusy() && a->result()->hazzidakis && a->result()->hazzidakis->rect.i1 == full.i1, 20000);
    // A narrow dock stacks the histograms, each the dock's width; a wide one
    // puts them side by side. Neither is narrower than kChartWidth then.
    auto* shear = a->findChild<QWidget*>("shearChart");
    auto* deviation = a->findChild<QWidget*>("deviationChart");
    QVERIFY(shear && deviation);
    // Floated, so its size is the test's to set.
    auto* dock = w_->findChild<QDockWidget*>("dockAnalysis");
    dock->show();
    dock->setFloating(true);
    for (const int width : {2 * AnalysisPanel::kChartWidth - 100, 3 * AnalysisPanel::kChartWidth}) {
      dock->resize(width, 1200);
      QTRY_COMPARE(a->chartsStacked(), a->width() < 2 * AnalysisPanel::kChartWidth + 40);
      QTRY_VERIFY2(a->chartsStacked() ? deviation->geometry().top() >= shear->geometry().bottom()
                                      : deviation->geometry().left() >= shear->geometry().right(),
                   qPrintable(QString("panel %1 px wide").arg(a->width())));
      QVERIFY2(shear->width() >= std::min(AnalysisPanel::kChartWidth, a->width() - 40), qPrintable(QString::number(shear->width())));
    }
    QVERIFY2(!a->chartsStacked(), qPrintable(QString("panel %1 px in a dock of %2").arg(a->width()).arg(dock->width())));  // the wide dock
    dock->setFloating(false);
    // The optimized net is Chebyshev to the tolerance only: the identity holds
    // up to its cells' opposite-angle gaps.
    if (r->hazzidakis) {
      const HazzidakisCheck& h = *r->hazzidakis;
      QVERIFY(std::abs(h.identityResidual) <= 8.0 * h.rect.width() * h.rect.height() * h.maxOppositeAngleGap + 1e-9);
    }
    auto* verdict = a->findChild<QLabel*>("hazzidakisVerdict");
    QVERIFY(verdict && !verdict->text().isEmpty());
    // The areas read as numbers in the guide's unit squared, every
    // placeholder filled ("%3²" had been read as a 32nd one and left as is).
    auto* table = a->findChild<QTableWidget*>("hazzidakisTable");
    QVERIFY(table && table->rowCount() > 0);
    int areas = 0;
    for (int k = 0; k < table->rowCount(); ++k) {
      const QString value = table->item(k, 1)->text();
      QVERIFY2(!value.contains('%'), qPrintable(value));
      if (value.contains("area")) {
        ++areas;
        QVERIFY2(value.endsWith(QString::fromStdString(doc->guide()->unit()) + "²"), qPrintable(value));
      }
    }
    QCOMPARE(areas, 2);
    auto* bar = a->findChild<QProgressBar*>("budgetBar");
    QVERIFY(bar && bar->value() >= 0 && bar->value() <= 100);
    // Self-intersections are an analysis result: counted in the dock, marked in 3D on request.
    QVERIFY(r->selfIntersections.has_value());
    auto* crossings = a->findChild<QLabel*>("selfIntersections");
    QVERIFY(crossings && crossings->text().contains(QString("%1 crossing cell pairs").arg(r->selfIntersections->pairs.size())));
    auto* mark = a->findChild<QPushButton*>("markSelfIntersections");
    QVERIFY(mark);
    QCOMPARE(mark->isEnabled(), !r->selfIntersections->pairs.empty());
    if (mark->isEnabled()) {
      mark->click();
      QCOMPARE(w_->scene()->stopMarkerCount(), static_cast<int>(r->selfIntersections->pairs.size()));
    }
    // And how near an optimum the net is, with its least balanced vertices
    // marked in blue on request.
    auto* optimality = a->findChild<QLabel*>("optimality");
    QVERIFY(optimality && r->stationarity);
    QVERIFY2(optimality->text().startsWith("Optimality: unbalanced force"), qPrintable(optimality->text()));
    auto* markUnbalanced = a->findChild<QPushButton*>("markUnbalanced");
    QVERIFY(markUnbalanced);
    QCOMPARE(markUnbalanced->isEnabled(), r->stationarity->relative() > 1e-3);
    if (markUnbalanced->isEnabled()) {
      markUnbalanced->click();
      QCOMPARE(w_->scene()->stopMarkerCount(), static_cast<int>(r->stationarity->mostUnbalanced.size()));
    }
    // A rubber band in the parameter-domain view selects whole cells.
    ParamDomainView* domain = w_->findChild<ParamDomainView*>("paramDomainView");
    QVERIFY(domain);
    w_->findChild<QDockWidget*>("dockAnalysis")->show();
    w_->findChild<QDockWidget*>("dockAnalysis")->raise();
    QTRY_VERIFY(domain->isVisible() && domain->width() > 50);
    const ParamRect whole = a->rectangle();
    const ParamRect want{whole.i0 + 1, whole.j0 + 1, whole.i0 + 4, whole.j0 + 3};
    QTest::mousePress(domain, Qt::LeftButton, {}, domain->cellCentre(want.i0, want.j0).toPoint());
    QTest::mouseMove(domain, domain->cellCentre(want.i1 - 1, want.j1 - 1).toPoint());
    QTest::mouseRelease(domain, Qt::LeftButton, {}, domain->cellCentre(want.i1 - 1, want.j1 - 1).toPoint());
    const ParamRect got = a->rectangle();
    QVERIFY2(got.i0 == want.i0 && got.j0 == want.j0 && got.i1 == want.i1 && got.j1 == want.j1,
             qPrintable(QString("%1 %2 %3 %4").arg(got.i0).arg(got.j0).arg(got.i1).arg(got.j1)));
    // … and the same cells become the tools' selection, shown in 3D too.
    QVERIFY(w_->selectionModel()->selection() == NetSelection::rectangle(want.i0, want.j0, want.i1, want.j1));
    int liveInside = 0;
    const ChebyshevNet& shown = doc->nets()[a->netIndex()].net;
    for (const NetCell& c : shown.cells())
      liveInside += c.live && c.i >= want.i0 && c.i < want.i1 && c.j >= want.j0 && c.j < want.j1;
    QCOMPARE(w_->scene()->selectedCellCount(), liveInside);
    QVERIFY(!domain->grab().isNull());
    a->wholeNet();
    QTRY_VERIFY_WITH_TIMEOUT(!a->isBusy(), 20000);
    // The parameter-domain dock draws the rectangle the check judges, whoever set it.
    QVERIFY(domain->selection().has_value());
    QVERIFY(domain->selection()->i0 == a->rectangle().i0 && domain->selection()->j1 == a->rectangle().j1);
    a->setCurvatureColouring(true);
    QTRY_VERIFY(w_->scene()->guideColoured());
    a->setCurvatureColouring(false);
    QVERIFY(!w_->scene()->guideColoured());
    // An edit reaches the dock without a button press.
    const double deviationBefore = r->distributions->deviationHistogram.max;
    const ChebyshevNet before = doc->nets()[0].net;
    ChebyshevNet moved = before;
    for (int v = 0; v < moved.vertexCount(); ++v) moved.setPosition(v, moved.position(v) * 1.01);
    doc->push(new ReplaceNetCommand(doc, 0, moved, "scale"));
    QTRY_VERIFY_WITH_TIMEOUT(!a->isBusy() && a->result() && a->result()->table1 &&
                                 std::abs(a->result()->distributions->deviationHistogram.max - deviationBefore) > 0,
                             20000);
    doc->undoStack()->undo();
    QTRY_VERIFY_WITH_TIMEOUT(!a->isBusy(), 20000);
    // File › Export › Realizability report writes the same files the CLI does.
    QTemporaryDir dir;
    w_->setFileChooser([&](MainWindow::FileDialog) { return dir.path(); });
    w_->action("actionExportReport")->trigger();
    QTRY_VERIFY(!w_->exportRunning());  // the pictures are drawn off the UI thread
    QTRY_VERIFY(QFile::exists(dir.filePath("report.html")));
    QVERIFY(QFile::exists(dir.filePath("report.pdf")));
    QVERIFY(!QImage(dir.filePath("shear_histogram.png")).isNull());
  }

  // Net › Reflect / Cut / Subdivide act on the Realizability dock's net and
  // selection, one undo step each.
  void phaseTwoToolsAreOneUndoStepEach() {
    Document* doc = w_->document();
    QVERIFY(!doc->nets().empty());
    AnalysisPanel* a = w_->analysisPanel();
    const int net = a->netIndex();
    QVERIFY(net >= 0);
    const ChebyshevNet before = doc->nets()[net].net;
    const int steps = doc->undoStack()->index();
    w_->action("actionReflectRelaxed")->trigger();  // no empty slot selected: the whole boundary ring
    QVERIFY(doc->nets()[net].net.liveCellCount() > before.liveCellCount());
    QCOMPARE(doc->undoStack()->index(), steps + 1);
    QVERIFY2(w_->statusBar()->currentMessage().contains("Reflection (relaxed)"), qPrintable(w_->statusBar()->currentMessage()));
    // Select one live cell and cut it: exactly one cell fewer.
    const NetCell& target = before.cell(0);
    QVERIFY(target.live);
    w_->selectionModel()->setSelection(NetSelection::rectangle(target.i, target.j, target.i + 1, target.j + 1));
    const int live = doc->nets()[net].net.liveCellCount();
    w_->action("actionCutCells")->trigger();
    QCOMPARE(doc->nets()[net].net.liveCellCount(), live - 1);
    w_->action("actionSubdivide")->trigger();
    QCOMPARE(doc->nets()[net].net.edgeLength(), before.edgeLength() / 2);
    while (doc->undoStack()->index() > steps) doc->undoStack()->undo();
    QVERIFY(doc->nets()[net].net == before);
    // File › Export › Flattened net writes the cutting pattern.
    QTemporaryDir dir;
    w_->setFileChooser([&](MainWindow::FileDialog) { return dir.filePath("pattern.svg"); });
    w_->action("actionExportPattern")->trigger();
    QTRY_VERIFY(!w_->exportRunning());  // written off the UI thread
    QVERIFY(QFileInfo(dir.filePath("pattern.svg")).size() > 1000);
    w_->setFileChooser([&](MainWindow::FileDialog) { return dir.filePath("shaded.pdf"); });
    w_->action("actionExportPatternShear")->trigger();
    QTRY_VERIFY(!w_->exportRunning());
    QVERIFY(QFileInfo(dir.filePath("shaded.pdf")).size() > 1000);
    // Each export through its own dialog kind; returns what it wrote.
    auto exportThrough = [&](MainWindow::FileDialog want, const QString& name, const char* action, const QString& written) {
      w_->setFileChooser([&](MainWindow::FileDialog kind) { return kind == want ? dir.filePath(name) : QString(); });
      w_->action(action)->trigger();
      [&] { QTRY_VERIFY(!w_->exportRunning()); }();
      QFile f(dir.filePath(written));
      return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
    };
    // … and the DXF for the cutting table: its header says the guide's unit.
    const QString text = exportThrough(MainWindow::FileDialog::ExportDxf, "cut", "actionExportPatternDxf", "cut.dxf");
    QVERIFY(text.contains(QRegularExpression("\\$INSUNITS\\s+70\\s+4\\s")));  // the cap is in mm
    QVERIFY(text.contains("LIVE_CELLS"));
    // … and the net for FE: an Abaqus include with one S4 element per live cell.
    const QString deck = exportThrough(MainWindow::FileDialog::ExportFe, "fe.inp", "actionExportFe", "fe.inp");
    // … and the roll layout: a roll narrower than the sheet makes several;
    // one narrower than a cell is an error shown to the user.
    const double ell = doc->nets()[net].net.edgeLength();
    w_->setNumberQuestion([&](const QString&, double) { return std::optional<double>(6.5 * ell); });
    QVERIFY(exportThrough(MainWindow::FileDialog::ExportRollLayout, "roll.svg", "actionExportRollLayout", "roll.svg").contains("<svg"));
    QVERIFY(exportThrough(MainWindow::FileDialog::ExportRollLayout, "least.svg", "actionExportRollLayoutSave", "least.svg").contains("<svg"));
    errors_.clear();
    w_->setNumberQuestion([&](const QString&, double) { return std::optional<double>(0.5 * ell); });
    exportThrough(MainWindow::FileDialog::ExportRollLayout, "thin.svg", "actionExportRollLayoutBias", "thin.svg");
    QTRY_COMPARE(errors_.size(), 1);  // reported when the job's end reaches the UI thread
    QVERIFY2(errors_[0].contains("narrower than one cell"), qPrintable(errors_[0]));
    QCOMPARE(deck.count(QRegularExpression("^\\*\\* WIRE \\d", QRegularExpression::MultilineOption)), doc->nets()[net].net.liveCellCount());
  }

  // Picking in the 3D view (Select mode) and clicking in the parameter
  // domain edit one selection; both views show it.
  void selectionIsPickedIn3DAndSharedWithTheParameterDomain() {
    Document* doc = w_->document();
    AnalysisPanel* a = w_->analysisPanel();
    const int net = a->netIndex();
    QVERIFY(net >= 0);
    NetSelectionModel* sel = w_->selectionModel();
    QCOMPARE(sel->net(), net);
    sel->clear();
    w_->action("actionResetCamera")->trigger();
    w_->action("actionSelectMode")->setChecked(true);
    QCOMPARE(w_->view()->toolMode(), VtkView::ToolMode::Select);
    QTest::qWait(100);
    // The live cell nearest the view's centre, clicked at its centroid.
    const ChebyshevNet& n = doc->nets()[net].net;
    VtkView* v = w_->view();
    const QPointF mid(v->width() / 2.0, v->height() / 2.0);
    int best = -1;
    double bestD = 1e300;
    QPointF at;
    for (int c = 0; c < n.cellCount(); ++c) {
      if (!n.cell(c).live) continue;
      Vec3 centre = Vec3::Zero();
      for (int k : n.cell(c).v) centre += 0.25 * n.position(k);
      const QPointF p = v->project(centre.data());
      if (QLineF(p, mid).length() < bestD) bestD = QLineF(p, mid).length(), best = c, at = p;
    }
    QVERIFY(best >= 0 && bestD < 60);
    QTest::mouseClick(v, Qt::LeftButton, {}, at.toPoint());
    const std::array<int, 2> ij = n.canonicalParams(n.cell(best).i, n.cell(best).j);
    const std::set<std::array<int, 2>> justThat{ij};
    const std::set<int> thatCell{best};
    QVERIFY2(sel->selection().cellIds == thatCell && sel->selection().cells.empty(),
             qPrintable(QString("picked %1 cell(s)").arg(sel->selection().cellIds.size())));
    QCOMPARE(w_->scene()->selectedCellCount(), 1);
    // Grow it into a region and back.
    w_->action("actionGrowSelection")->trigger();
    QVERIFY(w_->scene()->selectedCellCount() > 1);
    // The selection is seen over the guide it lies on (the net is on a
    // convex cap here: its cells are chords, inside the surface): the
    // selection's pale yellow is in the frame, and goes with it (the shear
    // bar's yellow stays); and the guide hides none of it (without the
    // selection's depth lift it hid half: 733 pixels against 1505).
    auto yellow = [](const QImage& f) {
      int count = 0;
      for (int y = 0; y < f.height(); y += 2)
        for (int x = 0; x < f.width(); x += 2) {
          const QColor c = f.pixelColor(x, y);
          count += c.red() > 200 && c.green() > 180 && c.blue() < 160 && c.red() - c.blue() > 60;
        }
      return count;
    };
    QTest::qWait(100);
    const int withSelection = yellow(v->snapshot());
    doc->setLayerVisible(LayerKind::Guide, 0, false);
    QTest::qWait(100);
    const int withoutGuide = yellow(v->snapshot());
    doc->setLayerVisible(LayerKind::Guide, 0, true);
    QVERIFY2(withSelection >= 0.9 * withoutGuide,
             qPrintable(QString("%1 yellow pixels over the guide, %2 with the guide hidden").arg(withSelection).arg(withoutGuide)));
    QVERIFY(sel->selection() == (NetSelection{{}, thatCell, {}}).grown(n));
    sel->clear();
    QTest::qWait(100);
    const int without = yellow(v->snapshot());
    QVERIFY2(withSelection - without > 30, qPrintable(QString("%1 yellow pixels with the selection, %2 without").arg(withSelection).arg(without)));
    NetSelection back;
    back.cellIds = thatCell;
    sel->setSelection(back);
    // The parameter domain draws it: the pixel at the cell changes when it is deselected.
    ParamDomainView* domain = w_->findChild<ParamDomainView*>("paramDomainView");
    QVERIFY(domain);
    w_->findChild<QDockWidget*>("dockAnalysis")->raise();
    QTRY_VERIFY(domain->isVisible());
    const QPoint cellPixel = domain->cellCentre(ij[0], ij[1]).toPoint();
    const QRgb selected = domain->grab().toImage().pixel(cellPixel);
    QTest::mouseClick(v, Qt::LeftButton, Qt::ControlModifier, at.toPoint());  // Ctrl toggles it off
    QVERIFY(sel->selection().empty());
    QVERIFY(domain->grab().toImage().pixel(cellPixel) != selected);
    // Ctrl+click in the parameter domain adds a cell; Shift+click picks a boundary edge there.
    QTest::mouseClick(domain, Qt::LeftButton, Qt::ControlModifier, cellPixel);
    QVERIFY(sel->selection().cells == justThat);
    const BoundaryRun run = boundaryRuns(n).front();
    const auto e0 = run.params(run.from, run.line), e1 = run.params(run.from + 1, run.line);
    const QPointF onEdge = 0.5 * (domain->paramPoint(e0[0], e0[1]) + domain->paramPoint(e1[0], e1[1]));
    QTest::mouseClick(domain, Qt::LeftButton, Qt::ShiftModifier, onEdge.toPoint());
    QVERIFY(sel->selection().edge.has_value());
    const auto picked = boundaryRunAt(n, sel->selection().edge->direction, sel->selection().edge->i, sel->selection().edge->j);
    QVERIFY(picked && *picked == run);
    QCOMPARE(w_->scene()->selectedRunEdges(), run.edgeCount());
    QCOMPARE(w_->toolsPanel()->runBox()->currentText(), QString::fromStdString(run.describe()));
    w_->action("actionSelectMode")->setChecked(false);
    QCOMPARE(w_->view()->toolMode(), VtkView::ToolMode::Navigate);
    w_->action("actionClearSelection")->trigger();
    QVERIFY(sel->selection().empty());
  }

  // A cylinder's parameter domain is drawn cut open; the edges on either
  // side of the cut are the same wires, and the view marks both (the
  // pattern and the DXF do too), and nothing of the kind on a disk.
  void theParameterDomainMarksWhereACylinderClosesOnItself() {
    Document* doc = w_->document();
    doc->push(new AddNetCommand(doc, NetLayer{"tube", test::squareCylinder(12, 5, 10.0), true}));
    const int net = static_cast<int>(doc->nets().size()) - 1;
    auto* choice = w_->analysisPanel()->findChild<QComboBox*>();
    QVERIFY(choice);
    choice->setCurrentIndex(net);
    ParamDomainView* domain = w_->findChild<ParamDomainView*>("paramDomainView");
    QVERIFY(domain);
    w_->findChild<QDockWidget*>("dockAnalysis")->raise();
    QTRY_VERIFY(domain->isVisible());
    QCOMPARE(domain->net(), net);
    auto magenta = [&](double i, double j) {
      return QColor(domain->grab().toImage().pixel(domain->paramPoint(i, j).toPoint())) == kClosingSeamColour;
    };
    // Cell 11's +i neighbour is cell 0, a period away: the seam at i = 12 and i = 0, every row.
    for (double j : {0.5, 2.5, 4.5}) {
      QVERIFY2(magenta(12, j), qPrintable(QString("i = 12, j = %1").arg(j)));
      QVERIFY2(magenta(0, j), qPrintable(QString("i = 0, j = %1").arg(j)));
    }
    QVERIFY(!magenta(6, 2.5));  // an inner wire line
    // A block selected up to the seam does not hide it.
    domain->setSelection(ParamRect{0, 0, 6, 5});
    QVERIFY(magenta(0, 2.5));
    domain->setSelection(std::nullopt);
    // Cut the column beside the seam: it no longer closes there.
    doc->undoStack()->undo();
    ChebyshevNet cut = test::squareCylinder(12, 5, 10.0);
    for (int c = 0; c < cut.cellCount(); ++c)
      if (cut.cell(c).i == 11) cut.setCellLive(c, false);
    doc->push(new AddNetCommand(doc, NetLayer{"tube, cut", cut, true}));
    choice->setCurrentIndex(static_cast<int>(doc->nets().size()) - 1);
    QVERIFY(!magenta(0, 2.5) && !magenta(11, 2.5));
    doc->undoStack()->undo();
  }

  // §4.2.1 translational surface tool from the Design tools dock: one undo
  // step; §4.2.3 overlaps are highlighted in 3D.
  void translationalSurfaceToolAndOverlapHighlight() {
    Document* doc = w_->document();
    const int steps = doc->undoStack()->index();
    // A flat 4 × 3 net above the cap and a profile leaving its top edge.
    doc->push(new AddNetCommand(doc, NetLayer{"flat", makePlanarRhombicNet(4, 3, 10.0, kPi / 2), true}));
    GuideCurve profile;
    profile.points = {Vec3(0, 30, 0), Vec3(0, 60, 20)};
    doc->push(new AddCurveCommand(doc, CurveLayer{"profile", profile, true}));
    const int net = static_cast<int>(doc->nets().size()) - 1;
    auto* choice = w_->analysisPanel()->findChild<QComboBox*>();
    QVERIFY(choice);
    choice->setCurrentIndex(net);
    QCOMPARE(w_->selectionModel()->net(), net);
    NetSelection s;
    s.edge = ParamEdge{WireDirection::AlongI, 1, 3};
    w_->selectionModel()->setSelection(s);
    ToolsPanel* tools = w_->toolsPanel();
    QVERIFY(tools->chosenRun() && tools->chosenRun()->line == 3 && tools->chosenRun()->edgeCount() == 4);
    QCOMPARE(tools->profileBox()->currentText(), QStringLiteral("profile"));
    tools->rowsBox()->setValue(2);
    const ChebyshevNet before = doc->nets()[net].net;
    w_->action("actionTranslateStrict")->trigger();
    QVERIFY2(w_->statusBar()->currentMessage().contains("Translational surface (strict): 8 cell(s)"),
             qPrintable(w_->statusBar()->currentMessage()));
    QCOMPARE(doc->nets()[net].net.liveCellCount(), before.liveCellCount() + 8);
    doc->undoStack()->undo();
    QVERIFY(doc->nets()[net].net == before);
    // The strict tool is told where it refused: a profile leaning 60° off the
    // run's normal breaks γmax = 45° in every column, each marked in 3D.
    GuideCurve leaning;
    leaning.points = {Vec3(0, 30, 0), Vec3(0, 30, 0) + 20 * Vec3(std::sin(kPi / 3), std::cos(kPi / 3), 0)};
    doc->push(new AddCurveCommand(doc, CurveLayer{"leaning", leaning, true}));
    tools->profileBox()->setCurrentIndex(tools->profileBox()->count() - 1);
    w_->action("actionTranslateStrict")->trigger();
    QVERIFY2(w_->statusBar()->currentMessage().contains("0 cell(s)") && w_->statusBar()->currentMessage().contains("4 column(s) stopped"),
             qPrintable(w_->statusBar()->currentMessage()));
    QCOMPARE(w_->scene()->stopMarkerCount(), 4);
    QVERIFY(doc->nets()[net].net == before);
    // Two cells on the same (i, j): both drawn as an overlap in the 3D view.
    ChebyshevNet overlapping = before;
    const int a0 = overlapping.addVertex(Vec3(0, 0, 5), 0, 0), a1 = overlapping.addVertex(Vec3(10, 0, 5), 1, 0),
              a2 = overlapping.addVertex(Vec3(10, 10, 5), 1, 1), a3 = overlapping.addVertex(Vec3(0, 10, 5), 0, 1);
    overlapping.addCell({a0, a1, a2, a3}, 0, 0);
    QCOMPARE(w_->scene()->overlapCellCount(net), 0);
    doc->push(new ReplaceNetCommand(doc, net, overlapping, "overlap"));
    QCOMPARE(w_->scene()->overlapCellCount(net), 2);
    // Resolved by cutting one side: the newer cell (by index), not both at (0, 0).
    const int upper = overlapping.cellCount() - 1;
    w_->action("actionSelectNewerOverlaps")->trigger();
    QVERIFY(w_->selectionModel()->selection().cellIds == std::set<int>{upper});
    QCOMPARE(w_->scene()->selectedCellCount(), 1);
    w_->action("actionCutCells")->trigger();
    QVERIFY(!doc->nets()[net].net.cell(upper).live);
    QVERIFY(doc->nets()[net].net.cell(0).live);  // the older side at (0, 0) stays
    QCOMPARE(w_->scene()->overlapCellCount(net), 0);
    QVERIFY(w_->selectionModel()->selection().cellIds == std::set<int>{upper});
    doc->undoStack()->undo();  // the cut
    QCOMPARE(w_->scene()->overlapCellCount(net), 2);
    doc->undoStack()->undo();  // the overlap: cell `upper` is gone, and so is its pick
    QVERIFY(w_->selectionModel()->selection().cellIds.empty());
    while (doc->undoStack()->index() > steps) doc->undoStack()->undo();
    choice->setCurrentIndex(0);
  }

  // §4.2.4 the brush: a press-drag-release on the guide is one undo step,
  // and the guide shows W while painting.
  void paintingWeightsIsOneUndoStepPerStroke() {
    Document* doc = w_->document();
    w_->action("actionResetCamera")->trigger();
    QTest::qWait(100);
    const std::vector<double> before = doc->weights().values(doc->guide()->vertexCount());
    const int steps = doc->undoStack()->index();
    w_->action("actionPaintWeights")->setChecked(true);
    QVERIFY(w_->scene()->weightsShown());
    QCOMPARE(w_->view()->toolMode(), VtkView::ToolMode::Paint);
    VtkView* v = w_->view();
    const QPoint c(v->width() / 2, v->height() / 2);
    QTest::mousePress(v, Qt::LeftButton, {}, c);
    for (int k = 1; k <= 5; ++k) {
      QMouseEvent move(QEvent::MouseMove, QPointF(c + QPoint(8 * k, 0)), v->mapToGlobal(QPointF(c + QPoint(8 * k, 0))),
                       Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(v, &move);
    }
    QTest::mouseRelease(v, Qt::LeftButton, {}, c + QPoint(40, 0));
    QCOMPARE(doc->undoStack()->index(), steps + 1);
    QVERIFY(doc->weights().isPainted());
    QVERIFY(doc->weights().values(doc->guide()->vertexCount()) != before);
    doc->undoStack()->undo();
    QVERIFY(doc->weights().values(doc->guide()->vertexCount()) == before);
    w_->action("actionPaintWeights")->setChecked(false);
    QVERIFY(!w_->scene()->weightsShown());
    QCOMPARE(v->toolMode(), VtkView::ToolMode::Navigate);
    // The relaxed tools' allowance is a design setting, edited like the others.
    QDoubleSpinBox* relax = w_->findChild<QDoubleSpinBox*>("relaxEditor");
    QVERIFY(relax);
    relax->setValue(20);
    emit relax->editingFinished();
    QCOMPARE(doc->settings().relaxFraction, 0.2);
    doc->undoStack()->undo();
    QCOMPARE(doc->settings().relaxFraction, 0.1);
  }

  void pickingFindsTheGuideUnderTheCursor() {
    w_->action("actionResetCamera")->trigger();
    QTest::qWait(100);
    double p[3];
    VtkView* v = w_->view();
    QVERIFY(v->pickAt(QPointF(v->width() / 2.0, v->height() / 2.0), p));
    const SurfacePoint sp = GuideBvh(*w_->document()->guide()).closestPoint(Vec3(p[0], p[1], p[2]));
    QVERIFY2(sp.distance < 1e-3 * w_->document()->guide()->boundingBox().diagonal(), qPrintable(QString::number(sp.distance)));
    QVERIFY(!v->pickAt(QPointF(2, 2), p));  // the corner shows background only
  }

  void resetLayoutBringsBackClosedDocks() {
    auto* dock = w_->findChild<QDockWidget*>("dockHistory");
    QVERIFY(dock);
    dock->close();
    QVERIFY(!dock->isVisible());
    w_->action("actionResetLayout")->trigger();
    QVERIFY(dock->isVisible());
  }

  void floatingTheViewKeepsRendering() {
    // Re-parenting a QOpenGLWidget destroys its context; the view must recover.
    auto* holder = new QWidget;
    holder->resize(400, 300);
    VtkView* view = w_->view();
    QWidget* oldParent = view->parentWidget();
    view->setParent(holder);
    holder->show();
    QVERIFY(QTest::qWaitForWindowExposed(holder));
    view->resize(400, 300);
    view->show();
    QTest::qWait(100);
    // The guide is drawn again in the new context (how large depends on the
    // camera the earlier tests left, so only "clearly something" is asked).
    QVERIFY(foregroundFraction(view->grabFramebuffer()) > 0.005);
    w_->setCentralWidget(view);
    delete holder;
    Q_UNUSED(oldParent);
    QTest::qWait(100);
    QVERIFY(foregroundFraction(view->grabFramebuffer()) > 0.005);

  }

  // A tool with nothing to act on is off, as in any CAD application; the
  // first net turns the net tools on, and the Cut dialog names what to select.
  void netToolsAreOffUntilThereIsANet() {
    Document* doc = w_->document();
    const DocumentState original = doc->state();
    DocumentState noNets = original;
    noNets.nets.clear();
    doc->push(new AddNetCommand(doc, {"to select on", makePlanarRhombicNet(3, 3, 5.0, 1.3), true}));
    w_->action("actionSelectMode")->setChecked(true);
    doc->reset(noNets);
    QVERIFY(!w_->action("actionSelectMode")->isChecked());  // the select mode ends with its net
    for (const char* name : {"actionSubdivide", "actionCutCells", "actionReflectStrict", "actionTranslateStrict", "actionExportPattern"})
      QVERIFY2(!w_->action(name)->isEnabled(), name);
    QVERIFY(w_->action("actionPaintWeights")->isEnabled());  // the guide is there
    doc->push(new AddNetCommand(doc, {"flat", makePlanarRhombicNet(3, 3, 5.0, 1.3), true}));
    for (const char* name : {"actionSubdivide", "actionCutCells", "actionReflectStrict", "actionTranslateStrict", "actionExportPattern"})
      QVERIFY2(w_->action(name)->isEnabled(), name);
    errors_.clear();
    w_->selectionModel()->clear();
    w_->action("actionCutCells")->trigger();
    QVERIFY2(errors_.size() == 1 && errors_.front().contains("Select the cells to cut"), qPrintable(errors_.join("; ")));
    errors_.clear();
    doc->undoStack()->undo();
    QVERIFY(!w_->action("actionSubdivide")->isEnabled());
    doc->reset(original);  // as the other tests expect it
    w_->action("actionResetCamera")->trigger();
  }

  // One current net: a new net becomes it in every dock, and choosing a net
  // in one dock chooses it in all of them and for the Phase II selection.
  void aNewNetBecomesTheCurrentNetOfEveryDock() {
    Document* doc = w_->document();
    const DocumentState original = doc->state();
    doc->push(new AddNetCommand(doc, {"first", makePlanarRhombicNet(3, 3, 5.0, 1.3), true}));
    doc->push(new AddNetCommand(doc, {"second", makePlanarRhombicNet(4, 4, 5.0, 1.3), true}));
    const int second = static_cast<int>(doc->nets().size()) - 1;
    const auto choices = w_->findChildren<NetChoice*>();
    QVERIFY(choices.size() >= 3);  // Optimizer, Compare, Realizability
    for (NetChoice* c : choices) QCOMPARE(c->currentIndex(), second);
    QCOMPARE(w_->currentNet()->index(), second);
    QCOMPARE(w_->selectionModel()->net(), second);
    choices.front()->setCurrentIndex(second - 1);
    for (NetChoice* c : choices) QCOMPARE(c->currentIndex(), second - 1);
    QCOMPARE(w_->selectionModel()->net(), second - 1);
    doc->undoStack()->undo();  // the second net goes: the current one stays
    QCOMPARE(w_->currentNet()->index(), second - 1);
    doc->reset(original);
    w_->action("actionResetCamera")->trigger();
  }

  // Properties shows the current net's ℓ beside the design's and says when
  // they differ (a net laid out by the CLI at another ℓ); ℓ is shown and
  // kept in significant digits at any scale (a unit-size scan's 0.00046).
  void propertiesShowTheCurrentNetsEdgeLength() {
    Document* doc = w_->document();
    const DocumentState original = doc->state();
    auto* panel = w_->findChild<SettingsPanel*>();
    DesignSettings s = doc->settings();
    s.edgeLength = 0.00046;
    doc->push(new SetSettingsCommand(doc, s));
    QVERIFY(std::abs(panel->edgeLengthEditor()->value() - 0.00046) < 1e-12);
    QVERIFY2(panel->edgeLengthEditor()->text().startsWith("0.00046"), qPrintable(panel->edgeLengthEditor()->text()));
    const int steps = doc->undoStack()->count();
    emit panel->edgeLengthEditor()->editingFinished();  // no change: no command
    QVERIFY(std::abs(doc->settings().edgeLength - 0.00046) < 1e-15);
    QCOMPARE(doc->undoStack()->count(), steps);
    doc->push(new AddNetCommand(doc, {"coarse", makePlanarRhombicNet(3, 3, 0.0025, 1.3), true}));
    QCOMPARE(w_->currentNet()->index(), static_cast<int>(doc->nets().size()) - 1);
    const QString text = panel->netInfo()->text();
    QVERIFY2(text.contains("coarse") && text.contains("0.0025") && text.contains("16 vertices"), qPrintable(text));
    QVERIFY2(text.contains("not the ℓ above"), qPrintable(text));
    s.edgeLength = 0.0025;
    doc->push(new SetSettingsCommand(doc, s));
    QVERIFY2(!panel->netInfo()->text().contains("not the ℓ above"), qPrintable(panel->netInfo()->text()));
    doc->reset(original);
  }

  // Two great circles cross at both poles: Start at picks the crossing the
  // net starts at (its vertex (0, 0)); a malformed point is refused with a
  // message and nothing is integrated.
  void startAtChoosesTheCrossingOfCurvesThatCrossTwice() {
    w_->action("actionNewExample_sphere")->trigger();
    Document* doc = w_->document();
    PhaseOnePanel* panel = w_->phaseOnePanel();
    panel->setCurveKind(CurveRequest::Kind::PlaneSection);
    panel->setPointText("0 0 100");
    for (const char* normal : {"0 1 0", "1 0 0"}) {
      panel->setVectorText(normal);
      panel->addCurve();
      QTRY_VERIFY_WITH_TIMEOUT(!panel->isBusy(), 20000);
    }
    QTRY_COMPARE(doc->curves().size(), size_t(2));
    auto* startAt = panel->findChild<QLineEdit*>("cauchyStartAt");
    QVERIFY(startAt);
    panel->setMethod(IntegrationMethod::Cauchy);
    panel->setCurves(0, 1);
    startAt->setText("5 0");
    panel->integrate();
    QVERIFY2(panel->lastMessage().contains("three numbers"), qPrintable(panel->lastMessage()));
    QCOMPARE(doc->nets().size(), size_t(0));
    startAt->setText("5 0 -100");
    panel->integrate();
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isBusy(), 20000);
    QTRY_COMPARE(doc->nets().size(), size_t(1));
    QVERIFY2(panel->lastMessage().contains("the crossing nearest the point given"), qPrintable(panel->lastMessage()));
    bool atSouthPole = false;
    for (const NetVertex& v : doc->nets()[0].net.vertices())
      if (v.i == 0 && v.j == 0) atSouthPole = v.position.z() < -98;
    QVERIFY(atSouthPole);
    startAt->clear();
  }
};

int main(int argc, char** argv) {
  wm::ui::setupApplicationGraphics();
  QApplication app(argc, argv);
  TestMainWindow t;
  return QTest::qExec(&t, argc, argv);
}
#include "test_main_window.moc"
