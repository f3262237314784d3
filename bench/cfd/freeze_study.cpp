// bedlab-cfd-freeze SCENE [--set k=v ...] [--settle-s T] [--sim-s T] [--from-s T] [--sample-s DT]
//                   [--print-s DT] [--profile]
// Does a CFD-DEM bed above U_mf keep moving? Optionally pours and settles the scene's particles
// without gas first (--settle-s, velocities then zeroed, as a saved packing starts), then runs
// the gas scene for --sim-s and reports, over the window t >= --from-s (time since the gas
// started): mean and standard deviation of the pressure drop, mean and minimum kinetic energy,
// mean bed height; with --profile also the final solid-fraction profile over height (slices of
// d/2 through the whole cross-section: gas gaps between slabs show as solid fraction ~0).
// One JSON line at the end; progress rows (t, KE, dP, F/A, bed height) every --print-s.
#include <numbers>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "cfd/cfd_gas_effect.h"
#include "cfd/face_interp.h"
#include "cfd/void_fraction.h"
#include "common/errors.h"
#include "engine/simulation.h"
#include "scene/scene.h"

namespace {

struct Stats {
  double n = 0, sum = 0, sum2 = 0, min = 1e300;
  void add(double x) {
    n += 1;
    sum += x;
    sum2 += x * x;
    min = std::min(min, x);
  }
  double mean() const { return n > 0 ? sum / n : NAN; }
  double sd() const { return n > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1))) : NAN; }
};

double diag(const bedlab::Simulation& s, const char* k) {
  auto it = s.diagnostics().find(k);
  return it == s.diagnostics().end() ? NAN : it->second;
}

// Solid fraction of horizontal slices of height dy through the whole cross-section.
std::vector<double> solid_profile(const bedlab::Simulation& sim, double dy) {
  const auto& p = sim.particles();
  const auto& box = sim.scene().box_m;
  const int n = static_cast<int>(std::ceil(box.y / dy));
  std::vector<double> v(n, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i], y = p.pos[i].y, vp = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const int lo = std::max(0, static_cast<int>(std::floor((y - r) / dy))),
              hi = std::min(n - 1, static_cast<int>(std::floor((y + r) / dy)));
    for (int j = lo; j <= hi; ++j)
      v[j] += vp * (bedlab::cfd::sphere_fraction_below(j * dy + dy - y, r) - bedlab::cfd::sphere_fraction_below(j * dy - y, r));
  }
  for (double& x : v) x /= box.x * box.z * dy;
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bedlab;
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: bedlab-cfd-freeze SCENE [--set k=v ...] [--settle-s T] [--sim-s T] [--from-s T] "
                 "[--sample-s DT] [--print-s DT] [--profile]\n");
    return 2;
  }
  std::vector<std::string> sets;
  double settle = 0, sim_s = 0.5, from = 0.2, sample = 1e-3, print = 0.05;
  bool profile = false, cells = false;
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    auto next = [&] {
      if (k + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return std::string(argv[++k]);
    };
    if (a == "--set") sets.push_back(next());
    else if (a == "--settle-s") settle = std::stod(next());
    else if (a == "--sim-s") sim_s = std::stod(next());
    else if (a == "--from-s") from = std::stod(next());
    else if (a == "--sample-s") sample = std::stod(next());
    else if (a == "--print-s") print = std::stod(next());
    else if (a == "--profile") profile = true;
    else if (a == "--cells") cells = true;
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  try {
    Scene scene = load_scene_file(argv[1], sets);
    Particles start;
    if (settle > 0) {
      std::vector<std::string> dry = sets;
      dry.push_back("gas.model=none");
      Simulation pour(load_scene_file(argv[1], dry));
      pour.advance_to(settle);
      start = pour.particles();
      for (std::size_t i = 0; i < start.size(); ++i) start.vel[i] = start.omega[i] = Vec3{};
    }
    std::unique_ptr<Simulation> owner = settle > 0 ? std::make_unique<Simulation>(scene, start) : std::make_unique<Simulation>(scene);
    Simulation& sim = *owner;
    const double d = scene.particles.diameter_m;
    Stats dp, ke, h, f;
    double next_sample = 0, next_print = 0, h0 = NAN;
    while (sim.time_s() < sim_s) {
      sim.step();
      const double t = sim.time_s();
      if (t >= next_sample) {
        next_sample += sample;
        const Frame fr = sim.make_frame();
        const auto& dg = fr.diagnostics;
        const double e = dg.at("kinetic_energy_J"), bh = dg.at("bed_height_m");
        if (std::isnan(h0)) h0 = bh;
        if (t >= from) {
          dp.add(dg.at("pressure_drop_Pa"));
          f.add(dg.at("fluid_force_per_area_Pa"));
          ke.add(e);
          h.add(bh);
        }
        if (t >= next_print) {
          next_print += print;
          std::printf("t %.3f  KE %.3e J  dP %.3f Pa  F/A %.3f Pa  bed %.2f mm  it %.0f\n", t, e,
                      dg.at("pressure_drop_Pa"), dg.at("fluid_force_per_area_Pa"), 1e3 * bh, diag(sim, "gas_simple_iterations"));
          std::fflush(stdout);
        }
      }
    }
    if (profile) {
      const auto prof = solid_profile(sim, 0.5 * d);
      std::printf("solid fraction by height (slices of d/2):\n");
      for (int j = static_cast<int>(prof.size()) - 1; j >= 0; --j)
        if (prof[j] > 0 || (j > 0 && prof[j - 1] > 0))
          std::printf("  y %6.2f mm  %5.3f  %s\n", 1e3 * (j + 0.5) * 0.5 * d, prof[j],
                      std::string(static_cast<int>(60 * prof[j]), '#').c_str());
    }
    if (cells)
      for (const auto& e : sim.effects())
        if (const auto* g = dynamic_cast<const cfd::CfdGasEffect*>(e.get())) {
          const auto& st = g->state();
          const auto& gr = st.grid;
          std::array<std::vector<double>, 3> flux;
          cfd::superficial_velocity(st, flux);
          std::printf("gas cells (rows top to bottom, x across; per z: eps / superficial v_y at the cell's upper face m/s):\n");
          for (int j = gr.n[1] - 1; j >= 0; --j) {
            std::printf("  j %2d", j);
            for (int k = 0; k < gr.n[2]; ++k) {
              std::printf("  |");
              for (int i = 0; i < gr.n[0]; ++i)
                std::printf(" %.3f/%+.3f", st.eps[gr.cell(i, j, k)], flux[1][gr.face(1, {i, j + 1, k})]);
            }
            std::printf("\n");
          }
        }
    std::printf(
        "{\"sim_s\":%.4g,\"from_s\":%.4g,\"dP_mean_Pa\":%.5g,\"dP_sd_Pa\":%.4g,\"force_per_area_mean_Pa\":%.5g,"
        "\"ke_mean_J\":%.4g,\"ke_min_J\":%.4g,\"bed_height_start_mm\":%.4g,\"bed_height_mean_mm\":%.4g,\"bed_height_sd_mm\":%.4g,"
        "\"gas_solver_wall_s\":%.4g}\n",
        sim_s, from, dp.mean(), dp.sd(), f.mean(), ke.mean(), ke.min, 1e3 * h0, 1e3 * h.mean(), 1e3 * h.sd(),
        diag(sim, "gas_solver_wall_s"));
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const NumericalError& e) {
    std::fprintf(stderr, "numerical failure: %s\n", e.what());
    return 3;
  }
  return 0;
}
