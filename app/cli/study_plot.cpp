// PNG charts of the accuracy study: one per model, log10(relative error) vs log10(wall s), one
// series of points per error measure (headless VTK, like png_output.cpp's run charts).
#include <algorithm>
#include <cmath>
#include <map>

#include "study_report.h"
#ifdef BEDLAB_HAVE_HEADLESS
#include "headless/headless_renderer.h"
#endif

namespace bedlab::cli::study {

std::vector<std::string> write_charts(const std::vector<Point>& pts, const std::filesystem::path& dir) {
  std::vector<std::string> files;
#ifdef BEDLAB_HAVE_HEADLESS
  std::vector<std::string> models;
  for (const auto& p : pts)
    if (std::find(models.begin(), models.end(), p.model) == models.end()) models.push_back(p.model);
  for (const auto& model : models) {
    std::vector<views::Series> series;
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Point& p = pts[i];
      if (p.model != model || !(p.wall_s > 0)) continue;
      if (!index.count(p.error_name)) {
        index[p.error_name] = series.size();
        views::Series s;
        s.name = p.error_name;
        s.rgb = views::series_colour(static_cast<int>(series.size()));
        s.points = true;
        series.push_back(s);
      }
      auto& s = series[index[p.error_name]];
      s.x.push_back(std::log10(p.wall_s));
      s.y.push_back(std::log10(std::max(p.error, 1e-9)));  // an exact result is drawn at 1e-9
    }
    // The legend sits in the top-right corner: an invisible (background-white) point above the data
    // keeps that corner free, so no measured point hides behind it.
    double xmin = 1e300, ymin = 1e300, ymax = -1e300;
    for (const auto& se : series)
      for (std::size_t k = 0; k < se.x.size(); ++k) {
        xmin = std::min(xmin, se.x[k]);
        ymin = std::min(ymin, se.y[k]);
        ymax = std::max(ymax, se.y[k]);
      }
    if (!series.empty()) {
      views::Series pad;
      pad.name = " ";
      pad.rgb = {255, 255, 255};
      pad.points = true;
      pad.x = {xmin};
      pad.y = {ymax + 0.25 * (ymax - ymin) + 0.3 * (1 + static_cast<double>(series.size()))};
      series.push_back(pad);
    }
    std::string name = model;
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return c == '-' ? '_' : std::tolower(c); });
    const std::string file = "pareto_" + name + ".png";
    headless::write_chart_png(series, {model + ": error vs cost (each point one knob setting)", "log10 wall time (s)",
                                       "log10 relative error"},
                              (dir / file).string());
    files.push_back(file);
  }
#else
  (void)pts;
  (void)dir;
#endif
  return files;
}

}  // namespace bedlab::cli::study
