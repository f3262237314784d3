#include "dem_mpi/particle_pack.h"

#include <algorithm>
#include <numeric>

namespace bedlab::dem_mpi {

namespace {
void put(double*& o, const Vec3& v) {
  o[0] = v.x;
  o[1] = v.y;
  o[2] = v.z;
  o += 3;
}
Vec3 take(const double*& b) {
  const Vec3 v{b[0], b[1], b[2]};
  b += 3;
  return v;
}
}  // namespace

void pack_whole(const Particles& p, std::size_t i, std::vector<double>& out) {
  const std::size_t at = out.size();
  out.resize(at + kWhole);
  double* o = out.data() + at;
  for (const Vec3* v : {&p.pos[i], &p.vel[i], &p.omega[i], &p.force[i], &p.torque[i]}) put(o, *v);
  o[0] = p.radius[i];
  o[1] = p.mass[i];
  o[2] = p.inv_mass[i];
  o[3] = p.inv_inertia[i];
  o[4] = static_cast<double>(p.id[i]);
}

void append_whole(Particles& p, const double* b) {
  p.pos.push_back(take(b));
  p.vel.push_back(take(b));
  p.omega.push_back(take(b));
  p.force.push_back(take(b));
  p.torque.push_back(take(b));
  p.radius.push_back(b[0]);
  p.mass.push_back(b[1]);
  p.inv_mass.push_back(b[2]);
  p.inv_inertia.push_back(b[3]);
  p.id.push_back(static_cast<std::int64_t>(b[4]));
}

void pack_motion(const Particles& p, std::size_t i, double* o) {
  put(o, p.pos[i]);
  put(o, p.vel[i]);
  put(o, p.omega[i]);
}

void unpack_motion(Particles& p, std::size_t i, const double* b) {
  p.pos[i] = take(b);
  p.vel[i] = take(b);
  p.omega[i] = take(b);
}

void select(Particles& p, const std::vector<std::size_t>& keep) {
  auto pick = [&](auto& v) {
    std::remove_reference_t<decltype(v)> out;
    out.reserve(keep.size());
    for (std::size_t i : keep) out.push_back(v[i]);
    v = std::move(out);
  };
  pick(p.pos);
  pick(p.vel);
  pick(p.omega);
  pick(p.force);
  pick(p.torque);
  pick(p.radius);
  pick(p.mass);
  pick(p.inv_mass);
  pick(p.inv_inertia);
  pick(p.id);
  p.n_local = keep.size();
}

std::vector<std::size_t> id_order(const Particles& p, std::size_t n) {
  std::vector<std::size_t> o(n);
  std::iota(o.begin(), o.end(), std::size_t{0});
  std::sort(o.begin(), o.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  return o;
}

}  // namespace bedlab::dem_mpi
