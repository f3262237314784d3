// The study charts (app/cli/study_chart.cpp, study_plot.cpp) rendered headless: each PNG has the
// size it was asked for, is not blank (axes, text and every series' colour present), and the
// legend column leaves the data visible (a point at the top-right corner of the data is drawn).
#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "study_chart.h"
#include "study_report.h"

using namespace bedlab::cli::study;
namespace fs = std::filesystem;

namespace {

struct Png {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;  // top row first
  const unsigned char* at(int x, int y) const { return &rgb[(std::size_t(y) * w + x) * 3]; }
};

Png read_png(const fs::path& file) {
  vtkNew<vtkPNGReader> r;
  r->SetFileName(file.string().c_str());
  r->Update();
  vtkImageData* img = r->GetOutput();
  int d[3];
  img->GetDimensions(d);
  Png p;
  p.w = d[0];
  p.h = d[1];
  const int nc = img->GetNumberOfScalarComponents();
  auto* px = static_cast<unsigned char*>(img->GetScalarPointer());
  p.rgb.resize(std::size_t(p.w) * p.h * 3);
  for (int y = 0; y < p.h; ++y)
    for (int x = 0; x < p.w; ++x)
      for (int c = 0; c < 3; ++c)
        p.rgb[(std::size_t(y) * p.w + x) * 3 + c] = px[(std::size_t(p.h - 1 - y) * p.w + x) * nc + c];
  return p;
}

// Pixels within 40 (sum of |difference|) of the colour, in the box [x0, x1) x [y0, y1).
int count_colour(const Png& p, std::array<unsigned char, 3> c, int x0 = 0, int y0 = 0, int x1 = -1, int y1 = -1) {
  if (x1 < 0) x1 = p.w;
  if (y1 < 0) y1 = p.h;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* q = p.at(x, y);
      if (std::abs(q[0] - c[0]) + std::abs(q[1] - c[1]) + std::abs(q[2] - c[2]) < 40) ++n;
    }
  return n;
}

double non_white_fraction(const Png& p) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < p.rgb.size(); i += 3)
    if (p.rgb[i] + p.rgb[i + 1] + p.rgb[i + 2] < 3 * 235) ++n;
  return double(n) / (double(p.w) * p.h);
}

fs::path tmp_dir() {
  fs::path d = fs::temp_directory_path() / ("bedlab_charts_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(StudyCharts, LogChartHasItsSizeEverySeriesAndTheCornerPointVisible) {
  ChartSpec c;
  c.title = "test: error vs cost";
  c.x_title = "wall time [s]";
  c.y_title = "relative error [%]";
  c.width = 820;
  c.height = 470;
  for (int k = 0; k < 3; ++k) {
    ChartSeries s;
    s.name = "series " + std::to_string(k);
    s.rgb = chart_colour(k);
    s.marker = chart_marker(k);
    for (int i = 0; i < 5; ++i) {
      s.x.push_back(0.01 * std::pow(10.0, i * 0.7 + 0.1 * k));
      s.y.push_back(30 / std::pow(2.0, i + k));
      s.labels.push_back("N " + std::to_string(4 << i));
    }
    c.series.push_back(s);
  }
  // the largest x and y of all: the top-right corner of the plot area
  c.series[2].x.push_back(1000);
  c.series[2].y.push_back(100);
  c.series[2].labels.push_back("corner");
  c.marks.push_back({c.series[0].x[2], c.series[0].y[2], "a preset"});
  const fs::path f = tmp_dir() / "chart.png";
  ASSERT_TRUE(write_chart(c, f));
  const Png p = read_png(f);
  EXPECT_EQ(p.w, 820);
  EXPECT_EQ(p.h, 470);
  const double ink = non_white_fraction(p);
  std::printf("chart %dx%d, non-white %.1f %%\n", p.w, p.h, 100 * ink);
  EXPECT_GT(ink, 0.01);
  EXPECT_LT(ink, 0.6);
  for (int k = 0; k < 3; ++k) EXPECT_GT(count_colour(p, chart_colour(k)), 40) << "series " << k;
  // The corner point (series 2's colour) is drawn in the top-right quarter of the plot, left of the
  // legend column (which starts right of the plot area) and below the title.
  const int corner = count_colour(p, chart_colour(2), p.w / 3, 0, p.w * 4 / 5, p.h / 3);
  EXPECT_GT(corner, 10);
}

TEST(StudyCharts, ParetoChartPerModelWithPresetsAndLabels) {
  std::vector<Point> pts;
  auto add = [&](const char* model, const char* knob, const char* setting, double v, const char* measure, double err,
                 double wall) {
    Point p{model, "test problem", knob, setting, v, measure, 1 + err, 1};
    p.error = err;
    p.wall_s = wall;
    pts.push_back(p);
  };
  for (int n : {4, 6, 8, 12}) {
    const std::string s = std::to_string(n);
    add("LBM-DEM", "cells per diameter", s.c_str(), n, "drag K vs Zick & Homsy", 0.8 / n, 0.01 * n * n);
  }
  add("LBM-DEM", "collision", "trt", 2, "drag K vs Zick & Homsy", 0.11, 0.5);
  add("CFD-DEM", "cell size", "2 d", 2, "bed dP vs Beetstra uniform bed", 0.08, 0.3);
  add("CFD-DEM", "cell size", "3 d", 3, "bed dP vs Beetstra uniform bed", 0.12, 0.2);
  add("CFD-DEM", "cell size", "5 d", 5, "bed dP vs Beetstra uniform bed", 0.18, 0.1);
  add("DEM", "dt / t_c", "0.1", 0.1, "restitution vs set e", 2e-3, 1e-3);
  add("DEM", "dt / t_c", "0.01", 0.01, "restitution vs set e", 5e-4, 1e-2);
  add("DEM", "dt / t_c", "0.01", 0.01, "resting overlap vs m g / k_n", 0, 1e-1);  // exact: drawn at 1e-9 %
  const fs::path d = tmp_dir();
  const auto files = write_charts(pts, d);
  ASSERT_EQ(files.size(), 3u);
  for (const auto& f : files) {
    const Png p = read_png(d / f);
    EXPECT_EQ(p.w, 1200) << f;
    EXPECT_EQ(p.h, 720) << f;
    EXPECT_GT(non_white_fraction(p), 0.01) << f;
    EXPECT_GT(count_colour(p, chart_colour(0)), 40) << f;
  }
}
