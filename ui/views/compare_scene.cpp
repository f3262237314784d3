#include "views/compare_scene.h"

#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "views/style.h"

namespace bedlab::views {
namespace {
// Window bands (normalised heights): header with the clock and titles, beds, charts.
constexpr double kChartsTop = 0.30, kBedsTop = 0.90;

Series cursor_at(double t, double lo, double hi) {
  Series c;
  c.name = "clock";
  c.x = {t, t};
  c.y = {lo, hi};
  c.rgb = {120, 120, 120};
  return c;
}
void y_range(const Series& s, double& lo, double& hi) {
  for (double v : s.y)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
}
std::string model_name(const std::string& method) {
  if (method == "cfd-dem") return "CFD-DEM";
  if (method == "lbm-dem") return "LBM-DEM";
  if (method.empty() || method == "dem") return "DEM (no gas)";
  return method;
}
}  // namespace

std::string compare_title(const Frame& f, const std::string& name) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s   U = %.3f m/s", model_name(f.method).c_str(), f.inlet_velocity_m_per_s);
  return name.empty() ? std::string(buf) : std::string(buf) + "   (" + name + ")";
}

void add_metrics(CompareSide& side, double t_s, const std::map<std::string, double>& diagnostics) {
  auto c = diagnostics.find("convection_index_m_per_s");
  if (c != diagnostics.end() && std::isfinite(c->second)) {
    side.convection.x.push_back(t_s);
    side.convection.y.push_back(1e3 * c->second);
  }
  auto b = diagnostics.find("bubble_area_fraction");
  if (b != diagnostics.end() && std::isfinite(b->second)) {
    side.bubbles.x.push_back(t_s);
    side.bubbles.y.push_back(100 * b->second);
  }
}

CompareScene::CompareScene() {
  header_->SetBackground(0.97, 0.97, 0.96);
  header_->SetBackgroundAlpha(1.0);
  header_->InteractiveOff();
  use_project_font(clock_actor_->GetTextProperty(), 18, true);
  clock_actor_->GetTextProperty()->SetJustificationToCentered();
  clock_actor_->GetTextProperty()->SetVerticalJustificationToTop();
  clock_actor_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  clock_actor_->GetPositionCoordinate()->SetValue(0.5, 0.95);
  header_->AddActor2D(clock_actor_);
  for (int i = 0; i < 2; ++i) {
    vtkTextActor* t = title_actor_[i];
    use_project_font(t->GetTextProperty(), 16, true);
    t->GetTextProperty()->SetJustificationToCentered();
    t->GetTextProperty()->SetVerticalJustificationToBottom();
    t->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    t->GetPositionCoordinate()->SetValue(0.25 + 0.5 * i, 0.06);
    header_->AddActor2D(t);
  }
  for (auto& b : beds_) b.set_text_visible(false);  // the header carries t, model and U
  // One camera per view kind for both beds: a mouse drag on either moves both.
  beds_[1].particle_renderer()->SetActiveCamera(beds_[0].particle_renderer()->GetActiveCamera());
  beds_[1].slice_renderer()->SetActiveCamera(beds_[0].slice_renderer()->GetActiveCamera());
}

CompareScene::~CompareScene() { detach(); }

void CompareScene::detach() {
  if (!win_) return;
  for (auto& b : beds_) b.detach();
  for (auto& c : charts_) win_->RemoveRenderer(c.renderer());
  win_->RemoveRenderer(header_);
  win_ = nullptr;
}

void CompareScene::attach(vtkRenderWindow* win, Layout layout) {
  detach();
  win_ = win;
  header_->SetViewport(0, kBedsTop, 1, 1);
  win->AddRenderer(header_);
  for (int i = 0; i < 2; ++i) {
    beds_[std::size_t(i)].attach(win, layout, 0.5 * i, kChartsTop, 0.5 * (i + 1), kBedsTop);
    for (int k = 0; k < 2; ++k) {
      vtkRenderer* r = charts_[std::size_t(2 * i + k)].renderer();
      r->SetViewport(0.5 * i + 0.25 * k, 0, 0.5 * i + 0.25 * (k + 1), kChartsTop);
      win->AddRenderer(r);
    }
  }
}

void CompareScene::update(double t_s, const Frame& a, const Frame& b, const std::array<CompareSide, 2>& sides,
                          const ViewOptions& o, const std::string& clock) {
  int h = 800;
  if (win_ && win_->GetSize()[1] > 0) h = win_->GetSize()[1];
  const double ts = text_scale_for(int(h * (kBedsTop - kChartsTop)));
  char buf[96];
  std::snprintf(buf, sizeof buf, "t = %.3f s", t_s);
  clock_ = clock.empty() ? std::string(buf) : clock;
  clock_actor_->SetInput(clock_.c_str());
  clock_actor_->GetTextProperty()->SetFontSize(int(std::lround(17 * ts)));
  const Frame* f[2] = {&a, &b};
  for (int i = 0; i < 2; ++i) {
    titles_[std::size_t(i)] = sides[std::size_t(i)].title;
    title_actor_[i]->SetInput(titles_[std::size_t(i)].c_str());
    title_actor_[i]->GetTextProperty()->SetFontSize(int(std::lround(15 * ts)));
    beds_[std::size_t(i)].update(*f[i], o);
  }
  // One y range per quantity over both runs, so the two charts of a row read alike.
  double clo = 0, chi = 0, blo = 0, bhi = 0;
  for (const auto& s : sides) {
    y_range(s.convection, clo, chi);
    y_range(s.bubbles, blo, bhi);
  }
  if (!(chi > clo)) chi = clo + 1;
  if (!(bhi > blo)) bhi = blo + 1;
  for (int i = 0; i < 2; ++i) {
    const CompareSide& s = sides[std::size_t(i)];
    Series conv = s.convection, bub = s.bubbles;
    conv.name = "convection index";
    bub.name = "bubble area";
    bub.rgb = series_colour(1);
    // No legend (it would cover data): the title names the line, the grey bar is the clock (said
    // under the axis, where a narrow window keeps it).
    views::ChartLabels lc{"Convection index", "t (s), grey: now", "centre - wall v_y (mm/s)"};
    views::ChartLabels lb{"Bubble metric", "t (s), grey: now", "void area (% of bed)"};
    lc.legend = lb.legend = false;
    charts_[std::size_t(2 * i)].set({conv, cursor_at(t_s, clo, chi)}, lc);
    charts_[std::size_t(2 * i + 1)].set({bub, cursor_at(t_s, blo, bhi)}, lb);
  }
}

}  // namespace bedlab::views
