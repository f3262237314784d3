#include "engine/initial_state.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/errors.h"
#include "dem/packing.h"
#include "dem/parallel.h"
#include "io/hdf5_snapshots.h"

namespace bedlab {

namespace {
void spatial_order(const Scene& scene, Particles& p) {
  const std::size_t n = p.size();
  if (static_cast<long>(n) < dem::kMinParallel) return;
  const Vec3& g = scene.gravity_m_per_s2;
  const double ag[3] = {std::abs(g.x), std::abs(g.y), std::abs(g.z)};
  const int gaxis = ag[0] + ag[1] + ag[2] > 0 ? static_cast<int>(std::max_element(ag, ag + 3) - ag) : -1;
  int ax[3] = {0, 1, 2};  // slowest first: longest across gravity, then the others by length
  std::stable_sort(ax, ax + 3, [&](int u, int v) {
    if ((u == gaxis) != (v == gaxis)) return v == gaxis;
    return scene.box_m[u] > scene.box_m[v];
  });
  const double h = std::max(scene.particles.diameter_m, 1e-12);
  auto cell = [&](const Vec3& x, int a) {
    const double c = std::floor(x[a] / h);
    return c > 0 ? (c < 1e9 ? static_cast<long long>(c) : 1000000000LL) : 0LL;
  };
  std::vector<long long> key(n);
  for (std::size_t i = 0; i < n; ++i)
    key[i] = (cell(p.pos[i], ax[0]) * 1000003LL + cell(p.pos[i], ax[1])) * 1000003LL + cell(p.pos[i], ax[2]);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t u, std::size_t v) { return key[u] < key[v]; });
  Particles q;
  q.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    q.pos[k] = p.pos[i];
    q.vel[k] = p.vel[i];
    q.omega[k] = p.omega[i];
    q.force[k] = p.force[i];
    q.torque[k] = p.torque[i];
    q.radius[k] = p.radius[i];
    q.mass[k] = p.mass[i];
    q.inv_mass[k] = p.inv_mass[i];
    q.inv_inertia[k] = p.inv_inertia[i];
    q.id[k] = p.id[i];
  }
  p = std::move(q);
}
}  // namespace

void load_initial_particles(const Scene& scene, Particles& p) {
  if (scene.packing.kind != "hdf5") {
    dem::build_packing(scene, p);
    if (scene.packing.kind == "random_fill") spatial_order(scene, p);
    return;
  }
  // A saved packing: the last snapshot of a bedlab run (e.g. paper-table1-settle's output).
  SnapshotReader reader(scene.packing.file);
  if (reader.count() == 0) throw InputError("packing.file", "\"" + scene.packing.file + "\" holds no snapshot");
  p = reader.particles(reader.count() - 1, scene.particles.density_kg_per_m3);
  if (static_cast<long long>(p.size()) != scene.particles.count)
    throw InputError("particles.count", "= " + std::to_string(scene.particles.count) + " but packing.file \"" +
                                            scene.packing.file + "\" holds " + std::to_string(p.size()) +
                                            " particles; set particles.count to match");
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int c = 0; c < 3; ++c)
      if (p.pos[i][c] - p.radius[i] < -0.5 * p.radius[i] || p.pos[i][c] + p.radius[i] > scene.box_m[c] + 0.5 * p.radius[i])
        throw InputError("packing.file", "particle id " + std::to_string(p.id[i]) + " of \"" + scene.packing.file +
                                             "\" lies outside this scene's domain.size_m");
    p.vel[i] = p.omega[i] = Vec3{};  // a saved packing starts at rest
  }
  spatial_order(scene, p);
}

}  // namespace bedlab
