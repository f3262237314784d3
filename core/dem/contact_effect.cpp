#include "dem/contact_effect.h"

#include <omp.h>

#include <algorithm>

#include "common/errors.h"

#include "dem/kernel_variant.h"
#include "dem/parallel.h"
#include "dem/time_step.h"
#include "scene/scene.h"

namespace bedlab::dem {

ContactEffect::ContactEffect(const Scene& s, bool friction, bool rotation)
    : params_(make_contact_params(s)), dt_limit_s_(pair_stable_dt_limit_s(s)), friction_(friction), rotation_(rotation && friction) {
  const bool tdash = params_.eta_t > 0 && params_.kt > 0;
  const bool pair = !params_.nominal_mass;
  kernel_ = pick_kernel<ContactEffect>(friction_, rotation_, tdash, pair);
  nl_.configure(s.box_m, neighbour_skin_m(s));
}

void ContactEffect::setup(World& w) {
  restore_pending_ = false;  // a new state: whatever load_state() held is stale
  rebuild(w.particles, kernel_threads(static_cast<long>(w.particles.size())));
}

void ContactEffect::rebuild(const Particles& p, int threads) {
  nl_.build(p, threads);
  setup_buffers(p, threads);
}

void ContactEffect::setup_buffers(const Particles& p, int threads) {
  threads_ = threads;
  const std::size_t n = nl_.size();
  rs_.resize(n);
  ims_.resize(n);
  xs_.resize(n);
  vs_.resize(n);
  if (rotation_) ws_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    rs_[k] = p.radius[nl_.perm[k]];
    ims_[k] = p.inv_mass[nl_.perm[k]];
  }
  if (!params_.nominal_mass) {
    pair_sqrt_m_.resize(nl_.pair_count());
    for (std::size_t a = 0; a < n; ++a)
      for (int k = nl_.row_start[a]; k < nl_.row_start[a + 1]; ++k) {
        const double is = ims_[a] + ims_[nl_.nbr[k]];   // 1/m_ij = 1/m_i + 1/m_j (frozen: 0)
        pair_sqrt_m_[k] = is > 0 ? std::sqrt(1.0 / is) : 0.0;
      }
  }
  fbuf_.resize(threads);
  tbuf_.resize(threads);
  lo_.assign(threads, 0);
  hi_.assign(threads, 0);
  for (int t = 0; t < threads; ++t) {
    fbuf_[t].assign(n, Vec3{});
    if (rotation_) tbuf_[t].assign(n, Vec3{});
    const int a0 = nl_.chunk[t], a1 = nl_.chunk[t + 1];
    int hi = a1;
    for (int a = a0; a < a1; ++a)
      for (int k = nl_.row_start[a]; k < nl_.row_start[a + 1]; ++k) hi = std::max(hi, nl_.nbr[k] + 1);
    lo_[t] = a0;
    hi_[t] = a1 > a0 ? hi : a0;
  }
}

namespace {
std::vector<double> flatten(const std::vector<Vec3>& x) {
  std::vector<double> out(3 * x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int c = 0; c < 3; ++c) out[3 * i + c] = x[i][c];
  return out;
}
}  // namespace

void ContactEffect::save_state(EffectState& s) {
  if (restore_pending_) {  // saved again before any step: what was loaded is still the state
    s["contacts/build_positions"] = flatten(restore_pos_);
    s["contacts/history"] = restore_history_;
    return;
  }
  s["contacts/build_positions"] = flatten(nl_.build_positions());
  s["contacts/history"] = nl_.history_records();
}

void ContactEffect::load_state(const EffectState& s) {
  auto pos = s.find("contacts/build_positions"), hist = s.find("contacts/history");
  if (pos == s.end() || hist == s.end()) return;  // an older checkpoint: list from the current positions, no history
  if (pos->second.size() != 3 * nl_.size())
    throw InputError("checkpoint", "\"contacts/build_positions\" holds " + std::to_string(pos->second.size()) +
                                       " values, the checkpoint's " + std::to_string(nl_.size()) + " particles need " +
                                       std::to_string(3 * nl_.size()));
  restore_pos_.resize(pos->second.size() / 3);
  for (std::size_t i = 0; i < restore_pos_.size(); ++i)
    restore_pos_[i] = {pos->second[3 * i], pos->second[3 * i + 1], pos->second[3 * i + 2]};
  restore_history_ = hist->second;
  restore_pending_ = true;
}

void ContactEffect::add_forces(World& w) {
  Particles& p = w.particles;
  const int threads = kernel_threads(static_cast<long>(p.size()));
  if (restore_pending_) {  // the list the checkpointed run had, with its contact history
    restore_pending_ = false;
    nl_.restore(p, restore_pos_, restore_history_, threads);
    setup_buffers(p, threads);
    restore_pos_.clear();
    restore_history_.clear();
  }
  if (threads != threads_ || nl_.builds() == 0 || p.size() != nl_.size()) rebuild(p, threads);
  // One parallel region per step: gather into sorted space while testing the rebuild criterion
  // (NeighborList::needs_rebuild: some particle moved > skin/2 since the build), then the pair
  // kernel and the fixed-order reduction of the per-thread buffers. When the list is stale
  // the region ends after the gather, the list is rebuilt, and the region runs again.
  bool stale = step_region(p, w.dt_s, true);
  if (stale) {
    rebuild(p, threads_);
    step_region(p, w.dt_s, false);
  }
}

bool ContactEffect::step_region(Particles& p, double dt, bool check) {
  const int n = static_cast<int>(nl_.size());
  const int* perm = nl_.perm.data();
  const Vec3* x0 = nl_.build_positions().data();
  const double lim2 = 0.25 * nl_.skin() * nl_.skin();
  const bool rot = rotation_;
  int moved = 0;
#pragma omp parallel num_threads(threads_) if (threads_ > 1)
  {
#pragma omp for schedule(static) reduction(| : moved)
    for (int k = 0; k < n; ++k) {
      const int i = perm[k];
      const Vec3 xi = p.pos[i];
      xs_[k] = xi;
      vs_[k] = p.vel[i];
      if (rot) ws_[k] = p.omega[i];
      if (check) {
        const Vec3 d = xi - x0[i];
        moved |= dot(d, d) > lim2 ? 1 : 0;
      }
    }
    // (the loop's barrier: every slot gathered, `moved` reduced)
    const bool stale = moved != 0;
    if (!stale) {
      (this->*kernel_)(dt, omp_get_thread_num());
#pragma omp barrier
      // Fixed-order reduction over threads (deterministic for a given thread count); the
      // region's end is the only barrier after it.
#pragma omp for schedule(static) nowait
      for (int k = 0; k < n; ++k) {
        Vec3 f, tq;
        for (int th = 0; th < threads_; ++th)
          if (k >= lo_[th] && k < hi_[th]) {
            f += fbuf_[th][k];
            if (rot) tq += tbuf_[th][k];
          }
        p.force[perm[k]] += f;
        if (rot) p.torque[perm[k]] += tq;
      }
    }
  }
  return moved != 0;
}

template <bool Fric, bool Rot, bool TDash, bool PairMass>
void ContactEffect::kernel(double dt, int t) {
  const ContactParams c = params_;
  const Vec3* x = xs_.data();
  const Vec3* v = vs_.data();
  const Vec3* w = Rot ? ws_.data() : nullptr;
  const double* r = rs_.data();
  const int* start = nl_.row_start.data();
  const int* nbr = nl_.nbr.data();
  Vec3* shear = nl_.shear.data();
  const double* psm = PairMass ? pair_sqrt_m_.data() : nullptr;
  // Damping mass "nominal": the nominal sphere pair, m_ij = m/2 (the peers' fixed gamma_n).
  const double sm_nom = std::sqrt(0.5 * c.m_nominal);
  Vec3* F = fbuf_[t].data();
  Vec3* T = Rot ? tbuf_[t].data() : nullptr;
  for (int k = lo_[t]; k < hi_[t]; ++k) F[k] = Vec3{};
  if constexpr (Rot)
    for (int k = lo_[t]; k < hi_[t]; ++k) T[k] = Vec3{};
  const Vec3 zero{};
  for (int a = nl_.chunk[t]; a < nl_.chunk[t + 1]; ++a) {
    const Vec3 xa = x[a], va = v[a];
    const Vec3 wa = Rot ? w[a] : zero;
    const double ra = r[a];
    Vec3 fa, ta;
    for (int k = start[a]; k < start[a + 1]; ++k) {
      const int b = nbr[k];
      const Vec3 d = xa - x[b];
      const double r2 = dot(d, d);
      const double cut = ra + r[b];
      if (r2 >= cut * cut) {
        if constexpr (Fric) shear[k] = zero;  // contact over: history ends
        continue;
      }
      const double dist = std::sqrt(r2);
      // Coincident centres (|d| = 0): any normal will do; +x keeps the state finite.
      const Vec3 nrm = dist > 0 ? d * (1.0 / dist) : Vec3{1, 0, 0};
      const double sm = PairMass ? psm[k] : sm_nom;
      const ContactResult res = contact_force<Fric, Rot, TDash>(
          c, nrm, cut - dist, ra, r[b], va - v[b], wa, Rot ? w[b] : zero, c.damp_n_per_sqrt_kg * sm,
          c.damp_t_per_sqrt_kg * sm, shear[k], dt);
      fa += res.f;
      F[b] -= res.f;
      if constexpr (Rot) {
        ta -= ra * res.n_cross_ft;
        T[b] -= r[b] * res.n_cross_ft;
      }
    }
    F[a] += fa;
    if constexpr (Rot) T[a] += ta;
  }
}

double ContactEffect::elastic_energy_J(const Particles& p) const {
  double e = 0;
  for (std::size_t a = 0; a < nl_.size(); ++a)
    for (int k = nl_.row_start[a]; k < nl_.row_start[a + 1]; ++k) {
      const int i = nl_.perm[a], j = nl_.perm[nl_.nbr[k]];
      const Vec3 d = p.pos[i] - p.pos[j];
      const double delta = p.radius[i] + p.radius[j] - norm(d);
      if (delta > 0) e += 0.5 * params_.kn * delta * delta;
      if (friction_) e += 0.5 * params_.kt * dot(nl_.shear[k], nl_.shear[k]);
    }
  return e;
}

long ContactEffect::touching_pairs(const Particles& p) const {
  long n = 0;
  for (std::size_t a = 0; a < nl_.size(); ++a)
    for (int k = nl_.row_start[a]; k < nl_.row_start[a + 1]; ++k) {
      const int i = nl_.perm[a], j = nl_.perm[nl_.nbr[k]];
      const Vec3 d = p.pos[i] - p.pos[j];
      const double cut = p.radius[i] + p.radius[j];
      n += dot(d, d) < cut * cut;
    }
  return n;
}

}  // namespace bedlab::dem
