#include "dem/contact_effect.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "common/errors.h"

#include "dem/contact_simd.h"
#include "dem/kernel_variant.h"
#include "dem/parallel.h"
#include "dem/time_step.h"
#include "dem/wall_effect.h"
#include "scene/scene.h"

namespace bedlab::dem {

ContactEffect::ContactEffect(const Scene& s, bool friction, bool rotation)
    : params_(make_contact_params(s)), dt_limit_s_(pair_stable_dt_limit_s(s)), friction_(friction), rotation_(rotation && friction) {
  const bool tdash = params_.eta_t > 0 && params_.kt > 0;
  const bool pair = !params_.nominal_mass;
  kernel_ = pick_kernel<ContactEffect>(friction_, rotation_, tdash, pair);
  // The bed is layered along gravity (when there is one): the list's slabs go across it.
  const Vec3& g = s.gravity_m_per_s2;
  const double ag[3] = {std::abs(g.x), std::abs(g.y), std::abs(g.z)};
  const int gaxis = static_cast<int>(std::max_element(ag, ag + 3) - ag);
  nl_.configure(s.box_m, neighbour_skin_m(s), ag[gaxis] > 0 ? gaxis : -1);
}

void ContactEffect::setup(World& w) {
  restore_pending_ = false;  // a new state: whatever load_state() held is stale
  rebuild(w.particles, kernel_threads(static_cast<long>(w.particles.size())));
}

void ContactEffect::rebuild(const Particles& p, int threads) {
  const double t0 = omp_get_wtime();
  nl_.build(p, threads);
  after_build(p, threads);
  build_s_ += omp_get_wtime() - t0;
}

void ContactEffect::rebuild_with(const Particles& p, const std::vector<double>& extra) {
  const int threads = kernel_threads(static_cast<long>(p.size()));
  nl_.build(p, threads, extra);
  after_build(p, threads);
}

void ContactEffect::restore_at(const Particles& p, const std::vector<double>& records) {
  restore_pending_ = false;
  const int threads = kernel_threads(static_cast<long>(p.size()));
  nl_.restore(p, p.pos, records, threads);
  after_build(p, threads);
}

void ContactEffect::after_build(const Particles& p, int threads) {
  sorted_current_ = index_stale_ = false;  // a new list: its sorted copies are gathered from p
  shift_ = Vec3{};
  setup_buffers(p, threads);
  if (fused_on_ && fused_.walls) fused_.walls->list_sorted(p, nl_.perm, pchunk_, threads);
}

void ContactEffect::attach_fused(const FusedDem& f) {
  fused_ = f;
  fused_on_ = true;
  nl_.set_walls_in_cost(f.walls != nullptr);
  if (f.walls) f.walls->set_fused(true);
}

namespace {
// Whether one pass per step over the sorted slots may also write the particle arrays (index
// space): only when few cache lines of those arrays would be written by two threads (false
// sharing), i.e. when the index order nearly follows the sorted one (a bed built layer by
// layer). Above this fraction the passes over particles and over slots are split.
constexpr double kMaxSharedLines = 0.05;

// Fraction of the 64-byte lines of a Vec3 particle array written by more than one thread when
// thread t takes the slots [range[t], range[t+1]).
double shared_line_fraction(const std::vector<int>& perm, const std::vector<int>& range, int threads) {
  const std::size_t n = perm.size();
  const std::size_t lines = (n * sizeof(Vec3) + 63) / 64;
  if (lines == 0) return 0;
  std::vector<int> owner(lines, -1);
  std::size_t shared = 0;
  for (int t = 0; t < threads; ++t)
    for (int k = range[t]; k < range[t + 1]; ++k) {
      const std::size_t line = static_cast<std::size_t>(perm[k]) * sizeof(Vec3) / 64;
      if (owner[line] == -1) owner[line] = t;
      else if (owner[line] != t && owner[line] != -2) {
        owner[line] = -2;
        ++shared;
      }
    }
  return static_cast<double>(shared) / static_cast<double>(lines);
}
}  // namespace

void ContactEffect::setup_buffers(const Particles& p, int threads) {
  threads_ = threads;
  bar_.reset(threads);
  const std::size_t n = nl_.size();
  rs_.resize(n);
  ims_.resize(n);
  xs_.resize(n);
  vs_.resize(n);
  if (rotation_) ws_.resize(n);
  iis_.resize(n);
  ms_.resize(n);
  x0s_.resize(n);
  slot_.resize(n);
  fs_.resize(n);
  ts_.resize(n);
  mg_.resize(n);
  const bool pair_mass = !params_.nominal_mass;
  if (pair_mass) pair_sqrt_m_.resize(nl_.pair_count());
  pair_row_.resize(nl_.pair_count());
  pair_cut_.resize(nl_.pair_count());
  pf_.resize(nl_.pair_count());
  if (rotation_) pq_.resize(nl_.pair_count());
  const int ni = static_cast<int>(n);
  const int* perm = nl_.perm.data();
  const int* start = nl_.row_start.data();
  const int* nbr = nl_.nbr.data();
#pragma omp parallel if (parallel(ni))
  {
#pragma omp for schedule(static)
    for (int k = 0; k < ni; ++k) {
      const int i = perm[k];
      rs_[k] = p.radius[i];
      ims_[k] = p.inv_mass[i];
      iis_[k] = p.inv_inertia[i];
      ms_[k] = p.mass[i];
      mg_[k] = ms_[k] * fused_.g;
      x0s_[k] = nl_.build_positions()[i];
      slot_[i] = k;
    }
    // (the loop's barrier: rs_, ims_ complete)
#pragma omp for schedule(static)
    for (int a = 0; a < ni; ++a)
      for (int k = start[a]; k < start[a + 1]; ++k) {
        const int b = nbr[k];
        if (pair_mass) {
          const double is = ims_[a] + ims_[b];  // 1/m_ij = 1/m_i + 1/m_j (frozen: 0)
          pair_sqrt_m_[k] = is > 0 ? std::sqrt(1.0 / is) : 0.0;
        }
        pair_row_[k] = a;
        pair_cut_[k] = rs_[a] + rs_[b];
        pf_[k] = Vec3{};
        if (rotation_) pq_[k] = Vec3{};
      }
  }
  consts_dt_ = -1;  // expand_constants() at the next step
  touch_.resize(threads);
  was_touching_.resize(threads);
  res_.resize(threads);
  if (busy_total_.size() < 2 * static_cast<std::size_t>(threads)) busy_total_.resize(2 * static_cast<std::size_t>(threads), 0.0);
  if (balance_.threads() != threads) balance_.reset(threads);
  busy_.assign(static_cast<std::size_t>(threads) * 16, 0.0);
  pchunk_ = {0, static_cast<int>(n)};
  if (!fused_on_) pchunk_ = nl_.chunk;  // (step_region's passes and gathers take the row chunks)
  else if (threads > 1) {
    if (balance_on_) balance_.apply(nl_.cost_prefix, nl_.chunk);  // the shares learnt so far
    pchunk_ = nl_.chunk;
  }
  index_range_.resize(threads + 1);
  for (int t = 0; t <= threads; ++t) index_range_[t] = static_cast<int>(static_cast<long long>(n) * t / threads);
  split_passes_ = threads > 1 && (pass_layout_ == PassLayout::kAuto
                                      ? shared_line_fraction(nl_.perm, pchunk_, threads) > kMaxSharedLines
                                      : pass_layout_ == PassLayout::kSplit);
  fbuf_.resize(threads);
  tbuf_.resize(threads);
  for (int t = 0; t < threads; ++t) {
    fbuf_[t].assign(n, Vec3{});
    if (rotation_) tbuf_[t].assign(n, Vec3{});
  }
  chunks_changed();
}

void ContactEffect::add_forces(World& w) {
  Particles& p = w.particles;
  const int threads = kernel_threads(static_cast<long>(p.size()));
  restore_if_pending(p, threads);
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
  to_slots_ = false;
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
      const int t = omp_get_thread_num();
      (this->*kernel_)(dt, t);
#pragma omp barrier
      gather_boundary(t, fbuf_[t].data(), rot ? tbuf_[t].data() : nullptr);
#pragma omp barrier
      // Each slot from the buffer of the thread that owns it; the region's end is the only
      // barrier after it.
#pragma omp for schedule(static) nowait
      for (int k = 0; k < n; ++k) {
        Vec3 f, tq;
        for (int th = 0; th < threads_; ++th)
          if (k >= nl_.chunk[th] && k < nl_.chunk[th + 1]) {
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


bool ContactEffect::simd_ = kAvx512;
ContactEffect::PassLayout ContactEffect::pass_layout_ = ContactEffect::PassLayout::kAuto;
bool ContactEffect::resident_on_ = true;
bool ContactEffect::balance_on_ = true;
int ContactEffect::jitter_every_ = 0;

// The pair kernel on AVX-512: (1) the thread's listed pairs 8 at a time, distance test, the
// touching ones' pair index, particles, separation and radii compressed into touch_[t] and
// res_[t] (the others' history ends); (2) the touching pairs 8 at a time through
// contact_force8, the new delta_t scattered back, force and n x F_t stored per pair; (3) a
// scalar pass adds them to both particles in pair order.
template <bool Fric, bool Rot, bool TDash, bool PairMass>
void ContactEffect::kernel_simd(double dt, int t, Vec3* F, Vec3* T, Vec3* Ff, Vec3* Tf) {
#if defined(BEDLAB_DEM_AVX512)
  using namespace simd;
  const ContactParams c = params_;
  const Vec3* x = xs_.data();
  const Vec3* v = vs_.data();
  const Vec3* w = Rot ? ws_.data() : nullptr;
  const double* r = rs_.data();
  const int* nbr = nl_.nbr.data();
  const int* pa = pair_row_.data();
  const double* pcut = pair_cut_.data();
  Vec3* shear = nl_.shear.data();
  const double* psm = PairMass ? pair_sqrt_m_.data() : nullptr;
  const double sm_nom = std::sqrt(0.5 * c.m_nominal);
  const std::size_t ms = touch_[t].size() / 3;  // capacity: the thread's listed pairs + 8
  int* tk = touch_[t].data();   // touching pairs: pair index, row a, partner b
  int* tia = tk + ms;
  int* tib = tk + 2 * ms;
  double* res = res_[t].data();  // per touching pair: d (3), r_a, r_b, then f (3), n x F_t (3)
  double *tdx = res, *tdy = res + ms, *tdz = res + 2 * ms, *tra = res + 3 * ms, *trb = res + 4 * ms;
  double *tfx = res + 5 * ms, *tfy = res + 6 * ms, *tfz = res + 7 * ms;
  double *tqx = res + 8 * ms, *tqy = res + 9 * ms, *tqz = res + 10 * ms;
  const int k0 = nl_.row_start[nl_.chunk[t]], k1 = nl_.row_start[nl_.chunk[t + 1]];
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  // Clearing ended contacts' history: by walking the last step's touching pairs where they are
  // few against the listed ones (a loose bed), else by clearing every non-touching pair.
  const bool was_valid = Fric && was_valid_[t] && 2 * was_touching_[t].size() < static_cast<std::size_t>(k1 - k0);
  int nt = 0;
  for (int k = k0; k < k1; k += 8) {
    const int cnt = k1 - k < 8 ? k1 - k : 8;
    const M m = static_cast<M>((1u << cnt) - 1);
    const __m256i ib = _mm256_maskz_loadu_epi32(m, nbr + k);
    const __m256i ia = _mm256_maskz_loadu_epi32(m, pa + k);
    const V3 d = sub(gather3(m, ia, x), gather3(m, ib, x));
    const D cut = _mm512_maskz_loadu_pd(m, pcut + k);  // r_a + r_b
    const M touch = lt(dot(d, d), mul(cut, cut)) & m;
    // Compress the touching lanes to the front and store all 8 (the tail is overwritten next).
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(tk + nt),
                        _mm256_maskz_compress_epi32(touch, _mm256_add_epi32(_mm256_set1_epi32(k), iota)));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(tia + nt), _mm256_maskz_compress_epi32(touch, ia));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(tib + nt), _mm256_maskz_compress_epi32(touch, ib));
    _mm512_storeu_pd(tdx + nt, _mm512_maskz_compress_pd(touch, d.x));
    _mm512_storeu_pd(tdy + nt, _mm512_maskz_compress_pd(touch, d.y));
    _mm512_storeu_pd(tdz + nt, _mm512_maskz_compress_pd(touch, d.z));
    nt += __builtin_popcount(touch);
    if constexpr (Fric) {
      if (!was_valid)
        for (unsigned off = m & ~touch & 0xffu; off; off &= off - 1) shear[k + __builtin_ctz(off)] = Vec3{};
    }
  }
  if constexpr (Fric) {
    // A contact that ended loses its history. Only the pairs touching at the last step can
    // have any (both lists ascend): clear those not touching now, then remember this step's.
    std::vector<int>& was = was_touching_[t];
    if (was_valid) {
      int j = 0;
      for (const int k : was) {
        while (j < nt && tk[j] < k) ++j;
        if (j == nt || tk[j] != k) shear[k] = Vec3{};
      }
    }
    was_valid_[t] = 2 * nt < k1 - k0;
    if (was_valid_[t]) was.assign(tk, tk + nt);
  }
  const D zero = _mm512_setzero_pd(), one = set1(1.0);
  const D dampn = set1(c.damp_n_per_sqrt_kg), dampt = set1(c.damp_t_per_sqrt_kg), smn = set1(sm_nom);
  for (int j = 0; j < nt; j += 8) {
    const int cnt = nt - j < 8 ? nt - j : 8;
    const M m = static_cast<M>((1u << cnt) - 1);
    const __m256i kv = _mm256_maskz_loadu_epi32(m, tk + j);
    const __m256i ia = _mm256_maskz_loadu_epi32(m, tia + j);
    const __m256i ib = _mm256_maskz_loadu_epi32(m, tib + j);
    const V3 d{_mm512_maskz_loadu_pd(m, tdx + j), _mm512_maskz_loadu_pd(m, tdy + j), _mm512_maskz_loadu_pd(m, tdz + j)};
    const D ra = gather1(m, ia, r), rb = gather1(m, ib, r);
    if constexpr (Rot) {  // (for the torques' lever arms below)
      _mm512_mask_storeu_pd(tra + j, m, ra);
      _mm512_mask_storeu_pd(trb + j, m, rb);
    }
    const D r2 = dot(d, d);
    const D cut = add(ra, rb);
    const D dist = sqrt(r2);
    const M pos = gt(dist, zero);
    const D inv = div(one, sel(pos, dist, one));
    const V3 nrm{sel(pos, mul(d.x, inv), one), sel(pos, mul(d.y, inv), zero), sel(pos, mul(d.z, inv), zero)};
    const D sm = PairMass ? gather1(m, kv, psm) : smn;
    const V3 dv = sub(gather3(m, ia, v), gather3(m, ib, v));
    V3 wa{zero, zero, zero}, wb{zero, zero, zero};
    if constexpr (Rot) {
      wa = gather3(m, ia, w);
      wb = gather3(m, ib, w);
    }
    V3 s{zero, zero, zero};
    if constexpr (Fric) s = gather3(m, kv, shear);
    V3 f, nxf{zero, zero, zero};
    contact_force8<Fric, Rot, TDash>(c, nrm, sub(cut, dist), ra, rb, dv, wa, wb, mul(dampn, sm), mul(dampt, sm), s, dt,
                                     f, nxf);
    if constexpr (Fric) {
      const __m256i k3 = _mm256_add_epi32(_mm256_add_epi32(kv, kv), kv);
      double* sb = &shear->x;
      _mm512_mask_i32scatter_pd(sb, m, k3, s.x, 8);
      _mm512_mask_i32scatter_pd(sb + 1, m, k3, s.y, 8);
      _mm512_mask_i32scatter_pd(sb + 2, m, k3, s.z, 8);
    }
    _mm512_mask_storeu_pd(tfx + j, m, f.x);
    _mm512_mask_storeu_pd(tfy + j, m, f.y);
    _mm512_mask_storeu_pd(tfz + j, m, f.z);
    if constexpr (Rot) {
      _mm512_mask_storeu_pd(tqx + j, m, nxf.x);
      _mm512_mask_storeu_pd(tqy + j, m, nxf.y);
      _mm512_mask_storeu_pd(tqz + j, m, nxf.z);
    }
  }
  // As the scalar kernel sums: the pairs of row a into registers, added to F[a] at the row's
  // end (touching pairs are in row order); each partner's share at once.
  // A boundary slot's pair from above its lowest chunk is stored per pair (gather_boundary).
  const int* low = low_.data();
  const bool any_bnd = !bslot_.empty();  // (one thread: none)
  Vec3* pf = pf_.data();
  Vec3* pq = Rot ? pq_.data() : nullptr;
  Vec3 fa, ta;
  for (int j = 0; j < nt; ++j) {
    const int a = tia[j], b = tib[j];
    const Vec3 f{tfx[j], tfy[j], tfz[j]};
    fa += f;
    if constexpr (Rot) ta -= tra[j] * Vec3{tqx[j], tqy[j], tqz[j]};
    if (!any_bnd || low[b] < 0) {
      F[b] -= f;
      if constexpr (Rot) T[b] -= trb[j] * Vec3{tqx[j], tqy[j], tqz[j]};
    } else if (low[b] == t) {
      Ff[b] -= f;
      if constexpr (Rot) Tf[b] -= trb[j] * Vec3{tqx[j], tqy[j], tqz[j]};
    } else {
      pf[tk[j]] = f;
      if constexpr (Rot) pq[tk[j]] = Vec3{tqx[j], tqy[j], tqz[j]};
    }
    if (j + 1 == nt || tia[j + 1] != a) {
      F[a] += fa;
      fa = Vec3{};
      if constexpr (Rot) {
        T[a] += ta;
        ta = Vec3{};
      }
    }
  }
#else
  (void)dt;
  (void)t;
  (void)F;
  (void)T;
  (void)Ff;
  (void)Tf;
#endif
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
  Vec3* F = to_slots_ ? fs_.data() : fbuf_[t].data();  // the chunk's own slots
  Vec3* T = Rot ? (to_slots_ ? ts_.data() : tbuf_[t].data()) : nullptr;
  Vec3* Ff = fbuf_[t].data();  // slots above the chunk whose lowest reaching chunk this is
  Vec3* Tf = Rot ? tbuf_[t].data() : nullptr;
  const int c1 = nl_.chunk[t + 1];
  for (int k = lo_[t]; k < c1; ++k) F[k] = Vec3{};
  for (int k = c1; k < hi_[t]; ++k) Ff[k] = Vec3{};
  if constexpr (Rot) {
    for (int k = lo_[t]; k < c1; ++k) T[k] = Vec3{};
    for (int k = c1; k < hi_[t]; ++k) Tf[k] = Vec3{};
  }
  if constexpr (kAvx512) {
    if (simd_) {
      kernel_simd<Fric, Rot, TDash, PairMass>(dt, t, F, T, Ff, Tf);
      return;
    }
  }
  const Vec3 zero{};
  const int* low = low_.data();
  const bool any_bnd = !bslot_.empty();  // (one thread: none)
  Vec3* pf = pf_.data();
  Vec3* pq = Rot ? pq_.data() : nullptr;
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
      if constexpr (Rot) ta -= ra * res.n_cross_ft;
      if (!any_bnd || low[b] < 0) {  // b's pairs all in this chunk
        F[b] -= res.f;
        if constexpr (Rot) T[b] -= r[b] * res.n_cross_ft;
      } else if (low[b] == t) {  // this chunk reaches b first: its partial sum
        Ff[b] -= res.f;
        if constexpr (Rot) Tf[b] -= r[b] * res.n_cross_ft;
      } else {  // a boundary slot's later pair: summed in order by gather_boundary
        pf[k] = res.f;
        if constexpr (Rot) pq[k] = res.n_cross_ft;
      }
    }
    F[a] += fa;
    if constexpr (Rot) T[a] += ta;
  }
}

}  // namespace bedlab::dem
