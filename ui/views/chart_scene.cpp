#include "views/chart_scene.h"

#include <vtkAxis.h>

#include <algorithm>
#include <cmath>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include "views/style.h"

namespace bedlab::views {

std::array<unsigned char, 3> series_colour(int i) {
  static const std::array<std::array<unsigned char, 3>, 6> k{
      {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}, {148, 103, 189}, {140, 86, 75}}};
  return k[std::size_t(i) % k.size()];
}

ChartScene::ChartScene() {
  renderer_->SetBackground(1, 1, 1);
  renderer_->SetBackgroundAlpha(1.0);
  actor_->GetScene()->AddItem(chart_);
  renderer_->AddActor(actor_);
  use_project_font(chart_->GetTitleProperties(), 16, true);
  for (int a : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
    vtkAxis* axis = chart_->GetAxis(a);
    use_project_font(axis->GetTitleProperties(), 14);
    use_project_font(axis->GetLabelProperties(), 12);
    axis->GetTitleProperties()->SetBold(false);
  }
  use_project_font(chart_->GetLegend()->GetLabelProperties(), 12);
  chart_->SetShowLegend(true);
}

ChartScene::~ChartScene() = default;

int ChartScene::plot_count() const { return int(chart_->GetNumberOfPlots()); }

void ChartScene::set(const std::vector<Series>& series, const ChartLabels& labels) {
  chart_->ClearPlots();
  chart_->SetTitle(labels.title);
  chart_->GetAxis(vtkAxis::BOTTOM)->SetTitle(labels.x);
  chart_->GetAxis(vtkAxis::LEFT)->SetTitle(labels.y);
  for (const Series& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (n < (s.points ? 1u : 2u)) continue;  // VTK cannot draw a line through one point
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> x, y;
    x->SetName("x");
    y->SetName(s.name.empty() ? "y" : s.name.c_str());
    x->SetNumberOfTuples(vtkIdType(n));
    y->SetNumberOfTuples(vtkIdType(n));
    for (std::size_t i = 0; i < n; ++i) {
      x->SetValue(vtkIdType(i), s.x[i]);
      y->SetValue(vtkIdType(i), s.y[i]);
    }
    table->AddColumn(x);
    table->AddColumn(y);
    vtkPlot* plot = chart_->AddPlot(s.points ? vtkChart::POINTS : vtkChart::LINE);
    plot->SetInputData(table, 0, 1);
    plot->SetColor(s.rgb[0], s.rgb[1], s.rgb[2], 255);
    plot->SetWidth(s.points ? 1.0f : 2.0f);
    if (s.points) static_cast<vtkPlotPoints*>(plot)->SetMarkerStyle(vtkPlotPoints::CIRCLE);
  }
  chart_->SetShowLegend(labels.legend && series.size() > 1);
  chart_->GetLegend()->SetHorizontalAlignment(labels.legend_top_left ? vtkChartLegend::LEFT : vtkChartLegend::RIGHT);
  chart_->RecalculateBounds();
  // Data range plus 4 % on each side, so markers at the extremes (e.g. the highest U of a sweep) are
  // not cut in half by the frame.
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const auto& s : series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      lo[0] = std::min(lo[0], s.x[i]); hi[0] = std::max(hi[0], s.x[i]);
      lo[1] = std::min(lo[1], s.y[i]); hi[1] = std::max(hi[1], s.y[i]);
    }
  const int axes[2] = {vtkAxis::BOTTOM, vtkAxis::LEFT};
  for (int k = 0; k < 2; ++k) {
    vtkAxis* axis = chart_->GetAxis(axes[k]);
    if (!(hi[k] > lo[k])) { axis->SetBehavior(vtkAxis::AUTO); continue; }
    const double pad = 0.04 * (hi[k] - lo[k]);
    axis->SetBehavior(vtkAxis::FIXED);
    axis->SetRange(lo[k] - pad, hi[k] + pad);
  }
  chart_->Update();
}

void thin_series(Series& s, std::size_t max_points) {
  if (s.x.size() <= max_points) return;
  Series thin{s.name, {}, {}, s.rgb, s.points};
  const std::size_t n = std::min(s.x.size(), s.y.size());
  for (std::size_t i = 0; i < n; i += (i < n / 2 ? 2 : 1)) {
    thin.x.push_back(s.x[i]);
    thin.y.push_back(s.y[i]);
  }
  s = std::move(thin);
}

}  // namespace bedlab::views
