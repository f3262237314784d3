// One particle as doubles, for the messages of the decomposed DEM: the whole particle (migration,
// ghosts, gathers: kWhole values) or the state a ghost follows each step (kMotion values).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "model/particles.h"

namespace bedlab::dem_mpi {

// pos, vel, omega, force, torque (3 each), radius, mass, inv_mass, inv_inertia, id (exact as a
// double below 2^53).
constexpr std::size_t kWhole = 20;
// pos, vel, omega.
constexpr std::size_t kMotion = 9;

void pack_whole(const Particles& p, std::size_t i, std::vector<double>& out);
// Appends one particle from b[0, kWhole) (p.n_local is left to the caller).
void append_whole(Particles& p, const double* b);
void pack_motion(const Particles& p, std::size_t i, double* out);
void unpack_motion(Particles& p, std::size_t i, const double* b);

// Keeps particles `keep` (indices, in that order) of p, their count as n_local.
void select(Particles& p, const std::vector<std::size_t>& keep);
// The order that sorts particles [0, n) by id.
std::vector<std::size_t> id_order(const Particles& p, std::size_t n);

}  // namespace bedlab::dem_mpi
