// The scene both hosts draw: a 3-D particle view (splats, box outline, optional gas plane,
// overlay text) and a 2-D gas-slice view (the gas plane with the circles where it cuts the
// particles, as the seed's Figure 2), each in its own vtkRenderer. Colour bars and text live
// in a second renderer per view (layer 0: it also clears the background) covering the view's
// whole region, while the picture renderer (layer 1) gets the region less a right margin (bar)
// and a top margin (text lines): they never overlap the picture, at any window size. The host owns the render window and calls
// attach() + update().
#pragma once
#include <array>
#include <string>

#include <vtkNew.h>

#include "model/frame.h"
#include "views/particle_layer.h"
#include "views/slice_layer.h"
#include "views/view_options.h"

class vtkActor;
class vtkCamera;
class vtkOutlineSource;
class vtkRenderWindow;
class vtkRenderer;
class vtkTextActor;

namespace bedlab::views {

class BedScene {
 public:
  BedScene();
  ~BedScene();
  BedScene(const BedScene&) = delete;
  BedScene& operator=(const BedScene&) = delete;

  // Adds the renderers that `layout` shows to `win` (side by side: 3-D left, slice right),
  // inside the region [x0, x1] x [y0, y1] of the window (normalised; default: all of it).
  void attach(vtkRenderWindow* win, Layout layout, double x0 = 0, double y0 = 0, double x1 = 1, double y1 = 1);
  void detach();
  vtkRenderer* particle_renderer() { return ren3d_; }
  vtkRenderer* slice_renderer() { return ren2d_; }

  // Refresh every layer from `f`. The 3-D camera is reset to o.camera when the preset or the
  // box changes (so the mouse camera survives ordinary frame updates).
  void update(const Frame& f, const ViewOptions& o);
  void apply_camera(CameraPreset p);
  // One more overlay line in the 3-D view (e.g. the GUI's "replay" marker); empty: none.
  void set_extra_text(const std::string& s) { extra_text_ = s; }
  // Overlay text of the 3-D view off (e.g. when a comparison writes its own titles).
  void set_text_visible(bool on) { text_on_ = on; }
  const std::string& overlay_text() const { return overlay_; }
  bool time_text_shown() const;
  std::size_t particles_drawn() const { return p3d_.drawn(); }
  std::size_t cut_particles_drawn() const { return p2d_.drawn(); }
  // Pixel rectangles (x0, y0, x1, y1; origin bottom left) of the picture renderers, after update().
  std::array<int, 4> particle_picture_px() const;
  std::array<int, 4> slice_picture_px() const;
  bool slice_visible() const { return s2d_.visible(); }

 private:
  void update_overlays(const Frame& f, const GasSlice* s, const ViewOptions& o);
  void update_slice_camera(const Frame& f, const GasSlice* s);
  void place_pictures(int text_lines_3d, int text_lines_2d, int font_px);

  vtkNew<vtkRenderer> ren3d_, ren2d_, ov3d_, ov2d_;  // pictures (layer 1); background, bars, text (layer 0)
  vtkRenderWindow* win_ = nullptr;
  Layout layout_ = Layout::SideBySide;
  double region_[4] = {0, 0, 1, 1};
  double slice_aspect_ = 0;
  bool text_on_ = true;
  ParticleLayer p3d_, p2d_;
  SliceLayer s3d_, s2d_;
  vtkNew<vtkOutlineSource> outline_;
  vtkNew<vtkActor> outline3d_, outline2d_;
  vtkNew<vtkTextActor> text3d_, text2d_, empty2d_;
  Vec3 box_{-1, -1, -1};
  CameraPreset camera_ = CameraPreset::Iso;
  bool camera_set_ = false;
  int slice_axis_ = -1;
  std::string extra_text_, overlay_;
};

// Camera pose of a preset around the box (0..box), vertical = y: returns position, focal point.
void camera_pose(const Vec3& box, CameraPreset p, Vec3& position, Vec3& focal);

}  // namespace bedlab::views
