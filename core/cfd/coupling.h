// Particle <-> gas exchange of CFD-DEM (model A, see drag_law.h and simple_solver.h).
//
// Gas side: each particle's drag coefficient beta_p is spread over the cells with the same
// shares as its volume (void_fraction.h), giving the implicit cell source -(B u - S),
// B = sum w beta_p / V_cell, S = sum w beta_p v_p / V_cell (faces: momentum.cpp).
// Particle side, with eps_p = sum w eps_cell over the particle's shares (the drag law's own eps
// argument may be denser, particle_void_fraction.h; beta_p is the same on both sides):
//   gas velocity  u = (eps u)_interp / eps_p, the superficial velocity interpolated trilinearly
//                 from the staggered faces (face_interp.h) -- continuous across the bed surface;
//   grad p        = sum w (grad p)_cell (face pressures split by drag resistance, face_interp.h);
//   F = beta_p (u - v)  -  V_p grad p  -  rho_g V_p g
//       drag (model A)    pressure grad.  hydrostatic buoyancy (p excludes the gas head)
#pragma once
#include <array>
#include <vector>

#include "cfd/drag_law.h"
#include "cfd/gas_state.h"
#include "cfd/particle_void_fraction.h"
#include "cfd/void_fraction.h"
#include "common/vec3.h"
#include "model/particles.h"

namespace bedlab::cfd {

struct CouplingSums {
  Vec3 drag;       // sum of F_d, N
  Vec3 pressure;   // sum of -V_p grad p, N
  Vec3 buoyancy;   // sum of -rho_g V_p g, N
  double solid_volume = 0;  // of the coupled particles, m^3
  int coupled = 0;          // particles inside the box
};

class Coupling {
 public:
  Coupling(double rho, double mu, Vec3 gravity, bool buoyancy)
      : rho_(rho), mu_(mu), g_(gravity), buoyancy_(buoyancy) {}
  // Sauter mean diameter sum d^3 / sum d^2 (for the polydisperse drag correction).
  void set_mean_diameter(double d) { d_mean_ = d; }
  // How eps_p is found; bin_m: fine-bin edge of the centred box (about d / 2).
  void set_particle_void_fraction(ParticleVoidFraction mode, const Grid& g, double bin_m);

  // Particle shares, the clamped cell void fraction into s.eps and each particle's eps_p;
  // returns the clamped cell count.
  int map(Mapping mapping, double eps_min, const Particles& p, GasState& s);
  // beta_p from the present gas velocity and the cell sources B, S into s.
  void drag_sources(const DragLaw& law, const Particles& p, GasState& s);
  // Fluid force on every particle from the gas state (0 for particles outside the box).
  CouplingSums particle_forces(const DragLaw& law, const Particles& p, const GasState& s, std::vector<Vec3>& force);

  const std::vector<CellShare>& shares() const { return shares_; }
  // sum w eps_cell over the particle's shares: the eps of its interstitial gas velocity.
  double particle_eps(std::size_t i, const GasState& s) const;
  // The eps of its drag law (particle_void_fraction.h).
  double drag_eps(std::size_t i, const GasState& s) const;

 private:
  double beta(const DragLaw& law, const Particles& p, std::size_t i, const GasState& s, const Vec3& u) const;
  Vec3 gas_velocity(std::size_t i, const Particles& p, const GasState& s) const;  // needs flux_ filled
  double rho_, mu_;
  Vec3 g_;
  bool buoyancy_;
  double d_mean_ = 0;
  ParticleVoidFraction peps_mode_ = ParticleVoidFraction::cell_shares;
  BoxVoidFraction box_;
  std::vector<double> peps_;  // eps_p per particle (centred_box)
  std::vector<CellShare> shares_;
  std::vector<double> vs_;
  std::array<std::vector<double>, 3> flux_;  // superficial face velocity
  std::vector<Vec3> grad_;                   // cell pressure gradient
  std::vector<double> beta_, ratio_;         // drag_sources: per particle
  std::vector<Vec3> drag_, pressure_;        // particle_forces: per particle
};

}  // namespace bedlab::cfd
