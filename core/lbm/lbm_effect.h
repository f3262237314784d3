// The LBM-DEM gas model as an effect: "gas:lbm", built when scene.gas.model is GasModel::Lbm ("lbm").
//
// Lattice over scene.box_m (n = round(box / dx) nodes per axis, dx = d / N). Faces of kind "wall"
// are halfway bounce-back (or specular with gas.lbm.wall = "free_slip"); y_min "open" is a Zou-He
// velocity inlet at U = world.inlet_velocity_m_per_s (read every LBM step, so a live slider acts);
// y_max "open" is a Zou-He pressure outlet (gauge 0); x or z "open" on both sides is periodic, and
// so is any face pair of kind "periodic". gas.lbm.body_force_Pa_per_m drives the gas uniformly.
// Coupling: one LBM step every k DEM steps (k from units.h, dt_LBM = k dt_DEM exactly); particles
// are mapped to solid fractions at that step, the PSM force/torque is converted to SI once and held
// (added to particles.force/torque on every DEM step until the next LBM step). In the engine's
// initial force pass (world.initial_force_pass) the particles are mapped and the partially-saturated
// exchange is evaluated on the current populations without advancing the lattice; the first regular
// step then takes the first LBM step. Gas gravity (hydrostatic
// pressure, buoyancy rho_g/rho_p ~ 1e-3) is not modelled.
// Diagnostics: pressure_drop_Pa = sum of the held vertical fluid forces / (box x * box z),
//   lbm_tau, lbm_mach (expected max velocity), lbm_dem_steps_per_lbm_step, lbm_solid_nodes,
//   solid_fraction (sum of node fractions / lattice nodes), and in a fully periodic box with a body
//   force: drag_K = F / (6 pi mu a U) per particle (Zick & Homsy 1982; F includes the body force
//   acting through the solid term, a = d/2 nominal, U = mean gas velocity over all nodes along the
//   force) and superficial_velocity_m_per_s.
// fill_frame: GasSlice on the z mid-plane (gas_velocity_y_m_per_s, gas_speed_m_per_s, pressure_Pa,
//   solid_fraction) and a GasField3D (every s-th node, s chosen so it holds <= gas.lbm.field_max_cells).
#pragma once
#include "model/effect_registry.h"

namespace bedlab::lbm {

EffectEntry gas_entry();
void register_effects(EffectRegistry& r);  // adds gas_entry()

}  // namespace bedlab::lbm
