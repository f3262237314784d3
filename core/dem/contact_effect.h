// Particle-particle contacts (seed eqs. 1-2) over the Verlet list; effect "contacts".
// Friction and rotation are chosen at construction and select a kernel instantiation with no
// tangential / rotational code path when off.
#pragma once
#include <cstdint>
#include <vector>

#include "dem/chunk_balance.h"
#include "dem/contact_law.h"
#include "dem/contact_simd.h"
#include "dem/neighbor_list.h"
#include "model/effect.h"
#include "model/spin_barrier.h"

namespace bedlab::dem {

class WallEffect;

// What the engine's fused DEM step does besides the contacts (ContactEffect::attach_fused).
struct FusedDem {
  WallEffect* walls = nullptr;  // walls listed and evaluated in the contacts' sorted order
  bool gravity = false;         // F += m g
  Vec3 g;
  bool rotation = false;        // integrate omega (the engine's "rotation")
};

class ContactEffect : public Effect {
 public:
  ContactEffect(const Scene& s, bool friction, bool rotation);
  std::string name() const override { return "contacts"; }
  void setup(World& w) override;
  void add_forces(World& w) override;
  // pair_stable_dt_limit_s (time_step.h).
  double max_stable_dt_s() const override { return dt_limit_s_; }
  // Checkpoint: "contacts/build_positions" (the positions the neighbour list was built at, n x 3),
  // "contacts/history" (NeighborList::history_records()) and "contacts/rebuild_shift" (the
  // rebuild test's common shift, 3). A resumed run rebuilds the very same list (pairs, order,
  // rebuild schedule) before its first step, so it sums the same pairs in the same order as the
  // run that went on (bitwise).
  //
  // The sums do not depend on the threads' row chunks, nor so on the thread count: a slot's
  // force is (0 - the pair forces of the rows before it, in row order) + its own row's sum, then
  // walls, gravity, held forces. A thread adds a partner's share at once in its own buffer where
  // the partner's listed pairs all lie in the thread's rows, or where the thread's chunk is the
  // lowest that reaches the partner (those pairs come first in row order); a boundary slot's
  // other pairs are stored per pair (pf_, pq_) and summed in pair order by its owner after the
  // kernels (gather_boundary). So the chunks may follow the threads' measured speed
  // (chunk_balance.h) without changing a bit.
  void save_state(EffectState& s) override;
  void load_state(const EffectState& s) override;

  const NeighborList& neighbors() const { return nl_; }
  const ContactParams& params() const { return params_; }
  // Elastic energy stored in the normal springs, sum 1/2 k_n delta^2 (J), from the last step's
  // positions. Tangential springs add 1/2 k_t |delta_t|^2 (included).
  double elastic_energy_J(const Particles& p) const;
  // Pairs touching now (overlap > 0) among the listed ones.
  long touching_pairs(const Particles& p) const;

  template <bool Fric, bool Rot, bool TDash, bool PairMass>
  void kernel(double dt, int thread);  // thread's rows, inside the step's parallel region
  // The AVX-512 pair kernel (contact_simd.h) where the build has it (default on), else the
  // scalar one. Process-wide; for tests and benchmarks that compare the two.
  static void set_simd(bool on) { simd_ = on && kAvx512; }
  static bool simd() { return simd_; }
  // How fused_step lays out its per-particle passes on several threads (split_passes()):
  // chosen per list build (kAuto), or forced, for tests and benchmarks that compare the two.
  enum class PassLayout { kAuto, kSplit, kJoined };
  static void set_pass_layout(PassLayout l) { pass_layout_ = l; }
  // Feedback balancing of the row and pass chunks by the threads' busy time (chunk_balance.h;
  // default on). Process-wide, for tests and benchmarks; set_rebalance_every(n) > 0 instead
  // moves both kinds of boundaries every n steps by pseudo-random amounts (tests: the sums must
  // not change).
  static void set_balance(bool on) { balance_on_ = on; }
  static void set_rebalance_every(int n) { jitter_every_ = n; }
  long long chunk_moves() const { return chunk_moves_; }
  // Seconds each thread was busy in the fused steps' kernels (thread_busy_s()[2 t]) and
  // per-particle passes ([2 t + 1]), summed since construction: the rest of a thread's wall
  // time there is waiting at the barriers. Kept where the chunks are balanced (2+ threads).
  const std::vector<double>& thread_busy_s() const { return busy_total_; }
  // Wall seconds of the steps' list builds with their buffers (rebuild()), summed.
  double list_build_s() const { return build_s_; }
  // Whether the current list's passes over particles (index space) and over its sorted slots
  // are separate (see fused_region); false on one thread.
  bool split_passes() const { return split_passes_; }

  // Fused DEM step: the engine steps gravity, contacts, walls and velocity Verlet's kicks and
  // drift in one parallel region per step (two on a step that rebuilds the list). Every
  // per-particle pass runs in the list's sorted order and thread t always takes the slots of
  // its pass chunk (pchunk_: its row chunk), so a particle's data mostly stays with one
  // thread (core) from one rebuild to the next. add_forces() is then not used.
  void attach_fused(const FusedDem& f);
  bool fused() const { return fused_on_; }
  // One step's DEM part: when `drift`, the first half kick with F(t) and the drift; then
  // p.force and p.torque are SET to gravity + contacts + walls at the new positions; when
  // `kick`, the second half kick with them (of the owned particles [0, p.n_local)). Returns
  // the sum of the x, y, z of every position, velocity (and angular velocity) after the step
  // for the engine's finite check (0 when not `kick`).
  // `extra` (or nullptr): per-particle forces (index space) added before the kick, as the
  // effect that holds them would add them after this step's (gas models' held forces).
  double fused_step(World& w, bool drift, bool kick, const Vec3* extra = nullptr);
  // The second half kick alone (after other effects added their forces); returns that sum.
  double fused_kick(Particles& p, double dt);
  // `steps` calls of fused_step(w, true, true, extra), bit for bit, with several steps in one
  // parallel region where the state is resident (contact_fused_batch.cpp): there one step's
  // second half kick and the next step's first half kick and drift are one pass over the
  // thread's slots, and there is no fork or join between the steps. `extra`: forces (index
  // space) held over all the steps, or nullptr. Returns the steps made: `steps`, or fewer when
  // a step's state was not finite (then sum is not finite). sum: the last step's (fused_step).
  long fused_steps(World& w, long steps, double& sum, const Vec3* extra = nullptr);
  // Resident state: with the passes joined or split alike, the state lives in the sorted
  // copies between list builds, and fused_step
  // writes the particle arrays only when a list is built. The engine allows it where nothing
  // else reads the particles during a step (no gas model, or a CFD gas on the steps it only
  // adds held forces; one rank), calls write_back() before the particles are read, and
  // particles_changed() when they may be written. Bitwise the same as writing them every step.
  // set_resident(false): never (process-wide, for tests and benchmarks that compare the two).
  void allow_resident(bool on) { resident_ok_ = on; }
  void write_back(Particles& p);
  void particles_changed(Particles& p);  // write_back, then gather from p at the next step
  static void set_resident(bool on) { resident_on_ = on; }
  bool resident_now() const { return sorted_current_; }  // the last step left its state resident

  // Decomposed DEM (core/dem_mpi): particles [p.n_local, size) are ghosts and the caller decides
  // every rebuild, for all ranks at once (a ghost set is valid as long as the list is), so
  // fused_step then only rebuilds a list that does not fit the particles. rebuild_with() lists
  // the pairs at the current positions, carrying this list's history and `extra` records (those
  // that migrating particles brought); restore_at() lists them at the current positions with
  // exactly the history in `records` (a checkpoint's). Both as history_records() formats them.
  void rebuild_with(const Particles& p, const std::vector<double>& extra);
  // The rebuild test's common shift (RebuildTest, neighbor_list.h): a decomposed DEM sets it
  // from all ranks' displacements (on one rank fused_step does, from the step's own).
  const Vec3& rebuild_shift() const { return shift_; }
  void set_rebuild_shift(const Vec3& c) { shift_ = c; }
  void restore_at(const Particles& p, const std::vector<double>& records);

 private:
  void rebuild(const Particles& p, int threads);
  void restore_if_pending(const Particles& p, int threads);
  void setup_buffers(const Particles& p, int threads);  // after nl_ was (re)built
  // Gather (+ rebuild test when `check`), kernel, reduction; returns true (and adds no force)
  // when the list is stale.
  bool step_region(Particles& p, double dt, bool check);
  template <bool Fric, bool Rot, bool TDash, bool PairMass>
  void kernel_simd(double dt, int thread, Vec3* F, Vec3* T, Vec3* Ff, Vec3* Tf);
  // The kernels' output: the fused step's slot arrays fs_, ts_ (true) or the thread's buffer
  // fbuf_[t] (add_forces). The sums a thread's chunk makes for slots above it go to fbuf_[t].
  bool to_slots_ = false;
  static bool simd_;
  static PassLayout pass_layout_;
  static bool balance_on_;
  static int jitter_every_;
  ChunkBalance balance_;  // the row chunks (nl_.chunk; the fused step's pchunk_ too)
  long long chunk_moves_ = 0;
  long long jitter_steps_ = 0;
  std::vector<double> busy_;  // per thread (padded): this step's busy seconds, kernels and passes
  std::vector<double> busy_total_;  // thread_busy_s()
  double build_s_ = 0;              // list_build_s()
  void add_busy(int t, double kernel_s, double pass_s);  // to the balancer and busy_total_
  // The fused step's per-particle passes (kicks, drift, rebuild test, walls, boundary gathers):
  // thread t's slots [pchunk_[t], pchunk_[t+1]). The kernels' row chunks, balanced on both
  // kinds of work together: a slot's data then stays with one core, and the fuzzy barrier
  // after the kernels lets a thread with the lighter kernel pass its inner slots meanwhile.
  // (Tests move the two apart: set_rebalance_every.)
  std::vector<int> pchunk_;
  loops::SpinBarrier bar_;  // fused_region's barriers (threads_)
  void passes_changed();  // pchunk_ moved or the boundary slots changed: bchunk_
  // The chunks moved (or were set by a build): per-thread capacities, kernel ranges, boundary
  // slots and their incoming pairs.
  void chunks_changed();
  // After `steps` fused steps (at most steps_to_rebalance()): the balancer's update, or the
  // test jitter.
  void after_fused_steps(int steps);
  void after_fused_region();  // after a fused_region step: its busy times to the balancers, after_fused_steps(1)
  int steps_to_rebalance() const;
  // Thread t's boundary slots: F[b] = (0 - their incoming pair forces in pair order) + F[b].
  void gather_boundary(int t, Vec3* F, Vec3* T);
  std::vector<int> low_;            // per slot: the lowest other chunk listing a pair to it, or -1
  std::vector<int> bslot_;          // the boundary slots, ascending
  std::vector<int> bchunk_;         // thread t's (pchunk_): bslot_[bchunk_[t] .. bchunk_[t+1])
  // Thread t's inner slots [inner_[2t], inner_[2t+1]): of both its pass chunk and its kernel
  // rows, above every boundary slot among those rows. Their forces are complete once its own
  // kernel is, and no other thread's kernel reads or writes them, so batch_region's pass takes
  // them before the other kernels are done (passes_changed sets them).
  std::vector<int> inner_;
  std::vector<int> bin_start_, bin_pair_;  // CSR: each boundary slot's pairs from above low_, ascending
  std::vector<Vec3> pf_, pq_;       // per listed pair: force on a, n x F_t of a boundary slot's pair
                                    // from above its lowest chunk (zero unless touching; reset by the gather)
  static bool resident_on_;
  bool resident_ok_ = false;
  bool sorted_current_ = false;  // xs_, vs_, ws_, fs_, ts_ hold the current state
  bool index_stale_ = false;     // ... and p's arrays are behind them (write_back)
  std::vector<int> pair_row_;                 // row a of each listed pair
  std::vector<double> pair_cut_;              // r_a + r_b of each listed pair
  std::vector<std::vector<int>> touch_;       // per thread: touching pairs of this step
  std::vector<std::vector<double>> res_;      // per thread: their force and n x F_t
  std::vector<std::vector<int>> was_touching_;  // per thread: the last step's touching pairs
  std::vector<char> was_valid_;                 // ... listed since the last build
  void after_build(const Particles& p, int threads);  // buffers, fused walls
  bool fused_region(Particles& p, double dt, bool drift, bool check, bool kick, const Vec3* extra, double& sum);
  // fused_steps: whether the next steps may run as a batch; one batch of at most len steps, of
  // which `made` completed; returns kBatchDone, kBatchStale (step made + 1 drifted onto a stale
  // list: to be rebuilt and its forces and kick made) or kBatchNotFinite.
  bool batch_ready(const Particles& p) const;
  static constexpr int kBatchDone = 0, kBatchStale = 1, kBatchNotFinite = 2;
  // E: the held forces in slot order, 3 n doubles (extra_s_), or nullptr.
  int batch_region(Particles& p, double dt, long len, long& made, double& sum, const double* E);
  std::vector<double> extra_s_;
  FusedDem fused_;
  bool fused_on_ = false;
  bool split_passes_ = true;  // fused_region: particle and slot passes apart (setup_buffers)
  std::vector<int> flag_;     // per thread (padded): moved / stale
  std::vector<double> shift_sum_;  // per thread (padded): least, greatest displacement per axis
  Vec3 shift_;                // the rebuild test's common shift (fused_region); zero at a build
  std::vector<double> part_sum_;
  using Kernel = void (ContactEffect::*)(double, int);
  ContactParams params_;
  double dt_limit_s_;
  bool friction_, rotation_;
  Kernel kernel_ = nullptr;
  NeighborList nl_;
  int threads_ = 0;
  std::vector<Vec3> restore_pos_;       // load_state: list to rebuild at the next add_forces
  std::vector<double> restore_history_;
  Vec3 restore_shift_;
  bool restore_pending_ = false;
  // Sorted-space copies (slot k = particle perm[k]).
  std::vector<Vec3> xs_, vs_, ws_;
  std::vector<double> rs_, ims_;
  // Per-particle constants (inverse mass and inertia, mass) and the build positions, in sorted
  // space, refreshed at every build (the engine sets masses only before the first).
  std::vector<double> iis_, ms_;
  std::vector<Vec3> x0s_;
  std::vector<Vec3> mg_;  // gravity's force m g per slot
  // The resident passes' constants per component (3 n, resident_passes.h): im dt/2, the drift
  // step (dt, 0 when frozen), ii dt/2; for the step consts_dt_.
  std::vector<double> imh3_, iih3_;
  double consts_dt_ = -1;
  void expand_constants(double dt);
  std::vector<int> slot_;        // particle index -> sorted slot
  std::vector<Vec3> fs_, ts_;    // reduced force / torque per slot (split passes, resident state)
  std::vector<double> pair_sqrt_m_;  // sqrt(m_ij) per pair (damping mass "pair")
  std::vector<std::vector<Vec3>> fbuf_, tbuf_;  // per-thread force / torque, sorted space (see to_slots_)
  std::vector<int> lo_, hi_;                    // slots thread t's kernel writes: [lo_[t], hi_[t])
  std::vector<int> index_range_;                // split passes: thread t's particles [r[t], r[t+1])
};

}  // namespace bedlab::dem
