#include "headless/headless_renderer.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "headless/offscreen_window.h"
#include "views/bed_scene.h"

namespace bedlab::headless {

struct HeadlessRenderer::Impl {
  Impl(int w, int h) : win(w, h) {}
  OffscreenWindow win;
  views::BedScene scene;
  bool attached = false;
  views::Layout layout = views::Layout::SideBySide;

  void draw(const Frame& f, const views::ViewOptions& o) {
    if (!attached || layout != o.layout) {
      scene.attach(win.window(), o.layout);
      attached = true;
      layout = o.layout;
    }
    scene.update(f, o);
    win.render();
  }
};

HeadlessRenderer::HeadlessRenderer(int width, int height) : impl_(std::make_unique<Impl>(width, height)) {}
HeadlessRenderer::~HeadlessRenderer() = default;

void HeadlessRenderer::render_png(const Frame& f, const views::ViewOptions& o, const std::string& path) {
  impl_->draw(f, o);
  impl_->win.write_png(path);
}

std::vector<unsigned char> HeadlessRenderer::render_rgb(const Frame& f, const views::ViewOptions& o) {
  impl_->draw(f, o);
  return impl_->win.read_rgb();
}

void HeadlessRenderer::resize(int width, int height) { impl_->win.resize(width, height); }
int HeadlessRenderer::width() const { return impl_->win.width(); }
int HeadlessRenderer::height() const { return impl_->win.height(); }
std::size_t HeadlessRenderer::particles_drawn() const { return impl_->scene.particles_drawn(); }
bool HeadlessRenderer::slice_drawn() const { return impl_->scene.slice_visible(); }
std::string HeadlessRenderer::overlay_text() const { return impl_->scene.overlay_text(); }
std::size_t HeadlessRenderer::cut_particles_drawn() const { return impl_->scene.cut_particles_drawn(); }
std::array<int, 4> HeadlessRenderer::particle_picture_px() const { return impl_->scene.particle_picture_px(); }
std::array<int, 4> HeadlessRenderer::slice_picture_px() const { return impl_->scene.slice_picture_px(); }

struct CompareRenderer::Impl {
  Impl(int w, int h) : win(w, h) {}
  OffscreenWindow win;
  views::CompareScene scene;
  bool attached = false;
  views::Layout layout = views::Layout::SideBySide;
  void draw(double t, const Frame& a, const Frame& b, const std::array<views::CompareSide, 2>& sides,
            const views::ViewOptions& o) {
    if (!attached || layout != o.layout) {
      scene.attach(win.window(), o.layout);
      attached = true;
      layout = o.layout;
    }
    scene.update(t, a, b, sides, o);
    win.render();
  }
};

CompareRenderer::CompareRenderer(int width, int height) : impl_(std::make_unique<Impl>(width, height)) {}
CompareRenderer::~CompareRenderer() = default;
views::CompareScene& CompareRenderer::scene() { return impl_->scene; }

std::vector<unsigned char> CompareRenderer::render_rgb(double t, const Frame& a, const Frame& b,
                                                       const std::array<views::CompareSide, 2>& sides,
                                                       const views::ViewOptions& o) {
  impl_->draw(t, a, b, sides, o);
  return impl_->win.read_rgb();
}

void CompareRenderer::render_png(double t, const Frame& a, const Frame& b, const std::array<views::CompareSide, 2>& sides,
                                 const views::ViewOptions& o, const std::string& path) {
  impl_->draw(t, a, b, sides, o);
  impl_->win.write_png(path);
}

namespace {
void draw_chart(OffscreenWindow& win, views::ChartScene& chart, const std::vector<views::Series>& series,
                const views::ChartLabels& labels) {
  win.window()->AddRenderer(chart.renderer());
  chart.set(series, labels);
  win.render();
}
}  // namespace

void write_chart_png(const std::vector<views::Series>& series, const views::ChartLabels& labels,
                     const std::string& path, int width, int height) {
  OffscreenWindow win(width, height);
  views::ChartScene chart;
  draw_chart(win, chart, series, labels);
  win.write_png(path);
}

std::vector<unsigned char> render_chart_rgb(const std::vector<views::Series>& series,
                                            const views::ChartLabels& labels, int width, int height) {
  OffscreenWindow win(width, height);
  views::ChartScene chart;
  draw_chart(win, chart, series, labels);
  return win.read_rgb();
}

}  // namespace bedlab::headless
