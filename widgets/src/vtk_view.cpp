#include "exo/widgets/vtk_view.hpp"

#include "vtk_blit.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>

namespace exo::widgets {

namespace {
void forwardEvent(vtkObject* /*caller*/, unsigned long id, void* clientData, void* callData) {
  static_cast<VtkView*>(clientData)->handleVtkEvent(id, callData);
}
}  // namespace

QSurfaceFormat VtkView::defaultFormat() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(3, 2);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setDepthBufferSize(8);
  f.setAlphaBufferSize(8);
  f.setStencilBufferSize(0);
  f.setSamples(0);
  f.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  return f;
}

VtkView::VtkView(QWidget* parent) : QOpenGLWidget(parent) {
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->SetMultiSamples(0);  // MSAA costs ~35 ms a frame on llvmpipe (VTK-QT6.md)
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  window_->AddRenderer(renderer_);
  interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  interactor_->SetRenderWindow(window_);
  interactor_->EnableRenderOff();
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor_->SetInteractorStyle(style);

  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(&forwardEvent);
  cb->SetClientData(this);
  window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, cb);
  window_->AddObserver(vtkCommand::WindowIsCurrentEvent, cb);
  window_->AddObserver(vtkCommand::WindowFrameEvent, cb);
  interactor_->AddObserver(vtkCommand::RenderEvent, cb);

  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(200, 150);
}

VtkView::~VtkView() {
  // Release VTK's GL resources while Qt's context is still alive.
  if (initialized_ && context()) {
    makeCurrent();
    window_->Finalize();
    doneCurrent();
  }
  window_->RemoveAllObservers();
  interactor_->RemoveAllObservers();
}

vtkRenderer* VtkView::renderer() const {
  return renderer_;
}
vtkGenericOpenGLRenderWindow* VtkView::renderWindow() const {
  return window_;
}
vtkGenericRenderWindowInteractor* VtkView::interactor() const {
  return interactor_;
}

void VtkView::handleVtkEvent(unsigned long id, void* callData) {
  switch (id) {
    case vtkCommand::WindowMakeCurrentEvent:
      // Not QOpenGLWidget::makeCurrent(): that re-binds Qt's FBO behind VTK's state cache.
      if (context()) context()->makeCurrent(context()->surface());
      break;
    case vtkCommand::WindowIsCurrentEvent: {
      bool* current = static_cast<bool*>(callData);
      *current = context() != nullptr && QOpenGLContext::currentContext() == context();
      break;
    }
    case vtkCommand::WindowFrameEvent:
      if (!painting_) update();
      break;
    case vtkCommand::RenderEvent:
      update();
      break;
    default:
      break;
  }
}

void VtkView::initializeGL() {
  window_->SetOwnContext(0);
  window_->SetReadyForRendering(true);
  window_->OpenGLInitContext();
  const double dpr = devicePixelRatioF();
  const int w = static_cast<int>(width() * dpr), h = static_cast<int>(height() * dpr);
  window_->SetSize(w, h);
  interactor_->Initialize();
  interactor_->UpdateSize(w, h);
  initialized_ = true;
}

void VtkView::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  interactor_->UpdateSize(static_cast<int>(w * dpr), static_cast<int>(h * dpr));
  window_->SetSize(static_cast<int>(w * dpr), static_cast<int>(h * dpr));
}

void VtkView::paintGL() {
  if (!initialized_) return;
  painting_ = true;
  QElapsedTimer timer;
  timer.start();
  window_->SetReadyForRendering(true);
  window_->Render();
  // Copy VTK's display framebuffer into Qt's FBO.
  const double dpr = devicePixelRatioF();
  const int w = static_cast<int>(width() * dpr);
  const int h = static_cast<int>(height() * dpr);
  blitVtkToFramebuffer(window_, defaultFramebufferObject(), w, h);
  window_->SetReadyForRendering(false);
  lastRenderMs_ = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  ++frames_;
  painting_ = false;
  if (onRendered) onRendered();
}

void VtkView::setEventPosition(const QPointF& p, Qt::KeyboardModifiers mods, int repeat) {
  const double dpr = devicePixelRatioF();
  interactor_->SetEventInformationFlipY(
      static_cast<int>(p.x() * dpr), static_cast<int>(p.y() * dpr),
      (mods & Qt::ControlModifier) ? 1 : 0, (mods & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
  interactor_->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
}

void VtkView::mousePressEvent(QMouseEvent* e) {
  setEventPosition(e->position(), e->modifiers(), e->type() == QEvent::MouseButtonDblClick);
  pressPos_ = e->position().toPoint();
  dragged_ = false;
  switch (e->button()) {
    case Qt::LeftButton:
      interactor_->InvokeEvent(vtkCommand::LeftButtonPressEvent);
      break;
    case Qt::MiddleButton:
      interactor_->InvokeEvent(vtkCommand::MiddleButtonPressEvent);
      break;
    case Qt::RightButton:
      interactor_->InvokeEvent(vtkCommand::RightButtonPressEvent);
      break;
    default:
      break;
  }
}

void VtkView::mouseMoveEvent(QMouseEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  if ((e->position().toPoint() - pressPos_).manhattanLength() > 3) dragged_ = true;
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent);
}

void VtkView::mouseReleaseEvent(QMouseEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  switch (e->button()) {
    case Qt::LeftButton:
      interactor_->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
      if (!dragged_) emit clicked(e->position().toPoint());
      break;
    case Qt::MiddleButton:
      interactor_->InvokeEvent(vtkCommand::MiddleButtonReleaseEvent);
      break;
    case Qt::RightButton:
      interactor_->InvokeEvent(vtkCommand::RightButtonReleaseEvent);
      break;
    default:
      break;
  }
}

void VtkView::wheelEvent(QWheelEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  const int dy = e->angleDelta().y();
  if (dy > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
  if (dy < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
  e->accept();
}

void VtkView::keyPressEvent(QKeyEvent* e) {
  // Only 'r' (reset camera) and 'w'/'s' (wireframe/surface) reach VTK's style; keys such as
  // 'q'/'e' (exit) or '3' (stereo) must not act inside an application.
  const QString t = e->text();
  if (t == "r" || t == "w" || t == "s") {
    interactor_->SetKeyCode(t.at(0).toLatin1());
    interactor_->InvokeEvent(vtkCommand::KeyPressEvent);
    interactor_->InvokeEvent(vtkCommand::CharEvent);
    update();
    return;
  }
  QOpenGLWidget::keyPressEvent(e);
}

void VtkView::enterEvent(QEnterEvent* e) {
  interactor_->InvokeEvent(vtkCommand::EnterEvent);
  QOpenGLWidget::enterEvent(e);
}

void VtkView::leaveEvent(QEvent* e) {
  interactor_->InvokeEvent(vtkCommand::LeaveEvent);
  QOpenGLWidget::leaveEvent(e);
}

}  // namespace exo::widgets
