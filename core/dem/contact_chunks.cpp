// The contacts' row chunks (ContactEffect, contact_effect.h): each thread's kernel ranges and
// the boundary slots, whose pairs from above their lowest reaching chunk are summed in pair order
// after the kernels (by the thread whose pass chunk holds the slot), so that the sums do not
// depend on where the chunks lie.
#include <algorithm>

#include "dem/contact_effect.h"

namespace bedlab::dem {

void ContactEffect::chunks_changed() {
  const int threads = threads_;
  const int n = static_cast<int>(nl_.size());
  const int* chunk = nl_.chunk.data();
  const int* start = nl_.row_start.data();
  const int* nbr = nl_.nbr.data();
  lo_.assign(threads, 0);
  hi_.assign(threads, 0);
  was_valid_.assign(threads, 0);  // the next step clears every non-touching history
  for (int t = 0; t < threads; ++t) {
    const std::size_t m = static_cast<std::size_t>(start[chunk[t + 1]] - start[chunk[t]]) + 8;
    if (touch_[t].size() < 3 * m) touch_[t].resize(3 * m);
    if (res_[t].size() < 11 * m) res_[t].resize(11 * m);
    was_touching_[t].clear();
  }
  // Boundary slots: partners b of a row in a lower chunk (b > a, so b lies at or above a's
  // chunk); low_[b] is the lowest such chunk, whose thread sums b's pairs in its own buffer.
  low_.assign(n, -1);
  for (int t = 0; t < threads; ++t) {
    lo_[t] = chunk[t];
    int hi = chunk[t + 1];
    for (int k = start[chunk[t]]; k < start[chunk[t + 1]]; ++k) {
      const int b = nbr[k];
      if (b >= chunk[t + 1] && low_[b] < 0) {
        low_[b] = t;
        hi = std::max(hi, b + 1);
      }
    }
    hi_[t] = chunk[t + 1] > chunk[t] ? hi : chunk[t];
  }
  bslot_.clear();
  std::vector<int> index(n, -1);
  for (int b = 0; b < n; ++b)
    if (low_[b] >= 0) {
      index[b] = static_cast<int>(bslot_.size());
      bslot_.push_back(b);
    }
  // Each boundary slot's pairs from chunks above low_[b] (its owner's own among them), ascending.
  bin_start_.assign(bslot_.size() + 1, 0);
  auto per_pair = [&](int t, int k) { return index[nbr[k]] >= 0 && low_[nbr[k]] != t; };
  for (int t = 0; t < threads; ++t)
    for (int k = start[chunk[t]]; k < start[chunk[t + 1]]; ++k)
      if (per_pair(t, k)) ++bin_start_[index[nbr[k]] + 1];
  for (std::size_t i = 0; i < bslot_.size(); ++i) bin_start_[i + 1] += bin_start_[i];
  bin_pair_.resize(bin_start_.back());
  std::vector<int> fill(bin_start_.begin(), bin_start_.end() - 1);
  for (int t = 0; t < threads; ++t)
    for (int k = start[chunk[t]]; k < start[chunk[t + 1]]; ++k)
      if (per_pair(t, k)) bin_pair_[fill[index[nbr[k]]]++] = k;
  passes_changed();
}

void ContactEffect::passes_changed() {
  const int threads = threads_;
  bchunk_.assign(threads + 1, 0);
  for (int t = 0; t <= threads; ++t)
    bchunk_[t] = static_cast<int>(std::lower_bound(bslot_.begin(), bslot_.end(), pchunk_[t]) - bslot_.begin());
  inner_.assign(2 * static_cast<std::size_t>(threads), 0);
  const int* chunk = nl_.chunk.data();
  for (int t = 0; t < threads; ++t) {
    int lo = std::max(chunk[t], pchunk_[t]);
    const int hi = std::min(chunk[t + 1], pchunk_[t + 1]);
    const auto above = std::lower_bound(bslot_.begin(), bslot_.end(), hi);  // the last boundary slot below hi
    if (above != bslot_.begin() && *(above - 1) >= lo) lo = *(above - 1) + 1;
    inner_[2 * t] = std::min(lo, hi);
    inner_[2 * t + 1] = hi;
  }
}

void ContactEffect::gather_boundary(int t, Vec3* F, Vec3* T) {
  const double* r = rs_.data();
  for (int i = bchunk_[t]; i < bchunk_[t + 1]; ++i) {
    const int b = bslot_[i];
    const int low = low_[b];
    // The lowest chunk's pairs, summed in its thread's buffer (they come first in pair order),
    // then the others' one by one, as the kernels' F[b] -= f (a pair not touching adds zero: exact).
    Vec3 f = fbuf_[low][b], q;
    if (T) q = tbuf_[low][b];
    for (int j = bin_start_[i]; j < bin_start_[i + 1]; ++j) {
      const int k = bin_pair_[j];
      f -= pf_[k];
      pf_[k] = Vec3{};
      if (T) {
        q -= r[b] * pq_[k];
        pq_[k] = Vec3{};
      }
    }
    F[b] = f + F[b];  // F[b]: the row's own sum (or zero)
    if (T) T[b] = q + T[b];
  }
}

}  // namespace bedlab::dem
