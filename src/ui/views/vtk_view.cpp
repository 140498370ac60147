#include "ui/views/vtk_view.h"

#include <QCoreApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <vtkAxesActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

namespace wm::ui {
namespace {

// Trackball camera without the keys that would quit, go stereo or pick through
// VTK's defaults; 'r' resets the camera, 'w'/'s' toggle wireframe/surface.
class WorkbenchInteractorStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static WorkbenchInteractorStyle* New();
  vtkTypeMacro(WorkbenchInteractorStyle, vtkInteractorStyleTrackballCamera)
  void OnChar() override {
    switch (this->Interactor->GetKeyCode()) {
      case 'r':
      case 'R':
      case 'w':
      case 'W':
      case 's':
      case 'S':
        vtkInteractorStyleTrackballCamera::OnChar();
        break;
      default:
        break;
    }
  }
};
vtkStandardNewMacro(WorkbenchInteractorStyle);

}  // namespace

void VtkView::setDefaultSurfaceFormat() {
  QSurfaceFormat fmt;
  fmt.setRenderableType(QSurfaceFormat::OpenGL);
  fmt.setVersion(3, 2);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  fmt.setRedBufferSize(8);
  fmt.setGreenBufferSize(8);
  fmt.setBlueBufferSize(8);
  fmt.setAlphaBufferSize(8);
  fmt.setDepthBufferSize(24);
  fmt.setStencilBufferSize(8);
  fmt.setSamples(0);  // VTK does its own FXAA-free rendering into an offscreen FBO
  QSurfaceFormat::setDefaultFormat(fmt);
}

void setupApplicationGraphics() {
  // Docks may float and re-parent GL widgets; shared contexts keep VTK's
  // resources valid across that.
  QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  VtkView::setDefaultSurfaceFormat();
}

VtkView::VtkView(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(200, 150);

  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();

  window_->SetOwnContext(false);
  window_->SetFrameBlitModeToBlitToCurrent();
  window_->SetReadyForRendering(false);
  window_->SetMultiSamples(0);
  window_->AddRenderer(renderer_);
  window_->SetInteractor(interactor_);
  interactor_->SetRenderWindow(window_);
  // The interactor must not render by itself: it asks us (RenderEvent → update()).
  interactor_->EnableRenderOff();
  vtkNew<WorkbenchInteractorStyle> style;
  style->SetDefaultRenderer(renderer_);
  interactor_->SetInteractorStyle(style);

  renderer_->SetBackground(0.93, 0.94, 0.96);
  renderer_->SetBackground2(0.70, 0.74, 0.80);
  renderer_->GradientBackgroundOn();
  // Key, fill and back lights: relief reads better than under a lone headlight.
  vtkNew<vtkLightKit> lights;
  lights->SetKeyLightIntensity(0.85);
  lights->AddLightsToRenderer(renderer_);

  // Orientation axes in the lower-left corner (ParaView's convention): a
  // renderer of its own on the top layer, its camera turned with the main one
  // in paintGL, taking no mouse input.
  window_->SetNumberOfLayers(2);
  axesRenderer_ = vtkSmartPointer<vtkRenderer>::New();
  axesRenderer_->SetLayer(1);
  axesRenderer_->SetViewport(0.0, 0.0, 0.14, 0.2);
  axesRenderer_->InteractiveOff();
  vtkNew<vtkAxesActor> axes;
  axes->SetShaftTypeToCylinder();
  axes->SetTotalLength(1.0, 1.0, 1.0);
  axesRenderer_->AddActor(axes);
  window_->AddRenderer(axesRenderer_);

  auto observe = [this](vtkObject* obj, unsigned long event) {
    vtkNew<vtkCallbackCommand> cb;
    cb->SetClientData(this);
    cb->SetCallback(&VtkView::onWindowEvent);
    obj->AddObserver(event, cb);
  };
  observe(window_, vtkCommand::WindowMakeCurrentEvent);
  observe(window_, vtkCommand::WindowIsCurrentEvent);
  observe(interactor_, vtkCommand::RenderEvent);
}

VtkView::~VtkView() {
  // QOpenGLWidget's destructor destroys the context after ours has run: stop
  // listening first, or the context's signal would call into a half-destroyed view.
  if (context()) disconnect(context(), nullptr, this, nullptr);
  if (glReady_ && context()) {
    makeCurrent();
    releaseGraphics();
    doneCurrent();
  }
}

vtkRenderer* VtkView::renderer() const { return renderer_; }
vtkGenericOpenGLRenderWindow* VtkView::renderWindow() const { return window_; }
vtkGenericRenderWindowInteractor* VtkView::interactor() const { return interactor_; }

void VtkView::onWindowEvent(vtkObject*, unsigned long eventId, void* clientData, void* callData) {
  auto* self = static_cast<VtkView*>(clientData);
  switch (eventId) {
    case vtkCommand::WindowMakeCurrentEvent:
      if (self->context() && QOpenGLContext::currentContext() != self->context()) self->makeCurrent();
      break;
    case vtkCommand::WindowIsCurrentEvent:
      *static_cast<bool*>(callData) =
          self->context() != nullptr && QOpenGLContext::currentContext() == self->context();
      break;
    case vtkCommand::RenderEvent:
      self->update();
      break;
    default:
      break;
  }
}

void VtkView::initializeGL() {
  // Called again with a new context after re-parenting (a floating dock):
  // release what belonged to the old context first.
  if (glReady_) releaseGraphics();
  window_->SetReadyForRendering(true);
  window_->InitializeFromCurrentContext();
  window_->SetReadyForRendering(false);
  glReady_ = true;
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &VtkView::contextAboutToBeDestroyed,
          Qt::UniqueConnection);
}

void VtkView::contextAboutToBeDestroyed() {
  makeCurrent();
  releaseGraphics();
  doneCurrent();
}

void VtkView::releaseGraphics() {
  if (!glReady_) return;
  window_->SetReadyForRendering(true);
  renderer_->ReleaseGraphicsResources(window_);
  window_->Finalize();
  window_->SetReadyForRendering(false);
  glReady_ = false;
}

void VtkView::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  const int pw = static_cast<int>(w * dpr + 0.5), ph = static_cast<int>(h * dpr + 0.5);
  window_->SetSize(pw, ph);
  interactor_->SetSize(pw, ph);
}

void VtkView::paintGL() {
  if (!glReady_) return;
  const double dpr = devicePixelRatioF();
  const int pw = static_cast<int>(width() * dpr + 0.5), ph = static_cast<int>(height() * dpr + 0.5);
  int* size = window_->GetSize();
  if (size[0] != pw || size[1] != ph) {
    window_->SetSize(pw, ph);
    interactor_->SetSize(pw, ph);
  }
  syncAxesCamera();
  window_->SetReadyForRendering(true);
  // Qt touches GL state between our frames; VTK caches state, so resync it.
  window_->GetState()->Reset();
  window_->GetState()->Push();
  window_->Render();
  window_->GetState()->Pop();
  window_->SetReadyForRendering(false);
}

void VtkView::syncAxesCamera() {
  vtkCamera* main = renderer_->GetActiveCamera();
  vtkCamera* cam = axesRenderer_->GetActiveCamera();
  double dir[3];
  main->GetDirectionOfProjection(dir);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(-4 * dir[0], -4 * dir[1], -4 * dir[2]);
  cam->SetViewUp(main->GetViewUp());
  cam->ParallelProjectionOn();
  cam->SetParallelScale(1.6);
  axesRenderer_->ResetCameraClippingRange();
}

void VtkView::setStandardView(StandardView v) {
  // From where the camera looks: along the axis towards the origin (+X: from
  // the +x side), z up except when looking along z (then y up).
  vtkCamera* cam = renderer_->GetActiveCamera();
  double pos[3] = {0, 0, 0}, up[3] = {0, 0, 1};
  switch (v) {
    case StandardView::PlusX: pos[0] = 1; break;
    case StandardView::MinusX: pos[0] = -1; break;
    case StandardView::PlusY: pos[1] = 1; break;
    case StandardView::MinusY: pos[1] = -1; break;
    case StandardView::PlusZ: pos[2] = 1, up[1] = 1, up[2] = 0; break;
    case StandardView::MinusZ: pos[2] = -1, up[1] = 1, up[2] = 0; break;
    case StandardView::Isometric: pos[0] = 1, pos[1] = -1, pos[2] = 1; break;
  }
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(pos);
  cam->SetViewUp(up);
  renderer_->ResetCamera();
  update();
}

void VtkView::setParallelProjection(bool on) {
  renderer_->GetActiveCamera()->SetParallelProjection(on);
  renderer_->ResetCamera();
  update();
}

bool VtkView::parallelProjection() const { return renderer_->GetActiveCamera()->GetParallelProjection() != 0; }

QImage VtkView::snapshot() {
  // The framebuffer's alpha is what blending left and its colours are not
  // premultiplied by it: read them as the opaque widget shows them.
  QImage frame = grabFramebuffer();
  frame.reinterpretAsFormat(QImage::Format_RGB32);
  return frame.convertToFormat(QImage::Format_RGB32);
}

void VtkView::resetCamera() {
  // An oblique view from the front-right, z up: shows relief better than a
  // view straight down an axis. ResetCamera keeps the direction, fits bounds.
  vtkCamera* cam = renderer_->GetActiveCamera();
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(1.0, -1.6, 1.1);
  cam->SetViewUp(0, 0, 1);
  renderer_->ResetCamera();
  update();
}

void VtkView::setEventPosition(const QPointF& pos, Qt::KeyboardModifiers mods, int repeat) {
  const double dpr = devicePixelRatioF();
  interactor_->SetEventInformationFlipY(static_cast<int>(pos.x() * dpr + 0.5), static_cast<int>(pos.y() * dpr + 0.5),
                                        (mods & Qt::ControlModifier) ? 1 : 0, (mods & Qt::ShiftModifier) ? 1 : 0,
                                        0, repeat);
  interactor_->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
}

bool VtkView::pickAt(const QPointF& pos, double world[3]) const {
  const double dpr = devicePixelRatioF();
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.0005);
  // VTK's display origin is the bottom-left corner.
  const double x = pos.x() * dpr, y = (height() - pos.y()) * dpr;
  if (!picker->Pick(x, y, 0, renderer_)) return false;
  picker->GetPickPosition(world);
  return true;
}

void VtkView::rayAt(const QPointF& pos, double origin[3], double direction[3]) const {
  const double dpr = devicePixelRatioF();
  const double x = pos.x() * dpr, y = (height() - pos.y()) * dpr;
  double ends[2][4];
  for (int k = 0; k < 2; ++k) {
    renderer_->SetDisplayPoint(x, y, k);  // depth 0: near plane, 1: far plane
    renderer_->DisplayToWorld();
    renderer_->GetWorldPoint(ends[k]);
    for (int c = 0; c < 3; ++c) ends[k][c] /= ends[k][3];
  }
  for (int c = 0; c < 3; ++c) {
    origin[c] = ends[0][c];
    direction[c] = ends[1][c] - ends[0][c];
  }
}

QPointF VtkView::project(const double world[3]) const {
  renderer_->SetWorldPoint(world[0], world[1], world[2], 1.0);
  renderer_->WorldToDisplay();
  double d[3];
  renderer_->GetDisplayPoint(d);
  const double dpr = devicePixelRatioF();
  return {d[0] / dpr, height() - d[1] / dpr};
}

void VtkView::mousePressEvent(QMouseEvent* e) {
  if (pickMode_ && e->button() == Qt::LeftButton) {
    double w[3];
    if (pickAt(e->position(), w)) emit pointPicked(w[0], w[1], w[2]);
    return;
  }
  // Alt+left still turns the camera in a tool mode.
  if (toolMode_ != ToolMode::Navigate && e->button() == Qt::LeftButton && !(e->modifiers() & Qt::AltModifier)) {
    toolDrag_ = toolMode_ == ToolMode::Paint;
    toolPress_ = true;
    emit rayPressed(e->position(), e->modifiers());
    return;
  }
  setEventPosition(e->position(), e->modifiers());
  switch (e->button()) {
    case Qt::LeftButton: interactor_->InvokeEvent(vtkCommand::LeftButtonPressEvent, e); break;
    case Qt::MiddleButton: interactor_->InvokeEvent(vtkCommand::MiddleButtonPressEvent, e); break;
    case Qt::RightButton: interactor_->InvokeEvent(vtkCommand::RightButtonPressEvent, e); break;
    default: break;
  }
}

void VtkView::mouseDoubleClickEvent(QMouseEvent* e) {
  setEventPosition(e->position(), e->modifiers(), 1);
  if (e->button() == Qt::LeftButton) interactor_->InvokeEvent(vtkCommand::LeftButtonPressEvent, e);
}

void VtkView::mouseReleaseEvent(QMouseEvent* e) {
  if (toolDrag_ && e->button() == Qt::LeftButton) {
    toolDrag_ = toolPress_ = false;
    emit rayReleased();
    return;
  }
  if (toolPress_ && e->button() == Qt::LeftButton) {
    toolPress_ = false;
    return;
  }
  setEventPosition(e->position(), e->modifiers());
  switch (e->button()) {
    case Qt::LeftButton: interactor_->InvokeEvent(vtkCommand::LeftButtonReleaseEvent, e); break;
    case Qt::MiddleButton: interactor_->InvokeEvent(vtkCommand::MiddleButtonReleaseEvent, e); break;
    case Qt::RightButton: interactor_->InvokeEvent(vtkCommand::RightButtonReleaseEvent, e); break;
    default: break;
  }
}

void VtkView::mouseMoveEvent(QMouseEvent* e) {
  if (toolDrag_) {
    emit rayDragged(e->position());
    return;
  }
  setEventPosition(e->position(), e->modifiers());
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent, e);
}

void VtkView::wheelEvent(QWheelEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  const int dy = e->angleDelta().y();
  if (dy > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, e);
  if (dy < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, e);
  e->accept();
}

void VtkView::keyPressEvent(QKeyEvent* e) {
  const QString text = e->text();
  const char ascii = text.isEmpty() ? 0 : text.at(0).toLatin1();
  const QByteArray sym = text.toLatin1();
  interactor_->SetKeyEventInformation((e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                      (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, ascii,
                                      e->isAutoRepeat() ? 1 : 0, sym.isEmpty() ? nullptr : sym.constData());
  interactor_->InvokeEvent(vtkCommand::KeyPressEvent, e);
  if (ascii) interactor_->InvokeEvent(vtkCommand::CharEvent, e);
  QOpenGLWidget::keyPressEvent(e);
}

void VtkView::keyReleaseEvent(QKeyEvent* e) {
  const QString text = e->text();
  const char ascii = text.isEmpty() ? 0 : text.at(0).toLatin1();
  interactor_->SetKeyEventInformation((e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                      (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, ascii, 0, nullptr);
  interactor_->InvokeEvent(vtkCommand::KeyReleaseEvent, e);
  QOpenGLWidget::keyReleaseEvent(e);
}

void VtkView::enterEvent(QEnterEvent* e) {
  interactor_->InvokeEvent(vtkCommand::EnterEvent, e);
  QOpenGLWidget::enterEvent(e);
}

void VtkView::leaveEvent(QEvent* e) {
  interactor_->InvokeEvent(vtkCommand::LeaveEvent, e);
  QOpenGLWidget::leaveEvent(e);
}

}  // namespace wm::ui
