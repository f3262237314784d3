#include "dem/chunk_balance.h"

#include <algorithm>
#include <cstdlib>

namespace bedlab::dem {

void ChunkBalance::reset(int threads) {
  busy_.assign(static_cast<std::size_t>(threads) * kPad, 0.0);
  share_.assign(threads, 1.0 / threads);
  steps_ = 0;
}

namespace {
// Boundaries that give thread t the cost fraction share[t] of the rows (cost_prefix ascends).
std::vector<int> boundaries(const std::vector<double>& cost_prefix, const std::vector<double>& share) {
  const int n = static_cast<int>(cost_prefix.size()) - 1;
  const int threads = static_cast<int>(share.size());
  std::vector<int> c(threads + 1, n);
  c[0] = 0;
  double acc = 0;
  for (int t = 1; t < threads; ++t) {
    acc += share[t - 1];
    const double target = acc * cost_prefix[n];
    const int a = static_cast<int>(std::lower_bound(cost_prefix.begin(), cost_prefix.end(), target) - cost_prefix.begin());
    c[t] = std::clamp(a, c[t - 1], n);
  }
  return c;
}

bool moved_enough(const std::vector<int>& a, const std::vector<int>& b, int min_move) {
  for (std::size_t t = 0; t < a.size(); ++t)
    if (std::abs(a[t] - b[t]) >= min_move) return true;
  return false;
}
}  // namespace

bool ChunkBalance::apply(const std::vector<double>& cost_prefix, std::vector<int>& chunk) const {
  const int threads = static_cast<int>(share_.size());
  if (threads < 2 || static_cast<int>(chunk.size()) != threads + 1 || cost_prefix.size() < 2) return false;
  std::vector<int> c = split(cost_prefix);
  if (!moved_enough(c, chunk, kMinMove)) return false;
  chunk = c;
  return true;
}

std::vector<int> ChunkBalance::split(const std::vector<double>& cost_prefix) const {
  return boundaries(cost_prefix, share_);
}

bool ChunkBalance::end_steps(int steps, const std::vector<double>& cost_prefix, std::vector<int>& chunk) {
  const int threads = static_cast<int>(share_.size());
  if (threads < 2 || (steps_ += steps) < kSteps) return false;
  steps_ = 0;
  if (static_cast<int>(chunk.size()) != threads + 1 || cost_prefix.size() < 2) return false;
  // speed_t = modelled cost of the chunk / busy time; the new share moves halfway toward the
  // speeds' proportions (damped, so that one noisy window moves the split only half as far).
  std::vector<double> speed(threads, 0.0);
  double sum = 0;
  bool ok = true;
  for (int t = 0; t < threads; ++t) {
    const double cost = cost_prefix[chunk[t + 1]] - cost_prefix[chunk[t]];
    double& busy = busy_[static_cast<std::size_t>(t) * kPad];
    if (!(busy > 0) || !(cost > 0)) ok = false;  // an empty chunk or no timing: keep the split
    else speed[t] = cost / busy;
    busy = 0;
    sum += speed[t];
  }
  if (!ok) return false;
  const double total = cost_prefix.back();
  double norm = 0;
  for (int t = 0; t < threads; ++t) {
    const double now = (cost_prefix[chunk[t + 1]] - cost_prefix[chunk[t]]) / total;
    share_[t] = std::max(now + 0.5 * (speed[t] / sum - now), kMinShare / threads);
    norm += share_[t];
  }
  for (double& s : share_) s /= norm;
  return apply(cost_prefix, chunk);
}

}  // namespace bedlab::dem
