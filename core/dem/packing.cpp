#include "dem/packing.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "dem/neighbor_list.h"
#include "dem/size_distribution.h"
#include "scene/scene.h"

namespace bedlab::dem {

namespace {

std::string fmt(double v) { return format_number(v); }

void lattice(const Scene& s, Particles& p, PyRandom& rng, double dmax) {
  const ParticleSpec& ps = s.particles;
  Vec3 sp = s.packing.lattice_spacing_m;
  for (int a = 0; a < 3; ++a)
    if (sp[a] == 0) sp[a] = 1.07 * ps.diameter_m;
  for (int a = 0; a < 3; ++a) {
    if (!(sp[a] > 0)) throw InputError("packing.lattice_spacing_m", "components must be >= 0 (0 = 1.07 d)");
    if (sp[a] < dmax)
      throw InputError("packing.lattice_spacing_m", "spacing " + fmt(sp[a]) + " m is below the largest diameter " +
                                                        fmt(dmax) + " m: particles would overlap");
  }
  const Vec3& L = s.box_m;
  const long nx = static_cast<long>(std::floor(L.x / sp.x + 1e-9));
  const long nz = static_cast<long>(std::floor(L.z / sp.z + 1e-9));
  const long ny = static_cast<long>(std::floor(L.y / sp.y + 1e-9));
  const long n = ps.count;
  if (nx < 1 || nz < 1 || nx * ny * nz < n)
    throw InputError("particles.count", "the lattice holds at most " + std::to_string(std::max(0L, nx * ny * nz)) +
                                            " particles in this box with spacing [" + fmt(sp.x) + ", " + fmt(sp.y) +
                                            ", " + fmt(sp.z) + "] m; allowed range [1, that]");
  const double ox = 0.5 * (L.x - nx * sp.x), oz = 0.5 * (L.z - nz * sp.z);
  const double v0 = s.packing.initial_speed_m_per_s;
  long i = 0;
  for (long j = 0; i < n; ++j)
    for (long k = 0; k < nz && i < n; ++k)
      for (long ix = 0; ix < nx && i < n; ++ix, ++i) {
        p.set_sphere(i, sample_diameter(ps.sizes, ps.diameter_m, rng), ps.density_kg_per_m3);
        p.pos[i] = {ox + (ix + 0.5) * sp.x, (j + 0.5) * sp.y, oz + (k + 0.5) * sp.z};
        const double vx = rng.uniform(-v0, v0), vy = rng.uniform(-v0, v0), vz = rng.uniform(-v0, v0);
        p.vel[i] = {vx, vy, vz};
      }
}

void random_fill(const Scene& s, Particles& p, PyRandom& rng, double dmax) {
  const ParticleSpec& ps = s.particles;
  const Vec3& L = s.box_m;
  const double H = s.packing.fill_height_m > 0 ? std::min(s.packing.fill_height_m, L.y) : L.y;
  const Vec3 region{L.x, H, L.z};
  CellGrid g;
  g.setup(region, dmax);
  std::vector<int> head(g.count(), -1), next(p.size(), -1);
  const double v0 = s.packing.initial_speed_m_per_s;
  const long n = ps.count;
  constexpr int kTries = 20000;
  for (long i = 0; i < n; ++i) {
    const double d = sample_diameter(ps.sizes, ps.diameter_m, rng);
    const double r = 0.5 * d;
    p.set_sphere(i, d, ps.density_kg_per_m3);
    bool placed = false;
    for (int t = 0; t < kTries && !placed; ++t) {
      const Vec3 x{rng.uniform(r, L.x - r), rng.uniform(r, H - r), rng.uniform(r, L.z - r)};
      int cx, cy, cz;
      g.cell_index(x, cx, cy, cz);
      bool ok = true;
      for (int z = std::max(0, cz - 1); ok && z <= std::min(g.nz - 1, cz + 1); ++z)
        for (int y = std::max(0, cy - 1); ok && y <= std::min(g.ny - 1, cy + 1); ++y)
          for (int xx = std::max(0, cx - 1); ok && xx <= std::min(g.nx - 1, cx + 1); ++xx)
            for (int q = head[(z * g.ny + y) * g.nx + xx]; q >= 0; q = next[q]) {
              const Vec3 dd = x - p.pos[q];
              const double c = r + p.radius[q];
              if (dot(dd, dd) < c * c) { ok = false; break; }
            }
      if (!ok) continue;
      p.pos[i] = x;
      const int c = g.cell_index(x, cx, cy, cz);
      next[i] = head[c];
      head[c] = static_cast<int>(i);
      placed = true;
    }
    if (!placed)
      throw InputError("particles.count",
                       "only " + std::to_string(i) + " particles fit by random loose fill below " + fmt(H) +
                           " m (packing.fill_height_m) in this box; allowed range [1, " + std::to_string(i) +
                           "]: lower the count, enlarge the box or raise packing.fill_height_m");
    const double vx = rng.uniform(-v0, v0), vy = rng.uniform(-v0, v0), vz = rng.uniform(-v0, v0);
    p.vel[i] = {vx, vy, vz};
  }
}

}  // namespace

void build_packing(const Scene& s, Particles& p) {
  const ParticleSpec& ps = s.particles;
  if (ps.count < 0) throw InputError("particles.count", "must be >= 0");
  if (!(ps.diameter_m > 0)) throw InputError("particles.diameter_m", "must be > 0");
  if (!(ps.density_kg_per_m3 > 0)) throw InputError("particles.density_kg_per_m3", "must be > 0");
  const DiameterBounds b = diameter_bounds(ps.sizes, ps.diameter_m);
  const Vec3& L = s.box_m;
  if (!(L.x > b.max_m && L.y > b.max_m && L.z > b.max_m))
    throw InputError("box_m", "every side must exceed the largest diameter " + fmt(b.max_m) + " m");
  if (!(s.packing.initial_speed_m_per_s >= 0))
    throw InputError("packing.initial_speed_m_per_s", "must be >= 0");
  p.resize(static_cast<std::size_t>(ps.count));
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.id[i] = static_cast<std::int64_t>(i);
    p.omega[i] = p.force[i] = p.torque[i] = Vec3{};
  }
  PyRandom rng(s.packing.seed);
  if (s.packing.kind == "lattice") lattice(s, p, rng, b.max_m);
  else if (s.packing.kind == "random_fill") {
    if (s.packing.fill_height_m < 0) throw InputError("packing.fill_height_m", "must be >= 0 (0 = box height)");
    if (s.packing.fill_height_m > 0 && s.packing.fill_height_m <= b.max_m)
      throw InputError("packing.fill_height_m", "must exceed the largest diameter " + fmt(b.max_m) + " m");
    random_fill(s, p, rng, b.max_m);
  } else if (s.packing.kind == "hdf5")
    throw InputError("packing.kind", "\"hdf5\" packings are loaded by the engine, not by build_packing");
  else
    throw InputError("packing.kind", "must be \"random_fill\", \"lattice\" or \"hdf5\"");
}

}  // namespace bedlab::dem
