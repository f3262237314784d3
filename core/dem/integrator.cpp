// Velocity Verlet (kick-drift-kick):  v(t+dt/2) = v(t) + F(t)/m dt/2,  x(t+dt) = x(t) + v(t+dt/2) dt,
// v(t+dt) = v(t+dt/2) + F(t+dt)/m dt/2; the same for omega with T / I (I = m d^2 / 10).
// A frozen particle (inv_mass == 0) is neither kicked nor drifted, whatever its velocity.
#include "dem/integrator.h"

#include "dem/parallel.h"

namespace bedlab::dem {

namespace {
template <bool Drift>
void kick_impl(Particles& p, double dt, bool rotation) {
  const long n = static_cast<long>(p.n_local);
  const double h = 0.5 * dt;
  Vec3* x = p.pos.data();
  Vec3* v = p.vel.data();
  Vec3* w = p.omega.data();
  const Vec3* f = p.force.data();
  const Vec3* t = p.torque.data();
  const double* im = p.inv_mass.data();
  const double* ii = p.inv_inertia.data();
#pragma omp parallel for schedule(static) if (parallel(n))
  for (long i = 0; i < n; ++i) {
    const double a = im[i] * h;
    v[i] += a * f[i];
    if constexpr (Drift) {
      const double move = im[i] > 0 ? dt : 0.0;  // frozen: stays put
      x[i] += move * v[i];
    }
    if (rotation) w[i] += (ii[i] * h) * t[i];
  }
}
}  // namespace

void kick_drift(Particles& p, double dt, bool rotation) { kick_impl<true>(p, dt, rotation); }
void kick(Particles& p, double dt, bool rotation) { kick_impl<false>(p, dt, rotation); }

// Serial: a memset-like pass, cheaper than a fork/join of the threads.
void zero_forces(Particles& p) {
  const long n = static_cast<long>(p.size());
  Vec3* f = p.force.data();
  Vec3* t = p.torque.data();
  for (long i = 0; i < n; ++i) {
    f[i] = Vec3{};
    t[i] = Vec3{};
  }
}

}  // namespace bedlab::dem
