#pragma once
// ToolsPanel: the Phase II design loop in one dock (§4.2) — the shared
// selection and how to make it (pick in 3D, drag in the parameter domain),
// adding material (reflection; the translational surface tool from a
// boundary run along a profile curve), cutting, subdivision, and the weight
// brush. The tools themselves are document operations (operations/net_operations.h,
// operations/paint_weights.h) behind the main window's actions; this panel holds
// their parameters and turns clicks in the 3D view into selections and brush
// strokes.

#include <QWidget>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "design/net_edits.h"
#include "design/net_selection.h"
#include "design/weight_brush.h"
#include "operations/design_tools.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QHBoxLayout;
class QVBoxLayout;

namespace wm::ui {

class DesignScene;
class NetSelectionModel;
class VtkView;

class ToolsPanel : public QWidget {
  Q_OBJECT
 public:
  ToolsPanel(Document* doc, NetSelectionModel* selection, VtkView* view, DesignScene* scene, QWidget* parent = nullptr);

  // Buttons for the main window's actions, in rows under a heading, above the
  // translation and brush groups; and the buttons inside those groups.
  void addActionRow(const QString& heading, const QList<QAction*>& actions);
  void setTranslateAction(QAction* translate);
  void setBrushActions(QAction* paint, QAction* reset);

  // The translational surface tool's inputs.
  std::optional<BoundaryRun> chosenRun() const;
  int chosenProfile() const;  // curve index, −1: none
  int rows() const;           // 0: as far as the profile goes
  QComboBox* runBox() const { return runs_; }
  QComboBox* profileBox() const { return profiles_; }

  // The brush (§4.2.4).
  WeightBrush brush() const;
  QComboBox* brushModeBox() const { return mode_; }
  QDoubleSpinBox* radiusBox() const { return radius_; }
  QDoubleSpinBox* strengthBox() const { return strength_; }

  // 3D view modes (the main window's checkable actions call these).
  void setSelecting(bool on);
  void setPainting(bool on);
  // Whether the brush may change W now (not while a solver reads it).
  void setPaintAllowed(std::function<bool()> allowed) { paintAllowed_ = std::move(allowed); }

 signals:
  void message(const QString& text);

 private:
  void refreshRuns();  // the net changed: list its runs again
  void showRuns();     // the list, with the selected edge's run chosen
  void refreshProfiles();
  void describeSelection();
  void pressed(const QPointF& pos, Qt::KeyboardModifiers mods);
  void dragged(const QPointF& pos);
  void dab(const QPointF& pos);

  Document* doc_;
  NetSelectionModel* selection_;
  VtkView* view_;
  DesignScene* scene_;
  QLabel* summary_;
  QComboBox* runs_;
  std::vector<BoundaryRun> runList_, allRuns_;
  int runsNet_ = -1;
  std::optional<ParamEdge> runsEdge_;
  QComboBox* profiles_;
  QSpinBox* rows_;
 public:
  QSpinBox* rowsBox() const { return rows_; }

 private:
  QComboBox* mode_;
  QDoubleSpinBox* radius_;
  QDoubleSpinBox* strength_;
  QDoubleSpinBox* maxWeight_;
  QVBoxLayout* actionsLayout_;
  QHBoxLayout* translateButtons_;
  QHBoxLayout* brushButtons_;
  bool selecting_ = false, painting_ = false;
  int stroke_ = 0;
  std::optional<Vec3> lastDab_;
  std::function<bool()> paintAllowed_;
  std::shared_ptr<GuideContext> context_;  // the guide's BVH for the brush's rays
};

}  // namespace wm::ui
