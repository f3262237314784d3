#include "views/bed_scene.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkOutlineSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "views/frame_quantities.h"
#include "views/style.h"

namespace bedlab::views {
namespace {
void style_outline(vtkActor* a, vtkOutlineSource* src) {
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputConnection(src->GetOutputPort());
  a->SetMapper(m);
  a->GetProperty()->SetColor(0.2, 0.2, 0.2);
  a->GetProperty()->SetLineWidth(1.5);
}
void style_text(vtkTextActor* t, double x, double y, int size) {
  use_project_font(t->GetTextProperty(), size);
  t->GetTextProperty()->SetVerticalJustificationToTop();
  t->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  t->GetPositionCoordinate()->SetValue(x, y);
}
const char* axis_name(int a) { return a == 0 ? "x" : (a == 1 ? "y" : "z"); }
}  // namespace

void camera_pose(const Vec3& box, CameraPreset p, Vec3& position, Vec3& focal) {
  focal = 0.5 * box;
  const double extent = std::max({box.x, box.y, box.z, 1e-6});
  Vec3 dir;
  switch (p) {
    case CameraPreset::Front: dir = {0, 0, 1}; break;   // looking along -z
    case CameraPreset::Side: dir = {1, 0, 0}; break;    // looking along -x
    case CameraPreset::Iso: dir = {0.9, 0.55, 1.3}; break;
  }
  dir *= 1.0 / norm(dir);
  position = focal + (3.0 * extent) * dir;
}

BedScene::BedScene() {
  for (vtkRenderer* r : {ren3d_.Get(), ren2d_.Get()}) {
    r->SetBackground(0.97, 0.97, 0.96);
    r->SetBackground2(0.82, 0.86, 0.90);
    r->GradientBackgroundOn();
    r->SetBackgroundAlpha(1.0);  // opaque: Qt composes the widget's FBO with its alpha
  }
  ren2d_->GradientBackgroundOff();
  ren2d_->GetActiveCamera()->ParallelProjectionOn();
  style_outline(outline3d_, outline_);
  style_outline(outline2d_, outline_);
  p3d_.add_to(ren3d_, true);
  s3d_.add_to(ren3d_, false);
  ren3d_->AddActor(outline3d_);
  s2d_.add_to(ren2d_, true);
  p2d_.add_to(ren2d_, false);
  p2d_.set_solid_colour(0.93, 0.93, 0.90);  // the gas colours the slice view, not the grains
  ren2d_->AddActor(outline2d_);
  style_text(text3d_, 0.02, 0.98, 15);
  style_text(text2d_, 0.02, 0.98, 15);
  style_text(empty2d_, 0.30, 0.55, 16);
  empty2d_->SetInput("no gas in this run");
  ren3d_->AddActor2D(text3d_);
  ren2d_->AddActor2D(text2d_);
  ren2d_->AddActor2D(empty2d_);
}

BedScene::~BedScene() = default;

void BedScene::attach(vtkRenderWindow* win, Layout layout) {
  win->RemoveRenderer(ren3d_);
  win->RemoveRenderer(ren2d_);
  switch (layout) {
    case Layout::Particles:
      ren3d_->SetViewport(0, 0, 1, 1);
      win->AddRenderer(ren3d_);
      break;
    case Layout::Slice:
      ren2d_->SetViewport(0, 0, 1, 1);
      win->AddRenderer(ren2d_);
      break;
    case Layout::SideBySide:
      ren3d_->SetViewport(0, 0, 0.5, 1);
      ren2d_->SetViewport(0.5, 0, 1, 1);
      win->AddRenderer(ren3d_);
      win->AddRenderer(ren2d_);
      break;
  }
}

void BedScene::apply_camera(CameraPreset p) {
  Vec3 pos, focal;
  camera_pose(box_, p, pos, focal);
  vtkCamera* c = ren3d_->GetActiveCamera();
  c->SetFocalPoint(focal.x, focal.y, focal.z);
  c->SetPosition(pos.x, pos.y, pos.z);
  c->SetViewUp(0, 1, 0);
  c->SetViewAngle(30);
  ren3d_->ResetCamera(0, box_.x, 0, box_.y, 0, box_.z);  // fits the bounding sphere
  camera_ = p;
  camera_set_ = true;
}

void BedScene::update_slice_camera(const Frame& f, const GasSlice* s) {
  const int axis = s ? s->normal_axis : 2;
  if (axis == slice_axis_ && camera_set_) return;
  slice_axis_ = axis;
  vtkCamera* c = ren2d_->GetActiveCamera();
  Vec3 focal = 0.5 * f.box, dir;
  dir[axis] = 1.0;
  const Vec3 pos = focal + (2.0 * std::max({f.box.x, f.box.y, f.box.z})) * dir;
  c->SetFocalPoint(focal.x, focal.y, focal.z);
  c->SetPosition(pos.x, pos.y, pos.z);
  c->SetViewUp(0, 1, 0);
  ren2d_->ResetCamera(0, f.box.x, 0, f.box.y, 0, f.box.z);
  c->SetParallelScale(0.55 * f.box.y);
}

void BedScene::update(const Frame& f, const ViewOptions& o) {
  const bool box_changed = f.box.x != box_.x || f.box.y != box_.y || f.box.z != box_.z;
  box_ = f.box;
  outline_->SetBounds(0, f.box.x, 0, f.box.y, 0, f.box.z);

  int vp[2] = {500, 500};
  if (ren3d_->GetRenderWindow()) {
    const int* sz = ren3d_->GetSize();  // this renderer's viewport, pixels
    vp[0] = sz[0];
    vp[1] = sz[1];
  }
  const double ts = text_scale_for(std::min(vp[0], vp[1]));
  for (vtkTextActor* t : {text3d_.Get(), text2d_.Get()}) t->GetTextProperty()->SetFontSize(int(std::lround(14 * ts)));
  p3d_.update(f, visible_particles(f, o.clip_to_slab), o, ts);
  const auto slice = slice_for(f, o);
  s3d_.update(o.slice_in_3d ? slice.get() : nullptr, o);
  // 2-D view: the plane drawn behind the particles it cuts (|centre - plane| < radius).
  std::vector<std::size_t> cut;
  if (slice) {
    for (std::size_t i = 0; i < f.count(); ++i)
      if (std::abs(f.pos[3 * i + slice->normal_axis] - slice->position_m) < 0.5 * f.diameter[i]) cut.push_back(i);
  }
  p2d_.update(f, cut, o);
  const double thickness = slice ? (slice->normal_axis == 0 ? f.box.x : slice->normal_axis == 1 ? f.box.y : f.box.z) : 0;
  s2d_.update(slice.get(), o, thickness, ts);
  p2d_.scalar_bar()->SetVisibility(false);
  empty2d_->SetVisibility(!s2d_.visible());

  if (box_changed || !camera_set_ || camera_ != o.camera) apply_camera(o.camera);
  if (box_changed) slice_axis_ = -1;
  update_slice_camera(f, slice.get());
  update_overlays(f, slice.get(), o);
}

void BedScene::update_overlays(const Frame& f, const GasSlice* s, const ViewOptions& o) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "t = %.4f s   U = %.3f m/s\n%s   N = %zu%s", f.time_s, f.inlet_velocity_m_per_s,
                f.method.empty() ? "dem" : f.method.c_str(), f.count(), o.clip_to_slab ? "  (mid-z slab)" : "");
  overlay_ = buf;
  auto dp = f.diagnostics.find("pressure_drop_Pa");
  if (dp != f.diagnostics.end()) {
    std::snprintf(buf, sizeof buf, "   dP = %.1f Pa", dp->second);
    overlay_ += buf;
  }
  if (!extra_text_.empty()) overlay_ += "\n" + extra_text_;
  text3d_->SetInput(overlay_.c_str());
  text3d_->SetVisibility(o.overlays);
  if (s) {
    std::snprintf(buf, sizeof buf, "gas slice %s = %.2f mm", axis_name(s->normal_axis), 1e3 * s->position_m);
  } else {
    std::snprintf(buf, sizeof buf, "gas slice");
  }
  text2d_->SetInput(buf);
  text2d_->SetVisibility(o.overlays);
}

}  // namespace bedlab::views
