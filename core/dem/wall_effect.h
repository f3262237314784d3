// Particle-wall contacts with the same law as particle pairs (m_ij = m of the particle, the
// wall flat at each box face of kind "wall", at rest); effect "walls".
// Candidates (particle, face) within r + skin of a face are listed and refreshed when any
// particle has moved more than skin since (the wall itself does not move). The tangential
// history per (particle id, face) survives refreshes.
#pragma once
#include <cstdint>
#include <vector>

#include "dem/contact_law.h"
#include "model/effect.h"

namespace bedlab::dem {

class WallEffect : public Effect {
 public:
  WallEffect(const Scene& s, bool friction, bool rotation);
  std::string name() const override { return "walls"; }
  void setup(World& w) override;
  void add_forces(World& w) override;
  // The pair limit (pair_stable_dt_limit_s) x sqrt(2): a wall contact has m_ij = m, not m / 2.
  double max_stable_dt_s() const override { return dt_limit_s_; }
  // 1/2 k_n delta^2 + 1/2 k_t |delta_t|^2 over the wall contacts (J).
  double elastic_energy_J(const Particles& p) const;
  std::size_t candidate_count() const { return cand_i_.size(); }
  // Particle-wall contacts touching now.
  long touching(const Particles& p) const;
  // Checkpoint: "walls/history" = records (id * 8 + face, s_x, s_y, s_z) of the nonzero
  // tangential histories, sorted by key (restored onto the candidates setup() listed).
  void save_state(EffectState& s) override;
  void load_state(const EffectState& s) override;

  // Per-particle inputs of the kernel: the particle arrays (index space, src = candidate's
  // particle), or the contacts' sorted copies (src = candidate's slot) in the fused step.
  struct WallInputs {
    const Vec3 *x, *v, *w;
    const double *r, *m, *im;
    const int* src;
  };
  // Candidates [c0, c1), inside a parallel region: adds candidate c's force to F[dst(c)] and its
  // torque to T[dst(c)] (dst: the particle index, or the sorted slot when listed by list_sorted).
  template <bool Fric, bool Rot, bool TDash, bool PairMass>
  void kernel(const WallInputs& in, double dt, int c0, int c1, Vec3* F, Vec3* T);

  // Fused DEM step (ContactEffect::attach_fused): the candidates are listed with the contacts'
  // neighbour list, in its sorted order, each thread taking those of the slots it owns
  // (slot_chunk, the list's row chunks), and add_forces / setup are not used.
  void set_fused(bool on) { fused_ = on; }
  void list_sorted(const Particles& p, const std::vector<int>& perm, const std::vector<int>& slot_chunk, int threads);
  // The contacts' row chunks moved (ContactEffect's balancing): the same candidates, each
  // thread again taking those of its slots.
  void rechunk_sorted(const std::vector<int>& slot_chunk);
  void fused_kernel(const WallInputs& sorted, double dt, int thread, Vec3* F_sorted, Vec3* T_sorted) {
    fused_kernel_slots(sorted, dt, thread, 0, 1 << 30, F_sorted, T_sorted);
  }
  // The thread's candidates of the slots [s0, s1) only.
  void fused_kernel_slots(const WallInputs& sorted, double dt, int thread, int s0, int s1, Vec3* F_sorted,
                          Vec3* T_sorted);

 private:
  void rebuild(const Particles& p, int threads);
  void list(const Particles& p, int threads, const int* perm, const int* slot_chunk);
  double gap(const Particles& p, int i, int face) const;  // distance centre - wall
  using Kernel = void (WallEffect::*)(const WallInputs&, double, int, int, Vec3*, Vec3*);
  ContactParams params_;
  double dt_limit_s_;
  bool friction_, rotation_;
  Kernel kernel_ = nullptr;
  Vec3 box_;
  double skin_ = 0;
  std::vector<int> faces_;           // active faces: 0..5 = x_min, x_max, y_min, y_max, z_min, z_max
  std::vector<int> cand_i_;          // candidates sorted by particle index (or by slot when fused)
  std::vector<int> cand_dst_;        // where each candidate's force goes: particle index or slot
  std::vector<std::uint8_t> cand_face_;
  std::vector<Vec3> shear_;
  std::vector<int> chunk_;           // thread t: candidates [chunk_[t], chunk_[t+1]), split at particle boundaries
  std::vector<Vec3> pos_at_build_;
  std::vector<std::int64_t> ids_at_build_;
  int threads_ = 0;
  bool fused_ = false;
  std::vector<std::pair<std::int64_t, Vec3>> history() const;  // sorted by key
};

}  // namespace bedlab::dem
