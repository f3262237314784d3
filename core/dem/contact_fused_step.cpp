// The contacts' fused DEM step (ContactEffect::fused_step, contact_effect.h): one parallel
// region per step for gravity, contacts, walls and velocity Verlet's kicks and drift, the
// resident state and its write-back.
#include <omp.h>

#include <algorithm>
#include <string>

#include "common/errors.h"

#include "dem/contact_effect.h"
#include "dem/parallel.h"
#include "dem/resident_passes.h"
#include "dem/wall_effect.h"

namespace bedlab::dem {

using resident::flat;
using resident::widen;

double ContactEffect::fused_step(World& w, bool drift, bool kick, const Vec3* extra) {
  Particles& p = w.particles;
  const double dt = w.dt_s;
  const int threads = kernel_threads(static_cast<long>(p.size()));
  if (restore_pending_) write_back(p);
  restore_if_pending(p, threads);
  if (threads != threads_ || nl_.builds() == 0 || p.size() != nl_.size()) {
    write_back(p);
    if (drift) {  // (a new list: drift in index order first, then build at the new positions)
      const double h = 0.5 * dt;
      for (std::size_t i = 0; i < p.size(); ++i) {
        p.vel[i] += (p.inv_mass[i] * h) * p.force[i];
        p.pos[i] += (p.inv_mass[i] > 0 ? dt : 0.0) * p.vel[i];
        if (fused_.rotation) p.omega[i] += (p.inv_inertia[i] * h) * p.torque[i];
      }
      drift = false;
    }
    rebuild(p, threads);
  }
  double sum = 0;
  if (fused_region(p, dt, drift, true, kick, extra, sum)) {
    write_back(p);  // the drifted state, for the build
    rebuild(p, threads_);
    fused_region(p, dt, false, false, kick, extra, sum);
  }
  after_fused_region();
  return sum;
}

void ContactEffect::after_fused_region() {
  if (threads_ < 2) return;
  if (balance_on_ && jitter_every_ == 0)
    for (int t = 0; t < threads_; ++t) {
      add_busy(t, busy_[static_cast<std::size_t>(t) * 16], busy_[static_cast<std::size_t>(t) * 16 + 8]);
    }
  after_fused_steps(1);
}

void ContactEffect::add_busy(int t, double kernel_s, double pass_s) {  // (t's own entries: no race)
  balance_.add(t, kernel_s + pass_s);
  busy_total_[2 * static_cast<std::size_t>(t)] += kernel_s;
  busy_total_[2 * static_cast<std::size_t>(t) + 1] += pass_s;
}

int ContactEffect::steps_to_rebalance() const {
  if (threads_ < 2) return 1 << 30;
  if (jitter_every_ > 0) return static_cast<int>(jitter_every_ - jitter_steps_ % jitter_every_);
  if (balance_on_) return std::max(1, balance_.steps_left());
  return 1 << 30;
}

void ContactEffect::after_fused_steps(int steps) {
  bool moved = false, moved_p = false;
  if (jitter_every_ > 0) {  // tests: boundaries anywhere, every n steps
    const long long before = jitter_steps_;
    jitter_steps_ += steps;
    if (jitter_steps_ / jitter_every_ != before / jitter_every_) {
      const int n = static_cast<int>(nl_.size());
      unsigned h = static_cast<unsigned>(jitter_steps_) * 2654435761u;
      for (int t = 1; t < threads_; ++t) {
        h ^= h >> 13;
        h *= 0x5bd1e995u;
        const int lo = nl_.chunk[t - 1], hi = (t + 1 < threads_) ? nl_.chunk[t + 1] : n;
        nl_.chunk[t] = lo + static_cast<int>(h % static_cast<unsigned>(hi - lo + 1));
      }
      for (int t = 1; t < threads_; ++t) {  // and the passes' chunks, elsewhere
        h ^= h >> 13;
        h *= 0x5bd1e995u;
        const int lo = pchunk_[t - 1], hi = (t + 1 < threads_) ? pchunk_[t + 1] : n;
        pchunk_[t] = lo + static_cast<int>(h % static_cast<unsigned>(hi - lo + 1));
      }
      moved = moved_p = true;
    }
  } else if (balance_on_) {  // (the threads' busy times were added)
    moved = moved_p = balance_.end_steps(steps, nl_.cost_prefix, nl_.chunk);
    if (moved) pchunk_ = nl_.chunk;
  }
  if (moved || moved_p) ++chunk_moves_;
  if (moved) chunks_changed();  // (passes_changed() too)
  else if (moved_p) passes_changed();
  if (moved_p && fused_.walls) fused_.walls->rechunk_sorted(pchunk_);
}

void ContactEffect::expand_constants(double dt) {
  const std::size_t n = nl_.size();
  const double h = 0.5 * dt;
  imh3_.resize(3 * n);
  iih3_.resize(3 * n);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t c = 0; c < 3; ++c) {
      imh3_[3 * k + c] = ims_[k] * h;
      iih3_[3 * k + c] = iis_[k] * h;
    }
  consts_dt_ = dt;
}

bool ContactEffect::fused_region(Particles& p, double dt, bool drift, bool check, bool kick, const Vec3* extra,
                                 double& sum) {
  if (dt != consts_dt_) expand_constants(dt);
  const int* perm = nl_.perm.data();
  const int* chunk = pchunk_.data();  // each thread's slots of the per-particle passes
  const Vec3* x0 = x0s_.data();  // sorted space, as the constants below
  const double* flat_x0 = flat(x0s_);
  const RebuildTest test(shift_, nl_.skin());  // (neighbor_list.h)
  const double h = 0.5 * dt;
  const bool rot_k = rotation_;          // contact torques
  const bool rot_i = fused_.rotation;    // omega integrated
  const bool grav = fused_.gravity;
  WallEffect* walls = fused_.walls;
  constexpr int kPad = 16;  // ints per cache line: one flag per line
  flag_.assign(static_cast<std::size_t>(threads_) * kPad, 0);
  shift_sum_.assign(static_cast<std::size_t>(threads_) * kPad, 0.0);
  part_sum_.assign(static_cast<std::size_t>(threads_) * 8, 0.0);
  Vec3* pos = p.pos.data();
  Vec3* vel = p.vel.data();
  Vec3* om = p.omega.data();
  Vec3* force = p.force.data();
  Vec3* torque = p.torque.data();
  const double* im = ims_.data();
  const double* ii = iis_.data();
  const Vec3* mg = mg_.data();  // m g per slot
  // When the index order strays from the sorted one (a bed mixed by fluidisation: split_passes_), the
  // particle arrays (index space) are touched only by the thread owning the particle's index
  // range and the sorted copies only by the slot's owner: passes over particles (kicks, drift)
  // and over slots (gather, reduction) are separate, with a barrier between, so that no two
  // threads write the same cache lines. Else (one thread, or a bed built layer by layer) each
  // thread's passes over its slots also kick and drift their particles.
  const bool split = split_passes_;
  // Resident state (see allow_resident): the passes below read and write the sorted copies
  // only; from_sorted: they hold the current state already (else gathered from p first).
  // With split passes too: the sorted copies are each written by the slot's owner only, and
  // the particle arrays then only by write_back() (a bed mixed by fluidisation keeps its speed).
  const bool resident = resident_ok_ && resident_on_ && rot_i == rot_k && p.n_local == p.size();
  const bool from_sorted = resident && sorted_current_;
  const int n_owned = static_cast<int>(p.n_local);  // ghosts (a decomposed DEM) are not kicked
  const int* slot = slot_.data();
  const double* im_i = p.inv_mass.data();
  const double* ii_i = p.inv_inertia.data();
  Vec3* fs = fs_.data();
  Vec3* ts = ts_.data();
  bool stale = false;
  to_slots_ = true;  // the kernels sum into fs_, ts_
  // Inside another parallel region the team would be smaller than the chunks (and bar_ wait
  // for threads that never come).
  if (threads_ > 1 && omp_in_parallel())
    throw NumericalError("DEM: the fused step was called inside a parallel region (it needs a team of " +
                         std::to_string(threads_) + " threads)");
  const bool timed = threads_ > 1;  // each thread's busy time, for the chunks' balance
  double* busy = busy_.data();
#pragma omp parallel num_threads(threads_) if (threads_ > 1)
  {
    const int t = omp_get_thread_num();
    double t_mark = timed ? omp_get_wtime() : 0, t_busy = 0, t_kernel = 0;
    auto work_ends = [&] {  // before a barrier
      if (timed) t_busy += omp_get_wtime() - t_mark;
    };
    auto work_starts = [&] {  // after it
      if (timed) t_mark = omp_get_wtime();
    };
    const int k0 = chunk[t], k1 = chunk[t + 1];  // the thread's slots (its kernel's rows: nl_.chunk)
    // The thread's displacements since the build, their least and greatest per axis (for the
    // next step's c: the midrange, the centre of the box that holds them all).
    double lx = 1e300, ly = 1e300, lz = 1e300, hx = -1e300, hy = -1e300, hz = -1e300;
    auto stale_at = [&](const Vec3& d) {
      widen(lx, ly, lz, hx, hy, hz, d);
      return test.stale(d) ? 1 : 0;
    };
    const int i0 = index_range_[t], i1 = index_range_[t + 1];  // split passes: its particles
    int moved = 0;
    if (split && !from_sorted) {
      if (drift) {
        for (int i = i0; i < i1; ++i) {  // first half kick and drift of the thread's particles
          const Vec3 v = vel[i] + (im_i[i] * h) * force[i];
          vel[i] = v;
          pos[i] += (im_i[i] > 0 ? dt : 0.0) * v;
          if (rot_i) om[i] += (ii_i[i] * h) * torque[i];
        }
        work_ends();
        bar_.wait();  // (SpinBarrier: model/spin_barrier.h)
        work_starts();
      }
      for (int k = k0; k < k1; ++k) {  // gather and rebuild test of the thread's slots
        const int i = perm[k];
        const Vec3 x = pos[i];
        xs_[k] = x;
        vs_[k] = vel[i];
        if (rot_k) ws_[k] = om[i];
        if (check) moved |= stale_at(x - x0[k]);
      }
    } else if (from_sorted) {  // first half kick and drift in sorted space, rebuild test
      if (drift) {
        resident::kick_drift(flat(xs_), flat(vs_), flat(fs_), imh3_.data(), dt, 3 * k0, 3 * k1);
        if (rot_i) resident::spin(flat(ws_), flat(ts_), iih3_.data(), 3 * k0, 3 * k1);
      }
      if (check) {
        double lo[3] = {lx, ly, lz}, hi[3] = {hx, hy, hz};
        moved = test.any_stale(flat(xs_), flat_x0, k0, k1, lo, hi);
        lx = lo[0], ly = lo[1], lz = lo[2], hx = hi[0], hy = hi[1], hz = hi[2];
      }
    } else {
      for (int k = k0; k < k1; ++k) {  // first half kick, drift, gather, rebuild test
        const int i = perm[k];
        Vec3 x = pos[i], v = vel[i];
        if (drift) {
          v += (im[k] * h) * force[i];
          x += (im[k] > 0 ? dt : 0.0) * v;
          vel[i] = v;
          pos[i] = x;
          if (rot_i) om[i] += (ii[k] * h) * torque[i];
        }
        xs_[k] = x;
        vs_[k] = v;
        if (rot_k) ws_[k] = om[i];
        if (check) moved |= stale_at(x - x0[k]);
      }
    }
    flag_[t * kPad] = moved;
    if (check) {
      double* m = &shift_sum_[t * kPad];
      m[0] = lx, m[1] = ly, m[2] = lz, m[3] = hx, m[4] = hy, m[5] = hz;
    }
    work_ends();
    bar_.wait();
    work_starts();
    int any = 0;
    for (int th = 0; th < threads_; ++th) any |= flag_[th * kPad];
    if (!any) {
      (this->*kernel_)(dt, t);
      if (timed) t_kernel = omp_get_wtime() - t_mark;
      bar_.wait();
      work_starts();
      // Each slot: its owner's buffer (the boundary slots' pair forces gathered in pair order
      // first), then the walls, gravity and `extra`: the same sums whatever the chunks.
      gather_boundary(t, fs, rot_k ? ts : nullptr);
      if (walls) {
        const WallEffect::WallInputs in{xs_.data(), vs_.data(), rot_k ? ws_.data() : nullptr, rs_.data(), ms_.data(),
                                        ims_.data(), nullptr};
        walls->fused_kernel(in, dt, t, fs, rot_k ? ts : nullptr);
      }
      double s = 0;
      auto kick_one = [&](int i, const Vec3& f, const Vec3& tq) {
        const Vec3 v = vel[i] + (im_i[i] * h) * f;
        vel[i] = v;
        const Vec3& x = pos[i];
        s += x.x + x.y + x.z + v.x + v.y + v.z;
        if (rot_i) {
          const Vec3 w = om[i] + (ii_i[i] * h) * tq;
          om[i] = w;
          s += w.x + w.y + w.z;
        }
      };
      if (resident && kick && !extra) {  // gravity and the second half kick in one pass
        s += resident::force_kick(flat(xs_), flat(vs_), flat(fs_), grav ? flat(mg_) : nullptr, nullptr, imh3_.data(), 3 * k0,
                                  3 * k1);
        if (rot_k) s += resident::spin(flat(ws_), flat(ts_), iih3_.data(), 3 * k0, 3 * k1);
      } else if (resident) {  // force, torque and the second half kick in sorted space
        double* F = flat(fs_);
        double* T = rot_k ? flat(ts_) : nullptr;
        if (grav) resident::add(F, flat(mg_), 3 * k0, 3 * k1);
        if (extra)
          for (int k = k0; k < k1; ++k) fs[k] += extra[perm[k]];
        if (kick) {
          s += resident::kick(flat(xs_), flat(vs_), F, imh3_.data(), 3 * k0, 3 * k1);
          if (rot_i) s += resident::spin(flat(ws_), T, iih3_.data(), 3 * k0, 3 * k1);
        }
      }
      for (int k = resident ? k1 : k0; k < k1; ++k) {
        Vec3 f = fs[k], tq;
        if (rot_k) tq = ts[k];
        if (grav) f += mg[k];
        if (split) {
          fs[k] = f;
          ts[k] = tq;
          continue;
        }
        const int i = perm[k];
        if (extra) f += extra[i];
        force[i] = f;
        torque[i] = tq;
        if (kick && i < n_owned) kick_one(i, f, tq);
      }
      if (split && !resident) {
        work_ends();
        bar_.wait();
        work_starts();
        for (int i = i0; i < i1; ++i) {
          Vec3 f = fs[slot[i]];
          const Vec3 tq = ts[slot[i]];
          if (extra) f += extra[i];
          force[i] = f;
          torque[i] = tq;
          if (kick && i < n_owned) kick_one(i, f, tq);
        }
      }
      part_sum_[t * 8] = s;
    }
    work_ends();
    if (timed) {
      busy[t * 16] = t_kernel;
      busy[t * 16 + 8] = t_busy;
    }
#pragma omp master
    stale = any != 0;
  }
  if (check && !stale && p.n_local == p.size() && p.size() > 0) {  // the next step's common shift
    for (int a = 0; a < 3; ++a) {
      double lo = 1e300, hi = -1e300;
      for (int th = 0; th < threads_; ++th) {
        lo = std::min(lo, shift_sum_[th * kPad + a]);
        hi = std::max(hi, shift_sum_[th * kPad + 3 + a]);
      }
      shift_[a] = lo <= hi ? 0.5 * (lo + hi) : 0.0;
    }
  }
  if (resident) {
    // After the drift the sorted copies are ahead of p; after the forces they hold all of it.
    if (drift && from_sorted) index_stale_ = true;
    if (!stale) sorted_current_ = index_stale_ = true;
  }
  if (!stale && kick) {
    sum = 0;
    for (int th = 0; th < threads_; ++th) sum += part_sum_[th * 8];
  }
  return stale;
}

void ContactEffect::write_back(Particles& p) {
  if (!index_stale_) return;
  const int n = static_cast<int>(nl_.size());
  const int* perm = nl_.perm.data();
  const bool rot = rotation_;
  for (int k = 0; k < n; ++k) {
    const int i = perm[k];
    p.pos[i] = xs_[k];
    p.vel[i] = vs_[k];
    p.force[i] = fs_[k];
    p.torque[i] = rot ? ts_[k] : Vec3{};
    if (rot) p.omega[i] = ws_[k];
  }
  index_stale_ = false;
}

void ContactEffect::particles_changed(Particles& p) {
  write_back(p);
  sorted_current_ = false;
}

double ContactEffect::fused_kick(Particles& p, double dt) {
  const int* perm = nl_.perm.data();
  const double h = 0.5 * dt;
  const bool rot_i = fused_.rotation;
  part_sum_.assign(static_cast<std::size_t>(threads_) * 8, 0.0);
#pragma omp parallel num_threads(threads_) if (threads_ > 1)
  {
    const int t = omp_get_thread_num();
    double s = 0;
    // As fused_region's kicks: split passes take the thread's index range, joined ones its
    // slots (sorted order).
    const bool split = split_passes_;
    const int a0 = split ? index_range_[t] : pchunk_[t], a1 = split ? index_range_[t + 1] : pchunk_[t + 1];
    for (int k = a0; k < a1; ++k) {
      const int i = split ? k : perm[k];
      const Vec3 v = p.vel[i] + (p.inv_mass[i] * h) * p.force[i];
      p.vel[i] = v;
      const Vec3& x = p.pos[i];
      s += x.x + x.y + x.z + v.x + v.y + v.z;
      if (rot_i) {
        const Vec3 w = p.omega[i] + (p.inv_inertia[i] * h) * p.torque[i];
        p.omega[i] = w;
        s += w.x + w.y + w.z;
      }
    }
    part_sum_[t * 8] = s;
  }
  double sum = 0;
  for (int th = 0; th < threads_; ++th) sum += part_sum_[th * 8];
  return sum;
}

}  // namespace bedlab::dem
