#include "ui/app/main_window.h"

#include <QAction>
#include <sstream>
#include <tuple>

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QDesktopServices>
#include <QUrl>
#include <QInputDialog>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QTreeView>
#include <QUndoView>
#include <QVBoxLayout>
#include <QUndoStack>

#include "core/format.h"
#include "design/example_guides.h"
#include "report/analysis_report.h"
#include "report/flattened_net.h"
#include "report/net_picture.h"
#include "ui/panels/analysis_panel.h"
#include "ui/panels/compare_panel.h"
#include "ui/panels/seed_explorer_panel.h"
#include "ui/models/current_net.h"
#include "ui/views/design_scene.h"
#include "ui/models/layer_model.h"
#include "ui/panels/net_choice.h"
#include "ui/views/param_domain_view.h"
#include "ui/panels/phase_one_panel.h"
#include "ui/models/selection_model.h"
#include "ui/panels/settings_panel.h"
#include "ui/panels/solver_panel.h"
#include "ui/panels/tools_panel.h"
#include "ui/views/vtk_view.h"
#include "ui/app/operation_control.h"
#include "ui/models/autosave.h"
#include "fabrication/fe_export.h"
#include "fabrication/pattern_dxf.h"
#include "spatial/guide_cache.h"
#include "spatial/guide_queries.h"
#include "io/net_export.h"
#include "operations/recipe.h"
#include "document/commands.h"

namespace wm::ui {
namespace {
constexpr int kMaxRecentFiles = 8;
// The docks' arrangement; a saved layout of another version is not restored.
constexpr int kLayoutVersion = 3;  // 3: the Seed explorer dock
const char* kMeshFilter = "Meshes (*.obj *.off *.ply *.stl)";
const char* kProjectFilter = "WireMesh projects (*.wmd)";
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("MainWindow");
  setAcceptDrops(true);
  // Most of the screen, never more than it (a 1366 × 768 laptop included).
  const QRect screen = QGuiApplication::primaryScreen() ? QGuiApplication::primaryScreen()->availableGeometry() : QRect(0, 0, 1366, 768);
  resize(std::max(1024, screen.width() * 9 / 10), std::max(700, screen.height() * 9 / 10));

  // Default hooks: real dialogs.
  chooseFile_ = [this](FileDialog kind) {
    switch (kind) {
      case FileDialog::Open:
        // Projects and meshes together first: a user opening a scan should see it.
        return QFileDialog::getOpenFileName(this, tr("Open"), {},
                                            QString("%1;;%2;;%3;;All files (*)").arg(tr("Projects and meshes (*.wmd *.obj *.off *.ply *.stl)"),
                                                                                  kProjectFilter, kMeshFilter));
      case FileDialog::Save: return QFileDialog::getSaveFileName(this, tr("Save project"), doc_.filePath(), kProjectFilter);
      case FileDialog::ImportGuide: return QFileDialog::getOpenFileName(this, tr("Import guide"), {}, kMeshFilter);
      case FileDialog::ExportGuide: return QFileDialog::getSaveFileName(this, tr("Export guide"), {}, kMeshFilter);
      case FileDialog::ExportReport: return QFileDialog::getExistingDirectory(this, tr("Export the realizability report to"));
      case FileDialog::ExportPattern:
        return QFileDialog::getSaveFileName(this, tr("Export the flattened net"), {}, tr("Cutting pattern (*.svg *.pdf)"));
      case FileDialog::Screenshot:
        return QFileDialog::getSaveFileName(this, tr("Save screenshot"), {}, tr("PNG image (*.png)"));
      case FileDialog::Recipe: return QFileDialog::getOpenFileName(this, tr("Run recipe"), {}, tr("Recipes (*.json)"));
      case FileDialog::ExportNet:
        return QFileDialog::getSaveFileName(this, tr("Export the net"), {}, tr("Net (*.obj *.ply *.vtk)"));
      case FileDialog::ExportFe:
        return QFileDialog::getSaveFileName(this, tr("Export the net for FE"), {},
                                            tr("VTK unstructured grid (*.vtu);;VTK poly data with the guide (*.vtp);;Abaqus input (*.inp)"));
      case FileDialog::ExportSeedMap:
        return QFileDialog::getSaveFileName(this, tr("Export the seed map"), {}, tr("PNG image (*.png)"));
      case FileDialog::ExportRollLayout:
        return QFileDialog::getSaveFileName(this, tr("Export the roll layout"), {}, tr("Roll layout (*.svg *.pdf)"));
      case FileDialog::ExportDxf:
        return QFileDialog::getSaveFileName(this, tr("Export the cutting pattern"), {}, tr("DXF drawing (*.dxf)"));
    }
    return QString();
  };
  showError_ = [this](const QString& title, const QString& text) { QMessageBox::critical(this, title, text); };
  askUnit_ = [this](const QString& question, const QString& current) {
    QStringList units;
    for (LengthUnit u : allLengthUnits()) units << QString::fromLatin1(unitSymbol(u));
    bool ok = false;
    const QString u = QInputDialog::getItem(this, tr("Length unit"), question, units, std::max(0, static_cast<int>(units.indexOf(current))), false, &ok);
    return ok ? u : QString();
  };
  askNumber_ = [this](const QString& question, double current) -> std::optional<double> {
    bool ok = false;
    const double v = QInputDialog::getDouble(this, tr("Scale design"), question, current, 1e-9, 1e9, 6, &ok);
    return ok ? std::optional<double>(v) : std::nullopt;
  };
  askRestore_ = [this](const QString& project, const QDateTime& written) {
    const QString what = project.isEmpty() ? tr("an unsaved design") : tr("changes to %1").arg(project);
    return QMessageBox::question(this, tr("Restore autosaved work?"),
                                 tr("WireMesh Workbench did not close normally. Restore %1, autosaved at %2?")
                                     .arg(what, written.toString()),
                                 QMessageBox::Yes | QMessageBox::Discard, QMessageBox::Yes) == QMessageBox::Yes;
  };
  // Save is the default: Enter keeps the work (as CAD tools ask).
  confirmDiscard_ = [this]() {
    const auto answer = QMessageBox::question(this, tr("Unsaved changes"), tr("The design has unsaved changes. Save them first?"),
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    return answer == QMessageBox::Save      ? UnsavedChanges::Save
           : answer == QMessageBox::Discard ? UnsavedChanges::Discard
                                            : UnsavedChanges::Cancel;
  };

  view_ = new VtkView(this);
  setCentralWidget(view_);
  scene_ = new DesignScene(&doc_, view_, this);
  layerModel_ = new LayerModel(&doc_, this);

  selection_ = new NetSelectionModel(&doc_, this);
  currentNet_ = new CurrentNet(&doc_, this);
  createActions();
  createDocks();
  // Tools that act on a net or the guide are off while there is none.
  for (auto signal : {&Document::netsChanged, &Document::guideChanged, &Document::documentReset})
    connect(&doc_, signal, this, &MainWindow::updateActionStates);
  updateActionStates();
  // Plugins that did not load are said once, with the reason; the workbench
  // goes on with the backends it has.
  const auto pluginProblems = SolverRegistry::global().pluginProblems();
  for (const std::string& p : pluginProblems) qWarning("wiremesh: %s", p.c_str());
  if (!pluginProblems.empty())
    statusBar()->showMessage(QString::fromStdString(pluginProblems.front()) +
                                 (pluginProblems.size() > 1 ? tr(" (and %1 more)").arg(pluginProblems.size() - 1) : QString()),
                             20000);

  // Loading a file: how far it is, and a way to stop it (the reader polls).
  loadProgress_ = new QProgressBar(this);
  loadProgress_->setObjectName("loadProgress");
  loadProgress_->setRange(0, 1000);
  loadProgress_->setMaximumWidth(160);
  loadProgress_->setTextVisible(false);
  loadCancel_ = new QToolButton(this);
  loadCancel_->setObjectName("loadCancelButton");
  loadCancel_->setText(tr("Cancel"));
  loadCancel_->setToolTip(tr("Stop reading the file; the design stays as it is"));
  connect(loadCancel_, &QToolButton::clicked, this, [this] { loader_.requestStop(); });
  statusBar()->addPermanentWidget(loadProgress_);
  statusBar()->addPermanentWidget(loadCancel_);
  loadProgress_->hide();
  loadCancel_->hide();
  loadTimer_ = new QTimer(this);
  loadTimer_->setInterval(100);
  connect(loadTimer_, &QTimer::timeout, this, [this] { loadProgress_->setValue(loadPermille_ ? loadPermille_->load() : 0); });
  statusGuide_ = new QLabel(this);
  statusBar()->addPermanentWidget(statusGuide_);
  connect(&doc_, &Document::guideChanged, this, [this] {
    const GuideSurface* g = doc_.guide();
    statusGuide_->setText(g ? tr("guide: %1 faces").arg(g->faceCount()) : tr("no guide"));
  });
  connect(doc_.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
  connect(&doc_, &Document::filePathChanged, this, &MainWindow::updateTitle);
  connect(&loader_, &BackgroundJob::finished, this, &MainWindow::fileLoaded);
  autosave_ = new Autosave(&doc_, this);
  connect(autosave_, &Autosave::written, this, [this](const QString& path) {
    statusBar()->showMessage(tr("Autosaved a copy to %1").arg(path), 3000);
  });

  newFromExampleReaction(doc_, "cap");
  exampleBox_->setCurrentText("cap");
  defaultState_ = saveState(kLayoutVersion);
  restoreWindowState();
  updateTitle();
  statusBar()->showMessage(tr("Ready: example guide 'cap'. Drag a mesh or project here, or use File › Open."));
}

MainWindow::~MainWindow() {
  loader_.wait();
  // Destroyed, not crashed: a screenshot run or a test leaves no autosave behind.
  autosave_->discard();
  // Views, models and docks read the document: destroy them while it still
  // exists (members die before QWidget's destructor deletes the children).
  qDeleteAll(findChildren<QDockWidget*>(QString(), Qt::FindDirectChildrenOnly));  // panels first: they use the scene
  delete scene_;
  qDeleteAll(findChildren<QDockWidget*>(QString(), Qt::FindDirectChildrenOnly));
  delete layerModel_;
}

QAction* MainWindow::action(const QString& objectName) const { return findChild<QAction*>(objectName); }

QAction* MainWindow::makeAction(const QString& name, const QString& text, const QKeySequence& key, const char* operation,
                                ActsOn on) {
  auto* a = new QAction(text, this);
  a->setObjectName(name);
  if (!key.isEmpty()) a->setShortcut(key);
  if (operation) bindOperation(a, operation);
  setActsOn(a, on);
  return a;
}

void MainWindow::createActions() {
  createFileMenu();
  createEditMenu();
  createNetMenu();
  createViewMenu();
  createHelpMenu();
  QToolBar* tb = addToolBar(tr("Main"));
  tb->setObjectName("toolbarMain");
  for (const char* name : {"actionOpen", "actionSave", "actionUndoButton", "actionRedoButton", "actionResetCamera"}) tb->addAction(action(name));
  // The modes and the views a user switches between most, one click away.
  tb->addSeparator();
  for (const char* name : {"actionSelectMode", "actionPaintWeights", "actionViewIsometric", "actionViewPlusZ"})
    if (QAction* a = action(name)) tb->addAction(a);
  action("actionViewIsometric")->setIconText(tr("Isometric"));
  action("actionViewPlusZ")->setIconText(tr("Top"));
  updateRecentMenu();
}

void MainWindow::createFileMenu() {
  const auto make = [this](const QString& name, const QString& text, QKeySequence key = {}, const char* operation = nullptr,
                           ActsOn on = ActsOn::Nothing) { return makeAction(name, text, key, operation, on); };
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* actNew = make("actionNew", tr("&New"), QKeySequence::New);
  connect(actNew, &QAction::triggered, this, [this] {
    if (!maybeDiscard()) return;
    const QString err = newFromExampleReaction(doc_, exampleBox_ ? exampleBox_->currentText() : "cap");
    if (!err.isEmpty()) reportError(err);
  });
  file->addAction(actNew);
  QMenu* newFrom = file->addMenu(tr("New from e&xample"));
  for (const auto& e : exampleGuides()) {
    QAction* a = newFrom->addAction(QString::fromStdString(e.name) + " — " + QString::fromStdString(e.description));
    a->setObjectName("actionNewExample_" + QString::fromStdString(e.name));
    bindOperation(a, "example");
    const QString name = QString::fromStdString(e.name);
    connect(a, &QAction::triggered, this, [this, name] {
      if (!maybeDiscard()) return;
      const QString err = newFromExampleReaction(doc_, name);
      if (!err.isEmpty()) reportError(err);
    });
  }
  QAction* actOpen = make("actionOpen", tr("&Open…"), QKeySequence::Open, "open");
  connect(actOpen, &QAction::triggered, this, [this] {
    const QString p = chooseFile_(FileDialog::Open);
    if (!p.isEmpty()) openFile(p);
  });
  file->addAction(actOpen);
  recentMenu_ = file->addMenu(tr("Open &recent"));
  recentMenu_->setObjectName("menuRecent");
  QAction* actSave = make("actionSave", tr("&Save"), QKeySequence::Save, "save");
  connect(actSave, &QAction::triggered, this, [this] {
    QString p = doc_.filePath();
    if (p.isEmpty()) p = chooseFile_(FileDialog::Save);
    if (!p.isEmpty()) saveTo(p);
  });
  QAction* actSaveAs = make("actionSaveAs", tr("Save &as…"), QKeySequence::SaveAs, "save");
  connect(actSaveAs, &QAction::triggered, this, [this] {
    const QString p = chooseFile_(FileDialog::Save);
    if (!p.isEmpty()) saveTo(p);
  });
  file->addAction(actSave);
  file->addAction(actSaveAs);
  file->addSeparator();
  QAction* actImport = make("actionImportGuide", tr("&Import guide…"), QKeySequence(tr("Ctrl+I")), "open-guide");
  connect(actImport, &QAction::triggered, this, [this] {
    const QString p = chooseFile_(FileDialog::ImportGuide);
    if (!p.isEmpty()) openFile(p);
  });
  file->addAction(actImport);
  // §4's loop replayed from a file: the recipe's operations on this design,
  // in the background, as one undo step.
  QAction* actRecipe = make("actionRunRecipe", tr("Run re&cipe…"), {}, nullptr, ActsOn::Nothing);
  actRecipe->setStatusTip(tr("Run a recipe's operations (wiremesh-cli run) on this design, as one undo step"));
  connect(actRecipe, &QAction::triggered, this, [this] {
    const QString p = chooseFile_(FileDialog::Recipe);
    if (!p.isEmpty()) runRecipe(p);
  });
  file->addAction(actRecipe);
  QMenu* exportMenu = file->addMenu(tr("&Export"));
  QAction* actExportGuide = make("actionExportGuide", tr("Guide mesh…"), {}, nullptr, ActsOn::Guide);
  connect(actExportGuide, &QAction::triggered, this, [this] {
    const QString p = chooseFile_(FileDialog::ExportGuide);
    if (p.isEmpty()) return;
    const QString err = exportGuideReaction(doc_, p);
    if (!err.isEmpty()) reportError(err);
    else statusBar()->showMessage(tr("Exported guide to %1").arg(p), 5000);
  });
  exportMenu->addAction(actExportGuide);
  // The report is written from the Realizability dock's latest analysis, which
  // it keeps current in the background; drawing the plots is quick.
  QAction* actExportReport = make("actionExportReport", tr("Realizability report…"), {}, nullptr, ActsOn::Guide);
  connect(actExportReport, &QAction::triggered, this, [this] {
    if (!analysisPanel_->result() || analysisPanel_->isBusy()) {
      statusBar()->showMessage(tr("The analysis is still being computed; try again in a moment."), 5000);
      return;
    }
    const QString dir = chooseFile_(FileDialog::ExportReport);
    if (dir.isEmpty()) return;
    const int net = analysisPanel_->resultNet();
    const QString project =
        QFileInfo(doc_.filePath()).fileName().isEmpty() ? tr("untitled design") : QFileInfo(doc_.filePath()).fileName();
    // The design and the analysis as they are now; the pictures (the heavy,
    // QImage-only part) are drawn off the UI thread, the charts and files here.
    auto state = std::make_shared<DocumentState>(doc_.state());
    auto result = std::make_shared<AnalysisResult>(*analysisPanel_->result());
    const AnalysisMeta meta = analysisMeta(*state, net, project.toStdString(), QApplication::applicationVersion().toStdString());
    auto pictures = std::make_shared<ReportPictures>();
    runExport(tr("Drawing the realizability report…"),
              [state, net, meta, pictures] { *pictures = renderReportPictures(*state, net, meta.shearLimit, meta.netName); },
              [this, state, result, meta, pictures, net, dir] {
                try {
                  const QStringList files = writeAnalysisReport(*result, meta, *state, net, dir, 1200, 800, pictures.get());
                  statusBar()->showMessage(tr("Wrote the realizability report (%1 files) to %2").arg(files.size()).arg(dir), 10000);
                } catch (const std::exception& e) {
                  reportError(QString::fromStdString(e.what()));
                }
              });
  });
  exportMenu->addAction(actExportReport);
  // The 3D net as wires for CAD and ParaView (wiremesh-cli export -o net.obj|ply|vtk).
  QAction* actExportNet = make("actionExportNet", tr("&Net as wires (OBJ, PLY, VTK)…"), {}, nullptr, ActsOn::Net);
  connect(actExportNet, &QAction::triggered, this, [this] {
    int net = -1;
    QString path;
    if (!chooseNetExport(FileDialog::ExportNet, "obj", &net, &path)) return;
    auto info = std::make_shared<NetExportInfo>();
    runExport(tr("Writing %1…").arg(path), [net = doc_.nets()[net].net, path, info] { *info = writeNetFile(net, path.toStdString()); },
              [this, path, info] {
                statusBar()->showMessage(tr("Wrote %1: %2 vertices, %3 wires").arg(path).arg(info->vertices).arg(info->wires), 8000);
              });
  });
  exportMenu->addAction(actExportNet);
  // For FE and ParaView: shell elements with their wire directions, shear and
  // deviation (wiremesh-cli export -o net.vtu|vtp|inp).
  QAction* actExportFe = make("actionExportFe", tr("Net for &FE (VTU, VTP, Abaqus INP)…"), {}, nullptr, ActsOn::Net);
  connect(actExportFe, &QAction::triggered, this, [this] {
    int net = -1;
    QString path;
    if (!chooseNetExport(FileDialog::ExportFe, "vtu", &net, &path)) return;
    auto state = std::make_shared<DocumentState>(doc_.state());
    auto info = std::make_shared<FeExportInfo>();
    runExport(tr("Writing %1…").arg(path),
              [state, net, path, info] {
                const auto ctx = state->guide ? guideContext(state->guide) : nullptr;
                *info = writeFeFile(state->nets[net].net, state->guide.get(), ctx ? &ctx->queries->bvh() : nullptr, state->weights,
                                    state->guide ? state->guide->lengthUnit() : LengthUnit::Millimetre, path.toStdString());
              },
              [this, path, info] {
                statusBar()->showMessage(
                    tr("Wrote %1: %2 nodes, %3 elements with wire directions (%4 files)").arg(path).arg(info->nodes).arg(info->elements).arg(info->files.size()),
                    8000);
              });
  });
  exportMenu->addAction(actExportFe);
  // The cutting pattern, plain or shaded by shear like the parameter-domain
  // view (wiremesh-cli export [--shear]).
  auto exportPattern = [this](bool shaded) {
    const int net = currentNet_->index();
    if (net < 0 || net >= static_cast<int>(doc_.nets().size())) {
      statusBar()->showMessage(tr("There is no net to flatten."), 5000);
      return;
    }
    const QString path = chooseFile_(FileDialog::ExportPattern);
    if (path.isEmpty()) return;
    FlattenedNetOptions o;
    o.caption = QString::fromStdString(doc_.nets()[net].name);
    if (shaded) o.shadeShear = doc_.settings().shearLimit;
    if (doc_.guide()) o.unit = doc_.guide()->lengthUnit();
    auto info = std::make_shared<FlattenedNetInfo>();
    // Drawn off the UI thread (QPainter on an SVG or PDF device), from a copy.
    runExport(tr("Writing %1…").arg(path), [net = doc_.nets()[net].net, path, o, info] { *info = writeFlattenedNet(net, path, o); },
              [this, path, info] {
                QString msg = tr("Wrote %1: sheet %2 × %3 %4").arg(path).arg(info->sheetWidth).arg(info->sheetHeight).arg(unitSymbol(info->unit));
                if (info->overlappingCells > 0)
                  msg += tr("; %1 cells overlap (crossed): cut one side away first").arg(info->overlappingCells);
                statusBar()->showMessage(msg, 10000);
              });
  };
  QAction* actExportPattern = make("actionExportPattern", tr("Flattened net (SVG, PDF)…"), {}, nullptr, ActsOn::Net);
  connect(actExportPattern, &QAction::triggered, this, [=] { exportPattern(false); });
  exportMenu->addAction(actExportPattern);
  // For the cutting table and CAD: DXF at true scale in the guide's unit
  // (wiremesh-cli export -o pattern.dxf).
  QAction* actExportDxf = make("actionExportPatternDxf", tr("Flattened net for cutting (DXF)…"), {}, nullptr, ActsOn::Net);
  connect(actExportDxf, &QAction::triggered, this, [this] {
    int net = -1;
    QString path;
    if (!chooseNetExport(FileDialog::ExportDxf, "dxf", &net, &path)) return;
    const LengthUnit unit = doc_.guide() ? doc_.guide()->lengthUnit() : LengthUnit::Millimetre;
    auto info = std::make_shared<PatternDxfInfo>();
    runExport(tr("Writing %1…").arg(path),
              [net = doc_.nets()[net].net, name = doc_.nets()[net].name, unit, path, info] {
                *info = writePatternDxf(net, unit, path.toStdString(), name);
              },
              [this, path, info, unit] {
                statusBar()->showMessage(tr("Wrote %1: sheet %2 × %3 %4, %5 cut loop(s), %6 wire runs%7")
                                             .arg(path)
                                             .arg(info->sheetWidth)
                                             .arg(info->sheetHeight)
                                             .arg(unitSymbol(unit))
                                             .arg(info->outlineLoops)
                                             .arg(info->wireRuns)
                                             .arg(info->closingSides > 0
                                                      ? tr("; a cylinder: %1 wires to join where it closes").arg(info->closingSides)
                                                      : QString()),
                                         10000);
              });
  });
  exportMenu->addAction(actExportDxf);
  // The net on a roll of given width: fits, or sheets cut along wires with
  // their seams, laid for the shortest roll (wiremesh-cli sheets).
  auto exportRollLayout = [this](WireOrientation wires, bool splitToSave) {
    int net = -1;
    QString path;
    const double ell = doc_.settings().edgeLength;
    const QString unit = doc_.guide() ? QString::fromStdString(doc_.guide()->unit()) : QStringLiteral("mm");
    const auto width = askNumber_(tr("Roll width (%1), the wires %2:").arg(unit, wires == WireOrientation::Bias ? tr("on the bias") : tr("straight")),
                                  100 * ell);
    if (!width || !chooseNetExport(FileDialog::ExportRollLayout, "svg", &net, &path)) return;
    auto layout = std::make_shared<RollLayout>();
    const LengthUnit u = doc_.guide() ? doc_.guide()->lengthUnit() : LengthUnit::Millimetre;
    RollSpec roll;
    roll.width = *width;
    roll.wires = wires;
    roll.splitToSave = splitToSave;
    runExport(tr("Planning the roll layout…"),
              [n = doc_.nets()[net].net, name = QString::fromStdString(doc_.nets()[net].name), roll, u, path, layout] {
                *layout = planRollLayout(n, roll);
                writeRollLayout(n, *layout, u, path, name);
              },
              [this, path, layout, unit] {
                statusBar()->showMessage(tr("Wrote %1: %2 sheet(s), %3 seam(s), %4 %5 of roll, waste %6%")
                                             .arg(path)
                                             .arg(layout->sheets.size())
                                             .arg(layout->seams.size())
                                             .arg(layout->lengthUsed)
                                             .arg(unit)
                                             .arg(100 * layout->wasteFraction(), 0, 'f', 1),
                                         12000);
              });
  };
  QAction* actRoll = make("actionExportRollLayout", tr("Roll layout, wires straight (SVG, PDF)…"), {}, nullptr, ActsOn::Net);
  connect(actRoll, &QAction::triggered, this, [=] { exportRollLayout(WireOrientation::Straight, false); });
  exportMenu->addAction(actRoll);
  // Seams for material (wiremesh-cli sheets --save-material).
  QAction* actRollSave = make("actionExportRollLayoutSave", tr("Roll layout, least roll with seams (SVG, PDF)…"), {}, nullptr, ActsOn::Net);
  connect(actRollSave, &QAction::triggered, this, [=] { exportRollLayout(WireOrientation::Straight, true); });
  exportMenu->addAction(actRollSave);
  QAction* actRollBias = make("actionExportRollLayoutBias", tr("Roll layout, wires on the bias (SVG, PDF)…"), {}, nullptr, ActsOn::Net);
  connect(actRollBias, &QAction::triggered, this, [=] { exportRollLayout(WireOrientation::Bias, false); });
  exportMenu->addAction(actRollBias);
  // The Seed explorer's latest result as a report figure (wiremesh-cli sweep --map).
  QAction* actSeedMap = make("actionExportSeedMap", tr("Seed map (PNG)…"), {}, nullptr, ActsOn::Guide);
  connect(actSeedMap, &QAction::triggered, this, [this] {
    if (seedExplorer_->samples().empty()) {
      statusBar()->showMessage(tr("Explore the seeds first (the Seed explorer dock)."), 5000);
      return;
    }
    QString path = chooseFile_(FileDialog::ExportSeedMap);
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += ".png";
    auto image = std::make_shared<QImage>();
    runExport(tr("Drawing the seed map…"),
              [guide = doc_.state().guide, samples = seedExplorer_->samples(), image] { *image = renderSeedMap(*guide, samples, QSize(1600, 1200)); },
              [this, path, image] {
                if (!image->save(path)) reportError(tr("%1: the seed map cannot be written").arg(path));
                else statusBar()->showMessage(tr("Wrote %1").arg(path), 8000);
              });
  });
  exportMenu->addAction(actSeedMap);
  QAction* actExportShaded = make("actionExportPatternShear", tr("Flattened net shaded by shear (SVG, PDF)…"), {}, nullptr, ActsOn::Net);
  connect(actExportShaded, &QAction::triggered, this, [=] { exportPattern(true); });
  exportMenu->addAction(actExportShaded);
  file->addSeparator();
  QAction* actQuit = make("actionQuit", tr("&Quit"), QKeySequence::Quit);
  connect(actQuit, &QAction::triggered, this, &QWidget::close);
  file->addAction(actQuit);
}

void MainWindow::createEditMenu() {
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = doc_.undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setObjectName("actionUndo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = doc_.undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setObjectName("actionRedo");
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  // The toolbar's Undo and Redo keep their width: the command they would
  // undo is in the tooltip, not the label (the toolbar jumped after every edit).
  for (auto [name, label, isUndo] : {std::tuple{"actionUndoButton", tr("Undo"), true}, std::tuple{"actionRedoButton", tr("Redo"), false}}) {
    auto* a = new QAction(label, this);
    a->setObjectName(name);
    QUndoStack* stack = doc_.undoStack();
    auto update = [a, stack, isUndo] {
      a->setEnabled(isUndo ? stack->canUndo() : stack->canRedo());
      const QString text = isUndo ? stack->undoText() : stack->redoText();
      a->setToolTip(text.isEmpty() ? a->text() : tr("%1: %2").arg(a->text(), text));
    };
    connect(stack, &QUndoStack::indexChanged, a, update);
    connect(stack, &QUndoStack::cleanChanged, a, update);
    connect(a, &QAction::triggered, stack, isUndo ? &QUndoStack::undo : &QUndoStack::redo);
    update();
  }
  edit->addSeparator();
  // Units and scale: the whole design at once (guide, curves, nets, ℓ), one
  // undo step, as the recipe's "scale" operation and wiremesh-cli apply.
  auto scaleAction = [this](const QString& name, const QString& text) {
    return makeAction(name, text, {}, "scale", ActsOn::Guide);
  };
  QAction* actConvert = scaleAction("actionConvertUnits", tr("Con&vert units…"));
  connect(actConvert, &QAction::triggered, this, [this] {
    if (!doc_.guide()) return;
    const QString from = QString::fromStdString(doc_.guide()->unit());
    const QString u = askUnit_(tr("Convert the design from %1 to (the part keeps its physical size):").arg(from), from);
    if (u.isEmpty() || u == from) return;
    const QString err = errorText([&] {
      const LengthUnit to = *parseLengthUnit(u.toStdString());
      scaleInBackground(conversionFactorTo(doc_, to), to, [this, u] {
        statusBar()->showMessage(tr("The design is now in %1 (ℓ = %2 %1)").arg(u).arg(doc_.settings().edgeLength), 8000);
      });
    });
    if (!err.isEmpty()) reportError(err);
  });
  edit->addAction(actConvert);
  QAction* actUnit = scaleAction("actionGuideUnit", tr("Guide uni&t…"));
  connect(actUnit, &QAction::triggered, this, [this] {
    if (!doc_.guide()) return;
    const QString from = QString::fromStdString(doc_.guide()->unit());
    const QString u = askUnit_(tr("The guide's numbers are in (relabels; nothing is scaled):"), from);
    if (u.isEmpty() || u == from) return;
    const QString err = errorText([&] { scaleInBackground(1.0, parseLengthUnit(u.toStdString()), {}); });
    if (!err.isEmpty()) reportError(err);
  });
  edit->addAction(actUnit);
  QAction* actScale = scaleAction("actionScaleDesign", tr("Sc&ale design…"));
  connect(actScale, &QAction::triggered, this, [this] {
    if (!doc_.guide()) return;
    const auto factor = askNumber_(tr("Multiply every length of the design (guide, curves, nets, ℓ) by:"), 1.0);
    if (!factor || *factor == 1.0) return;
    scaleInBackground(*factor, std::nullopt, {});
  });
  edit->addAction(actScale);
}

void MainWindow::createNetMenu() {
  const auto make = [this](const QString& name, const QString& text, QKeySequence key = {}, const char* operation = nullptr,
                           ActsOn on = ActsOn::Net) { return makeAction(name, text, key, operation, on); };
  // Phase II tools (§4.2): on the Realizability dock's net and the shared
  // selection (3D picks and parameter-domain drags); each is one undo step.
  // Each material tool has two hotkeys, strict and relaxed (§4.2.1).
  QMenu* netMenu = menuBar()->addMenu(tr("&Net"));
  auto netEdit = [this](const NetEditOutcome& o) {
    statusBar()->showMessage(o.message, 15000);
    // Refused cells are marked where they would have been (red: a limit).
    if (!o.refusedAt.empty()) {
      std::vector<std::pair<Vec3, int>> marks;
      for (const Vec3& p : o.refusedAt) marks.emplace_back(p, 1);
      scene_->setStopMarkers(marks);
    } else if (o.changed) {
      scene_->clearStopMarkers();
    }
    if (o.needsInput) reportError(o.message);
  };
  auto net = [this] { return selection_->net(); };
  QAction* selectMode = make("actionSelectMode", tr("Select in the 3D view"), QKeySequence(tr("F2")));
  selectMode->setIconText(tr("Select"));  // the toolbar's short label
  selectMode->setCheckable(true);
  QAction* clearSelection = make("actionClearSelection", tr("Clear the selection"), QKeySequence(tr("Ctrl+Shift+A")));
  connect(clearSelection, &QAction::triggered, selection_, &NetSelectionModel::clear);
  QAction* growSelection = make("actionGrowSelection", tr("Grow the selection"), QKeySequence(tr("Ctrl+Shift+G")));
  connect(growSelection, &QAction::triggered, this, [this] {
    const int n = selection_->net();
    if (n >= 0 && n < static_cast<int>(doc_.nets().size())) selection_->setSelection(selection_->selection().grown(doc_.nets()[n].net));
  });
  QAction* reflectStrict = make("actionReflectStrict", tr("Reflect (strict)"), QKeySequence(tr("Ctrl+R")), "reflect");
  connect(reflectStrict, &QAction::triggered, this, [=] { netEdit(reflectReaction(doc_, net(), selection_->selection(), false)); });
  QAction* reflectRelaxed = make("actionReflectRelaxed", tr("Reflect (relaxed)"), QKeySequence(tr("Ctrl+Shift+R")), "reflect");
  connect(reflectRelaxed, &QAction::triggered, this, [=] { netEdit(reflectReaction(doc_, net(), selection_->selection(), true)); });
  auto translate = [=](bool relaxed) {
    netEdit(translateReaction(doc_, net(), toolsPanel_->chosenRun(), toolsPanel_->chosenProfile(), toolsPanel_->rows(), relaxed));
  };
  QAction* translateStrict = make("actionTranslateStrict", tr("Translational surface (strict)"), QKeySequence(tr("Ctrl+T")), "translate");
  connect(translateStrict, &QAction::triggered, this, [=] { translate(false); });
  QAction* translateRelaxed = make("actionTranslateRelaxed", tr("Translational surface (relaxed)"), QKeySequence(tr("Ctrl+Shift+T")), "translate");
  connect(translateRelaxed, &QAction::triggered, this, [=] { translate(true); });
  QAction* cut = make("actionCutCells", tr("Cut selected cells"), QKeySequence(tr("Ctrl+K")), "cut");
  connect(cut, &QAction::triggered, this, [=] { netEdit(cutReaction(doc_, net(), selection_->selection())); });
  QAction* subdivide = make("actionSubdivide", tr("Subdivide"), QKeySequence(tr("Ctrl+Shift+D")), "subdivide");
  connect(subdivide, &QAction::triggered, this, [=] { netEdit(subdivideReaction(doc_, net())); });
  QAction* paint = make("actionPaintWeights", tr("Paint weights on the guide"), QKeySequence(tr("F3")), "paint", ActsOn::Guide);
  paint->setIconText(tr("Paint W"));
  paint->setCheckable(true);
  QAction* resetWeights = make("actionResetWeights", tr("Reset weights (W = 1)"), {}, nullptr, ActsOn::Guide);
  connect(resetWeights, &QAction::triggered, this, [=] { netEdit(resetWeightsReaction(doc_)); });
  // The two 3D modes exclude each other (and both may be off: navigate).
  connect(selectMode, &QAction::toggled, this, [=](bool on) {
    if (on) paint->setChecked(false);
    toolsPanel_->setSelecting(on);
  });
  connect(paint, &QAction::toggled, this, [=](bool on) {
    if (on) selectMode->setChecked(false);
    toolsPanel_->setPainting(on);
  });
  // §4.2.3: pick a side of every overlap to cut (newer material has larger indices).
  auto selectOverlapSide = [this](bool newer) {
    const int n = selection_->net();
    if (n < 0 || n >= static_cast<int>(doc_.nets().size())) return;
    const NetSelection s = overlapSide(doc_.nets()[n].net, newer);
    selection_->setSelection(s);
    statusBar()->showMessage(s.empty() ? tr("No parametric overlaps.")
                                       : tr("%1 overlapping cell(s) of the %2 side selected; Cut (Ctrl+K) leaves one cell per slot")
                                             .arg(s.cellIds.size())
                                             .arg(newer ? tr("newer") : tr("older")),
                             10000);
  };
  QAction* newerSide = make("actionSelectNewerOverlaps", tr("Select the newer side of each overlap"));
  connect(newerSide, &QAction::triggered, this, [=] { selectOverlapSide(true); });
  QAction* olderSide = make("actionSelectOlderOverlaps", tr("Select the older side of each overlap"));
  connect(olderSide, &QAction::triggered, this, [=] { selectOverlapSide(false); });
  for (QAction* a : {selectMode, growSelection, newerSide, olderSide, clearSelection}) netMenu->addAction(a);
  netMenu->addSeparator();
  for (QAction* a : {reflectStrict, reflectRelaxed, translateStrict, translateRelaxed}) netMenu->addAction(a);
  netMenu->addSeparator();
  for (QAction* a : {cut, subdivide}) netMenu->addAction(a);
  netMenu->addSeparator();
  for (QAction* a : {paint, resetWeights}) netMenu->addAction(a);
}

void MainWindow::createViewMenu() {
  const auto make = [this](const QString& name, const QString& text, QKeySequence key = {}) { return makeAction(name, text, key); };
  viewMenu_ = menuBar()->addMenu(tr("&View"));
  QAction* actReset = make("actionResetCamera", tr("Reset &camera"), QKeySequence(tr("Ctrl+0")));
  connect(actReset, &QAction::triggered, view_, &VtkView::resetCamera);
  viewMenu_->addAction(actReset);
  QAction* showGuide = make("actionShowGuide", tr("Show &guide"), QKeySequence(tr("Ctrl+G")));
  showGuide->setCheckable(true);
  showGuide->setChecked(true);
  connect(showGuide, &QAction::toggled, this, [this](bool on) { doc_.setLayerVisible(LayerKind::Guide, 0, on); });
  connect(&doc_, &Document::layerVisibilityChanged, showGuide,
          [this, showGuide] { showGuide->setChecked(doc_.layerVisible(LayerKind::Guide)); });
  viewMenu_->addAction(showGuide);
  // The guide's opacity: the net, the selection and the markers through it.
  QMenu* opacity = viewMenu_->addMenu(tr("Guide &opacity"));
  opacity->setObjectName("menuGuideOpacity");
  auto* opacityGroup = new QActionGroup(this);
  for (int percent : {100, 70, 40, 15}) {
    QAction* a = opacity->addAction(tr("%1%").arg(percent));
    a->setObjectName(QString("actionGuideOpacity%1").arg(percent));
    a->setCheckable(true);
    a->setChecked(percent == 100);
    opacityGroup->addAction(a);
    connect(a, &QAction::triggered, this, [this, percent] { scene_->setGuideOpacity(percent / 100.0); });
  }
  QAction* showNets = make("actionShowNets", tr("Show all &nets"));
  connect(showNets, &QAction::triggered, this, [this] {
    for (int k = 0; k < static_cast<int>(doc_.nets().size()); ++k) doc_.setLayerVisible(LayerKind::Net, k, true);
  });
  QAction* hideNets = make("actionHideNets", tr("&Hide all nets"));
  connect(hideNets, &QAction::triggered, this, [this] {
    for (int k = 0; k < static_cast<int>(doc_.nets().size()); ++k) doc_.setLayerVisible(LayerKind::Net, k, false);
  });
  viewMenu_->addAction(showNets);
  viewMenu_->addAction(hideNets);
  viewMenu_->addSeparator();
  // Standard views and the projection, as in ParaView and FreeCAD.
  QMenu* views = viewMenu_->addMenu(tr("&Standard views"));
  views->setObjectName("menuStandardViews");
  const std::tuple<const char*, QString, VtkView::StandardView, const char*> standard[] = {
      {"actionViewPlusX", tr("From &+X"), VtkView::StandardView::PlusX, "Ctrl+1"},
      {"actionViewMinusX", tr("From &−X"), VtkView::StandardView::MinusX, "Ctrl+Shift+1"},
      {"actionViewPlusY", tr("From +&Y"), VtkView::StandardView::PlusY, "Ctrl+2"},
      {"actionViewMinusY", tr("From −Y (&front)"), VtkView::StandardView::MinusY, "Ctrl+Shift+2"},
      {"actionViewPlusZ", tr("From +&Z (top)"), VtkView::StandardView::PlusZ, "Ctrl+3"},
      {"actionViewMinusZ", tr("From −Z (&bottom)"), VtkView::StandardView::MinusZ, "Ctrl+Shift+3"},
      {"actionViewIsometric", tr("&Isometric"), VtkView::StandardView::Isometric, "Ctrl+4"}};
  for (const auto& [name, text, view, key] : standard) {
    QAction* a = make(name, text, QKeySequence(tr(key)));
    connect(a, &QAction::triggered, this, [this, v = view] { view_->setStandardView(v); });
    views->addAction(a);
  }
  QAction* tubes = make("actionWireTubes", tr("Wires as t&ubes"));
  tubes->setCheckable(true);
  connect(tubes, &QAction::toggled, this, [this](bool on) { scene_->setWireTubes(on); });
  viewMenu_->addAction(tubes);
  // The colour map's range: yellow at γmax by default, or at an angle the user picks.
  QAction* range = make("actionShearColourRange", tr("Shear colour &range…"));
  connect(range, &QAction::triggered, this, [this] {
    bool ok = false;
    const double top = QInputDialog::getDouble(this, tr("Shear colour range"),
                                               tr("Yellow at (degrees; red beyond it; 0 follows γmax):"),
                                               scene_->shearColourTop(), 0, 89, 1, &ok);
    if (ok) scene_->setShearColourTop(top);
  });
  viewMenu_->addAction(range);
  QAction* parallel = make("actionParallelProjection", tr("&Parallel projection"), QKeySequence(tr("Ctrl+5")));
  parallel->setCheckable(true);
  connect(parallel, &QAction::toggled, this, [this](bool on) { view_->setParallelProjection(on); });
  viewMenu_->addAction(parallel);
  QAction* shot = make("actionSaveScreenshot", tr("Save screensho&t…"), QKeySequence(tr("Ctrl+Alt+S")));
  connect(shot, &QAction::triggered, this, [this] {
    QString p = chooseFile_(FileDialog::Screenshot);
    if (p.isEmpty()) return;
    if (QFileInfo(p).suffix().isEmpty()) p += ".png";
    const QImage img = view_->snapshot();
    if (img.isNull() || !img.save(p)) reportError(tr("%1: the screenshot could not be written").arg(p));
    else statusBar()->showMessage(tr("Saved the 3D view (%1 × %2) to %3").arg(img.width()).arg(img.height()).arg(p), 8000);
  });
  viewMenu_->addAction(shot);
  viewMenu_->addSeparator();
  QAction* actLayout = make("actionResetLayout", tr("Reset &layout"));
  connect(actLayout, &QAction::triggered, this, &MainWindow::resetLayout);
  viewMenu_->addAction(actLayout);
  viewMenu_->addSeparator();
}

void MainWindow::createHelpMenu() {
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* about = makeAction("actionAbout", tr("&About"));
  connect(about, &QAction::triggered, this, [this] {
    QMessageBox::about(this, tr("About WireMesh Workbench"),
                       tr("<b>WireMesh Workbench</b> %1<br>Design freeform surfaces from woven wire mesh, after "
                          "Garg et al., <i>Wire Mesh Design</i>, SIGGRAPH 2014.")
                           .arg(QApplication::applicationVersion()));
  });
  // Every shortcut, listed from the actions themselves (so the list is never stale).
  QAction* keys = makeAction("actionShortcuts", tr("&Keyboard shortcuts"), QKeySequence(tr("F1")));
  connect(keys, &QAction::triggered, this, [this] {
    QString html = "<table cellpadding=3>";
    QList<QAction*> all = findChildren<QAction*>();
    std::sort(all.begin(), all.end(), [](QAction* a, QAction* b) { return a->text() < b->text(); });
    for (QAction* a : all)
      if (!a->shortcut().isEmpty())
        html += "<tr><td><b>" + a->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped() + "</b></td><td>" +
                QString(a->text()).remove('&').toHtmlEscaped() + "</td></tr>";
    html += "</table><p>" + tr("In the 3D view: left drag rotates, middle drag pans, the wheel zooms; in Select and Paint "
                               "mode Alt+left drag rotates.") + "</p>";
    QMessageBox box(QMessageBox::NoIcon, tr("Keyboard shortcuts"), html, QMessageBox::Close, this);
    box.setObjectName("shortcutsDialog");
    box.setTextFormat(Qt::RichText);
    box.exec();
  });
  help->addAction(keys);
  // The manual: the docs beside the program or in the source tree.
  QAction* manual = makeAction("actionManual", tr("&User guide"));
  connect(manual, &QAction::triggered, this, [this] {
    for (const QString& candidate : {QApplication::applicationDirPath() + "/../share/doc/wiremesh/design-loop.md",
                                     QStringLiteral(WM_SOURCE_DIR "/docs/design-loop.md")})
      if (QFileInfo::exists(candidate)) {
        QDesktopServices::openUrl(QUrl::fromLocalFile(QFileInfo(candidate).absoluteFilePath()));
        return;
      }
    statusBar()->showMessage(tr("The user guide (docs/design-loop.md) is not installed beside the program"), 8000);
  });
  help->addAction(manual);
  help->addAction(about);
}

void MainWindow::createDocks() {
  // A panel goes into a scroll area, so a dock can be shorter than its form
  // and the window fits a 1366 × 768 screen with every dock open; views
  // (trees, lists, drawings) scroll or scale by themselves.
  auto dock = [this](const QString& name, const QString& title, QWidget* w, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    if (qobject_cast<QAbstractScrollArea*>(w) || qobject_cast<ParamDomainView*>(w)) {
      d->setWidget(w);
    } else {
      auto* scroll = new QScrollArea(d);
      scroll->setObjectName(name + "Scroll");
      scroll->setWidget(w);
      scroll->setWidgetResizable(true);
      scroll->setFrameShape(QFrame::NoFrame);
      scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
      d->setWidget(scroll);
    }
    addDockWidget(area, d);
    viewMenu_->addAction(d->toggleViewAction());
    return d;
  };

  layerTree_ = new QTreeView(this);
  layerTree_->setObjectName("layerTree");
  layerTree_->setModel(layerModel_);
  layerTree_->setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::DoubleClicked);
  layerTree_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  layerTree_->expandAll();
  connect(layerModel_, &QAbstractItemModel::modelReset, layerTree_, &QTreeView::expandAll);
  auto* layersDock = dock("dockLayers", tr("Layers"), layerTree_, Qt::LeftDockWidgetArea);

  auto* tools = new QWidget(this);
  auto* tl = new QVBoxLayout(tools);
  tl->addWidget(new QLabel(tr("Guide surface"), tools));
  exampleBox_ = new QComboBox(tools);
  exampleBox_->setObjectName("exampleBox");
  for (const auto& e : exampleGuides()) {
    exampleBox_->addItem(QString::fromStdString(e.name));
    exampleBox_->setItemData(exampleBox_->count() - 1, QString::fromStdString(e.description), Qt::ToolTipRole);
  }
  auto* useExample = new QPushButton(tr("Use example as guide"), tools);
  useExample->setObjectName("useExampleButton");
  connect(useExample, &QPushButton::clicked, this, [this] {
    const QString err = useExampleGuideReaction(doc_, exampleBox_->currentText());
    if (!err.isEmpty()) {
      reportError(err);
      return;
    }
    // The nets stay where they were: say so, since they now float off the new guide.
    if (!doc_.nets().empty())
      statusBar()->showMessage(tr("Guide replaced; the %n net(s) stay where they were (off the new guide): remove them or "
                                  "undo (Ctrl+Z)",
                                  nullptr, static_cast<int>(doc_.nets().size())),
                               15000);
  });
  auto* importButton = new QPushButton(tr("Import guide…"), tools);
  connect(importButton, &QPushButton::clicked, action("actionImportGuide"), &QAction::trigger);
  tl->addWidget(exampleBox_);
  tl->addWidget(useExample);
  tl->addWidget(importButton);
  tl->addStretch(1);
  auto* toolsDock = dock("dockTools", tr("Guide"), tools, Qt::LeftDockWidgetArea);

  phaseOne_ = new PhaseOnePanel(&doc_, view_, scene_, this);
  phaseOne_->setObjectName("phaseOnePanel");
  connect(phaseOne_, &PhaseOnePanel::message, this, [this](const QString& m) { statusBar()->showMessage(m, 15000); });
  connect(phaseOne_, &PhaseOnePanel::failed, this, &MainWindow::reportError);
  auto* phaseDock = dock("dockPhaseOne", tr("Initial net"), phaseOne_, Qt::LeftDockWidgetArea);
  tabifyDockWidget(findChild<QDockWidget*>("dockTools"), phaseDock);
  phaseDock->raise();

  solverPanel_ = new SolverPanel(&doc_, scene_, this);
  solverPanel_->setObjectName("solverPanel");
  connect(solverPanel_, &SolverPanel::message, this, [this](const QString& m) { statusBar()->showMessage(m, 15000); });
  connect(solverPanel_, &SolverPanel::failed, this, &MainWindow::reportError);
  auto* solverDock = dock("dockSolver", tr("Optimizer"), solverPanel_, Qt::RightDockWidgetArea);

  comparePanel_ = new ComparePanel(&doc_, this);
  comparePanel_->setObjectName("comparePanel");
  connect(comparePanel_, &ComparePanel::message, this, [this](const QString& m) { statusBar()->showMessage(m, 15000); });
  connect(comparePanel_, &ComparePanel::failed, this, &MainWindow::reportError);
  auto* compareDock = dock("dockCompare", tr("Compare"), comparePanel_, Qt::RightDockWidgetArea);
  tabifyDockWidget(solverDock, compareDock);
  solverDock->raise();

  analysisPanel_ = new AnalysisPanel(&doc_, scene_, this);
  analysisPanel_->setObjectName("analysisPanel");
  connect(analysisPanel_, &AnalysisPanel::message, this, [this](const QString& m) { statusBar()->showMessage(m, 15000); });
  auto* analysisDock = dock("dockAnalysis", tr("Realizability"), analysisPanel_, Qt::RightDockWidgetArea);
  tabifyDockWidget(compareDock, analysisDock);
  // The seed explorer beside them: its map is drawn on the guide.
  seedExplorer_ = new SeedExplorerPanel(&doc_, this);
  seedExplorer_->setObjectName("seedExplorerPanel");
  seedExplorer_->setMapSink([this](const std::vector<std::pair<Vec3, double>>& map) { scene_->setSeedMap(map); });
  connect(seedExplorer_, &SeedExplorerPanel::message, this, [this](const QString& m) { statusBar()->showMessage(m, 15000); });
  connect(&doc_, &Document::guideChanged, this, [this] { scene_->setSeedMap({}); });
  auto* seedsDock = dock("dockSeeds", tr("Seed explorer"), seedExplorer_, Qt::RightDockWidgetArea);
  tabifyDockWidget(analysisDock, seedsDock);
  solverDock->raise();

  // One current net for every dock and the Phase II selection; the parameter
  // domain and the 3D view share that selection.
  for (NetChoice* choice : findChildren<NetChoice*>()) choice->bindTo(currentNet_);
  selection_->setNet(currentNet_->index());
  connect(currentNet_, &CurrentNet::changed, selection_, &NetSelectionModel::setNet);
  // The parameter domain (i, j) drawn flat, in its own dock: the Phase II
  // selection editor and the Hazzidakis rectangle's picker.
  domainView_ = new ParamDomainView(&doc_, this);
  domainView_->setObjectName("paramDomainView");
  domainView_->setMinimumHeight(160);
  domainView_->setSelectionModel(selection_);
  domainView_->setNet(currentNet_->index());
  connect(currentNet_, &CurrentNet::changed, domainView_, &ParamDomainView::setNet);
  connect(domainView_, &ParamDomainView::rectangleSelected, analysisPanel_, &AnalysisPanel::setRectangle);
  connect(analysisPanel_, &AnalysisPanel::rectangleChanged, domainView_,
          [this](const ParamRect& r) { domainView_->setSelection(r); });
  domainView_->setSelection(analysisPanel_->rectangle());
  auto* domainDock = dock("dockDomain", tr("Parameter domain"), domainView_, Qt::LeftDockWidgetArea);
  scene_->setSelectionModel(selection_);
  toolsPanel_ = new ToolsPanel(&doc_, selection_, view_, scene_, this);
  toolsPanel_->setObjectName("toolsPanel");
  toolsPanel_->addActionRow(tr("Select"), {action("actionSelectMode"), action("actionGrowSelection"), action("actionClearSelection")});
  toolsPanel_->addActionRow(tr("Reflection"), {action("actionReflectStrict"), action("actionReflectRelaxed")});
  toolsPanel_->addActionRow(tr("Overlaps"), {action("actionSelectNewerOverlaps"), action("actionSelectOlderOverlaps")});
  toolsPanel_->addActionRow(tr("Cut, refine"), {action("actionCutCells"), action("actionSubdivide")});
  toolsPanel_->setTranslateAction(action("actionTranslateStrict"));
  toolsPanel_->setTranslateAction(action("actionTranslateRelaxed"));
  toolsPanel_->setBrushActions(action("actionPaintWeights"), action("actionResetWeights"));
  toolsPanel_->setPaintAllowed([this] { return !solverPanel_->isRunning() && !comparePanel_->isRunning(); });
  connect(toolsPanel_, &ToolsPanel::message, this, [this](const QString& m) { statusBar()->showMessage(m, 15000); });
  auto* designDock = dock("dockDesign", tr("Design tools"), toolsPanel_, Qt::LeftDockWidgetArea);
  tabifyDockWidget(phaseDock, designDock);
  phaseDock->raise();

  settingsPanel_ = new SettingsPanel(&doc_, this);
  settingsPanel_->setObjectName("settingsPanel");
  settingsPanel_->bindTo(currentNet_);
  bindOperation(settingsPanel_, "settings");
  auto* propertiesDock = dock("dockProperties", tr("Properties"), settingsPanel_, Qt::RightDockWidgetArea);

  undoView_ = new QUndoView(doc_.undoStack(), this);
  undoView_->setObjectName("undoView");
  undoView_->setEmptyLabel(tr("<opened>"));
  auto* historyDock = dock("dockHistory", tr("History"), undoView_, Qt::RightDockWidgetArea);
  tabifyDockWidget(propertiesDock, historyDock);
  propertiesDock->raise();
  // The left column in two groups, laid out afresh in order: the tools on
  // top (Initial net in front), below them the parameter domain with the
  // layers behind it.
  for (QDockWidget* d : {layersDock, toolsDock, phaseDock, designDock, domainDock}) removeDockWidget(d);
  addDockWidget(Qt::LeftDockWidgetArea, phaseDock);
  tabifyDockWidget(phaseDock, designDock);
  tabifyDockWidget(phaseDock, toolsDock);
  addDockWidget(Qt::LeftDockWidgetArea, domainDock, Qt::Vertical);
  tabifyDockWidget(domainDock, layersDock);
  for (QDockWidget* d : {layersDock, toolsDock, phaseDock, designDock, domainDock}) d->show();
  phaseDock->raise();
  domainDock->raise();
  layoutDocks_ = {phaseDock, solverDock};
  // Compact forms: the panels' FormGrids wrap a long label (form_grid.h)
  // instead of pushing the dock wider.
  for (QDockWidget* d : findChildren<QDockWidget*>()) {
    // A combo as wide as its longest entry ("Cauchy (two crossing curves)")
    // set the docks' minimum width; it shows the entry elided instead.
    for (QComboBox* c : d->findChildren<QComboBox*>()) {
      c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
      c->setMinimumContentsLength(10);
      c->setMinimumWidth(90);  // the cached minimum size hint still holds the longest entry
    }
  }
}

void MainWindow::applyDefaultDockSizes() {
  // The 3D view first, as in ParaView: the two dock columns take 22% of the
  // width each, the view the rest.
  const int w = width();
  resizeDocks(layoutDocks_, {std::max(220, w * 11 / 50), std::max(220, w * 11 / 50)}, Qt::Horizontal);
}

void MainWindow::showEvent(QShowEvent* e) {
  QMainWindow::showEvent(e);
  if (shownOnce_) return;
  shownOnce_ = true;
  // A layout the user saved is theirs; the default one gets its proportions
  // once the window has its size.
  if (!restoredLayout_) applyDefaultDockSizes();
  // Fit the camera once the view has its final size (after this event's layout).
  QTimer::singleShot(0, view_, &VtkView::resetCamera);
  QTimer::singleShot(0, this, &MainWindow::offerRecovery);
}

void MainWindow::updateActionStates() {
  // Each control says what it acts on where it is made (ui/app/operation_control.h).
  const bool hasNet = !doc_.nets().empty(), hasGuide = doc_.guide() != nullptr;
  for (QAction* a : findChildren<QAction*>()) {
    const ActsOn on = actsOn(a);
    if (on == ActsOn::Nothing) continue;
    a->setEnabled(on == ActsOn::Net ? hasNet : hasGuide);
    // A 3D mode that lost what it acts on ends, instead of staying on behind a greyed-out action.
    if (a->isCheckable() && !a->isEnabled()) a->setChecked(false);
  }
}

void MainWindow::openFile(const QString& path) {
  if (isBusy()) {
    statusBar()->showMessage(tr("Still loading the previous file…"), 3000);
    return;
  }
  if (isProjectPath(path) && !maybeDiscard()) return;
  statusBar()->showMessage(tr("Loading %1…").arg(path));
  QApplication::setOverrideCursor(Qt::BusyCursor);
  loading_ = std::make_shared<LoadedFile>();
  loadPermille_ = std::make_shared<std::atomic<int>>(0);
  loadProgress_->setValue(0);
  loadProgress_->show();
  loadCancel_->show();
  loadTimer_->start();
  loader_.start([path, out = loading_, permille = loadPermille_](const std::atomic<bool>& stop) {
    *out = readFileForOpening(path, [&stop, &permille](double f) {
      permille->store(static_cast<int>(1000 * f));
      return !stop.load();
    });
  });
}

bool MainWindow::isBusy() const { return loader_.isRunning() || scaleJob_.isRunning(); }

// Units and scale rebuild the guide (0.31 s for the 22k-vertex mushroom
// design; a scan of a million triangles would freeze the window), so the
// scaled state is made off the UI thread and pushed as one command when it
// is done. A design edit meanwhile wins: the scale, made from the state
// before it, is dropped and the user told.
void MainWindow::scaleInBackground(double factor, std::optional<LengthUnit> unit, std::function<void()> done) {
  if (scaleJob_.isRunning()) {
    statusBar()->showMessage(tr("The design is still being scaled"), 4000);
    return;
  }
  auto scaled = std::make_shared<ScaledDesign>();
  auto state = std::make_shared<DocumentState>(doc_.state());
  auto edited = std::make_shared<bool>(false);
  const QMetaObject::Connection watch =
      connect(doc_.undoStack(), &QUndoStack::indexChanged, this, [edited] { *edited = true; });
  QApplication::setOverrideCursor(Qt::BusyCursor);
  statusBar()->showMessage(tr("Scaling the design…"));
  scaleJob_.start([scaled, state, factor, unit](const std::atomic<bool>&) { *scaled = scaledDesign(*state, factor, unit); });
  disconnect(&scaleJob_, nullptr, this, nullptr);
  connect(&scaleJob_, &BackgroundJob::finished, this, [this, scaled, edited, watch, done = std::move(done)] {
    disconnect(watch);
    QApplication::restoreOverrideCursor();
    statusBar()->clearMessage();
    if (!scaleJob_.error().isEmpty()) {
      reportError(scaleJob_.error());
      return;
    }
    if (*edited) {
      reportError(tr("The design changed while it was being scaled, so nothing was scaled; run it again."));
      return;
    }
    doc_.push(new ReplaceStateCommand(&doc_, std::move(scaled->state), scaled->text));
    if (done) done();
  });
}

void MainWindow::fileLoaded() {
  QApplication::restoreOverrideCursor();
  loadTimer_->stop();
  loadProgress_->hide();
  loadCancel_->hide();
  LoadedFile f = *loading_;
  if (!loader_.error().isEmpty()) f.error = loader_.error();  // readFileForOpening reports its own; this is the unexpected
  if (f.cancelled) {
    statusBar()->showMessage(tr("Stopped reading %1; the design is unchanged").arg(f.path), 8000);
    return;
  }
  if (!f.ok()) {
    statusBar()->showMessage(tr("Could not open %1").arg(f.path), 5000);
    reportError(f.error);
    return;
  }
  GuideImportOptions options;
  if (f.kind == LoadedFile::Kind::Guide && f.guide && !f.guide->unitDeclared()) {
    // The file does not say what its numbers are: ask, as CAD importers do.
    const QString diagonal = QString::fromStdString(numberText(f.guide->boundingBox().diagonal()));
    const QString u = askUnit_(tr("%1 does not say its unit. Its bounding box has a diagonal of %2. "
                                  "What are its numbers in?").arg(QFileInfo(f.path).fileName(), diagonal),
                               QStringLiteral("mm"));
    if (u.isEmpty()) {
      statusBar()->showMessage(tr("Import of %1 cancelled; the design is unchanged").arg(f.path), 8000);
      return;
    }
    options.unit = parseLengthUnit(u.toStdString());
  }
  const QString msg = applyLoadedFile(doc_, f, options);
  addRecentFile(f.path);
  statusBar()->showMessage(f.warnings.isEmpty() ? msg : msg + " — " + f.warnings.join("; "), 8000);
}

bool MainWindow::saveTo(const QString& path) {
  QString p = path;
  if (QFileInfo(p).suffix().isEmpty()) p += ".wmd";
  const QString err = saveProjectReaction(doc_, p);
  if (!err.isEmpty()) {
    reportError(err);
    return false;
  }
  addRecentFile(p);
  statusBar()->showMessage(tr("Saved %1").arg(p), 5000);
  return true;
}

bool MainWindow::chooseNetExport(FileDialog kind, const char* suffix, int* net, QString* path) {
  *net = currentNet_->index();
  if (*net < 0 || *net >= static_cast<int>(doc_.nets().size())) {
    statusBar()->showMessage(tr("There is no net to export."), 5000);
    return false;
  }
  *path = chooseFile_(kind);
  if (path->isEmpty()) return false;
  if (QFileInfo(*path).suffix().isEmpty()) *path += QStringLiteral(".") + QLatin1String(suffix);
  return true;
}

void MainWindow::reportError(const QString& text) { showError_(tr("WireMesh Workbench"), text); }

bool MainWindow::maybeDiscard() {
  if (!doc_.isModified()) return true;
  switch (confirmDiscard_()) {
    case UnsavedChanges::Discard:
      return true;
    case UnsavedChanges::Cancel:
      return false;
    case UnsavedChanges::Save: {
      // Go on only once the work is safe: a cancelled dialog or a failed save stops.
      QString p = doc_.filePath();
      if (p.isEmpty()) p = chooseFile_(FileDialog::Save);
      return !p.isEmpty() && saveTo(p);
    }
  }
  return false;
}

void MainWindow::updateTitle() {
  const QString name = doc_.filePath().isEmpty() ? tr("untitled") : QFileInfo(doc_.filePath()).fileName();
  setWindowTitle(tr("%1[*] — WireMesh Workbench").arg(name));
  setWindowModified(doc_.isModified());
}

QStringList MainWindow::recentFiles() const { return QSettings().value("recentFiles").toStringList(); }

void MainWindow::addRecentFile(const QString& path) {
  QStringList list = recentFiles();
  const QString abs = QFileInfo(path).absoluteFilePath();
  list.removeAll(abs);
  list.prepend(abs);
  while (list.size() > kMaxRecentFiles) list.removeLast();
  QSettings().setValue("recentFiles", list);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  recentMenu_->clear();
  const QStringList list = recentFiles();
  for (const QString& p : list) {
    QAction* a = recentMenu_->addAction(QFileInfo(p).fileName());
    a->setToolTip(p);
    connect(a, &QAction::triggered, this, [this, p] { openFile(p); });
  }
  recentMenu_->setEnabled(!list.isEmpty());
}

void MainWindow::restoreWindowState() {
  QSettings s;
  if (s.contains("window/geometry")) restoreGeometry(s.value("window/geometry").toByteArray());
  // A layout saved by an older arrangement of the docks is not restored.
  if (s.contains("window/state")) restoredLayout_ = restoreState(s.value("window/state").toByteArray(), kLayoutVersion);
}

void MainWindow::saveWindowState() {
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState(kLayoutVersion));
}

void MainWindow::resetLayout() {
  restoreState(defaultState_, kLayoutVersion);
  for (QDockWidget* d : findChildren<QDockWidget*>()) {
    d->setFloating(false);
    d->show();
  }
  for (const char* front : {"dockPhaseOne", "dockSolver", "dockProperties"}) findChild<QDockWidget*>(front)->raise();
  applyDefaultDockSizes();
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!maybeDiscard()) {
    e->ignore();
    return;
  }
  saveWindowState();
  autosave_->discard();  // a clean exit leaves nothing to recover
  e->accept();
}

void MainWindow::runExport(const QString& busy, std::function<void()> work, std::function<void()> done) {
  if (exportJob_.isRunning()) {
    statusBar()->showMessage(tr("An export is still being written; try again in a moment."), 5000);
    return;
  }
  statusBar()->showMessage(busy);
  disconnect(&exportJob_, nullptr, this, nullptr);
  connect(&exportJob_, &BackgroundJob::finished, this, [this, done = std::move(done)] {
    if (!exportJob_.error().isEmpty()) reportError(exportJob_.error());
    else done();
  });
  exportJob_.start([work = std::move(work)](const std::atomic<bool>&) { work(); });
}

void MainWindow::offerRecovery() {
  if (!askRestore_) return;  // not asked (a screenshot run)
  for (const Autosave::Leftover& l : Autosave::leftovers()) {
    if (!askRestore_(l.project, l.written)) {
      Autosave::remove(l);
      continue;
    }
    const QString err = Autosave::restore(doc_, l);
    if (!err.isEmpty()) {
      reportError(tr("The autosaved design %1 could not be restored: %2").arg(l.autosave, err));
      continue;
    }
    statusBar()->showMessage(tr("Restored the design autosaved at %1; save it to keep it").arg(l.written.toString()), 15000);
    return;  // one design at a time; older leftovers stay for the next start
  }
}

void MainWindow::runRecipe(const QString& path) {
  if (recipeJob_.isRunning()) return;
  auto state = std::make_shared<DocumentState>(doc_.state());
  auto log = std::make_shared<std::string>();
  const QString projectPath = doc_.filePath();
  statusBar()->showMessage(tr("Running recipe %1…").arg(path));
  // The recipe runs on a private document in the worker; the design takes
  // its result as one command when it ends.
  recipeJob_.start([state, log, path, projectPath](const std::atomic<bool>&) {
    Document worker;
    worker.reset(*state);
    worker.setFilePath(projectPath);
    std::ostringstream out;
    runRecipeFile(worker, path, out);
    *log = out.str();
    *state = worker.state();
  });
  disconnect(&recipeJob_, nullptr, this, nullptr);
  connect(&recipeJob_, &BackgroundJob::finished, this, [this, state, log, path] {
    if (!recipeJob_.error().isEmpty()) {
      reportError(tr("Recipe %1: %2").arg(path, recipeJob_.error()));
      return;
    }
    doc_.push(new ReplaceStateCommand(&doc_, *state, tr("Run recipe %1").arg(QFileInfo(path).fileName())));
    const QStringList lines = QString::fromStdString(*log).split('\n', Qt::SkipEmptyParts);
    statusBar()->showMessage(tr("Ran recipe %1: %2").arg(QFileInfo(path).fileName(), lines.isEmpty() ? tr("no operations") : lines.last()),
                             15000);
  });
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (!e->mimeData()->hasUrls()) return;
  for (const QUrl& u : e->mimeData()->urls()) {
    const QString p = u.toLocalFile();
    if (isProjectPath(p) || isMeshPath(p)) {
      e->acceptProposedAction();
      return;
    }
  }
}

void MainWindow::dropEvent(QDropEvent* e) {
  for (const QUrl& u : e->mimeData()->urls()) {
    const QString p = u.toLocalFile();
    if (isProjectPath(p) || isMeshPath(p)) {
      openFile(p);
      e->acceptProposedAction();
      return;
    }
  }
}

}  // namespace wm::ui
