// Shared helpers for the DEM tests: a small scene, hand-placed particles, steps of the engine
// (Simulation with gas.model = "none") and the energies of its state.
#pragma once
#include "dem/contact_effect.h"
#include "dem/wall_effect.h"
#include "engine/simulation.h"
#include "model/particles.h"
#include "scene/scene.h"

namespace bedlab::dem::test {

// Mono-sized Table 1 material, no gravity, walls off, large box; tests switch on what they need.
inline Scene small_scene(double restitution, double friction) {
  Scene s;
  s.box_m = {0.02, 0.02, 0.02};
  s.gravity_m_per_s2 = {0, 0, 0};
  s.particles.count = 2;
  s.particles.diameter_m = 0.9e-3;
  s.particles.density_kg_per_m3 = 1000;
  s.particles.sizes.kind = "mono";
  s.particles.material.restitution = restitution;
  s.particles.material.friction = friction;
  s.effects.walls = false;
  s.effects.gravity = false;
  return s;
}

inline Particles make_particles(const Scene& s, int n) {
  Particles p;
  p.resize(n);
  for (int i = 0; i < n; ++i) {
    p.set_sphere(i, s.particles.diameter_m, s.particles.density_kg_per_m3);
    p.id[i] = i;
  }
  return p;
}

inline void run(Simulation& sim, long steps) {
  for (long k = 0; k < steps; ++k) sim.step();
}

// Translational + rotational kinetic energy (J).
inline double kinetic_energy_J(const Simulation& sim) {
  const Particles& p = sim.particles();
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e += 0.5 * p.mass[i] * dot(p.vel[i], p.vel[i]);
    if (p.inv_inertia[i] > 0) e += 0.5 * dot(p.omega[i], p.omega[i]) / p.inv_inertia[i];
  }
  return e;
}

// Gravitational energy -sum m g . x (J), when the "gravity" effect is built.
inline double potential_energy_J(const Simulation& sim) {
  if (!plan_has(sim.plan(), "gravity")) return 0;
  const Particles& p = sim.particles();
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) e -= p.mass[i] * dot(sim.scene().gravity_m_per_s2, p.pos[i]);
  return e;
}

// Springs of the pair and wall contacts (J).
inline double elastic_energy_J(const Simulation& sim) {
  double e = 0;
  for (const auto& eff : sim.effects()) {
    if (auto* c = dynamic_cast<const ContactEffect*>(eff.get())) e += c->elastic_energy_J(sim.particles());
    if (auto* w = dynamic_cast<const WallEffect*>(eff.get())) e += w->elastic_energy_J(sim.particles());
  }
  return e;
}

}  // namespace bedlab::dem::test
