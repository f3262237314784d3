// A QOpenGLWidget hosting a vtkGenericOpenGLRenderWindow (what VTK's Qt 5-only
// QVTKOpenGLNativeWidget does; see docs/rendering-on-debian.md, "Qt 6 GUI hosting VTK").
// VTK renders only inside paintGL and blits into the widget's FBO; mouse and wheel events are
// forwarded to a vtkGenericRenderWindowInteractor (trackball camera in 3-D renderers, pan/zoom
// in renderers with a parallel projection).
#pragma once
#include <QOpenGLWidget>
#include <functional>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;

namespace bedlab::gui {

class VtkViewWidget : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkViewWidget(QWidget* parent = nullptr, bool interactive = true);
  ~VtkViewWidget() override;
  vtkGenericOpenGLRenderWindow* render_window();
  // Called at the start of every paintGL, with the GL context current (update the scene here).
  void set_before_render(std::function<void()> f) { before_render_ = std::move(f); }
  // Wall time of the last paintGL, ms (VTK render + blit).
  double last_render_ms() const { return last_render_ms_; }
  long long frames_rendered() const { return frames_; }

 signals:
  void rendered();       // after each paintGL
  void camera_changed(); // the user moved the camera with the mouse

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  void on_make_current(vtkObject*, unsigned long, void*);
  void on_is_current(vtkObject*, unsigned long, void* data);
  void forward(QMouseEvent* e, unsigned long vtk_event);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  std::function<void()> before_render_;
  bool interactive_ = true;
  double last_render_ms_ = 0;
  long long frames_ = 0;
};

}  // namespace bedlab::gui
