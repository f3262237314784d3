// Helpers of the stability tests: scene JSON built in the test, particles placed by hand,
// energy bookkeeping (KE + PE + elastic) and finiteness checks over a Simulation.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "cfd/cfd_gas_effect.h"
#include "common/errors.h"
#include "dem/contact_effect.h"
#include "dem/wall_effect.h"
#include "engine/simulation.h"
#include "scene/scene.h"

namespace bedlab::stability {

constexpr double kD = 1e-3;      // m, default diameter
constexpr double kRho = 1000;    // kg/m^3
constexpr double kKn = 1000;     // N/m
constexpr double kG = 9.81;      // m/s^2

inline double sphere_mass(double d = kD, double rho = kRho) { return rho * std::numbers::pi * d * d * d / 6; }

// A DEM scene: mono spheres, kn = 1000 N/m, kt = kn / 2, all faces walls unless changed.
inline Json dem_scene(const Vec3& box, int n, double e = 0.9, double mu = 0.0, bool gravity = true,
                      double d = kD, double rho = kRho) {
  Json g = gravity ? Json::array({0, -kG, 0}) : Json::array({0, 0, 0});
  return Json{{"version", 1},
              {"name", "stability"},
              {"domain", {{"size_m", {box.x, box.y, box.z}}}},
              {"gravity_m_per_s2", g},
              {"particles",
               {{"count", n},
                {"diameter_m", d},
                {"density_kg_per_m3", rho},
                {"size_distribution", {{"kind", "mono"}}},
                {"material", {{"kn_N_per_m", kKn}, {"kt_N_per_m", 0.5 * kKn}, {"restitution", e}, {"friction", mu}}}}},
              {"run", {{"duration_s", 1.0}, {"threads", 1}}},
              {"output", {{"hdf5", false}}}};
}

// Mono spheres at the given centres, at rest.
inline Particles place(const std::vector<Vec3>& pos, double d = kD, double rho = kRho) {
  Particles p;
  p.resize(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) {
    p.pos[i] = pos[i];
    p.set_sphere(i, d, rho);
    p.id[i] = static_cast<std::int64_t>(i);
  }
  return p;
}

template <class T>
const T* find_effect(const Simulation& sim) {
  for (const auto& e : sim.effects())
    if (auto* t = dynamic_cast<const T*>(e.get())) return t;
  return nullptr;
}

inline bool has_effect(const Simulation& sim, const std::string& name) {
  for (const auto& e : sim.effects())
    if (e->name() == name) return true;
  return false;
}

struct Energy {
  double kinetic = 0, potential = 0, elastic = 0;
  double total() const { return kinetic + potential + elastic; }
};

// KE (translation + rotation, I = m d^2 / 10) + PE (-m g . x, only if gravity is built) + the
// elastic energy stored in the particle and wall springs (normal and tangential).
inline Energy energy(const Simulation& sim) {
  Energy E;
  const Particles& p = sim.particles();
  const Vec3 g = has_effect(sim, "gravity") ? sim.scene().gravity_m_per_s2 : Vec3{};
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const double inertia = 0.4 * p.mass[i] * p.radius[i] * p.radius[i];
    E.kinetic += 0.5 * p.mass[i] * dot(p.vel[i], p.vel[i]) + 0.5 * inertia * dot(p.omega[i], p.omega[i]);
    E.potential -= p.mass[i] * dot(g, p.pos[i]);
  }
  if (auto* c = find_effect<dem::ContactEffect>(sim)) E.elastic += c->elastic_energy_J(p);
  if (auto* w = find_effect<dem::WallEffect>(sim)) E.elastic += w->elastic_energy_J(p);
  return E;
}

inline Vec3 momentum(const Particles& p) {
  Vec3 m;
  for (std::size_t i = 0; i < p.n_local; ++i) m += p.mass[i] * p.vel[i];
  return m;
}

inline bool finite_state(const Particles& p) {
  for (std::size_t i = 0; i < p.n_local; ++i)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(p.pos[i][c]) || !std::isfinite(p.vel[i][c]) || !std::isfinite(p.omega[i][c]) ||
          !std::isfinite(p.force[i][c]))
        return false;
  return true;
}

inline bool finite_diagnostics(const Simulation& sim, std::string* bad = nullptr) {
  for (const auto& [k, v] : sim.diagnostics())
    if (!std::isfinite(v)) {
      if (bad) *bad = k;
      return false;
    }
  return true;
}

// Runs `body` expecting InputError; returns it (field + message) for the caller's checks.
template <class F>
InputError expect_input_error(F&& body) {
  try {
    body();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError, none was thrown";
  return InputError("(none)", "(none)");
}

}  // namespace bedlab::stability
