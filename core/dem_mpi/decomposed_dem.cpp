#include "dem_mpi/decomposed_dem.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/errors.h"
#include "dem/contact_effect.h"
#include "dem/wall_effect.h"
#include "dem_mpi/particle_pack.h"
#include "parallel/comm.h"

namespace bedlab::dem_mpi {

namespace {
double wall_clock() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

std::unique_ptr<DecomposedDem> DecomposedDem::make(const Scene& s, const Particles& all, dem::ContactEffect* contacts,
                                                   dem::WallEffect* walls, bool gas) {
  const Mode m = requested_mode();
  if (parallel::size() == 1 || m == Mode::replicated) return nullptr;
  const bool asked = m != Mode::automatic;
  if (gas || !contacts) {
    if (!asked) return nullptr;
    throw InputError("--dem-decomposition",
                     gas ? "slabs need a DEM-only scene (gas.model = \"none\"): with a gas model the DEM stays replicated; "
                           "allowed here: replicated"
                         : "slabs need particle contacts (effects.contacts, effects.dem and 2 or more particles); allowed "
                           "here: replicated");
  }
  const int axis = m == Mode::slab_x ? 0 : m == Mode::slab_y ? 1 : m == Mode::slab_z ? 2 : auto_axis(s);
  return std::make_unique<DecomposedDem>(make_layout(s, all, axis, parallel::size()), contacts, walls);
}

DecomposedDem::DecomposedDem(const SlabLayout& l, dem::ContactEffect* contacts, dem::WallEffect* walls)
    : ex_(l), contacts_(contacts), walls_(walls) {}

void DecomposedDem::set_order(const Particles& all) {
  n_global_ = all.size();
  index_by_id_ = id_order(all, all.size());
}

Particles DecomposedDem::gather(const Particles& p, bool to_all) const {
  Particles by_id = ex_.gather(p, to_all);  // sorted by id: the k-th goes to index_by_id_[k]
  if (by_id.size() != index_by_id_.size()) return by_id;  // (a rank without the whole set)
  std::vector<std::size_t> pick(by_id.size());
  for (std::size_t k = 0; k < by_id.size(); ++k) pick[index_by_id_[k]] = k;
  select(by_id, pick);
  return by_id;
}

void DecomposedDem::start(Particles& p) {
  set_order(p);
  const Particles all = p;
  ex_.distribute(all, p);
  ex_.borders(p);
  contacts_->restore_at(p, {});
}

bool DecomposedDem::after_drift(Particles& p) {
  const double t0 = wall_clock();
  // The rebuild test of one rank's run (RebuildTest) over every rank's owned particles: the
  // vote and the next step's shift (the midrange of all displacements) travel with the forward
  // exchange (one wait for all); on a rebuild the ghosts' new state comes with the new ghost
  // lists instead.
  Vec3 lo, hi;
  const bool stale = contacts_->neighbors().stale_against(p, p.n_local, contacts_->rebuild_shift(), lo, hi);
  double v[7] = {(std::isfinite(last_sum_) ? 0.0 : 2.0) + (stale ? 1.0 : 0.0), -lo.x, -lo.y, -lo.z, hi.x, hi.y, hi.z};
  {
    parallel::Exchange x;
    x.reduce_max(v, 7);
    ex_.forward_start(p, x);
    x.wait();
  }
  const double vote = v[0];
  // (set after this step's force pass, whose own test must use the shift the vote used)
  next_shift_ = Vec3{0.5 * (v[4] - v[1]), 0.5 * (v[5] - v[2]), 0.5 * (v[6] - v[3])};
  if (!(v[4] >= -v[1])) next_shift_ = Vec3{};  // (no particle anywhere)
  if (vote >= 2) return false;
  if (vote > 0) {
    const std::vector<double> carried = ex_.migrate(p, contacts_->neighbors().history_records());
    ex_.borders(p);
    contacts_->rebuild_with(p, carried);
    next_shift_ = Vec3{};  // a new list: displacements start again from zero
    carried_ += static_cast<long long>(carried.size() / 5);
    ++rebuilds_;
  } else {
    ex_.forward_finish(p);
  }
  exchange_s_ += wall_clock() - t0;
  return true;
}

void DecomposedDem::end_step(double local_sum) {
  last_sum_ = local_sum;
  contacts_->set_rebuild_shift(next_shift_);
}

bool DecomposedDem::all_finite() const { return parallel::allreduce_max(std::isfinite(last_sum_) ? 0.0 : 1.0) == 0; }

namespace {
// The records of `r` (w values each) of particles in `set` (sorted ids): a pair record (w = 5:
// lo, hi, delta_t) by its lower id alone or by either, a wall record (w = 4: id * 8 + face, delta_t)
// by floor(key / div).
std::vector<double> pick(const std::vector<double>& r, int w, bool lower_only, double div,
                         const std::vector<std::int64_t>& set) {
  std::vector<double> out;
  auto in = [&](double key) {
    return std::binary_search(set.begin(), set.end(), static_cast<std::int64_t>(std::floor(key / div)));
  };
  for (std::size_t k = 0; k + w <= r.size(); k += static_cast<std::size_t>(w))
    if (in(r[k]) || (!lower_only && w == 5 && in(r[k + 1]))) out.insert(out.end(), &r[k], &r[k] + w);
  return out;
}

std::vector<std::int64_t> sorted_ids(const Particles& p, std::size_t n) {
  std::vector<std::int64_t> ids(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(n));
  std::sort(ids.begin(), ids.end());
  return ids;
}
}  // namespace

Particles DecomposedDem::save_state(Particles& p, EffectState& s) {
  // Each pair record once: from the rank owning its lower id; each wall record from its owner.
  const std::vector<std::int64_t> owned = sorted_ids(p, p.n_local);
  const std::vector<double> pairs =
      SlabExchange::gather_records(pick(contacts_->neighbors().history_records(), 5, true, 1, owned), 5, 2);
  std::vector<double> wall;
  if (walls_) {
    EffectState ws;
    walls_->save_state(ws);
    wall = SlabExchange::gather_records(pick(ws["walls/history"], 4, true, 8, owned), 4, 1);
  }
  Particles all = gather(p, true);
  std::vector<double> at(3 * all.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    for (int c = 0; c < 3; ++c) at[3 * i + c] = all.pos[i][c];
  s["contacts/build_positions"] = std::move(at);
  s["contacts/history"] = pairs;
  if (walls_) s["walls/history"] = wall;
  restore(p, all, s);
  return all;
}

void DecomposedDem::restore(Particles& p, const Particles& all, const EffectState& s) {
  set_order(all);
  ex_.distribute(all, p);
  ex_.borders(p);
  auto get = [&](const char* k) {
    auto it = s.find(k);
    return it == s.end() ? std::vector<double>{} : it->second;
  };
  // Every rank takes the records of the pairs it lists (owned-ghost pairs on both ranks alike)
  // and the wall records of the particles it holds, ghosts included.
  const std::vector<std::int64_t> held = sorted_ids(p, p.size());
  contacts_->restore_at(p, pick(get("contacts/history"), 5, false, 1, held));
  if (walls_) walls_->load_state({{"walls/history", pick(get("walls/history"), 4, true, 8, held)}});
}

}  // namespace bedlab::dem_mpi
