#include "qt/vtk_view_widget.h"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

namespace bedlab::gui {
namespace {
// Left drag rotates in a perspective renderer and pans in a parallel-projection one (the gas
// slice); right drag and the wheel zoom; middle drag pans.
class BedInteractorStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static BedInteractorStyle* New();
  vtkTypeMacro(BedInteractorStyle, vtkInteractorStyleTrackballCamera);
  void OnLeftButtonDown() override {
    const int* p = this->Interactor->GetEventPosition();
    this->FindPokedRenderer(p[0], p[1]);
    if (this->CurrentRenderer && this->CurrentRenderer->GetActiveCamera()->GetParallelProjection()) {
      this->GrabFocus(this->EventCallbackCommand);
      this->StartPan();
    } else {
      vtkInteractorStyleTrackballCamera::OnLeftButtonDown();
    }
  }
  void OnLeftButtonUp() override {
    if (this->State == VTKIS_PAN) {
      this->EndPan();
      if (this->Interactor) this->ReleaseFocus();
    } else {
      vtkInteractorStyleTrackballCamera::OnLeftButtonUp();
    }
  }
};
vtkStandardNewMacro(BedInteractorStyle);
}  // namespace

VtkViewWidget::VtkViewWidget(QWidget* parent, bool interactive) : QOpenGLWidget(parent), interactive_(interactive) {
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->SetReadyForRendering(false);
  window_->SetFrameBlitModeToBlitToCurrent();
  window_->SetMultiSamples(0);
  window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &VtkViewWidget::on_make_current);
  window_->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &VtkViewWidget::on_is_current);
  interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  interactor_->SetRenderWindow(window_);
  interactor_->EnableRenderOff();  // VTK renders only inside paintGL; we call update()
  vtkNew<BedInteractorStyle> style;
  interactor_->SetInteractorStyle(style);
  setMouseTracking(false);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(200, 150);
}

vtkGenericOpenGLRenderWindow* VtkViewWidget::render_window() { return window_; }

VtkViewWidget::~VtkViewWidget() {
  makeCurrent();
  window_->Finalize();
  doneCurrent();
}

void VtkViewWidget::on_make_current(vtkObject*, unsigned long, void*) {
  // Only if not already current: an unconditional makeCurrent() rebinds Qt's FBO behind VTK.
  if (QOpenGLContext::currentContext() != context()) makeCurrent();
}

void VtkViewWidget::on_is_current(vtkObject*, unsigned long, void* data) {
  *static_cast<bool*>(data) = QOpenGLContext::currentContext() == context();
}

void VtkViewWidget::initializeGL() {
  window_->SetOwnContext(false);
  window_->SetReadyForRendering(true);
  window_->InitializeFromCurrentContext();
  window_->SetReadyForRendering(false);
}

void VtkViewWidget::resizeGL(int w, int h) {
  const double r = devicePixelRatioF();
  window_->SetSize(int(w * r), int(h * r));
  interactor_->UpdateSize(int(w * r), int(h * r));
}

void VtkViewWidget::paintGL() {
  QElapsedTimer t;
  t.start();
  if (before_render_) before_render_();
  const double r = devicePixelRatioF();
  window_->SetSize(int(width() * r), int(height() * r));
  // Qt has bound this widget's FBO (its id changes on resize): tell VTK's state cache.
  window_->GetState()->ResetFramebufferBindings();
  window_->SetReadyForRendering(true);
  window_->Render();
  window_->SetReadyForRendering(false);
  last_render_ms_ = double(t.nsecsElapsed()) * 1e-6;
  ++frames_;
  emit rendered();
}

void VtkViewWidget::forward(QMouseEvent* e, unsigned long vtk_event) {
  if (!interactive_) return;
  const double r = devicePixelRatioF();
  const QPointF p = e->position();
  interactor_->SetEventInformationFlipY(int(p.x() * r), int(p.y() * r),
                                        (e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                        (e->modifiers() & Qt::ShiftModifier) ? 1 : 0);
  interactor_->InvokeEvent(vtk_event, e);
  update();
  if (vtk_event == vtkCommand::MouseMoveEvent && e->buttons() != Qt::NoButton) emit camera_changed();
}

void VtkViewWidget::mousePressEvent(QMouseEvent* e) {
  switch (e->button()) {
    case Qt::LeftButton: forward(e, vtkCommand::LeftButtonPressEvent); break;
    case Qt::RightButton: forward(e, vtkCommand::RightButtonPressEvent); break;
    case Qt::MiddleButton: forward(e, vtkCommand::MiddleButtonPressEvent); break;
    default: break;
  }
}

void VtkViewWidget::mouseReleaseEvent(QMouseEvent* e) {
  switch (e->button()) {
    case Qt::LeftButton: forward(e, vtkCommand::LeftButtonReleaseEvent); break;
    case Qt::RightButton: forward(e, vtkCommand::RightButtonReleaseEvent); break;
    case Qt::MiddleButton: forward(e, vtkCommand::MiddleButtonReleaseEvent); break;
    default: break;
  }
}

void VtkViewWidget::mouseMoveEvent(QMouseEvent* e) { forward(e, vtkCommand::MouseMoveEvent); }

void VtkViewWidget::wheelEvent(QWheelEvent* e) {
  if (!interactive_) return;
  const double r = devicePixelRatioF();
  const QPointF p = e->position();
  interactor_->SetEventInformationFlipY(int(p.x() * r), int(p.y() * r), 0, 0);
  interactor_->InvokeEvent(e->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent
                                                   : vtkCommand::MouseWheelBackwardEvent, e);
  update();
  emit camera_changed();
}

}  // namespace bedlab::gui
