// Headless PNG rendering through OSMesa: no X server, no DISPLAY. For bedlab-cli
// (`run --png-every`, `render FILE.h5 --time T`) and the tests.
//
// Link: target_link_libraries(<exe> PRIVATE bedlab_headless). Only into headless
// executables (never into the Qt GUI: it carries GLX shims, see glx_shims.cpp).
//
//   bedlab::headless::HeadlessRenderer r(1280, 720);
//   bedlab::views::ViewOptions o;            // layout, colour-by, camera, slice field, ...
//   o.camera = bedlab::views::CameraPreset::Front;
//   r.render_png(frame, o, "out/snap_0001.png");
//
//   bedlab::headless::write_chart_png({{"dp", t, dp}}, {"Pressure drop", "t (s)", "dp (Pa)"},
//                                     "out/dp.png");
// Errors: std::runtime_error (no context, cannot write the file).
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "model/frame.h"
#include "views/chart_scene.h"
#include "views/compare_scene.h"
#include "views/view_options.h"

namespace bedlab::headless {

class HeadlessRenderer {
 public:
  HeadlessRenderer(int width, int height);
  ~HeadlessRenderer();
  HeadlessRenderer(const HeadlessRenderer&) = delete;
  HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

  void render_png(const Frame& f, const views::ViewOptions& o, const std::string& path);
  // RGB bytes, width*height*3, top row first.
  std::vector<unsigned char> render_rgb(const Frame& f, const views::ViewOptions& o);
  void resize(int width, int height);
  int width() const;
  int height() const;
  // What the last render drew (for tests and progress lines).
  std::size_t particles_drawn() const;
  bool slice_drawn() const;
  std::string overlay_text() const;
  std::size_t cut_particles_drawn() const;
  // Pixel rectangles (x0, y0, x1, y1; origin bottom left) of the last render's pictures, without
  // their colour bars and text (views::BedScene).
  std::array<int, 4> particle_picture_px() const;
  std::array<int, 4> slice_picture_px() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Two runs side by side (views::CompareScene) at one clock time.
class CompareRenderer {
 public:
  CompareRenderer(int width, int height);
  ~CompareRenderer();
  CompareRenderer(const CompareRenderer&) = delete;
  CompareRenderer& operator=(const CompareRenderer&) = delete;
  std::vector<unsigned char> render_rgb(double t_s, const Frame& a, const Frame& b,
                                        const std::array<views::CompareSide, 2>& sides, const views::ViewOptions& o);
  void render_png(double t_s, const Frame& a, const Frame& b, const std::array<views::CompareSide, 2>& sides,
                  const views::ViewOptions& o, const std::string& path);
  views::CompareScene& scene();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A line/point chart as a PNG (pressure drop vs time or vs U; Ergun curve vs measurements).
void write_chart_png(const std::vector<views::Series>& series, const views::ChartLabels& labels,
                     const std::string& path, int width = 900, int height = 560);
// Same chart as RGB bytes (top row first).
std::vector<unsigned char> render_chart_rgb(const std::vector<views::Series>& series,
                                            const views::ChartLabels& labels, int width, int height);

}  // namespace bedlab::headless
