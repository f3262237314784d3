// DEM benchmark on the peers' Table 1 case (see bench/dem/README.md): 6144 spheres from the
// gen_data.py lattice, the peers' contact settings, dt = 2e-6 s, skin 0.135 mm.
#pragma once
#include <string>

#include "scene/scene.h"

namespace bedlab::bench {

// The peers' case as a scene (LAMMPS/LIGGGHTS inputs in ../shared/peers/dem).
Scene dem_peers_scene();

// Times the first `steps` steps from the loose lattice ("settling"), settles untimed to
// t = 0.2 s, times `steps` steps of the settled bed ("settled"), with `threads` OpenMP threads.
// Returns one JSON line:
// {"threads":N,"steps":S,"particles":6144,"settling":{"particle_steps_per_s":...,"wall_s":...,
//  "neighbour_builds":...},"settled":{...},"top_centre_m":...,"bed_void_fraction":...}
std::string run_dem_benchmark(int threads, long steps);

}  // namespace bedlab::bench
