// bedlab-cfd-figure1 RUN_DIR [OUT.png]: the seed's Figure 1 from a finished sweep run of
// bedlab-cli (summary.json's dP(U) table, rising and falling markers) with the Ergun equation
// (views/figure1_chart.h) for the initial bed (timeseries.csv's last row before the gas first
// flows) and the re-packed bed (last row). The same chart bedlab-cli run draws itself when run with
// --png-every (app/cli/png_output.cpp); this tool draws it for runs made without PNGs.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scene/fields.h"
#include "headless/headless_renderer.h"
#include "views/figure1_chart.h"
#include "scene/scene.h"

namespace {

// Columns bed_void_fraction and bed_height_m of the initial bed (the last row before the gas
// first flows, or the first row if it flows from the start) and of the last row.
bool bed_rows(const std::string& csv, double& e0, double& h0, double& e1, double& h1) {
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line)) return false;
  std::vector<std::string> cols;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
  int ie = -1, ih = -1, iu = -1;
  for (int k = 0; k < static_cast<int>(cols.size()); ++k) {
    if (cols[k] == "bed_void_fraction") ie = k;
    if (cols[k] == "bed_height_m") ih = k;
    if (cols[k] == "inlet_velocity_m_per_s") iu = k;
  }
  if (ie < 0 || ih < 0) return false;
  bool first = true, gas_started = false;
  while (std::getline(in, line)) {
    std::vector<std::string> v;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) v.push_back(c);
    if (static_cast<int>(v.size()) <= std::max({ie, ih, iu})) continue;
    e1 = std::stod(v[ie]);
    h1 = std::stod(v[ih]);
    const bool flowing = iu >= 0 && std::stod(v[iu]) > 0;
    if (first || (!gas_started && !flowing)) { e0 = e1; h0 = h1; }
    first = false;
    gas_started = gas_started || flowing;
  }
  return !first;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bedlab;
  if (argc < 2) {
    std::fprintf(stderr, "usage: bedlab-cfd-figure1 RUN_DIR [OUT.png]\n");
    return 2;
  }
  const std::string dir = argv[1];
  const std::string out = argc > 2 ? argv[2] : dir + "/pressure_drop_vs_velocity.png";
  std::ifstream sf(dir + "/summary.json");
  if (!sf) { std::fprintf(stderr, "bedlab-cfd-figure1: no %s/summary.json\n", dir.c_str()); return 2; }
  Json s = Json::parse(sf);
  if (!s.contains("pressure_drop_table")) { std::fprintf(stderr, "bedlab-cfd-figure1: not a sweep run\n"); return 2; }
  const Scene sc = parse_scene(s.at("scene"));
  std::vector<views::SweepPoint> sweep;
  for (const auto& row : s["pressure_drop_table"])
    sweep.push_back({row["inlet_velocity_m_per_s"], row["pressure_drop_Pa"], row["branch"] == "rising"});
  double e[2] = {0, 0}, h[2] = {0, 0};
  if (!bed_rows(dir + "/timeseries.csv", e[0], h[0], e[1], h[1])) {
    std::fprintf(stderr, "bedlab-cfd-figure1: %s/timeseries.csv has no bed_void_fraction / bed_height_m\n", dir.c_str());
    return 2;
  }
  const auto all = views::figure1_series(sweep, {{"initial", e[0], h[0]}, {"re-packed", e[1], h[1]}},
                                         {sc.particles.diameter_m, sc.gas.viscosity_Pa_s, sc.gas.density_kg_per_m3},
                                         s.value("weight_per_area_Pa", 0.0));
  const std::string model = sc.gas.model == GasModel::Lbm ? "LBM-DEM" : sc.gas.model == GasModel::Cfd ? "CFD-DEM" : "DEM";
  headless::write_chart_png(all, {"Pressure drop vs superficial velocity (" + model + ")", "U (m/s)", "dP (Pa)", true}, out);
  std::printf("wrote %s (Ergun: eps %.3f / %.3f, H %.2f / %.2f mm)\n", out.c_str(), e[0], e[1], h[0] * 1e3, h[1] * 1e3);
  return 0;
}
