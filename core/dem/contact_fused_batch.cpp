// Several fused DEM steps in one parallel region (ContactEffect::fused_steps, contact_effect.h):
// one step's second half kick and the next step's first half kick and drift in one pass over
// the thread's slots, and no fork or join between the steps; with a gas's held forces (the
// steps between its fluid steps) added before each kick, as fused_step adds them.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "common/errors.h"

#include "dem/contact_effect.h"
#include "dem/parallel.h"
#include "dem/resident_passes.h"
#include "dem/wall_effect.h"

namespace bedlab::dem {

using resident::flat;

bool ContactEffect::batch_ready(const Particles& p) const {
  return fused_on_ && resident_ok_ && resident_on_ && fused_.rotation == rotation_ && p.n_local == p.size() &&
         sorted_current_ && !restore_pending_ && nl_.builds() > 0 && p.size() == nl_.size() &&
         kernel_threads(static_cast<long>(p.size())) == threads_;
}

long ContactEffect::fused_steps(World& w, long steps, double& sum, const Vec3* extra) {
  Particles& p = w.particles;
  long done = 0;
  sum = 0;
  while (done < steps) {
    if (!batch_ready(p) || steps - done == 1) {  // (the first step after a build gathers from p)
      sum = fused_step(w, true, true, extra);
      ++done;
      if (!std::isfinite(sum)) return done;
      continue;
    }
    const long len = std::min<long>(steps - done, steps_to_rebalance());
    if (extra) {  // the held forces in slot order, per component (this list's)
      const int n = static_cast<int>(nl_.size());
      extra_s_.resize(3 * static_cast<std::size_t>(n));
      for (int k = 0; k < n; ++k) {
        const Vec3& e = extra[nl_.perm[k]];
        extra_s_[3 * k] = e.x;
        extra_s_[3 * k + 1] = e.y;
        extra_s_[3 * k + 2] = e.z;
      }
    }
    long made = 0;
    const int outcome = batch_region(p, w.dt_s, len, made, sum, extra ? extra_s_.data() : nullptr);
    done += made;
    if (threads_ > 1 && made > 0) after_fused_steps(static_cast<int>(made));
    if (outcome == kBatchNotFinite) return done;
    if (outcome == kBatchStale) {  // the next step drifted, its list is stale: as fused_step
      write_back(p);
      rebuild(p, threads_);
      fused_region(p, w.dt_s, false, false, true, extra, sum);
      after_fused_region();
      ++done;
      if (!std::isfinite(sum)) return done;
    }
  }
  return done;
}

int ContactEffect::batch_region(Particles& p, double dt, long len, long& made, double& sum, const double* E) {
  if (threads_ > 1 && omp_in_parallel())
    throw NumericalError("DEM: the fused step was called inside a parallel region (it needs a team of " +
                         std::to_string(threads_) + " threads)");
  if (dt != consts_dt_) expand_constants(dt);
  const int* chunk = pchunk_.data();  // (no chunk moves inside: len <= steps_to_rebalance())
  const double* x0 = flat(x0s_);
  const double skin = nl_.skin();
  const bool rot = rotation_;
  const bool grav = fused_.gravity;
  WallEffect* walls = fused_.walls;
  constexpr int kPad = 16;
  flag_.assign(static_cast<std::size_t>(threads_) * kPad, 0);
  shift_sum_.assign(static_cast<std::size_t>(threads_) * kPad, 0.0);
  part_sum_.assign(static_cast<std::size_t>(threads_) * 8, 0.0);
  Vec3* fs = fs_.data();
  Vec3* ts = ts_.data();
  double* X = flat(xs_);
  double* V = flat(vs_);
  double* F = flat(fs_);
  double* W = rot ? flat(ws_) : nullptr;
  double* T = rot ? flat(ts_) : nullptr;
  const double* G = grav ? flat(mg_) : nullptr;
  const double* imh = imh3_.data();
  const double* iih = iih3_.data();
  const bool timed = threads_ > 1 && balance_on_ && jitter_every_ == 0;
  to_slots_ = true;
  long steps_made = 0;
  int outcome = kBatchDone;
  Vec3 shift = shift_;
#pragma omp parallel num_threads(threads_) if (threads_ > 1)
  {
    const int t = omp_get_thread_num();
    const int k0 = chunk[t], k1 = chunk[t + 1];
    double t_mark = timed ? omp_get_wtime() : 0, t_pass = 0, t_kernel = 0;
    Vec3 c = shift_;  // the rebuild test's common shift, as every thread computes it
    const WallEffect::WallInputs in{xs_.data(), vs_.data(), rot ? ws_.data() : nullptr, rs_.data(), ms_.data(),
                                    ims_.data(), nullptr};
    // The thread's rebuild test result (1: stale, 2: not finite) and the box of its displacements
    // (least per axis, then greatest), for the others to read after the next barrier.
    auto publish = [&](int flags, const double box[6]) {
      flag_[t * kPad] = flags;
      std::copy(box, box + 6, &shift_sum_[t * kPad]);
    };
    // The first step's first half kick and drift, and its rebuild test.
    resident::kick_drift(X, V, F, imh, dt, 3 * k0, 3 * k1);
    if (rot) resident::spin(W, T, iih, 3 * k0, 3 * k1);
    {
      double box[6] = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
      publish(static_cast<int>(RebuildTest(c, skin).any_stale(X, x0, k0, k1, box, box + 3)), box);
    }
    long j = 0;  // steps completed
    for (;;) {
      if (timed) t_pass += omp_get_wtime() - t_mark;
      bar_.wait();
      int any = 0;
      for (int th = 0; th < threads_; ++th) any |= flag_[th * kPad];
      if (any) {  // step j + 1 drifted onto a stale list (1), or step j's state is not finite (2)
#pragma omp master
        outcome = (any & 2) ? kBatchNotFinite : kBatchStale;
        break;
      }
      for (int a = 0; a < 3; ++a) {  // the next step's shift: the midrange of this one's displacements
        double lo = 1e300, hi = -1e300;
        for (int th = 0; th < threads_; ++th) {
          lo = std::min(lo, shift_sum_[th * kPad + a]);
          hi = std::max(hi, shift_sum_[th * kPad + 3 + a]);
        }
        c[a] = lo <= hi ? 0.5 * (lo + hi) : 0.0;
      }
      if (timed) t_mark = omp_get_wtime();
      (this->*kernel_)(dt, t);
      if (timed) t_kernel += omp_get_wtime() - t_mark;
      if (j + 1 == len) {  // the last step: its second half kick only, once every kernel is done
        bar_.wait();
        if (timed) t_mark = omp_get_wtime();
        gather_boundary(t, fs, rot ? ts : nullptr);
        if (walls) walls->fused_kernel(in, dt, t, fs, rot ? ts : nullptr);
        double s = resident::force_kick(X, V, F, G, E, imh, 3 * k0, 3 * k1);
        if (rot) s += resident::spin(W, T, iih, 3 * k0, 3 * k1);
        part_sum_[t * 8] = s;
        ++j;
        if (timed) t_pass += omp_get_wtime() - t_mark;
        break;
      }
      // Walls, gravity, the second half kick and the next step's first half kick and drift, and
      // the rebuild test, of slots [a0, a1): each slot's sums in the same order wherever the
      // ranges lie (the boundary gather, when it has one, first).
      double s = 0, box[6] = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
      bool moved = false;
      const RebuildTest test(c, skin);
      auto pass = [&](int a0, int a1) {
        if (a1 <= a0) return;
        if (walls) walls->fused_kernel_slots(in, dt, t, a0, a1, fs, rot ? ts : nullptr);
        s += resident::kick_kick_drift(X, V, F, G, E, imh, dt, 3 * a0, 3 * a1);
        if (rot) s += resident::spin_spin(W, T, iih, 3 * a0, 3 * a1);
        moved |= test.any_stale(X, x0, a0, a1, box, box + 3);
      };
      // A fuzzy barrier: the inner slots while the other kernels may still run, then the rest.
      const unsigned round = bar_.arrive();
      if (timed) t_mark = omp_get_wtime();
      const int i0 = inner_[2 * t], i1 = inner_[2 * t + 1];
      pass(i0, i1);
      if (timed) t_pass += omp_get_wtime() - t_mark;
      bar_.wait_for(round);
      if (timed) t_mark = omp_get_wtime();
      gather_boundary(t, fs, rot ? ts : nullptr);
      pass(k0, i0);
      pass(i1, k1);
      part_sum_[t * 8] = s;
      ++j;
      // (only now: until every thread is past the kernels' barrier, others may read the last ones)
      publish(static_cast<int>(moved) | (std::isfinite(s) ? 0 : 2), box);
    }
    if (timed) add_busy(t, t_kernel, t_pass);
#pragma omp master
    {
      steps_made = j;
      shift = c;
    }
  }
  made = steps_made;
  index_stale_ = true;  // the sorted copies are ahead of p
  sum = 0;
  for (int th = 0; th < threads_; ++th) sum += part_sum_[th * 8];
  if (outcome == kBatchNotFinite) sum = std::nan("");
  if (outcome == kBatchDone) shift_ = shift;  // (a stale list is rebuilt: its shift starts at zero)
  return outcome;
}

}  // namespace bedlab::dem
