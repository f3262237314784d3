// DEM benchmark on the peers' Table 1 case (see bench/dem/README.md): 6144 spheres from the
// gen_data.py lattice, the peers' contact settings, dt = 2e-6 s, skin 0.135 mm, run by the
// engine (Simulation, gas.model = "none").
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "common/vec3.h"
#include "model/particles.h"
#include "scene/scene.h"

namespace bedlab::cfd {
class DragLaw;
}

namespace bedlab::bench {

// The peers' case as a scene (LAMMPS/LIGGGHTS inputs in ../shared/peers/dem).
Scene dem_peers_scene();

// Superficial gas velocity of the "fluidised" phase (m/s): the Table 1 bubbling velocity.
constexpr double kFluidisedU = 0.3;

// A prescribed upward gas flow for the "fluidised" phase: superficial velocity U along +y,
// interstitial u = U / eps with eps the void fraction of the particle's horizontal slab (2 d
// high), and the fluid force beta_p (u - v) / eps of the scene's drag law (cfd/drag_law.h, the
// total force of a particle in a uniform bed). No gas momentum is solved. Applied between
// steps as a velocity kick, implicit in v.
class PrescribedGasDrag {
 public:
  PrescribedGasDrag(const Scene& s, double u_superficial_m_per_s);
  ~PrescribedGasDrag();
  void kick(Particles& p, double dt);

 private:
  double u_, rho_, mu_;
  Vec3 box_;
  double slab_ = 0;
  int nslab_ = 1;
  std::unique_ptr<cfd::DragLaw> law_;
};

// Times the first `steps` steps from the loose lattice ("settling"), settles untimed to
// t = 0.2 s, times `steps` steps of the settled bed ("settled"), drives the bed with the
// prescribed gas (U = kFluidisedU) untimed to t = 0.25 s and times `steps` more ("fluidised"),
// with `threads` OpenMP threads. `lammps`: empty, or a JSON object
// {"procs":P,"settling":X,"settled":Y} (particle-steps/s of LAMMPS in the same run), echoed
// with the ratios. Returns one JSON line:
// {"threads":N,"steps":S,"particles":6144,"settling":{"particle_steps_per_s":...,"wall_s":...,
//  "neighbour_builds":...,"pair_contacts_per_particle":...,"wall_contacts":...,"bed_height_m":...},
//  "settled":{...},"top_centre_m":...,"bed_height_m":...,"bed_void_fraction":...,"fluidised":{...},
//  ["lammps_same_run":{...},"ratio_vs_lammps":{"settling":..,"settled":..}]}
std::string run_dem_benchmark(int threads, long steps, const std::string& lammps = "");

// Options for quick measurements: which phases to time ("settling", "settled", "fluidised"; all
// when empty), and a file holding the bed settled to t = 0.2 s (written when missing, read when
// present; no contact history, so the settled phase starts from unloaded tangential springs).
struct DemBenchOptions {
  std::vector<std::string> phases;
  std::string settled_cache;
};
std::string run_dem_benchmark(int threads, long steps, const std::string& lammps, const DemBenchOptions& o);

}  // namespace bedlab::bench
