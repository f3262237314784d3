// Small DEM scenes the DEM tests share: a loose random fill of 350 spheres, and 2400 of them in a
// box 4x its volume (above kMinParallel, so 2 threads are 2 threads).
#pragma once
#include "scene/scene.h"

namespace bedlab::dem::test {

// 350 spheres of 0.9 mm in 8 x 16 x 4 mm, random fill at 0.1 m/s: solid fraction 0.26 (random
// fill jams near 0.3 here).
inline Scene dense_scene() {
  Scene s;
  s.box_m = {8e-3, 16e-3, 4e-3};
  s.particles.count = 350;
  s.packing.kind = "random_fill";
  s.packing.seed = 11;
  s.packing.initial_speed_m_per_s = 0.1;
  return s;
}

// 2400 particles of dense_scene() in a box 4x its volume, with the tangential dashpot, packed as
// `packing`.
inline Scene bed_2400(const char* packing) {
  Scene s = dense_scene();
  s.box_m = {16e-3, 32e-3, 8e-3};
  s.particles.count = 2400;
  s.packing.kind = packing;
  s.particles.material.tangential_damping = 0.3;
  return s;
}

}  // namespace bedlab::dem::test
