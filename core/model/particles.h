// Particle storage shared by the DEM and both gas models.
//
// Layout: one array per quantity (vectors stored as Vec3 = 3 contiguous doubles).
// Local (owned) particles live in [0, n_local); indices [n_local, size()) hold ghost copies of
// a neighbouring rank's particles in a decomposed DEM (core/dem_mpi: appended and refreshed by
// its exchanges, never integrated; the pairs of two ghosts are not listed). Otherwise
// n_local == size().
#pragma once
#include <cstdint>
#include <numbers>
#include <vector>

#include "common/vec3.h"

namespace bedlab {

struct Particles {
  std::vector<Vec3> pos;      // m, particle centre
  std::vector<Vec3> vel;      // m/s
  std::vector<Vec3> omega;    // rad/s, angular velocity
  std::vector<Vec3> force;    // N, accumulated each step by the effects
  std::vector<Vec3> torque;   // N m
  std::vector<double> radius;       // m
  std::vector<double> mass;         // kg
  std::vector<double> inv_mass;     // 1/kg (0 for a frozen particle)
  std::vector<double> inv_inertia;  // 1/(kg m^2), I = m d^2 / 10 (0 for frozen)
  std::vector<std::int64_t> id;     // global id, stable across runs/restarts
  std::size_t n_local = 0;

  std::size_t size() const { return pos.size(); }
  void resize(std::size_t n) {
    pos.resize(n); vel.resize(n); omega.resize(n); force.resize(n); torque.resize(n);
    radius.resize(n); mass.resize(n); inv_mass.resize(n); inv_inertia.resize(n); id.resize(n);
    n_local = n;
  }
  // Set radius, mass and inertia of particle i from diameter d and density rho.
  void set_sphere(std::size_t i, double d, double rho) {
    radius[i] = 0.5 * d;
    mass[i] = rho * std::numbers::pi * d * d * d / 6.0;
    inv_mass[i] = 1.0 / mass[i];
    inv_inertia[i] = 1.0 / (0.1 * mass[i] * d * d);
  }
};

}  // namespace bedlab
