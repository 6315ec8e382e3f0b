#pragma once
/// \file vtk_view.hpp
/// The project's bridge from VTK 9.1 (built against Qt 5 on Debian 12) into a Qt 6
/// QOpenGLWidget: a vtkGenericOpenGLRenderWindow renders into the widget's framebuffer object,
/// and Qt mouse/wheel/key events drive a VTK interactor (orbit, pan, zoom).
/// See shared/docs/VTK-QT6.md for the facts this design rests on.
///
/// Thread contract: GUI thread only. All rendering happens inside paintGL(); call
/// requestRender() (a plain update()) to get a new frame.

#include <vtkSmartPointer.h>
#include <QOpenGLWidget>

#include <functional>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;
class vtkObject;

namespace exo::widgets {

class VtkView : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkView(QWidget* parent = nullptr);
  ~VtkView() override;

  /// The default surface format this bridge needs (OpenGL 3.2 core, depth 8, alpha 8, no
  /// stencil, no multisampling; see VTK-QT6.md). Call
  /// QSurfaceFormat::setDefaultFormat(VtkView::defaultFormat()) before the QApplication exists.
  static QSurfaceFormat defaultFormat();

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;

  /// Schedules a repaint (the render happens in paintGL).
  void requestRender() { update(); }
  /// Number of frames rendered so far and the duration of the last paintGL (VTK render + blit, ms).
  long long frameCount() const { return frames_; }
  double lastRenderMs() const { return lastRenderMs_; }

  /// Called after every render, inside paintGL (e.g. to update an FPS read-out).
  std::function<void()> onRendered;

  /// Forwards a VTK event to this view (used by the observer callback; not for callers).
  void handleVtkEvent(unsigned long eventId, void* callData);

 signals:
  /// A left click without drag at widget pixel `pos` (for picking by the owner).
  void clicked(QPoint pos);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void enterEvent(QEnterEvent* e) override;
  void leaveEvent(QEvent* e) override;

 private:
  void setEventPosition(const QPointF& p, Qt::KeyboardModifiers mods, int repeat = 0);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkRenderer> renderer_;
  bool painting_ = false;
  bool initialized_ = false;
  long long frames_ = 0;
  double lastRenderMs_ = 0;
  QPoint pressPos_;
  bool dragged_ = false;
};

}  // namespace exo::widgets
