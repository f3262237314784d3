// The slabs of a decomposed DEM: the box cut along one axis into P equal slabs, one per rank.
// A rank owns the particles whose centre lies in its slab (those outside the box belong to the
// edge slabs) and holds ghost copies of its neighbours' particles within `ghost_cut` of a shared
// face: the largest diameter + the Verlet skin, the neighbour list's pair cut-off, so every pair
// the list can hold has both particles on the ranks that need it.
#pragma once
#include <string>

#include "model/particles.h"
#include "scene/scene.h"

namespace bedlab::dem_mpi {

// How the DEM runs on P > 1 ranks: every rank steps every particle (replicated), or slabs.
// `automatic`: slabs for a DEM-only scene (no gas model), along auto_axis(); else replicated.
enum class Mode { automatic, replicated, slab_auto, slab_x, slab_y, slab_z };
// --dem-decomposition replicated|slab|slab:x|slab:y|slab:z (InputError naming the flag otherwise).
Mode parse_mode(const std::string& text);
// The run's choice (bedlab-cli sets it; default automatic).
void set_requested_mode(Mode m);
Mode requested_mode();

// The horizontal axis (not gravity's) of the longest box side, i.e. the most neighbour-list
// cells; without gravity the longest axis. Ties go to the lower axis.
int auto_axis(const Scene& s);

struct SlabLayout {
  int axis = 0;
  int ranks = 1;
  double length = 0;     // box side along axis (m)
  double ghost_cut = 0;  // m
  // Slab r covers [r L / P, (r + 1) L / P).
  double lower(int r) const { return length * r / ranks; }
  double upper(int r) const { return length * (r + 1) / ranks; }
  int owner(double x) const;
};

// The layout for `ranks` slabs along `axis`, the cut-off from the particles' largest radius and
// the scene's skin. Throws InputError when a slab would be thinner than the cut-off, with the
// rank counts allowed.
SlabLayout make_layout(const Scene& s, const Particles& p, int axis, int ranks);

}  // namespace bedlab::dem_mpi
