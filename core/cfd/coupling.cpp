#include "cfd/coupling.h"
#include <numbers>

#include <algorithm>

#include "cfd/face_interp.h"
#include "model/parallel_threshold.h"

namespace bedlab::cfd {

void Coupling::set_particle_void_fraction(ParticleVoidFraction mode, const Grid& g, double bin_m) {
  peps_mode_ = mode;
  if (mode != ParticleVoidFraction::cell_shares) box_.setup(g, bin_m);
}

int Coupling::map(Mapping mapping, double eps_min, const Particles& p, GasState& s) {
  map_particles(s.grid, mapping, p, shares_);
  solid_volume(s.grid, p, shares_, vs_);
  if (peps_mode_ != ParticleVoidFraction::cell_shares)
    box_.compute(p, eps_min, peps_, peps_mode_ == ParticleVoidFraction::paired_box);
  return void_fraction(s.grid, vs_, eps_min, s.eps);
}

double Coupling::particle_eps(std::size_t i, const GasState& s) const {
  const CellShare& sh = shares_[i];
  double e = 0;
  for (int k = 0; k < sh.n; ++k) e += sh.w[k] * s.eps[sh.cell[k]];
  return e;
}

double Coupling::drag_eps(std::size_t i, const GasState& s) const {
  const double e = particle_eps(i, s);
  // centred_box, paired_box: the denser of the two averages that contain the particle
  // (particle_void_fraction.h).
  return peps_mode_ == ParticleVoidFraction::cell_shares ? e : std::min(e, peps_[i]);
}

double Coupling::beta(const DragLaw& law, const Particles& p, std::size_t i, const GasState& s, const Vec3& u) const {
  DragInput in;
  in.eps = drag_eps(i, s);
  in.d = 2 * p.radius[i];
  in.slip = norm(u - p.vel[i]);
  in.rho = rho_;
  in.mu = mu_;
  in.d_mean = d_mean_;
  return law.coefficient(in);
}

// Interstitial gas velocity at the particle: the superficial velocity over eps_p; with paired_box
// over the void fraction the drag law is given (Beetstra's F(eps, Re) pairs eps with the slip
// U_s / eps - v of the same volume).
Vec3 Coupling::gas_velocity(std::size_t i, const Particles& p, const GasState& s) const {
  const double e = peps_mode_ == ParticleVoidFraction::paired_box ? drag_eps(i, s) : particle_eps(i, s);
  return interpolate_faces(s.grid, flux_, p.pos[i]) * (1.0 / e);
}

void Coupling::drag_sources(const DragLaw& law, const Particles& p, GasState& s) {
  const Grid& g = s.grid;
  const double inv_v = 1.0 / g.volume();
  s.drag_coef.assign(g.cells(), 0.0);
  for (int a = 0; a < 3; ++a) s.drag_src[a].assign(g.cells(), 0.0);
  superficial_velocity(s, flux_);
  const std::size_t np = shares_.size();
  beta_.resize(np);
  ratio_.resize(np);
  // Per particle (in parallel for large beds), then summed into the cells in particle order.
#pragma omp parallel for if (loops::parallel(long(np))) schedule(static)
  for (std::size_t i = 0; i < np; ++i) {
    if (shares_[i].n == 0) continue;
    beta_[i] = beta(law, p, i, s, gas_velocity(i, p, s));
    // paired_box: the particle sees u_i = U_s / eps_drag (gas_velocity), the gas solves for
    // u = U_s / eps_cell: B gets r = eps_cell / eps_drag so that the gas loses b (r u - v) =
    // b (u_i - v), the force the particle gains (Newton's third law, both still implicit in u).
    ratio_[i] = peps_mode_ == ParticleVoidFraction::paired_box ? particle_eps(i, s) / drag_eps(i, s) : 1.0;
  }
  for (std::size_t i = 0; i < np; ++i) {
    const CellShare& sh = shares_[i];
    if (sh.n == 0) continue;
    const double b = beta_[i], r = ratio_[i];
    for (int k = 0; k < sh.n; ++k) {
      const double wb = sh.w[k] * b * inv_v;
      s.drag_coef[sh.cell[k]] += wb * r;
      for (int a = 0; a < 3; ++a) s.drag_src[a][sh.cell[k]] += wb * p.vel[i][a];
    }
  }
}

CouplingSums Coupling::particle_forces(const DragLaw& law, const Particles& p, const GasState& s,
                                       std::vector<Vec3>& force) {
  CouplingSums sums;
  superficial_velocity(s, flux_);
  cell_pressure_gradient(s, grad_);
  force.assign(p.n_local, Vec3{});
  const std::size_t np = shares_.size();
  drag_.resize(np);
  pressure_.resize(np);
  // Per particle (in parallel for large beds), then summed in particle order.
#pragma omp parallel for if (loops::parallel(long(np))) schedule(static)
  for (std::size_t i = 0; i < np; ++i) {
    const CellShare& sh = shares_[i];
    if (sh.n == 0) continue;
    const double r = p.radius[i];
    const double vp = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const Vec3 u = gas_velocity(i, p, s);
    drag_[i] = beta(law, p, i, s, u) * (u - p.vel[i]);
    Vec3 gp;
    for (int k = 0; k < sh.n; ++k) gp += sh.w[k] * grad_[sh.cell[k]];
    pressure_[i] = -vp * gp;
  }
  for (std::size_t i = 0; i < np; ++i) {
    if (shares_[i].n == 0) continue;
    const double r = p.radius[i];
    const double vp = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const Vec3 fd = drag_[i], fp = pressure_[i];
    const Vec3 fb = buoyancy_ ? -rho_ * vp * g_ : Vec3{};
    force[i] = fd + fp + fb;
    sums.drag += fd;
    sums.pressure += fp;
    sums.buoyancy += fb;
    sums.solid_volume += vp;
    ++sums.coupled;
  }
  return sums;
}

}  // namespace bedlab::cfd
