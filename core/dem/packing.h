// Initial packings (scene "packing"). Deterministic for a given packing.seed.
//   "random_fill": particles placed one by one at random non-overlapping positions inside the
//                  box below packing.fill_height_m (0 = box height), up to 20000 tries each
//                  (random sequential addition, jams near solid fraction ~0.38). If one cannot
//                  be placed: InputError("particles.count") giving how many did fit.
//   "lattice"    : like the peers' gen_data.py: nx x nz sites per layer (nx = floor(L_x / s_x),
//                  nz = floor(L_z / s_z), centred), layers upward from y = s_y / 2, filled in
//                  the order layer, z, x. Spacing packing.lattice_spacing_m (0 = 1.07 d).
// Both draw, per particle, the diameter then 3 velocity components uniform in
// [-initial_speed, initial_speed] from PyRandom(seed) (CPython-compatible, see py_random.h).
// "hdf5" packings are loaded by the engine (io), not here.
#pragma once
#include "model/particles.h"

namespace bedlab {
struct Scene;
}

namespace bedlab::dem {

// Resizes `p` to scene.particles.count and fills pos, vel, radius, mass, inertia, id (= index).
void build_packing(const Scene& s, Particles& p);

}  // namespace bedlab::dem
