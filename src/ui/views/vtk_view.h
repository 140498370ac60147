#pragma once
// VtkView: a VTK render window hosted in a Qt6 QOpenGLWidget.
//
// Debian's VTK Qt module is built against Qt5, so we do not use
// QVTKOpenGLNativeWidget: a vtkGenericOpenGLRenderWindow renders into the
// widget's framebuffer inside paintGL (blit-to-current), and Qt mouse, wheel
// and key events are forwarded to a vtkGenericRenderWindowInteractor with a
// trackball-camera style. VTK's own render requests become update() calls, so
// all GL work happens in paintGL with the widget's context current.

#include <QOpenGLWidget>

#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;
class vtkObject;

namespace wm::ui {

class VtkView : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkView(QWidget* parent = nullptr);
  ~VtkView() override;

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;

  // The surface format VTK needs (OpenGL 3.2 core, depth, multisampling).
  // Call before the QApplication exists (see setupApplicationGraphics()).
  static void setDefaultSurfaceFormat();

  void resetCamera();
  // View conventions of ParaView/FreeCAD: looking from +X, −X, … along an axis
  // or from an isometric corner; perspective or parallel projection.
  enum class StandardView { PlusX, MinusX, PlusY, MinusY, PlusZ, MinusZ, Isometric };
  void setStandardView(StandardView v);
  void setParallelProjection(bool on);
  bool parallelProjection() const;
  // The rendered frame as the window shows it (RGB), for File › Save screenshot.
  QImage snapshot();
  vtkRenderer* axesRenderer() const { return axesRenderer_; }

  // While pick mode is on, a left click picks the visible surface under the
  // cursor and emits pointPicked (in world coordinates) instead of rotating.
  void setPickMode(bool on) { pickMode_ = on; }
  bool pickMode() const { return pickMode_; }
  // Picks at a widget position (logical pixels); false when nothing is there.
  bool pickAt(const QPointF& pos, double world[3]) const;

  // The view ray through a widget position: from the near clipping plane
  // towards the far one (world coordinates; direction not normalized).
  void rayAt(const QPointF& pos, double origin[3], double direction[3]) const;
  // Widget position (logical pixels) where a world point is drawn.
  QPointF project(const double world[3]) const;

  // Tool modes take the left button from the camera: Select emits one ray per
  // click (§4.2.2 "the designer selects wire mesh cells"); Paint emits a ray
  // on press and on every move while the button is held (§4.2.4 brush), then
  // rayReleased. The other buttons, the wheel and Alt+left still move the camera.
  enum class ToolMode { Navigate, Select, Paint };
  void setToolMode(ToolMode m) { toolMode_ = m; }
  ToolMode toolMode() const { return toolMode_; }

 signals:
  void pointPicked(double x, double y, double z);
  void rayPressed(const QPointF& pos, Qt::KeyboardModifiers modifiers);
  void rayDragged(const QPointF& pos);
  void rayReleased();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void keyReleaseEvent(QKeyEvent* e) override;
  void enterEvent(QEnterEvent* e) override;
  void leaveEvent(QEvent* e) override;

 private slots:
  void contextAboutToBeDestroyed();

 private:
  void releaseGraphics();  // while our context is current (context about to die)
  void setEventPosition(const QPointF& pos, Qt::KeyboardModifiers mods, int repeat = 0);
  static void onWindowEvent(vtkObject* caller, unsigned long eventId, void* clientData, void* callData);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkRenderer> axesRenderer_;  // the orientation axes in the corner
  void syncAxesCamera();
  bool glReady_ = false;
  bool pickMode_ = false;
  ToolMode toolMode_ = ToolMode::Navigate;
  bool toolDrag_ = false;
  bool toolPress_ = false;  // the left button went down as a tool click
};

// Sets the application attributes and default surface format the VTK views
// need. Must run before QApplication is constructed.
void setupApplicationGraphics();

}  // namespace wm::ui
