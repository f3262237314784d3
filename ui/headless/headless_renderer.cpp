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
