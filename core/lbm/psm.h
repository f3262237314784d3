// Partially saturated cells (Noble & Torczynski 1998), the seed paper's evolution equation:
//   f_i(x + e_i, t + 1) = f_i - (1 - sum_s B_s) (f_i - f_i^eq)/tau + sum_s B_s Omega_i^s
// (the collision part is BGK or TRT, with the Guo source scaled by 1 - sum B as well), with
//   B(eps, tau) = eps (tau - 1/2) / ((1 - eps) + (tau - 1/2))     [weighting "noble_torczynski"]
//   B = eps                                                        [weighting "solid_fraction"]
// Solid collision term Omega_i^s, U_s = V + w x (x - X) the particle velocity at the node:
//   noble_torczynski (default; Owen et al. 2011 eq. 28 "SC1"):
//       f_-i - f_i + f_i^eq(rho, U_s) - f_-i^eq(rho, u)
//   on partially covered nodes. On a node one particle covers fully (B = 1) only the linear part of
//   its equilibria, f_-i - f_i + 3 w_i e_i.(U_s + u): the same mass and momentum, but NT's quadratic
//   terms w_i (4.5 (e_i.U_s)^2 - 1.5 U_s^2 - 4.5 (e_i.u)^2 + 1.5 u^2) do not cancel over the links to
//   the partial shell and pump gas into the particle (a frozen FCC bed at 0.2 m/s kept 9 % of the
//   gas: LbmPressureSplit.FrozenFccBedNobleTorczynskiKeepsNoGasInsideParticles).
//   (The seed paper's printed text has f_i^eq(rho, u) in place of f_-i^eq(rho, u): not zero when the
//   fluid moves with the solid, and it maps the momentum j of a fully covered node to -2 j every
//   step, so it diverges; the scene parser refuses it and the kernel has no case for it.)
//   owen_sc2 (Owen et al. 2011 eq. 29, superposition):
//       f_i^eq(rho, U_s) - f_i + (1 - 1/tau) (f_i - f_i^eq(rho, u))
//   owen_sc3 (Owen et al. 2011 eq. 33): f_-i - f_-i^eq(rho, U_s) + f_i^eq(rho, U_s) - f_i
// Hydrodynamic force on particle s (lattice units, momentum per step), and torque about its centre:
//   F_s = - sum_nodes B_s sum_i Omega_i^s e_i ,  T_s = sum_nodes (x - X_s) x F_s,node
// With a body force g every node receives g (the Guo source at weight 1 - sum B, the rest enters
// through Omega^s), so the steady-state balance in a periodic box is F_s + g sum B_s = g N_cells.
#pragma once
#include <vector>

#include "common/vec3.h"
#include "lbm/lattice.h"
#include "lbm/solid_map.h"

namespace bedlab::lbm {

enum class SolidTerm { NobleTorczynski, OwenSC2, OwenSC3 };
enum class Weighting { NobleTorczynski, SolidFraction };

struct PsmOptions {
  SolidTerm term = SolidTerm::NobleTorczynski;
  Weighting weighting = Weighting::NobleTorczynski;
};

double psm_weight(double eps, double tau, Weighting w);

// Overwrites the solid nodes of lat.next() (call between stream_collide() and finish_step()) and
// returns the force and torque on each particle (lattice units; resized to parts.size()).
template <class T>
void psm_collide(Lattice<T>& lat, const SolidNodes& nodes, const std::vector<ParticleState>& parts,
                 const PsmOptions& opt, std::vector<Vec3>& force, std::vector<Vec3>& torque);

// Sum of B_s over all nodes of particle pid (for the body-force balance above).
double weight_sum(const SolidNodes& nodes, int pid, double tau, Weighting w);

}  // namespace bedlab::lbm
