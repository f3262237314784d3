// Shared helpers for the DEM tests: a small scene and hand-placed particles.
#pragma once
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

}  // namespace bedlab::dem::test
