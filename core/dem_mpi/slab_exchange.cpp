#include "dem_mpi/slab_exchange.h"

#include <algorithm>
#include <cstring>

#include "dem_mpi/particle_pack.h"
#include "parallel/comm.h"

namespace bedlab::dem_mpi {

namespace {
constexpr int kTagCount = 7101, kTagData = 7102;

// Sends `out` to `dest` and receives what `src` sends (-1: nobody): sizes first, then the values.
std::vector<double> shift(const std::vector<double>& out, int dest, int src) {
  long long n_out = static_cast<long long>(out.size()), n_in = 0;
  parallel::sendrecv(&n_out, sizeof n_out, dest, &n_in, sizeof n_in, src, kTagCount);
  std::vector<double> in(src >= 0 ? static_cast<std::size_t>(n_in) : 0);
  parallel::sendrecv(out.data(), out.size() * sizeof(double), dest, in.data(), in.size() * sizeof(double), src, kTagData);
  return in;
}

// Records of width w sorted by their first k values, repeats dropped.
std::vector<double> sort_records(const std::vector<double>& r, int w, int k) {
  const std::size_t n = r.size() / static_cast<std::size_t>(w);
  std::vector<std::size_t> o(n);
  for (std::size_t i = 0; i < n; ++i) o[i] = i;
  auto key_less = [&](std::size_t a, std::size_t b) {
    return std::lexicographical_compare(&r[a * w], &r[a * w] + k, &r[b * w], &r[b * w] + k);
  };
  std::stable_sort(o.begin(), o.end(), key_less);
  std::vector<double> out;
  out.reserve(r.size());
  for (std::size_t j = 0; j < n; ++j) {
    if (j > 0 && !key_less(o[j - 1], o[j])) continue;  // the same key again
    out.insert(out.end(), &r[o[j] * w], &r[o[j] * w] + w);
  }
  return out;
}
}  // namespace

SlabExchange::SlabExchange(const SlabLayout& l) : l_(l), rank_(parallel::rank()) {
  nb_[0] = rank_ > 0 ? rank_ - 1 : -1;
  nb_[1] = rank_ + 1 < l_.ranks ? rank_ + 1 : -1;
}

void SlabExchange::distribute(const Particles& all, Particles& p) const {
  std::vector<std::size_t> keep;
  for (std::size_t i : id_order(all, all.size()))
    if (l_.owner(all.pos[i][l_.axis]) == rank_) keep.push_back(i);
  p = all;
  select(p, keep);
}

std::vector<double> SlabExchange::migrate(Particles& p, const std::vector<double>& history) const {
  std::vector<std::size_t> owned(p.n_local);
  for (std::size_t i = 0; i < p.n_local; ++i) owned[i] = i;
  select(p, owned);  // the ghosts go
  std::vector<double> carried;
  // A particle moves one slab per pass; the passes end when no rank sends any (in one pass
  // unless a particle jumped more than a slab since the last rebuild).
  for (int pass = 0; pass < l_.ranks; ++pass) {
    std::array<std::vector<double>, 2> out;   // particles, then their records
    std::array<std::vector<std::int64_t>, 2> ids;
    std::vector<std::size_t> stay;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      const int o = l_.owner(p.pos[i][l_.axis]);
      if (o == rank_) {
        stay.push_back(i);
        continue;
      }
      const int side = o < rank_ ? 0 : 1;
      pack_whole(p, i, out[side]);
      ids[side].push_back(p.id[i]);
    }
    long long moving = static_cast<long long>(p.n_local - stay.size());
    parallel::allreduce_sum(&moving, 1);
    if (moving == 0) break;
    for (int side = 0; side < 2; ++side) {  // the records each side's particles are part of
      std::sort(ids[side].begin(), ids[side].end());
      std::vector<double> rec;
      auto in = [&](double id) { return std::binary_search(ids[side].begin(), ids[side].end(), static_cast<std::int64_t>(id)); };
      for (std::size_t k = 0; k + 5 <= history.size(); k += 5)
        if (in(history[k]) || in(history[k + 1])) rec.insert(rec.end(), &history[k], &history[k] + 5);
      for (std::size_t k = 0; k + 5 <= carried.size(); k += 5)  // passed on by an earlier hop
        if (in(carried[k]) || in(carried[k + 1])) rec.insert(rec.end(), &carried[k], &carried[k] + 5);
      const double n_particles = static_cast<double>(ids[side].size());
      out[side].insert(out[side].begin(), n_particles);
      out[side].insert(out[side].end(), rec.begin(), rec.end());
    }
    select(p, stay);
    // To the upper neighbour and from the lower one, then the other way.
    for (int side : {1, 0}) {
      const std::vector<double> in = shift(out[side], nb_[side], nb_[1 - side]);
      if (in.empty()) continue;
      const std::size_t n = static_cast<std::size_t>(in[0]);
      for (std::size_t j = 0; j < n; ++j) append_whole(p, &in[1 + j * kWhole]);
      carried.insert(carried.end(), in.begin() + 1 + static_cast<std::ptrdiff_t>(n * kWhole), in.end());
    }
    p.n_local = p.size();
  }
  select(p, id_order(p, p.n_local));
  return sort_records(carried, 5, 2);
}

void SlabExchange::borders(Particles& p) {
  std::vector<std::size_t> owned(p.n_local);
  for (std::size_t i = 0; i < p.n_local; ++i) owned[i] = i;
  select(p, owned);
  const double lo = l_.lower(rank_) + l_.ghost_cut, hi = l_.upper(rank_) - l_.ghost_cut;
  std::array<std::vector<double>, 2> out;
  for (int side = 0; side < 2; ++side) {
    send_[side].clear();
    if (nb_[side] < 0) continue;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      const double x = p.pos[i][l_.axis];
      if (side == 0 ? x < lo : x >= hi) {
        send_[side].push_back(i);
        pack_whole(p, i, out[side]);
      }
    }
  }
  const std::size_t n_owned = p.n_local;
  for (int side : {0, 1}) {  // ghosts from the lower neighbour (what it sends up) first
    const std::vector<double> in = shift(out[1 - side], nb_[1 - side], nb_[side]);
    recv_[side] = in.size() / kWhole;
    for (std::size_t j = 0; j < recv_[side]; ++j) append_whole(p, &in[j * kWhole]);
  }
  p.n_local = n_owned;
}

void SlabExchange::forward(Particles& p) {
  parallel::Exchange x;
  forward_start(p, x);
  x.wait();
  forward_finish(p);
}

void SlabExchange::forward_start(const Particles& p, parallel::Exchange& x) {
  // Both neighbours at once (one message each way per face); ghosts in borders() order.
  for (int side : {0, 1}) {
    rbuf_[side].resize(recv_[side] * kMotion);
    x.receive(rbuf_[side].data(), rbuf_[side].size() * sizeof(double), nb_[side], kTagData);
  }
  for (int side : {0, 1}) {
    sbuf_[side].resize(send_[side].size() * kMotion);
    for (std::size_t j = 0; j < send_[side].size(); ++j) pack_motion(p, send_[side][j], &sbuf_[side][j * kMotion]);
    x.send(sbuf_[side].data(), sbuf_[side].size() * sizeof(double), nb_[side], kTagData);
  }
}

void SlabExchange::forward_finish(Particles& p) const {
  std::size_t at = p.n_local;
  for (int side : {0, 1}) {
    for (std::size_t j = 0; j < recv_[side]; ++j) unpack_motion(p, at + j, &rbuf_[side][j * kMotion]);
    at += recv_[side];
  }
}

Particles SlabExchange::gather(const Particles& p, bool to_all) const {
  std::vector<double> mine, all;
  mine.reserve(p.n_local * kWhole);
  for (std::size_t i = 0; i < p.n_local; ++i) pack_whole(p, i, mine);
  std::vector<long long> counts;
  parallel::gather_to_root(mine, all, counts);
  if (to_all) {
    long long n = static_cast<long long>(all.size());
    parallel::broadcast(&n, 1, 0);
    all.resize(static_cast<std::size_t>(n));
    parallel::broadcast(all.data(), all.size(), 0);
  }
  Particles out;
  for (std::size_t j = 0; j < all.size() / kWhole; ++j) append_whole(out, &all[j * kWhole]);
  out.n_local = out.size();
  select(out, id_order(out, out.size()));
  return out;
}

std::vector<double> SlabExchange::gather_records(const std::vector<double>& mine, int width, int key_len) {
  std::vector<double> all;
  std::vector<long long> counts;
  parallel::gather_to_root(mine, all, counts);
  long long n = static_cast<long long>(all.size());
  parallel::broadcast(&n, 1, 0);
  all.resize(static_cast<std::size_t>(n));
  parallel::broadcast(all.data(), all.size(), 0);
  return sort_records(all, width, key_len);
}

}  // namespace bedlab::dem_mpi
