// The seed's soft-sphere contact law (Cundall & Strack linear spring-dashpot with Coulomb cap).
//
// Sign conventions: n is the unit vector from j to i (from the wall into particle i),
// delta = r_i + r_j - |x_i - x_j| > 0 the overlap, v_n = (v_i - v_j) . n the normal relative
// velocity, SEPARATION-positive (v_n < 0 while the particles approach; -v_n = d(delta)/dt is
// the approach-positive rate). With that sign the seed's normal law
//     F_n = max(0, k_n delta - 2 eta_n sqrt(m_ij k_n) v_n)                         (seed eq. 1)
// adds damping resistance while approaching and never turns attractive.
// Tangential (seed eq. 2): a spring on delta_t = int v_t dt (kept per contact, rotated into the
// current tangent plane each step) plus a dashpot, capped by Coulomb:
//     F_t = -(k_t delta_t + 2 eta_t sqrt(m_ij k_t) v_t),   |F_t| <= mu k_n delta
// The cap is mu k_n delta as the seed writes it (the elastic normal force), not mu |F_n| as
// LAMMPS uses: they differ only by the normal dashpot term, and the seed's form keeps the
// friction limit independent of the normal damping (and nonzero while the cut-off is active).
// When the cap is hit the spring is reset consistently: delta_t is rescaled so that
// k_t |delta_t| equals the cap (sliding keeps the spring at its Coulomb limit).
#pragma once
#include <cmath>
#include <string>

#include "common/vec3.h"

namespace bedlab {
struct Scene;
}

namespace bedlab::dem {

// Everything the kernels need, derived once from the scene (eta_n from the restitution:
// damping.h; the dt limits of the contact effects: time_step.h).
struct ContactParams {
  double kn = 0, kt = 0, mu = 0;
  double eta_n = 0, eta_t = 0;
  bool nominal_mass = false;  // damping mass: nominal sphere (peers' fixed gamma_n) or m_ij
  double m_nominal = 0;       // kg, mass of the nominal sphere
  double density_kg_per_m3 = 0;
  // Damping coefficient c = 2 eta sqrt(m k) = damp_*_per_sqrt_kg * sqrt(m).
  double damp_n_per_sqrt_kg = 0, damp_t_per_sqrt_kg = 0;
  double min_diameter_m = 0, max_diameter_m = 0;  // bounds the scene's size distribution allows
};
ContactParams make_contact_params(const Scene& s);

// Output of one contact: force on i (on j: minus that) and n x F_t (torque on i is
// -r_i n x F_t, on j -r_j n x F_t).
struct ContactResult {
  Vec3 f;
  Vec3 n_cross_ft;
};

// One contact. dv = v_i - v_j, w_i/w_j angular velocities (zero for a wall), rj = 0 for a wall.
// cn, ct: damping coefficients 2 eta sqrt(m_ij k). `shear` = delta_t (history, updated).
// Templates remove the friction / rotation / tangential dashpot code paths when off. Written
// without branches (selects only) so that the pair kernel vectorises across contacts.
template <bool Friction, bool Rotation, bool TangentialDashpot>
inline ContactResult contact_force(const ContactParams& c, const Vec3& n, double delta, double ri,
                                   double rj, const Vec3& dv, const Vec3& wi, const Vec3& wj,
                                   double cn, double ct, Vec3& shear, double dt) {
  ContactResult out;
  const double vn = dot(dv, n);                   // separation-positive
  const double fn_el = c.kn * delta;
  double fn = fn_el - cn * vn;                    // seed eq. 1
  fn = fn > 0 ? fn : 0;
  out.f = fn * n;
  if constexpr (Friction) {
    Vec3 vr = dv;
    if constexpr (Rotation) vr -= cross(ri * wi + rj * wj, n);  // contact-point velocities
    const Vec3 vt = vr - dot(vr, n) * n;
    // Rotate the stored displacement into the current tangent plane, keeping its length.
    Vec3 s = shear;
    const double s2 = dot(s, s);
    s -= dot(s, n) * n;
    const double p2 = dot(s, s);
    s *= p2 > 0 ? std::sqrt(s2 / (p2 > 0 ? p2 : 1.0)) : 0.0;
    s += vt * dt;                                 // delta_t = int v_t dt
    Vec3 ft = -c.kt * s;
    if constexpr (TangentialDashpot) ft -= ct * vt;
    const double cap = c.mu * fn_el;              // seed: mu k_n delta_n
    const double ft2 = dot(ft, ft);
    const bool slide = ft2 > cap * cap;
    const double fac = slide ? cap / std::sqrt(slide ? ft2 : 1.0) : 1.0;
    ft *= fac;
    if constexpr (TangentialDashpot) {            // k_t |delta_t| = cap while sliding
      const double sl2 = dot(s, s);
      s *= (slide && sl2 > 0) ? cap / (c.kt * std::sqrt(sl2 > 0 ? sl2 : 1.0)) : 1.0;
    } else {
      s *= fac;                                   // F_t = -k_t delta_t: the same factor
    }
    shear = s;
    out.f += ft;
    out.n_cross_ft = cross(n, ft);
  }
  (void)ri; (void)rj; (void)wi; (void)wj; (void)ct; (void)dt;
  return out;
}

}  // namespace bedlab::dem
