// Helpers of the CFD tests: a Table 1 box scene, FCC packings, a World around the effect.
#pragma once
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "cfd/cfd_effects.h"
#include "cfd/cfd_gas_effect.h"
#include "model/particles.h"
#include "model/effect.h"
#include "scene/scene.h"

namespace bedlab::cfd::test {

constexpr double kD = 0.9e-3;  // Table 1 nominal diameter, m

// Table 1 bed (28.8 x 57.6 x 5.4 mm), monodisperse 0.9 mm particles, gas.model = cfd.
inline Json table1_json(const Json& cfd = Json::object(), const std::string& drag = "beetstra") {
  Json j = {{"version", 1},
            {"name", "cfd-test"},
            {"domain", {{"size_m", {0.0288, 0.0576, 0.0054}}}},
            {"walls", {{"y_min", "open"}, {"y_max", "open"}}},
            {"particles", {{"count", 1}, {"diameter_m", kD}, {"size_distribution", {{"kind", "mono"}}}}},
            {"gas", {{"model", "cfd"}, {"drag", drag}, {"inlet", {{"velocity_m_per_s", 0.3}}}, {"cfd", cfd}}},
            {"run", {{"duration_s", 1.0}}}};
  return j;
}

// FCC lattice with 2 x 2 x 2 unit cells per gas cell in the rows j < rows (32 particles per
// cell), sites shifted by a/4 so every gas cell holds the same pattern.
inline void fcc_bed(const Grid& g, int rows, double d, double rho_p, Particles& p) {
  const double base[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::array<int, 3> cells{2 * g.n[0], 2 * rows, 2 * g.n[2]};
  std::array<double, 3> a{g.h[0] / 2, g.h[1] / 2, g.h[2] / 2};
  std::size_t n = 0;
  p.resize(static_cast<std::size_t>(cells[0]) * cells[1] * cells[2] * 4);
  for (int k = 0; k < cells[2]; ++k)
    for (int j = 0; j < cells[1]; ++j)
      for (int i = 0; i < cells[0]; ++i)
        for (const auto& b : base) {
          p.pos[n] = Vec3{(i + b[0] + 0.25) * a[0], (j + b[1] + 0.25) * a[1], (k + b[2] + 0.25) * a[2]};
          p.set_sphere(n, d, rho_p);
          p.id[n] = static_cast<std::int64_t>(n);
          ++n;
        }
}

inline void freeze(Particles& p) {
  for (std::size_t i = 0; i < p.size(); ++i) p.inv_mass[i] = p.inv_inertia[i] = 0;
}

// The "gas:cfd" effect as the registry builds it.
inline std::unique_ptr<CfdGasEffect> make_gas(const Scene& s) {
  for (const auto& e : effect_entries())
    if (e.name == "gas:cfd") {
      auto eff = e.make(s, {});
      return std::unique_ptr<CfdGasEffect>(static_cast<CfdGasEffect*>(eff.release()));
    }
  return nullptr;
}

// One DEM step's worth of the engine's calls: zero forces, add_forces.
inline void call_step(CfdGasEffect& gas, World& w) {
  for (auto& f : w.particles.force) f = Vec3{};
  gas.add_forces(w);
  w.time_s += w.dt_s;
  ++w.step;
}

}  // namespace bedlab::cfd::test
