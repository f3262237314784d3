#include "dem/wall_effect.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "common/errors.h"

#include "dem/kernel_variant.h"
#include "dem/parallel.h"
#include "dem/time_step.h"
#include "scene/scene.h"

namespace bedlab::dem {

WallEffect::WallEffect(const Scene& s, bool friction, bool rotation)
    : params_(make_contact_params(s)),
      dt_limit_s_(pair_stable_dt_limit_s(s) * std::sqrt(2.0)),
      friction_(friction), rotation_(rotation && friction), box_(s.box_m) {
  for (int f = 0; f < 6; ++f)
    if (s.walls.face[f] == "wall") faces_.push_back(f);
  skin_ = neighbour_skin_m(s);
  const bool tdash = params_.eta_t > 0 && params_.kt > 0;
  const bool pair = !params_.nominal_mass;
  kernel_ = pick_kernel<WallEffect>(friction_, rotation_, tdash, pair);
}

double WallEffect::gap(const Particles& p, int i, int face) const {
  const int axis = face / 2;
  const double x = p.pos[i][axis];
  return (face % 2 == 0) ? x : box_[axis] - x;
}

std::vector<std::pair<std::int64_t, Vec3>> WallEffect::history() const {
  // History of the current candidates keyed by id * 8 + face.
  std::vector<std::pair<std::int64_t, Vec3>> old;
  for (std::size_t c = 0; c < cand_i_.size(); ++c) {
    const Vec3& s = shear_[c];
    if (s.x != 0 || s.y != 0 || s.z != 0) old.emplace_back(ids_at_build_[cand_i_[c]] * 8 + cand_face_[c], s);
  }
  std::sort(old.begin(), old.end(), [](const auto& u, const auto& v) { return u.first < v.first; });
  return old;
}

void WallEffect::save_state(EffectState& s) {
  std::vector<double> r;
  for (const auto& [key, v] : history()) r.insert(r.end(), {static_cast<double>(key), v.x, v.y, v.z});
  s["walls/history"] = std::move(r);
}

void WallEffect::load_state(const EffectState& s) {
  // setup() has listed the candidates at the checkpoint's positions; every wall contact of that
  // state is among them. The wall force of a particle does not depend on which non-touching
  // candidates are listed (they add nothing), so only the history needs restoring.
  auto it = s.find("walls/history");
  if (it == s.end()) return;  // an older checkpoint: no history
  const std::vector<double>& r = it->second;
  if (r.size() % 4 != 0) throw NumericalError("walls/history: " + std::to_string(r.size()) + " values is not a multiple of 4");
  shear_.assign(cand_i_.size(), Vec3{});  // the state is the checkpoint's: a record absent is no history
  std::vector<std::pair<std::int64_t, std::size_t>> keys;  // candidate key -> candidate
  for (std::size_t c = 0; c < cand_i_.size(); ++c) keys.emplace_back(ids_at_build_[cand_i_[c]] * 8 + cand_face_[c], c);
  std::sort(keys.begin(), keys.end());
  for (std::size_t k = 0; k < r.size(); k += 4) {
    const auto key = static_cast<std::int64_t>(r[k]);
    auto c = std::lower_bound(keys.begin(), keys.end(), std::make_pair(key, std::size_t{0}));
    if (!(r[k] >= 0 && r[k] < 9007199254740992.0) || r[k] != std::floor(r[k]) || c == keys.end() || c->first != key)
      throw NumericalError("walls/history record " + std::to_string(k / 4) + " (key " + std::to_string(r[k]) +
                           ") matches no particle-wall candidate of the checkpointed state");
    shear_[c->second] = {r[k + 1], r[k + 2], r[k + 3]};
  }
}

void WallEffect::rebuild(const Particles& p, int threads) { list(p, threads, nullptr, nullptr); }

void WallEffect::list_sorted(const Particles& p, const std::vector<int>& perm, const std::vector<int>& chunk, int threads) {
  list(p, threads, perm.data(), chunk.data());
}

void WallEffect::list(const Particles& p, int threads, const int* perm, const int* slot_chunk) {
  std::vector<std::pair<std::int64_t, Vec3>> old = history();
  cand_i_.clear();
  cand_dst_.clear();
  cand_face_.clear();
  const int n = static_cast<int>(p.size());
  for (int k = 0; k < n; ++k) {
    const int i = perm ? perm[k] : k;
    for (int f : faces_)
      if (gap(p, i, f) < p.radius[i] + skin_) {
        cand_i_.push_back(i);
        cand_dst_.push_back(k);
        cand_face_.push_back(static_cast<std::uint8_t>(f));
      }
  }
  shear_.assign(cand_i_.size(), Vec3{});
  if (!old.empty())
    for (std::size_t c = 0; c < cand_i_.size(); ++c) {
      const std::int64_t key = p.id[cand_i_[c]] * 8 + cand_face_[c];
      auto it = std::lower_bound(old.begin(), old.end(), key,
                                 [](const auto& u, std::int64_t k) { return u.first < k; });
      if (it != old.end() && it->first == key) shear_[c] = it->second;
    }
  threads_ = threads;
  const int nc = static_cast<int>(cand_i_.size());
  chunk_.assign(threads_ + 1, nc);
  chunk_[0] = 0;
  if (slot_chunk) {
    rechunk_sorted(std::vector<int>(slot_chunk, slot_chunk + threads + 1));
  } else {
    for (int t = 1; t < threads_; ++t) {
      int c = static_cast<int>(static_cast<long long>(nc) * t / threads_);
      c = std::max(c, chunk_[t - 1]);
      while (c > 0 && c < nc && cand_i_[c] == cand_i_[c - 1]) ++c;  // one particle, one thread
      chunk_[t] = c;
    }
  }
  if (!perm) pos_at_build_ = p.pos;
  ids_at_build_ = p.id;
}

void WallEffect::rechunk_sorted(const std::vector<int>& slot_chunk) {
  const int nc = static_cast<int>(cand_dst_.size());
  chunk_.assign(threads_ + 1, nc);
  chunk_[0] = 0;
  for (int t = 1; t < threads_; ++t)  // the candidates of the slots thread t owns (cand_dst_ ascends)
    chunk_[t] = static_cast<int>(std::lower_bound(cand_dst_.begin(), cand_dst_.end(), slot_chunk[t]) - cand_dst_.begin());
}

void WallEffect::fused_kernel_slots(const WallInputs& sorted, double dt, int t, int s0, int s1, Vec3* F, Vec3* T) {
  WallInputs in = sorted;
  in.src = cand_dst_.data();
  const auto first = cand_dst_.begin() + chunk_[t], last = cand_dst_.begin() + chunk_[t + 1];  // (ascending)
  const int c0 = static_cast<int>(std::lower_bound(first, last, s0) - cand_dst_.begin());
  const int c1 = static_cast<int>(std::lower_bound(first, last, s1) - cand_dst_.begin());
  (this->*kernel_)(in, dt, c0, c1, F, T);
}

void WallEffect::setup(World& w) {
  if (fused_) return;  // listed with the contacts' neighbour list (ContactEffect::rebuild)
  rebuild(w.particles, kernel_threads(static_cast<long>(w.particles.size())));
}

void WallEffect::add_forces(World& w) {
  Particles& p = w.particles;
  const int threads = kernel_threads(static_cast<long>(p.size()));
  if (p.size() != pos_at_build_.size() || threads != threads_) rebuild(p, threads);
  // One parallel region: the refresh test (some particle moved > skin since the listing), the
  // refresh itself on one thread when due, then the kernel over each thread's candidates.
  const long n = static_cast<long>(p.size());
  const double lim2 = skin_ * skin_;
  const double dt = w.dt_s;
  int moved = 0;
#pragma omp parallel num_threads(threads_) if (threads_ > 1)
  {
#pragma omp for schedule(static) reduction(| : moved)
    for (long i = 0; i < n; ++i) {
      const Vec3 d = p.pos[i] - pos_at_build_[i];
      moved |= dot(d, d) > lim2 ? 1 : 0;
    }
    if (moved) {
#pragma omp single
      rebuild(p, threads);
    }
    const WallInputs in{p.pos.data(), p.vel.data(), p.omega.data(), p.radius.data(), p.mass.data(), p.inv_mass.data(),
                        cand_i_.data()};
    const int t = omp_get_thread_num();
    (this->*kernel_)(in, dt, chunk_[t], chunk_[t + 1], p.force.data(), p.torque.data());
  }
}

template <bool Fric, bool Rot, bool TDash, bool PairMass>
void WallEffect::kernel(const WallInputs& in, double dt, int c0, int c1, Vec3* F, Vec3* T) {
  const ContactParams c = params_;
  const double sm_nom = std::sqrt(c.m_nominal);  // "nominal": m of the nominal sphere
  const Vec3 zero{};
  const int* src = in.src;
  for (int k = c0; k < c1; ++k) {
    const int i = src[k];
    const int face = cand_face_[k];
    const int axis = face / 2;
    const double r = in.r[i];
    const double x = in.x[i][axis];
    const double delta = r - ((face % 2 == 0) ? x : box_[axis] - x);
    if (delta <= 0) {
      if constexpr (Fric) shear_[k] = zero;
      continue;
    }
    Vec3 nrm;  // from the wall into the particle
    nrm[axis] = (face % 2 == 0) ? 1.0 : -1.0;
    double sm = sm_nom;
    if constexpr (PairMass) sm = in.im[i] > 0 ? std::sqrt(in.m[i]) : 0.0;
    const ContactResult res = contact_force<Fric, Rot, TDash>(
        c, nrm, delta, r, 0.0, in.v[i], Rot ? in.w[i] : zero, zero, c.damp_n_per_sqrt_kg * sm,
        c.damp_t_per_sqrt_kg * sm, shear_[k], dt);
    F[cand_dst_[k]] += res.f;
    if constexpr (Rot) T[cand_dst_[k]] -= r * res.n_cross_ft;
  }
}

double WallEffect::elastic_energy_J(const Particles& p) const {
  double e = 0;
  for (std::size_t k = 0; k < cand_i_.size(); ++k) {
    const double delta = p.radius[cand_i_[k]] - gap(p, cand_i_[k], cand_face_[k]);
    if (delta > 0) e += 0.5 * params_.kn * delta * delta;
    if (friction_) e += 0.5 * params_.kt * dot(shear_[k], shear_[k]);
  }
  return e;
}

long WallEffect::touching(const Particles& p) const {
  long n = 0;
  for (std::size_t k = 0; k < cand_i_.size(); ++k) n += gap(p, cand_i_[k], cand_face_[k]) < p.radius[cand_i_[k]];
  return n;
}

}  // namespace bedlab::dem
