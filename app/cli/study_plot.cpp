// Pareto charts of the accuracy study: one per model, relative error [%] against wall time [s] on
// log axes, one series per knob and error measure (the other knobs at their defaults), each point
// labelled with its setting, the GUI quality presets ringed (study_chart.h draws them).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "study_chart.h"
#include "scene/quality_presets.h"
#include "study_report.h"

namespace bedlab::cli::study {
namespace {

std::string g(double v, const char* suffix = "") {
  char b[32];
  std::snprintf(b, sizeof b, "%g%s", v, suffix);
  return b;
}

// The point of `model` that a preset's resolution setting corresponds to (same knob and setting,
// the error measure that knob is chosen on).
const Point* preset_point(const std::vector<Point>& pts, const std::string& model, const QualityPreset& q) {
  for (const auto& p : pts) {
    if (p.model != model || !(p.wall_s > 0)) continue;
    if (model == "LBM-DEM" && p.knob == "cells per diameter" && p.error_name.rfind("drag K", 0) == 0 &&
        p.setting == g(q.lbm_cells_per_diameter))
      return &p;
    if (model == "CFD-DEM" && p.knob == "cell size" && p.error_name.rfind("bed dP vs Beetstra", 0) == 0 &&
        p.setting == g(q.cfd_cell_size_diameters, " d"))
      return &p;
  }
  return nullptr;
}

}  // namespace

std::vector<std::string> write_charts(const std::vector<Point>& pts, const std::filesystem::path& dir) {
  std::vector<std::string> files;
  std::vector<std::string> models;
  for (const auto& p : pts)
    if (std::find(models.begin(), models.end(), p.model) == models.end()) models.push_back(p.model);
  for (const auto& model : models) {
    ChartSpec c;
    c.title = model == "LBM PSM"
                  ? "LBM PSM drag K on simple-cubic arrays vs Zick & Homsy (tau 0.52): error vs wall time, points: N"
                  : model + ": error vs wall time per accuracy knob (points: its setting; other knobs at defaults)";
    // (the moving-bed rows are recorded runs on 1 or 2 threads: core seconds, study_timestep.cpp)
    c.x_title = model == "LBM-DEM moving bed" ? "core seconds: wall time x threads [s]" : "wall time [s]";
    c.y_title = "relative error [%]";
    std::set<std::string> measures;
    for (const auto& p : pts)
      if (p.model == model && p.wall_s > 0) measures.insert(p.error_name);
    // One series per knob (and error measure, where the model has several); its points joined in
    // knob order.
    std::vector<std::string> keys;
    std::map<std::string, std::vector<const Point*>> by_key;
    for (const auto& p : pts) {
      if (p.model != model || !(p.wall_s > 0)) continue;
      const std::string key = measures.size() > 1 ? p.knob + " (" + p.error_name + ")" : p.knob;
      if (!by_key.count(key)) keys.push_back(key);
      by_key[key].push_back(&p);
    }
    for (const auto& key : keys) {
      auto& v = by_key[key];
      std::stable_sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->knob_value < b->knob_value; });
      ChartSeries s;
      s.name = key;
      s.rgb = chart_colour(int(c.series.size()));
      s.marker = chart_marker(int(c.series.size()));
      for (const Point* p : v) {
        s.x.push_back(p->wall_s);
        s.y.push_back(std::max(100 * p->error, 1e-9));  // an exact result is drawn at 1e-9 %
        s.labels.push_back(p->setting);
      }
      c.series.push_back(s);
    }
    for (const auto& q : quality_presets())
      if (const Point* p = preset_point(pts, model, q))
        c.marks.push_back({p->wall_s, std::max(100 * p->error, 1e-9), std::string(q.name) + " preset"});
    c.marks_name = "GUI quality preset (its resolution)";
    if (c.series.empty()) continue;
    std::string name = model;
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char ch) {
      return ch == '-' || ch == ' ' ? '_' : char(std::tolower(ch));
    });
    const std::string file = "pareto_" + name + ".png";
    if (write_chart(c, dir / file)) files.push_back(file);
  }
  return files;
}

}  // namespace bedlab::cli::study
