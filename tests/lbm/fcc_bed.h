// The frozen FCC packed bed of the LBM bed tests (test_packed_bed.cpp, test_psm_wall_bed.cpp): the
// CFD packed-bed test's packing at void fraction eps (d = 0.9 mm, Table 1 gas), 2 x 6 x 2 FCC unit
// cells (96 spheres) with x/z periodic, Zou-He inlet below (2 cells of gas) and outlet above (3),
// the FCC cell a spanning `nodes_per_cell` lattice nodes (10: N = 6.49 cells per diameter).
#pragma once
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>

#include "model/particles.h"
#include "model/effect.h"
#include "lbm/lbm_effect.h"
#include "scene/scene.h"

namespace bedlab::test {

struct FccBed {
  Scene scene;
  Particles particles;
  double a_m = 0;       // FCC cell edge
  double height_m = 0;  // bed height: whole FCC cells, so the bed's void fraction is exactly eps
  double cells_per_diameter = 0;
};

// `lbm` holds extra gas.lbm keys (solid_term, solid_fraction, ...).
inline FccBed frozen_fcc_bed(double eps, double nodes_per_cell, Json lbm = Json::object()) {
  constexpr double kD = 0.9e-3;
  const int cx = 2, cy = 6, cz = 2, below = 2, above = 3;
  FccBed b;
  b.a_m = std::cbrt(4 * std::numbers::pi * kD * kD * kD / 6 / (1 - eps));  // 4 spheres per a^3
  const double a = b.a_m;
  b.height_m = cy * a;
  b.cells_per_diameter = nodes_per_cell * kD / a;
  Scene& sc = b.scene;
  sc.particles.diameter_m = kD;
  sc.gas.density_kg_per_m3 = 1.14;
  sc.gas.viscosity_Pa_s = 1.8e-5;
  sc.box_m = {cx * a, (below + cy + above) * a, cz * a};
  sc.walls.face = {"open", "open", "wall", "wall", "open", "open"};
  sc.gas.model = GasModel::Lbm;
  lbm["cells_per_diameter"] = b.cells_per_diameter;
  lbm["expected_max_velocity_m_per_s"] = 0.6;
  lbm["coupling_interval"] = 1;
  sc.gas.lbm = lbm;
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  Particles& P = b.particles;
  P.resize(4 * cx * cy * cz);
  std::size_t k = 0;
  for (int j = 0; j < cy; ++j)
    for (int kz = 0; kz < cz; ++kz)
      for (int i = 0; i < cx; ++i)
        for (const auto& e : basis) {
          P.pos[k] = {(i + e[0] + 0.25) * a, (below + j + e[1] + 0.25) * a, (kz + e[2] + 0.25) * a};
          P.set_sphere(k, kD, 1000);
          P.inv_mass[k] = P.inv_inertia[k] = 0;
          P.id[k] = std::int64_t(k);
          ++k;
        }
  return b;
}

// The scene's gas:lbm effect set up on w at inlet velocity U, with its own stable step as w.dt_s.
inline std::unique_ptr<Effect> set_up_gas(World& w, double U) {
  auto eff = lbm::gas_entry().make(w.scene, {});
  w.dt_s = eff->max_stable_dt_s();
  w.inlet_velocity_m_per_s = U;
  eff->setup(w);
  return eff;
}

// Steps the frozen bed's gas effect until the pressure drop changes by < 1e-4 (relative) over 200
// steps (after min_steps), at most max_steps; returns the pressure drop (Pa), *steps the steps taken.
inline double run_to_steady_pressure_drop(Effect& eff, World& w, Particles& P, long long max_steps, long long* steps,
                                          long long min_steps = 1000) {
  double dp = 0, last = 0;
  long long s = 0;
  for (; s < max_steps; ++s) {
    w.step = s;
    for (auto& f : P.force) f = {};
    for (auto& t : P.torque) t = {};
    eff.add_forces(w);
    if (s % 200 == 199) {
      dp = w.diagnostics.at("pressure_drop_Pa");
      if (s > min_steps && std::abs(dp - last) < 1e-4 * std::abs(dp)) break;
      last = dp;
    }
  }
  *steps = s;
  return dp;
}

}  // namespace bedlab::test
