#pragma once
// MainWindow: wiring only. Menus and docks connect actions to reactions
// (reactions.h) and views to the Document; no design logic lives here.

#include <QMainWindow>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>

#include "document/document.h"
#include "ui/models/background_job.h"
#include "ui/app/operation_control.h"
#include "ui/app/reactions.h"

class QTreeView;
class QUndoView;
class QMenu;
class QLabel;
class QComboBox;
class QProgressBar;
class QTimer;
class QDateTime;
class QToolButton;

namespace wm::ui {

class VtkView;
class Autosave;
class DesignScene;
class LayerModel;
class SettingsPanel;
class PhaseOnePanel;
class SolverPanel;
class ComparePanel;
class SeedExplorerPanel;
class AnalysisPanel;
class ParamDomainView;
class NetSelectionModel;
class CurrentNet;
class ToolsPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Document* document() { return &doc_; }
  VtkView* view() const { return view_; }
  DesignScene* scene() const { return scene_; }
  LayerModel* layerModel() const { return layerModel_; }
  PhaseOnePanel* phaseOnePanel() const { return phaseOne_; }
  SolverPanel* solverPanel() const { return solverPanel_; }
  ComparePanel* comparePanel() const { return comparePanel_; }
  SeedExplorerPanel* seedExplorer() const { return seedExplorer_; }
  AnalysisPanel* analysisPanel() const { return analysisPanel_; }
  ToolsPanel* toolsPanel() const { return toolsPanel_; }
  NetSelectionModel* selectionModel() const { return selection_; }
  CurrentNet* currentNet() const { return currentNet_; }

  // Hooks that tests replace so no modal dialog ever blocks them.
  enum class FileDialog { Open, Save, ImportGuide, ExportGuide, ExportReport, ExportPattern, Recipe, ExportNet, Screenshot, ExportDxf, ExportFe, ExportRollLayout, ExportSeedMap };
  using FileChooser = std::function<QString(FileDialog)>;
  using MessageSink = std::function<void(const QString& title, const QString& text)>;
  // What to do with unsaved changes before they would be replaced.
  enum class UnsavedChanges { Save, Discard, Cancel };
  using DiscardQuestion = std::function<UnsavedChanges()>;
  void setFileChooser(FileChooser f) { chooseFile_ = std::move(f); }
  void setMessageSink(MessageSink f) { showError_ = std::move(f); }
  void setDiscardQuestion(DiscardQuestion f) { confirmDiscard_ = std::move(f); }
  // Whether to restore a crashed session's autosave (its project, when written).
  using RestoreQuestion = std::function<bool(const QString& project, const QDateTime& written)>;
  void setRestoreQuestion(RestoreQuestion f) { askRestore_ = std::move(f); }
  // Asks for a length unit (a guide whose file does not say, Edit › Convert
  // units): its symbol ("mm", "cm", "m", "in"), or empty when cancelled.
  using UnitQuestion = std::function<QString(const QString& question, const QString& current)>;
  void setUnitQuestion(UnitQuestion f) { askUnit_ = std::move(f); }
  // Asks for a positive number (Edit › Scale design); nullopt when cancelled.
  using NumberQuestion = std::function<std::optional<double>(const QString& question, double current)>;
  void setNumberQuestion(NumberQuestion f) { askNumber_ = std::move(f); }
  // Offers what crashed sessions left (on first show; tests call it directly).
  void offerRecovery();

  // Runs a recipe's operations on the design in the background, as one undo
  // step (File › Run recipe, `wiremesh --recipe`); returns at once.
  void runRecipe(const QString& path);
  bool recipeRunning() const { return recipeJob_.isRunning(); }
  bool exportRunning() const { return exportJob_.isRunning(); }
  Autosave* autosave() const { return autosave_; }

  // Opens a project or imports a mesh in the background; returns at once.
  void openFile(const QString& path);
  bool isBusy() const;
  QStringList recentFiles() const;

  QAction* action(const QString& objectName) const;

 protected:
  void closeEvent(QCloseEvent* e) override;
  void showEvent(QShowEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void createActions();
  void createFileMenu();
  void createEditMenu();
  void createNetMenu();
  void createViewMenu();
  void createHelpMenu();
  QAction* makeAction(const QString& name, const QString& text, const QKeySequence& key = {}, const char* operation = nullptr,
                      ActsOn on = ActsOn::Nothing);
  void createDocks();
  void updateActionStates();
  void restoreWindowState();
  void saveWindowState();
  void resetLayout();
  void updateTitle();
  void updateRecentMenu();
  void addRecentFile(const QString& path);
  void fileLoaded();
  bool maybeDiscard();
  bool saveTo(const QString& path);
  void reportError(const QString& text);
  // The current net and a file for exporting it (`suffix` added when the
  // name has none); false when there is no net or the user cancelled.
  bool chooseNetExport(FileDialog kind, const char* suffix, int* net, QString* path);

  Document doc_;
  VtkView* view_ = nullptr;
  DesignScene* scene_ = nullptr;
  LayerModel* layerModel_ = nullptr;
  QTreeView* layerTree_ = nullptr;
  QUndoView* undoView_ = nullptr;
  SettingsPanel* settingsPanel_ = nullptr;
  PhaseOnePanel* phaseOne_ = nullptr;
  SolverPanel* solverPanel_ = nullptr;
  ComparePanel* comparePanel_ = nullptr;
  SeedExplorerPanel* seedExplorer_ = nullptr;
  AnalysisPanel* analysisPanel_ = nullptr;
  ParamDomainView* domainView_ = nullptr;
  ToolsPanel* toolsPanel_ = nullptr;
  NetSelectionModel* selection_ = nullptr;
  QComboBox* exampleBox_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QLabel* statusGuide_ = nullptr;
  QProgressBar* loadProgress_ = nullptr;  // while a file loads, with loadCancel_
  QToolButton* loadCancel_ = nullptr;
  QTimer* loadTimer_ = nullptr;
  std::shared_ptr<std::atomic<int>> loadPermille_;  // the reader's progress, 0…1000
  BackgroundJob loader_;                 // reads a file off the UI thread
  std::shared_ptr<LoadedFile> loading_;  // what it read
  QByteArray defaultState_;
  QList<QDockWidget*> layoutDocks_;  // one dock of each column, for the default widths
  bool shownOnce_ = false, restoredLayout_ = false;
  void applyDefaultDockSizes();

  FileChooser chooseFile_;
  MessageSink showError_;
  CurrentNet* currentNet_ = nullptr;
  DiscardQuestion confirmDiscard_;
  RestoreQuestion askRestore_;
  UnitQuestion askUnit_;
  NumberQuestion askNumber_;
  Autosave* autosave_ = nullptr;
  BackgroundJob recipeJob_;
  BackgroundJob scaleJob_;  // Convert units, Guide unit, Scale design
  void scaleInBackground(double factor, std::optional<LengthUnit> unit, std::function<void()> done);
  BackgroundJob exportJob_;  // pattern and net files, written off the UI thread
  void runExport(const QString& busy, std::function<void()> work, std::function<void()> done);
};

}  // namespace wm::ui
