#pragma once
// PhaseOnePanel: the Phase I tools (§4.1) — draw curves on the guide (plane
// section, geodesic, picked polyline) and integrate a net from them (Cauchy,
// zig-zag, translation surface). The computation runs in a worker thread; the
// result enters the document as one undoable command, and the fronts' stop
// points appear as markers in the 3D view.

#include <QWidget>

#include <functional>
#include <memory>

#include <vtkSmartPointer.h>

#include "operations/design_tools.h"
#include "ui/models/background_job.h"

class QComboBox;
class QLineEdit;
class QDoubleSpinBox;
class QSpinBox;
class QCheckBox;
class QPushButton;
class QLabel;
class vtkImplicitPlaneWidget2;
class vtkImplicitPlaneRepresentation;

namespace wm::ui {

class VtkView;
class DesignScene;

class PhaseOnePanel : public QWidget {
  Q_OBJECT
 public:
  PhaseOnePanel(Document* doc, VtkView* view, DesignScene* scene, QWidget* parent = nullptr);
  ~PhaseOnePanel() override;

  // The curve editor's fields, for tests and scripting of the panel.
  void setCurveKind(CurveRequest::Kind kind);
  void setPointText(const QString& xyz);
  void setVectorText(const QString& xyz);
  void setPolylineText(const QString& text);
  void setLength(double length);
  void setMethod(IntegrationMethod m);
  void setCurves(int a, int b);
  void setAngleDegrees(double deg);

  bool isBusy() const;
  // The interactive plane widget for plane sections (§4.1 (i)).
  void setPlaneWidgetVisible(bool on);
  bool planeWidgetVisible() const;
  // Moves the widget's plane (as a drag would) and syncs the fields.
  void setWidgetPlane(const Vec3& origin, const Vec3& normal);
  const QString& lastMessage() const { return lastMessage_; }

 public slots:
  void addCurve();       // starts the job; returns at once
  void integrate();      // starts the job; returns at once

 signals:
  void message(const QString& text);  // for the status bar
  void failed(const QString& text);   // for an error dialog

 private:
  void refreshCurveLists();
  void updateCurveFields();
  void pointPicked(double x, double y, double z);
  void runJob(std::function<std::function<void()>()> work);
  void finish(const QString& text);

  Document* doc_;
  VtkView* view_;
  DesignScene* scene_;
  QComboBox* curveKind_;
  QLineEdit* point_;
  QLineEdit* vector_;
  QLineEdit* polyline_;
  QDoubleSpinBox* length_;
  QCheckBox* closed_;
  QLineEdit* angles_;
  QPushButton* pick_;
  QCheckBox* planeWidgetToggle_;
  QComboBox* method_;
  QComboBox* curveA_;
  QComboBox* curveB_;
  QDoubleSpinBox* angle_;
  QSpinBox* extent_;
  QLineEdit* startAt_;  // Cauchy: the crossing to start at (IntegrationOptions::cauchyAt)
  QPushButton* addCurveButton_;
  QPushButton* integrateButton_;
  QLabel* result_;
  BackgroundJob job_;
  std::shared_ptr<std::function<void()>> apply_;  // what the finished job does on the UI thread
  QString lastMessage_;
  vtkSmartPointer<vtkImplicitPlaneWidget2> planeWidget_;
  vtkSmartPointer<vtkImplicitPlaneRepresentation> planeRep_;
  void syncFromPlaneWidget();
};

}  // namespace wm::ui
