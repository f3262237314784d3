// LBM-DEM accuracy knobs: cells per diameter, float vs double, BGK vs TRT, solid-fraction method
// and sampling depth, coupling interval (DEM steps per LBM step).
// Reference problems (independent numbers):
//  - periodic simple-cubic array (one fixed sphere in a periodic cube, body-force driven, Stokes
//    regime, the periodic-array scene): K = F / (6 pi mu a U) vs Zick & Homsy (1982) through the
//    Sangani & Acrivos (1982) series (common/correlations.h);
//  - dense simple-cubic array (phi = 0.45, Zick & Homsy's Table 2, common/correlations.h) at tau = 0.52, the tau the
//    Mach limit gives the Table 1 bed at N = 6-8: cells per diameter, TRT's Lambda and the solid term
//    in the packed bed's regime, in seconds (bench/lbm/dense_array.py runs the same through the CLI);
//  - frozen packed bed (FCC, eps = 0.427, 96 spheres, periodic sides, inlet U = 0.05 m/s): particle
//    force / area vs Ergun (1952) dP over the bed. (A simple-cubic bed of touching spheres was tried
//    first: its straight open channels gave 8-23 % of Ergun at N = 4-8, so it is not used.)
#include <chrono>
#include <cmath>
#include <numbers>

#include "common/correlations.h"
#include "engine/simulation.h"
#include "scene/scene.h"
#include "study_types.h"

namespace bedlab::cli::study {
namespace {

constexpr double kD = 0.9e-3, kMu = 1.8e-5, kRhoG = 1.14;

Json base_scene(const std::string& name, Vec3 box, bool periodic_y, Json lbm, int count) {
  const char* side = "periodic";
  Json walls = {{"x_min", side}, {"x_max", side}, {"z_min", side}, {"z_max", side},
                {"y_min", periodic_y ? "periodic" : "wall"}, {"y_max", periodic_y ? "periodic" : "open"}};
  return {{"version", 1},
          {"name", name},
          {"domain", {{"size_m", {box.x, box.y, box.z}}}},
          {"walls", walls},
          {"gravity_m_per_s2", {0, 0, 0}},
          {"particles", {{"count", count}, {"diameter_m", kD}, {"density_kg_per_m3", 1000},
                         {"size_distribution", {{"kind", "mono"}}}}},
          {"effects", {{"gravity", false}, {"contacts", false}, {"friction", false}, {"rotation", false},
                       {"walls", false}, {"dem", false}}},
          {"gas", {{"model", "lbm"}, {"density_kg_per_m3", kRhoG}, {"viscosity_Pa_s", kMu},
                   {"inlet", {{"kind", "constant"}, {"velocity_m_per_s", periodic_y ? 0.0 : 0.02}}}, {"lbm", lbm}}},
          {"run", {{"duration_s", 1.0}, {"dt_s", 8e-6}}},
          {"output", {{"hdf5", false}}}};
}

Particles frozen(const std::vector<Vec3>& at) {
  Particles p;
  p.resize(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    p.set_sphere(i, kD, 1000);
    p.id[i] = static_cast<std::int64_t>(i);
    p.pos[i] = at[i];
  }
  return p;
}

// Steps until `key` changes by less than `tol` (relative) over `every_s` of simulated time.
double run_to_steady(Simulation& sim, const std::string& key, double every_s, double tol, double min_s, double max_s) {
  double last = 0, now = 0;
  for (double t = every_s; t <= max_s + 1e-12; t += every_s) {
    sim.advance_to(t);
    now = sim.diagnostics().at(key);
    if (t >= min_s && std::abs(now - last) <= tol * std::abs(now)) break;
    last = now;
  }
  return now;
}

struct DragCase {
  std::string knob, setting;
  double value;
  double N;
  Json extra;  // added to gas.lbm
};

Point drag_point(const DragCase& c, const Options& o, std::vector<Point>& out) {
  using clock = std::chrono::steady_clock;
  const int n = static_cast<int>(std::lround(1.625 * c.N));  // phi ~ 0.12 as the shipped scene
  const double L = n * kD / c.N, phi = std::numbers::pi / 6 * std::pow(c.N / n, 3);
  Json lbm = {{"cells_per_diameter", c.N}, {"expected_max_velocity_m_per_s", 0.3}, {"body_force_Pa_per_m", {0.2, 0, 0}}};
  for (auto& [k, v] : c.extra.items()) lbm[k] = v;
  Scene sc = parse_scene(base_scene("study-periodic-array", {L, L, L}, true, lbm, 1));
  auto t0 = clock::now();
  Simulation sim(sc, frozen({{L / 2, L / 2, L / 2}}));
  const double K = run_to_steady(sim, "drag_K", 1e-3, 2e-4, 5e-3, 0.12);
  Point p{"LBM-DEM", "periodic SC array, phi " + std::to_string(phi).substr(0, 5), c.knob, c.setting, c.value,
          "drag K vs Zick & Homsy", K, sangani_acrivos_K(phi)};
  p.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  p.steps = sim.step_count();
  p.sim_time_s = sim.time_s();
  p.note = std::to_string(n) + "^3 nodes, " + std::to_string(int(sim.diagnostics().at("lbm_dem_steps_per_lbm_step"))) +
           " DEM steps per LBM step, tau " + std::to_string(sim.diagnostics().at("lbm_tau")).substr(0, 6);
  finish_point(p, o, out);
  return p;
}

// Dense SC array, phi = 0.45 (L/d = (pi / (6 phi))^(1/3)), n^3 nodes, tau as asked: tau - 1/2 =
// 3 nu dt / dx^2 fixes the LBM step, made exactly k DEM steps (dem is off; its own limit is 8.68 us).
void dense_point(const std::string& knob, const std::string& setting, double value, int n, Json extra,
                 const Options& o, std::vector<Point>& out) {
  using clock = std::chrono::steady_clock;
  constexpr double phi = 0.45, tau = 0.52, u_max = 0.3;
  const double L = kD * std::cbrt(std::numbers::pi / (6 * phi)), N = n * kD / L, dx = kD / N;
  const double dt_lbm = (tau - 0.5) * dx * dx / (3 * kMu / kRhoG);
  const int k = static_cast<int>(std::ceil(dt_lbm / 8.5e-6));
  Json lbm = {{"cells_per_diameter", N}, {"expected_max_velocity_m_per_s", u_max},
              {"max_lattice_velocity", dt_lbm * u_max / dx}, {"body_force_Pa_per_m", {0.2, 0, 0}}};
  for (auto& [key, v] : extra.items()) lbm[key] = v;
  Json j = base_scene("study-dense-array", {L, L, L}, true, lbm, 1);
  j["run"]["dt_s"] = dt_lbm / k / (1 + 1e-9);
  Scene sc = parse_scene(j);
  auto t0 = clock::now();
  Simulation sim(sc, frozen({{L / 2, L / 2, L / 2}}));
  const double K = run_to_steady(sim, "drag_K", 2e-3, 2e-4, 0.01, 0.12);
  Point p{"LBM-DEM", "dense SC array, phi 0.45, tau 0.52", knob, setting, value, "drag K vs Zick & Homsy", K,
          zick_homsy_simple_cubic_K(phi)};
  p.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  p.steps = sim.step_count();
  p.sim_time_s = sim.time_s();
  char note[96];
  std::snprintf(note, sizeof note, "%d^3 nodes, N %.2f, tau %.4f", n, N, sim.diagnostics().at("lbm_tau"));
  p.note = note;
  finish_point(p, o, out);
}

// Frozen FCC bed at eps = 0.427 (the CFD packed-bed test's packing, as tests/lbm/test_packed_bed):
// 2 x 6 x 2 FCC cells of edge a = 1.540 d (96 spheres), 2 cells of gas below and 3 above, x/z
// periodic. a spans m whole lattice nodes, so N = m d / a.
void bed_point(int m, double max_s, const Options& o, std::vector<Point>& out) {
  using clock = std::chrono::steady_clock;
  const double eps = 0.427, a = std::cbrt(4 * std::numbers::pi * kD * kD * kD / 6 / (1 - eps)), U = 0.05;
  const int cx = 2, cy = 6, cz = 2, below = 2, above = 3;
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::vector<Vec3> at;
  for (int j = 0; j < cy; ++j)
    for (int k = 0; k < cz; ++k)
      for (int i = 0; i < cx; ++i)
        for (const auto& b : basis)
          at.push_back({(i + b[0] + 0.25) * a, (below + j + b[1] + 0.25) * a, (k + b[2] + 0.25) * a});
  const double N = m * kD / a;
  Json lbm = {{"cells_per_diameter", N}};
  Json j = base_scene("study-lbm-packed-bed", {cx * a, (below + cy + above) * a, cz * a}, false, lbm, int(at.size()));
  j["gas"]["inlet"]["velocity_m_per_s"] = U;
  Scene sc = parse_scene(j);
  auto t0 = clock::now();
  Simulation sim(sc, frozen(at));
  const double dp = run_to_steady(sim, "pressure_drop_Pa", 5e-3, 1e-3, 0.05, max_s);
  char setting[16];
  std::snprintf(setting, sizeof setting, "%.3g", N);
  Point p{"LBM-DEM", "frozen FCC bed, eps 0.427, U 0.05 m/s", "cells per diameter", setting, N,
          "bed force/area vs Ergun", dp, cy * a * ergun_pressure_gradient_Pa_per_m(U, eps, kD, kMu, kRhoG)};
  p.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  p.steps = sim.step_count();
  p.sim_time_s = sim.time_s();
  p.note = "FCC cell = " + std::to_string(m) + " nodes, tau " + std::to_string(sim.diagnostics().at("lbm_tau")).substr(0, 6);
  finish_point(p, o, out);
}

}  // namespace

std::vector<Point> run_lbm(const Options& o) {
  std::vector<Point> out;
  std::vector<double> Ns = o.quick ? std::vector<double>{4, 8} : std::vector<double>{4, 6, 8, 12, 16};
  for (double N : Ns) {
    char s[16];
    std::snprintf(s, sizeof s, "%g", N);
    drag_point({"cells per diameter", s, N, N, Json::object()}, o, out);
  }
  const double N0 = 8;  // the other knobs around N = 8
  drag_point({"precision", "float", 1, N0, {{"precision", "float"}}}, o, out);
  drag_point({"precision", "double", 2, N0, {{"precision", "double"}}}, o, out);
  drag_point({"collision", "bgk", 1, N0, {{"collision", "bgk"}}}, o, out);
  drag_point({"collision", "trt", 2, N0, {{"collision", "trt"}}}, o, out);
  drag_point({"solid fraction", "closed_form", 0, N0, {{"solid_fraction", "closed_form"}}}, o, out);
  std::vector<int> depths = o.quick ? std::vector<int>{2, 4} : std::vector<int>{2, 4, 8};
  for (int s : depths)
    drag_point({"solid fraction", "sampling " + std::to_string(s), double(s), N0,
                {{"solid_fraction", "sampling"}, {"sampling_depth", s}}}, o, out);
  std::vector<int> intervals = o.quick ? std::vector<int>{1, 4} : std::vector<int>{1, 2, 4, 8};
  for (int k : intervals)
    drag_point({"coupling interval", std::to_string(k), double(k), N0,
                {{"coupling_interval", k}, {"max_lattice_velocity", 0.3}}}, o, out);
  // The packed bed's regime: dense array at tau 0.52. Resolution with the options the array picks
  // (TRT Lambda 0.01, SC3, sampling), then Lambda and the solid term at 9 nodes (N = 8.56).
  const Json picked = {{"collision", "trt"}, {"trt_magic", 0.01}, {"solid_term", "owen_sc3"}, {"solid_fraction", "sampling"}};
  std::vector<int> dense_n = o.quick ? std::vector<int>{5, 9} : std::vector<int>{5, 7, 9, 13};
  for (int n : dense_n) {
    char s[16];
    std::snprintf(s, sizeof s, "%.2f", n * std::cbrt(6 * 0.45 / std::numbers::pi));
    dense_point("dense: cells per diameter (TRT 0.01, SC3, sampling)", s, n, n, picked, o, out);
  }
  std::vector<double> lambdas = o.quick ? std::vector<double>{0.01, 3.0 / 16} : std::vector<double>{0.01, 0.03, 1.0 / 12, 3.0 / 16, 0.25};
  for (double l : lambdas) {
    char s[16];
    std::snprintf(s, sizeof s, "%.4g", l);
    dense_point("dense: TRT Lambda (NT, closed form, N 8.56)", s, l, 9,
                {{"collision", "trt"}, {"trt_magic", l}, {"solid_fraction", "closed_form"}}, o, out);
  }
  dense_point("dense: solid term (TRT 0.01, N 8.56)", "noble_torczynski closed_form", 0, 9,
              {{"collision", "trt"}, {"trt_magic", 0.01}, {"solid_fraction", "closed_form"}}, o, out);
  dense_point("dense: solid term (TRT 0.01, N 8.56)", "owen_sc3 sampling", 1, 9, picked, o, out);
  // Quick: the two coarsest, at most 0.15 s simulated (the 6.49 point took 280 s at load 9);
  // full: up to N = 7.8 (cost ~ N^4: N = 10.4 and 13 would take hours on the shared machine).
  std::vector<int> bed_nodes = o.quick ? std::vector<int>{6, 8} : std::vector<int>{6, 8, 10, 12};
  for (int m : bed_nodes) bed_point(m, o.quick ? 0.15 : 0.3, o, out);  // N = 3.9 ... 13 cells per diameter
  return out;
}

}  // namespace bedlab::cli::study
