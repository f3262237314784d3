#include "dem_mpi/slab_layout.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/errors.h"
#include "dem/kernel_variant.h"

namespace bedlab::dem_mpi {

namespace {
Mode g_mode = Mode::automatic;
}

Mode parse_mode(const std::string& t) {
  if (t == "replicated") return Mode::replicated;
  if (t == "slab") return Mode::slab_auto;
  if (t == "slab:x") return Mode::slab_x;
  if (t == "slab:y") return Mode::slab_y;
  if (t == "slab:z") return Mode::slab_z;
  throw InputError("--dem-decomposition", "= \"" + t + "\": allowed replicated, slab, slab:x, slab:y, slab:z");
}

void set_requested_mode(Mode m) { g_mode = m; }
Mode requested_mode() { return g_mode; }

int auto_axis(const Scene& s) {
  const Vec3& g = s.gravity_m_per_s2;
  const double ag[3] = {std::abs(g.x), std::abs(g.y), std::abs(g.z)};
  const int gaxis = ag[0] + ag[1] + ag[2] > 0 ? static_cast<int>(std::max_element(ag, ag + 3) - ag) : -1;
  int best = -1;
  for (int a = 0; a < 3; ++a)
    if (a != gaxis && (best < 0 || s.box_m[a] > s.box_m[best])) best = a;
  return best;
}

int SlabLayout::owner(double x) const {
  // The slab of x, clamped to the edge slabs (a particle past an open face, or NaN, stays on one).
  const double u = x / length * ranks;
  if (!(u >= 0)) return 0;
  if (u >= ranks) return ranks - 1;
  int r = static_cast<int>(u);
  // The float division may land one slab off near a face: settle it on the bounds themselves.
  while (r > 0 && x < length * r / ranks) --r;
  while (r < ranks - 1 && x >= length * (r + 1) / ranks) ++r;
  return r;
}

SlabLayout make_layout(const Scene& s, const Particles& p, int axis, int ranks) {
  double rmax = 0;
  for (std::size_t i = 0; i < p.size(); ++i) rmax = std::max(rmax, p.radius[i]);
  SlabLayout l;
  l.axis = axis;
  l.ranks = ranks;
  l.length = s.box_m[axis];
  l.ghost_cut = 2 * rmax + dem::neighbour_skin_m(s);
  const double thick = l.length / ranks;
  if (thick < l.ghost_cut) {
    const int most = std::max(1, static_cast<int>(std::floor(l.length / l.ghost_cut)));
    std::ostringstream m;
    m << "slabs along " << "xyz"[axis] << ": " << ranks << " ranks cut the " << l.length << " m side into slabs "
      << thick << " m thick, thinner than the ghost cut-off " << l.ghost_cut
      << " m (largest diameter + run.neighbour_skin_m); allowed: mpirun -np 1.." << most
      << " for this scene, or --dem-decomposition replicated";
    throw InputError("--dem-decomposition", m.str());
  }
  return l;
}

}  // namespace bedlab::dem_mpi
