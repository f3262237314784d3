// Picks, once at construction, the kernel instantiation of a contact effect (particle-particle
// or particle-wall) so that disabled features have no code path: friction, rotation, tangential
// dashpot, pair damping mass. `E::kernel<F, R, T, P>` must be a public member template.
#pragma once
#include "scene/scene.h"

namespace bedlab::dem {

template <class E, bool F, bool R, bool T, bool P>
constexpr auto kernel_ptr() { return &E::template kernel<F, R, T, P>; }

template <class E>
auto pick_kernel(bool fric, bool rot, bool tdash, bool pair) {
  using K = decltype(kernel_ptr<E, false, false, false, false>());
  // Index bits: friction, rotation, dashpot, pair mass. Rotation needs friction (no torques without it).
  constexpr K table[16] = {
      kernel_ptr<E, false, false, false, false>(), kernel_ptr<E, false, false, false, true>(),
      kernel_ptr<E, false, false, true, false>(),  kernel_ptr<E, false, false, true, true>(),
      kernel_ptr<E, false, false, false, false>(), kernel_ptr<E, false, false, false, true>(),
      kernel_ptr<E, false, false, true, false>(),  kernel_ptr<E, false, false, true, true>(),
      kernel_ptr<E, true, false, false, false>(),  kernel_ptr<E, true, false, false, true>(),
      kernel_ptr<E, true, false, true, false>(),   kernel_ptr<E, true, false, true, true>(),
      kernel_ptr<E, true, true, false, false>(),   kernel_ptr<E, true, true, false, true>(),
      kernel_ptr<E, true, true, true, false>(),    kernel_ptr<E, true, true, true, true>()};
  return table[(fric ? 8 : 0) + (rot && fric ? 4 : 0) + (tdash ? 2 : 0) + (pair ? 1 : 0)];
}

// Verlet skin: run.neighbour_skin_m, or 0.15 nominal diameters.
inline double neighbour_skin_m(const Scene& s) {
  return s.run.neighbour_skin_m > 0 ? s.run.neighbour_skin_m : 0.15 * s.particles.diameter_m;
}

}  // namespace bedlab::dem
