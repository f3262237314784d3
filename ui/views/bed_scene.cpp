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
#include <numbers>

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

namespace {
constexpr double kPictureWidth = 0.77;  // of a view's region; the scalar bar sits right of it
}  // namespace

BedScene::BedScene() {
  // The frame renderers (layer 0) clear the whole region with the background and carry the bars
  // and text; the picture renderers (layer 1) draw over them without clearing the colour.
  for (vtkRenderer* r : {ren3d_.Get(), ren2d_.Get()}) r->SetLayer(1);
  for (vtkRenderer* r : {ov3d_.Get(), ov2d_.Get()}) {
    r->InteractiveOff();
    r->SetBackground(0.97, 0.97, 0.96);
    r->SetBackground2(0.82, 0.86, 0.90);
    r->GradientBackgroundOn();
    r->SetBackgroundAlpha(1.0);  // opaque: Qt composes the widget's FBO with its alpha
  }
  ov2d_->GradientBackgroundOff();
  ren2d_->GetActiveCamera()->ParallelProjectionOn();
  style_outline(outline3d_, outline_);
  style_outline(outline2d_, outline_);
  for (vtkRenderer* r : {ren3d_.Get(), ren2d_.Get()}) r->SetBackgroundAlpha(1.0);
  p3d_.add_to(ren3d_, false);
  ov3d_->AddActor2D(p3d_.scalar_bar());
  s3d_.add_to(ren3d_, false);
  ren3d_->AddActor(outline3d_);
  s2d_.add_to(ren2d_, false);
  ov2d_->AddActor2D(s2d_.scalar_bar());
  p2d_.add_to(ren2d_, false);
  // The plane's cut through each particle, unshaded (the gas colours the slice view).
  p2d_.actor()->GetProperty()->SetAmbient(1.0);
  p2d_.actor()->GetProperty()->SetDiffuse(0.0);
  ren2d_->AddActor(outline2d_);
  style_text(text3d_, 0.02, 0.98, 15);
  style_text(text2d_, 0.02, 0.98, 15);
  style_text(empty2d_, 0.30, 0.55, 16);
  empty2d_->SetInput("no gas in this run");
  ov3d_->AddActor2D(text3d_);
  ov2d_->AddActor2D(text2d_);
  ov2d_->AddActor2D(empty2d_);
}

BedScene::~BedScene() { detach(); }

void BedScene::detach() {
  if (!win_) return;
  for (vtkRenderer* r : {ren3d_.Get(), ren2d_.Get(), ov3d_.Get(), ov2d_.Get()}) win_->RemoveRenderer(r);
  win_ = nullptr;
}

void BedScene::attach(vtkRenderWindow* win, Layout layout, double x0, double y0, double x1, double y1) {
  detach();
  win_ = win;
  layout_ = layout;
  region_[0] = x0;
  region_[1] = y0;
  region_[2] = x1;
  region_[3] = y1;
  if (win->GetNumberOfLayers() < 2) win->SetNumberOfLayers(2);
  const double xm = layout == Layout::SideBySide ? 0.5 * (x0 + x1) : x1;
  if (layout != Layout::Slice) {
    ov3d_->SetViewport(x0, y0, xm, y1);
    win->AddRenderer(ren3d_);
    win->AddRenderer(ov3d_);
  }
  if (layout != Layout::Particles) {
    ov2d_->SetViewport(layout == Layout::Slice ? x0 : xm, y0, x1, y1);
    win->AddRenderer(ren2d_);
    win->AddRenderer(ov2d_);
  }
  place_pictures(2, 1, 15);
}

void BedScene::place_pictures(int lines3d, int lines2d, int font_px) {
  int wh[2] = {1000, 600};
  if (win_) {
    const int* sz = win_->GetSize();
    if (sz[0] > 0 && sz[1] > 0) wh[0] = sz[0], wh[1] = sz[1];
  }
  const int lines = std::max(layout_ != Layout::Slice ? lines3d : 0, layout_ != Layout::Particles ? lines2d : 0);
  const double h = std::max(1.0, (region_[3] - region_[1]) * wh[1]);
  // Text block height: lines at ~1.3 x the font size, the 2 % inset of style_text, a little air.
  const double top_px = lines * 1.3 * font_px + 0.02 * h + 6;
  const double top = std::min(0.4, top_px / h) * (region_[3] - region_[1]);
  for (auto [pic, ov] : {std::pair{ren3d_.Get(), ov3d_.Get()}, std::pair{ren2d_.Get(), ov2d_.Get()}}) {
    const double* v = ov->GetViewport();
    pic->SetViewport(v[0], v[1], v[0] + kPictureWidth * (v[2] - v[0]), v[3] - top);
  }
}

namespace {
std::array<int, 4> pixels_of(vtkRenderer* r) {
  const int* o = r->GetOrigin();
  const int* s = r->GetSize();
  return {o[0], o[1], o[0] + s[0], o[1] + s[1]};
}
}  // namespace
bool BedScene::time_text_shown() const { return text3d_->GetVisibility() != 0; }
std::array<int, 4> BedScene::particle_picture_px() const { return pixels_of(ren3d_.Get()); }
std::array<int, 4> BedScene::slice_picture_px() const { return pixels_of(ren2d_.Get()); }

void BedScene::apply_camera(CameraPreset p) {
  Vec3 pos, focal;
  camera_pose(box_, p, pos, focal);
  vtkCamera* c = ren3d_->GetActiveCamera();
  c->SetFocalPoint(focal.x, focal.y, focal.z);
  c->SetPosition(pos.x, pos.y, pos.z);
  c->SetViewUp(0, 1, 0);
  c->SetViewAngle(30);
  ren3d_->ResetCamera(0, box_.x, 0, box_.y, 0, box_.z);  // fits the bounding sphere
  if (p != CameraPreset::Iso) {
    // Looking square at a face: fit that face (plus 8 %) instead of the bounding sphere, which
    // leaves a tall bed small. Distance to the near face d = 0.54 H / tan(view angle / 2), with
    // H the face's height or its width over the picture's aspect, whichever needs more.
    const int* px = ren3d_->GetSize();
    const double aspect = px[1] > 0 ? double(px[0]) / px[1] : 1.0;
    const double width = p == CameraPreset::Front ? box_.x : box_.z, depth = p == CameraPreset::Front ? box_.z : box_.x;
    const double h = std::max(box_.y, width / aspect);
    const double d = 0.54 * h / std::tan(0.5 * 30.0 * std::numbers::pi / 180.0) + 0.5 * depth;
    c->SetPosition(focal.x + d * (pos.x - focal.x) / norm(pos - focal), focal.y + d * (pos.y - focal.y) / norm(pos - focal),
                   focal.z + d * (pos.z - focal.z) / norm(pos - focal));
    c->SetFocalPoint(focal.x, focal.y, focal.z);
    ren3d_->ResetCameraClippingRange(0, box_.x, 0, box_.y, 0, box_.z);
  }
  camera_ = p;
  camera_set_ = true;
}

void BedScene::update_slice_camera(const Frame& f, const GasSlice* s) {
  const int axis = s ? s->normal_axis : 2;
  const int* px = ren2d_->GetSize();
  const double aspect = px[1] > 0 ? double(px[0]) / px[1] : 1.0;
  if (axis == slice_axis_ && camera_set_ && std::abs(aspect - slice_aspect_) < 1e-3) return;
  slice_axis_ = axis;
  slice_aspect_ = aspect;
  vtkCamera* c = ren2d_->GetActiveCamera();
  Vec3 focal = 0.5 * f.box, dir;
  dir[axis] = 1.0;
  const Vec3 pos = focal + (2.0 * std::max({f.box.x, f.box.y, f.box.z})) * dir;
  c->SetFocalPoint(focal.x, focal.y, focal.z);
  c->SetPosition(pos.x, pos.y, pos.z);
  c->SetViewUp(0, 1, 0);
  ren2d_->ResetCamera(0, f.box.x, 0, f.box.y, 0, f.box.z);
  // The whole plane in view: half its height, or half its width over the aspect, plus 4 %.
  const int u_axis = axis == 0 ? 2 : 0;
  c->SetParallelScale(0.52 * std::max(f.box.y, f.box[u_axis] / aspect));
}

void BedScene::update(const Frame& f, const ViewOptions& o) {
  const bool box_changed = f.box.x != box_.x || f.box.y != box_.y || f.box.z != box_.z;
  box_ = f.box;
  outline_->SetBounds(0, f.box.x, 0, f.box.y, 0, f.box.z);

  int vp[2] = {500, 500};
  vtkRenderer* ov = layout_ == Layout::Slice ? ov2d_.Get() : ov3d_.Get();
  if (ov->GetRenderWindow()) {
    const int* sz = ov->GetSize();  // this view's whole region, pixels
    vp[0] = sz[0];
    vp[1] = sz[1];
  }
  const double ts = text_scale_for(std::min(vp[0], vp[1]));
  const int font_px = int(std::lround(14 * ts));
  for (vtkTextActor* t : {text3d_.Get(), text2d_.Get()}) t->GetTextProperty()->SetFontSize(font_px);
  p3d_.update(f, visible_particles(f, o.clip_to_slab), o, ts);
  const auto slice = slice_for(f, o);
  s3d_.update(o.slice_in_3d ? slice.get() : nullptr, o);
  // 2-D view: the plane drawn behind the circles where it cuts the particles: at distance h
  // from the centre a sphere of radius r meets the plane in a circle of radius sqrt(r^2 - h^2).
  std::vector<std::size_t> cut;
  std::vector<float> cut_r;
  if (slice) {
    for (std::size_t i = 0; i < f.count(); ++i) {
      const double h = f.pos[3 * i + slice->normal_axis] - slice->position_m, r = 0.5 * f.diameter[i];
      if (std::abs(h) < r) {
        cut.push_back(i);
        cut_r.push_back(float(std::sqrt(r * r - h * h)));
      }
    }
  }
  const bool discs = o.cut_style == CutStyle::Disc;
  p2d_.set_splat(discs ? ParticleLayer::Splat::Disc : ParticleLayer::Splat::Ring);
  p2d_.set_solid_colour(discs ? 0.95 : 0.08, discs ? 0.95 : 0.08, discs ? 0.93 : 0.08);
  p2d_.update(f, cut, o, 1, &cut_r);
  const double thickness = slice ? (slice->normal_axis == 0 ? f.box.x : slice->normal_axis == 1 ? f.box.y : f.box.z) : 0;
  s2d_.update(slice.get(), o, thickness, ts);
  p3d_.scalar_bar()->SetVisibility(o.overlays);
  s2d_.scalar_bar()->SetVisibility(o.overlays && s2d_.visible());
  empty2d_->SetVisibility(!s2d_.visible());

  update_overlays(f, slice.get(), o);
  // The margins do not depend on o.overlays: switching the text off leaves the picture in place.
  const int lines3d = text_on_ ? 1 + int(std::count(overlay_.begin(), overlay_.end(), '\n')) : 0;
  place_pictures(lines3d, 1, font_px);
  if (box_changed || !camera_set_ || camera_ != o.camera) apply_camera(o.camera);
  if (box_changed) slice_axis_ = -1;
  update_slice_camera(f, slice.get());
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
  text3d_->SetVisibility(o.overlays && text_on_);
  if (s) {
    std::snprintf(buf, sizeof buf, "gas slice %s = %.2f mm", axis_name(s->normal_axis), 1e3 * s->position_m);
  } else {
    std::snprintf(buf, sizeof buf, "gas slice");
  }
  text2d_->SetInput(buf);
  text2d_->SetVisibility(o.overlays);
}

}  // namespace bedlab::views
