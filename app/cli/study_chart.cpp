// Study charts (study_chart.h) on a vtkChartXY in the OSMesa offscreen window. Log axes are drawn
// as linear axes over log10 of the data with ticks placed and labelled at real values (1, 2, 5 x
// 10^k), so the tick labels read "0.1", "1", "10" rather than exponents. Point labels, preset rings
// and the legend are painted by one context item over the chart: the legend sits in a column right
// of the plot area, where no data can be.
#include "study_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#ifdef BEDLAB_HAVE_HEADLESS
#include <vtkAutoInit.h>
#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartXY.h>
#include <vtkContext2D.h>
#include <vtkContextActor.h>
#include <vtkContextItem.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkObjectFactory.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include "headless/offscreen_window.h"
#include "views/style.h"
// The OpenGL context device of vtkContext2D (the charts' painter), registered here so that a
// binary linking only this file and the offscreen window (the chart test) gets it too.
VTK_MODULE_INIT(vtkRenderingContextOpenGL2);
VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingFreeType);
#endif

namespace bedlab::cli::study {

std::array<unsigned char, 3> chart_colour(int k) {
  static const std::array<unsigned char, 3> c[12] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {214, 39, 40},
                                                     {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {90, 90, 90},
                                                     {188, 189, 34},  {23, 190, 207}, {0, 0, 128},    {128, 0, 0}};
  return c[k % 12];
}
int chart_marker(int k) { return (k / 12 + k) % 5; }

#ifdef BEDLAB_HAVE_HEADLESS
namespace {

int vtk_marker(int m) {
  static const int s[5] = {vtkPlotPoints::CIRCLE, vtkPlotPoints::SQUARE, vtkPlotPoints::DIAMOND, vtkPlotPoints::CROSS,
                           vtkPlotPoints::PLUS};
  return s[((m % 5) + 5) % 5];
}

struct Axis {
  bool log = true;
  double lo = 0, hi = 1;  // in plotted units (log10 for a log axis)
  double map(double v) const { return log ? std::log10(v) : v; }
};

// Range over the data (plotted units) with a margin; a log axis spans at least a factor 3.
Axis make_axis(const std::vector<double>& v, bool log) {
  Axis a;
  a.log = log;
  double lo = 1e300, hi = -1e300;
  for (double x : v) {
    if (!std::isfinite(x) || (log && !(x > 0))) continue;
    lo = std::min(lo, a.map(x));
    hi = std::max(hi, a.map(x));
  }
  if (lo > hi) lo = 0, hi = 1;
  const double min_span = log ? 0.5 : std::max(1e-12, 0.1 * std::abs(hi));
  if (hi - lo < min_span) {
    const double m = 0.5 * (lo + hi);
    lo = m - 0.5 * min_span, hi = m + 0.5 * min_span;
  }
  const double pad = 0.06 * (hi - lo);
  a.lo = lo - pad, a.hi = hi + pad;
  return a;
}

std::string tick_text(double v) {
  char b[32];
  if (v != 0 && (std::abs(v) < 1e-3 || std::abs(v) >= 1e5)) std::snprintf(b, sizeof b, "%.0e", v);
  else std::snprintf(b, sizeof b, "%g", v);
  return b;
}

void set_ticks(vtkAxis* axis, const Axis& a) {
  axis->SetBehavior(vtkAxis::FIXED);
  axis->SetRange(a.lo, a.hi);
  if (!a.log) return;
  vtkNew<vtkDoubleArray> pos;
  vtkNew<vtkStringArray> lab;
  const double span = a.hi - a.lo;
  const std::vector<double> mant = span <= 1.5 ? std::vector<double>{1, 1.5, 2, 3, 5, 7} : span <= 3.5
                                                     ? std::vector<double>{1, 2, 5}
                                                     : std::vector<double>{1};
  const int step = span > 8 ? 2 : 1;
  for (int e = int(std::floor(a.lo)); e <= int(std::ceil(a.hi)); e += 1) {
    if (mant.size() == 1 && e % step) continue;
    for (double m : mant) {
      const double v = m * std::pow(10.0, e), p = std::log10(v);
      if (p < a.lo || p > a.hi) continue;
      pos->InsertNextValue(p);
      lab->InsertNextValue(tick_text(v));
    }
  }
  axis->SetCustomTickPositions(pos, lab);
}

// Labels at points, preset rings and the legend column.
class Overlay : public vtkContextItem {
 public:
  static Overlay* New();
  vtkTypeMacro(Overlay, vtkContextItem);
  const ChartSpec* spec = nullptr;
  vtkChartXY* chart = nullptr;
  Axis ax, ay;
  float legend_x = 0;

  bool Paint(vtkContext2D* p) override {
    int p1[2], p2[2];
    chart->GetPoint1(p1);
    chart->GetPoint2(p2);
    auto sx = [&](double x) { return float(p1[0] + (ax.map(x) - ax.lo) / (ax.hi - ax.lo) * (p2[0] - p1[0])); };
    auto sy = [&](double y) { return float(p1[1] + (ay.map(y) - ay.lo) / (ay.hi - ay.lo) * (p2[1] - p1[1])); };
    views::use_project_font(p->GetTextProp(), 11);
    p->GetTextProp()->SetJustificationToLeft();
    p->GetTextProp()->SetVerticalJustificationToBottom();
    std::vector<std::array<float, 4>> used;  // placed label boxes (x0, y0, x1, y1)
    auto free_at = [&](float x0, float y0, float x1, float y1) {
      if (x0 < p1[0] || x1 > p2[0] + 40 || y0 < p1[1] - 4 || y1 > p2[1] + 14) return false;
      for (const auto& b : used)
        if (x0 < b[2] && x1 > b[0] && y0 < b[3] && y1 > b[1]) return false;
      return true;
    };
    auto place = [&](float x, float y, const std::string& text, const std::array<unsigned char, 3>& rgb) {
      float bounds[4];
      p->ComputeStringBounds(text, bounds);
      const float w = bounds[2], h = bounds[3];
      const float cand[6][2] = {{6, 3}, {6, -h - 3}, {-w - 6, 3}, {-w - 6, -h - 3}, {-w / 2, 7}, {-w / 2, -h - 7}};
      int pick = -1;
      for (int k = 0; k < 6 && pick < 0; ++k)
        if (free_at(x + cand[k][0], y + cand[k][1], x + cand[k][0] + w, y + cand[k][1] + h)) pick = k;
      if (pick < 0) return;  // no free spot next to the point: the marker stays readable, the label is left out
      const float X = x + cand[pick][0], Y = y + cand[pick][1];
      used.push_back({X, Y, X + w, Y + h});
      p->GetTextProp()->SetColor(rgb[0] / 400.0, rgb[1] / 400.0, rgb[2] / 400.0);
      p->DrawString(X, Y, text);
    };
    // reserve the markers first, so labels do not cover points
    for (const auto& s : spec->series)
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
        if (std::isfinite(ax.map(s.x[i])) && std::isfinite(ay.map(s.y[i])))
          used.push_back({sx(s.x[i]) - 4, sy(s.y[i]) - 4, sx(s.x[i]) + 4, sy(s.y[i]) + 4});
    for (const auto& m : spec->marks) {
      p->GetPen()->SetColor(0, 0, 0);
      p->GetPen()->SetWidth(2);
      p->GetBrush()->SetOpacity(0);
      p->DrawEllipse(sx(m.x), sy(m.y), 9, 9);
    }
    for (const auto& m : spec->marks) place(sx(m.x) + 5, sy(m.y) + 5, m.label, {0, 0, 0});
    for (const auto& s : spec->series)
      for (std::size_t i = 0; i < s.labels.size() && i < s.x.size() && i < s.y.size(); ++i)
        if (!s.labels[i].empty() && std::isfinite(ax.map(s.x[i])) && std::isfinite(ay.map(s.y[i])))
          place(sx(s.x[i]), sy(s.y[i]), s.labels[i], s.rgb);
    // title over the whole width (plot area and legend column)
    views::use_project_font(p->GetTextProp(), 15, true);
    p->GetTextProp()->SetColor(0, 0, 0);
    p->GetTextProp()->SetJustificationToCentered();
    p->GetTextProp()->SetVerticalJustificationToTop();
    p->DrawString(0.5f * float(spec->width), float(spec->height - 6), spec->title);
    // legend column
    views::use_project_font(p->GetTextProp(), 12);
    p->GetTextProp()->SetJustificationToLeft();
    p->GetTextProp()->SetColor(0, 0, 0);
    p->GetTextProp()->SetVerticalJustificationToCentered();
    float y = std::min(float(p2[1]), float(spec->height - 44));  // below the title
    const float row = 20;
    for (const auto& s : spec->series) {
      p->GetPen()->SetColor(s.rgb[0], s.rgb[1], s.rgb[2]);
      p->GetPen()->SetWidth(2);
      p->GetPen()->SetLineType(s.dashed ? vtkPen::DASH_LINE : vtkPen::SOLID_LINE);
      if (s.line) p->DrawLine(legend_x, y, legend_x + 26, y);
      p->GetPen()->SetLineType(vtkPen::SOLID_LINE);
      p->GetPen()->SetWidth(8);  // the marker size
      float pt[2] = {legend_x + 13, y};
      p->GetPen()->SetColor(s.rgb[0], s.rgb[1], s.rgb[2]);
      p->GetBrush()->SetColor(s.rgb[0], s.rgb[1], s.rgb[2]);
      p->GetBrush()->SetOpacity(255);
      p->DrawMarkers(vtk_marker(s.marker), false, pt, 1);
      p->DrawString(legend_x + 34, y, s.name);
      y -= row;
    }
    if (!spec->marks.empty()) {
      p->GetPen()->SetColor(0, 0, 0);
      p->GetPen()->SetWidth(2);
      p->GetBrush()->SetOpacity(0);
      p->DrawEllipse(legend_x + 13, y, 9, 9);
      p->DrawString(legend_x + 34, y, spec->marks_name.empty() ? "marked" : spec->marks_name);
    }
    return true;
  }
};
vtkStandardNewMacro(Overlay);

}  // namespace

bool write_chart(const ChartSpec& spec, const std::filesystem::path& file) {
  std::vector<double> xs, ys;
  std::size_t longest = 0;
  for (const auto& s : spec.series) {
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    ys.insert(ys.end(), s.y.begin(), s.y.end());
    longest = std::max(longest, s.name.size());
  }
  for (const auto& m : spec.marks) xs.push_back(m.x), ys.push_back(m.y);
  const Axis ax = make_axis(xs, spec.log_x), ay = make_axis(ys, spec.log_y);
  // legend column: wide enough for the longest name (~7 px per character at 12 pt)
  const int legend_w = std::min(spec.width * 2 / 5, int(60 + 7.2 * double(std::max<std::size_t>(longest, 14))));

  headless::OffscreenWindow win(spec.width, spec.height);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(1, 1, 1);
  vtkNew<vtkContextActor> actor;
  vtkNew<vtkChartXY> chart;
  chart->SetAutoSize(false);
  chart->SetSize(vtkRectf(0, 0, float(spec.width - legend_w), float(spec.height)));
  chart->SetShowLegend(false);
  chart->SetTitle(" ");  // keeps the title's room; the overlay writes it centred on the whole image
  views::use_project_font(chart->GetTitleProperties(), 15, true);
  vtkAxis* bx = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* ly = chart->GetAxis(vtkAxis::LEFT);
  bx->SetTitle(spec.x_title);
  ly->SetTitle(spec.y_title);
  for (vtkAxis* a : {bx, ly}) {
    views::use_project_font(a->GetTitleProperties(), 14);
    a->GetTitleProperties()->SetBold(false);
    views::use_project_font(a->GetLabelProperties(), 12);
    a->SetGridVisible(true);
    a->GetGridPen()->SetColor(225, 225, 225);
  }
  set_ticks(bx, ax);
  set_ticks(ly, ay);
  for (const auto& s : spec.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (!n) continue;
    vtkNew<vtkTable> t;
    vtkNew<vtkDoubleArray> x, y;
    x->SetName("x");
    y->SetName(s.name.empty() ? "y" : s.name.c_str());
    for (std::size_t i = 0; i < n; ++i) {
      const double X = ax.map(s.x[i]), Y = ay.map(s.y[i]);
      if (!std::isfinite(X) || !std::isfinite(Y)) continue;
      x->InsertNextValue(X);
      y->InsertNextValue(Y);
    }
    if (!x->GetNumberOfTuples()) continue;
    t->AddColumn(x);
    t->AddColumn(y);
    vtkPlot* plot = chart->AddPlot(s.line && x->GetNumberOfTuples() > 1 ? vtkChart::LINE : vtkChart::POINTS);
    plot->SetInputData(t, 0, 1);
    plot->SetColor(s.rgb[0], s.rgb[1], s.rgb[2], 255);
    plot->SetWidth(s.line ? 1.5f : 1.0f);
    if (s.dashed) plot->GetPen()->SetLineType(vtkPen::DASH_LINE);
    auto* pts = vtkPlotPoints::SafeDownCast(plot);
    if (pts) {
      pts->SetMarkerStyle(vtk_marker(s.marker));
      pts->SetMarkerSize(8);
    }
  }
  vtkNew<Overlay> overlay;
  overlay->spec = &spec;
  overlay->chart = chart;
  overlay->ax = ax;
  overlay->ay = ay;
  overlay->legend_x = float(spec.width - legend_w + 8);
  actor->GetScene()->AddItem(chart);
  actor->GetScene()->AddItem(overlay);
  ren->AddActor(actor);
  win.window()->AddRenderer(ren);
  win.render();
  win.write_png(file.string());
  return true;
}

#else
bool write_chart(const ChartSpec&, const std::filesystem::path&) { return false; }
#endif

}  // namespace bedlab::cli::study
