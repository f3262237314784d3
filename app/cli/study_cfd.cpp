// CFD-DEM accuracy knobs: cell size (2-5 d), void-fraction mapping (centre / divided), drag law
// (beetstra / gidaspow / difelice), fluid step (DEM sub-steps per fluid step).
// Reference problems (independent numbers):
//  - frozen packed bed (effects.dem = false): simple-cubic, touching spheres (eps = 1 - pi/6 =
//    0.476), 32 x 12 x 6 sites in a 28.8 x 36.9 x 5.4 mm box (41 d: no cell size puts a cell face
//    on the bed top), U = 0.1 m/s (below U_mf ~ 0.22 m/s): pressure drop vs Ergun (1952) over the
//    10.8 mm bed, and (Beetstra rows) vs Beetstra's own uniform-bed gradient n F_d / eps
//    (common/correlations.h), which isolates the grid / mapping error from the law's offset to Ergun;
//  - fluidised bed (600 particles, random fill, U = 0.4 m/s): the time-averaged pressure drop
//    plateau vs the buoyant bed weight per area  W (1 - rho_g / rho_p) / A.
// Both through the public Simulation API, so fixes to the gas model show up here.
#include <chrono>
#include <cmath>
#include <numbers>

#include "common/correlations.h"
#include "engine/simulation.h"
#include "scene/scene.h"
#include "study_types.h"

namespace bedlab::cli::study {
namespace {

constexpr double kD = 0.9e-3, kMu = 1.8e-5, kRhoG = 1.14, kRhoP = 1000;

Json cfd_scene(const std::string& name, Vec3 box, long long count, double U, const std::string& drag, Json cfd,
               bool frozen) {
  return {{"version", 1},
          {"name", name},
          {"domain", {{"size_m", {box.x, box.y, box.z}}}},
          {"walls", {{"y_min", "wall"}, {"y_max", "open"}}},
          {"particles", {{"count", count}, {"diameter_m", kD}, {"density_kg_per_m3", kRhoP},
                         {"size_distribution", {{"kind", "mono"}}}}},
          {"packing", {{"kind", "random_fill"}, {"seed", 7}, {"fill_height_m", 0.7 * box.y}}},
          {"effects", frozen ? Json{{"gravity", false}, {"contacts", false}, {"friction", false}, {"rotation", false},
                                    {"walls", false}, {"dem", false}}
                             : Json::object()},
          {"gas", {{"model", "cfd"}, {"density_kg_per_m3", kRhoG}, {"viscosity_Pa_s", kMu}, {"drag", drag},
                   {"inlet", {{"kind", "constant"}, {"velocity_m_per_s", U}}}, {"cfd", cfd}}},
          {"run", {{"duration_s", 1.0}}},
          {"output", {{"hdf5", false}}}};
}

struct BedCase {
  std::string knob, setting;
  double value;
  double cell = 3;
  std::string mapping = "divided", drag = "beetstra";
};

void packed_point(const BedCase& c, const Options& o, std::vector<Point>& out) {
  using clock = std::chrono::steady_clock;
  const int nx = 32, ny = 12, nz = 6;
  const double U = 0.1, eps = 1 - std::numbers::pi / 6;
  Particles p;
  p.resize(std::size_t(nx) * ny * nz);
  std::size_t n = 0;
  for (int j = 0; j < ny; ++j)
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i, ++n) {
        p.set_sphere(n, kD, kRhoP);
        p.id[n] = static_cast<std::int64_t>(n);
        p.pos[n] = {(i + 0.5) * kD, (j + 0.5) * kD, (k + 0.5) * kD};
      }
  Json cfd = {{"cell_size_diameters", c.cell}, {"void_fraction_mapping", c.mapping}, {"simple", {{"tolerance", 1e-8}}}};
  Scene sc = parse_scene(cfd_scene("study-cfd-packed-bed", {nx * kD, 41 * kD, nz * kD}, p.size(), U, c.drag, cfd, true));
  auto t0 = clock::now();
  Simulation sim(sc, p);
  double last = 0, dp = 0;
  for (int s = 1; s <= 100; ++s) {  // 1 ms chunks (~5 gas relaxation times rho eps / beta), at most 0.1 s
    sim.advance_to(1e-3 * s);
    dp = sim.diagnostics().at("pressure_drop_Pa");
    if (s > 3 && std::abs(dp - last) < 1e-6 * std::abs(dp)) break;
    last = dp;
  }
  Point q{"CFD-DEM", "frozen SC bed, eps 0.476, U 0.1 m/s", c.knob, c.setting, c.value, "bed dP vs Ergun", dp,
          ny * kD * ergun_pressure_gradient_Pa_per_m(U, eps, kD, kMu, kRhoG)};
  q.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  q.steps = sim.step_count();
  q.sim_time_s = sim.time_s();
  q.note = c.drag + ", " + c.mapping + ", cell " + std::to_string(c.cell).substr(0, 4) + " d";
  finish_point(q, o, out);
  if (c.drag == "beetstra") {
    Point b = q;
    b.error = -1;
    b.error_name = "bed dP vs Beetstra uniform bed";
    b.reference = ny * kD * beetstra_pressure_gradient_Pa_per_m(U, eps, kD, kMu, kRhoG);
    b.note += "; same run as the Ergun row (wall time shared)";
    finish_point(b, o, out);
  }
}

void plateau_point(int substeps, double duration, const Options& o, std::vector<Point>& out) {
  using clock = std::chrono::steady_clock;
  const long long count = 600;
  const Vec3 box{10 * kD, 40 * kD, 6 * kD};
  Json cfd = {{"cell_size_diameters", 3.0}};
  if (substeps > 0) cfd["dem_substeps"] = substeps;
  Scene sc = parse_scene(cfd_scene("study-cfd-plateau", box, count, 0.4, "beetstra", cfd, false));
  auto t0 = clock::now();
  Simulation sim(sc);
  const double from = 0.4 * duration;
  sim.advance_to(from);
  double sum = 0;
  long long samples = 0;
  while (sim.time_s() < duration) {
    sim.step();
    sum += sim.diagnostics().at("pressure_drop_Pa");
    ++samples;
  }
  const double m = kRhoP * std::numbers::pi * kD * kD * kD / 6;
  const double weight = count * m * 9.81 * (1 - kRhoG / kRhoP) / (box.x * box.z);
  const int k = static_cast<int>(std::lround(1.0 * substeps));
  Point q{"CFD-DEM", "fluidised bed, 600 particles, U 0.4 m/s", "DEM sub-steps per fluid step",
          substeps > 0 ? std::to_string(k) : std::string("auto"), double(substeps), "dP plateau vs bed weight",
          sum / std::max(1LL, samples), weight};
  q.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  q.steps = sim.step_count();
  q.sim_time_s = sim.time_s();
  char note[96];
  std::snprintf(note, sizeof note, "dt_DEM %.3g s, fluid step %.3g s, average over t > %.2f s", sim.dt_s(),
                sim.dt_s() * (substeps > 0 ? substeps : std::floor(1e-4 / sim.dt_s() + 1e-9)), from);
  q.note = note;
  finish_point(q, o, out);
}

}  // namespace

std::vector<Point> run_cfd(const Options& o) {
  std::vector<Point> out;
  std::vector<double> cells = o.quick ? std::vector<double>{2, 5} : std::vector<double>{2, 3, 4, 5};
  for (double c : cells) {
    char s[16];
    std::snprintf(s, sizeof s, "%g d", c);
    packed_point({"cell size", s, c, c}, o, out);
  }
  packed_point({"void-fraction mapping", "centre", 0, 3, "centre"}, o, out);
  packed_point({"void-fraction mapping", "divided", 1, 3, "divided"}, o, out);
  int i = 0;
  for (const char* law : {"beetstra", "gidaspow", "difelice"}) packed_point({"drag law", law, double(i++), 3, "divided", law}, o, out);
  if (o.quick) {
    plateau_point(0, 0.1, o, out);
  } else {
    for (int k : {10, 25, 50, 100}) plateau_point(k, 0.3, o, out);
  }
  return out;
}

}  // namespace bedlab::cli::study
