// D3Q19 lattice: structure of arrays, two copies (A/B), fused pull stream-collide, OpenMP.
//
// Storage: population i of cell c at data[i * stride + c], c = (z * ny + y) * nx + x (the
// GasField3D order), stride = ncell rounded up to 64 bytes, each copy 64-byte aligned; node (x, y, z) sits at ((x + 1/2) dx, (y + 1/2) dx, (z + 1/2) dx), so a
// halfway bounce-back wall lies exactly on the box face. The stored values are post-collision
// deviations g_i = f_i - w_i (rho0 = 1). One step: for every node pull g_i from x - e_i
// (boundaries below), collide, write; then swap the copies.
//
// Boundaries per face (x_min, x_max, y_min, y_max, z_min, z_max):
//   Periodic  - wraps (the opposite face must be periodic too).
//   NoSlip    - halfway bounce-back: g_i(x) <- g*_-i(x) when x - e_i lies beyond the face.
//   FreeSlip  - specular reflection: the normal component of e_i is flipped, the node is not
//               shifted along that axis (halfway, so the wall also lies on the face).
//   VelocityInlet  (y_min only) / PressureOutlet (y_max only) - Zou & He (1997), written for the
//               incompressible equilibrium: unknown g_i = g_-i + 6 w_i e_i.u (non-equilibrium
//               bounce-back), plus a tangential correction so sum g e_t = rho0 u_t exactly; the
//               outlet velocity follows from rho0 u_y = sum_{e_y=0} g + 2 sum_{e_y=+1} g - drho_out
//               with u_x = u_z = 0. Where a population comes through both a no-slip face and an open
//               face (edge nodes), the no-slip face wins.
// Body force: Guo forcing (collide.h), uniform, in lattice units (momentum per cell per step).
// Reference density (pressure split, pressure_split.h): with a layer profile d(y) set, every pulled
// population gets + w_i (d(y_src) - d(y)), y_src the layer it is pulled from: the lattice then
// evolves exactly as if d(y) were added to its density (every collision here is affine in drho with
// offset w_i, and Zou-He is too), without storing it.
//
// Speed: every node falls in one of 27 classes (min face / interior / max face per axis); within a
// class the source of population i is always the same direction at the same relative offset
// (periodic wrap, free-slip mirror and bounce-back are all translation invariant), so one table
// of 19 offsets per class drives the sweep (lattice_sweep.h). Each row (y, z) runs in whole 64-byte
// lines through one branch-free `omp simd` loop (one base pointer, 19 constant offsets, no
// remainder loop); its two x-edge nodes are then recomputed with their own class, and Zou-He rows
// take the scalar path. Where the rows are whole 64-byte lines (nx a multiple of 16 floats or 8
// doubles), stores go through a small per-thread buffer and non-temporal (streaming) stores where
// AVX-512 is available: the next copy is not read during the sweep, so skipping the
// write-allocate saves a third of the memory traffic. Zeroed pads around both copies keep the
// interior-offset loads of the row-end lines in bounds.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "common/vec3.h"
#include "lbm/collide.h"

namespace bedlab::lbm {

// Lattices below this many cells run single-threaded (tests: thread start-up and barriers cost
// more than the work on a shared 2-core machine).
constexpr std::size_t kParallelCells = 65536;

enum class Bc : std::uint8_t { Periodic, NoSlip, FreeSlip, VelocityInlet, PressureOutlet };

struct LatticeSpec {
  int nx = 3, ny = 3, nz = 3;  // each >= 3
  std::array<Bc, 6> bc{Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::Periodic};
  Collision collision = Collision::BGK;
  double tau = 1.0;             // > 1/2
  double trt_magic = 3.0 / 16;  // Lambda of TRT
  Vec3 body_force;              // lattice units
};

template <class T>
class Lattice {
 public:
  explicit Lattice(const LatticeSpec& spec);  // throws std::invalid_argument for an inconsistent spec

  const LatticeSpec& spec() const { return spec_; }
  int nx() const { return spec_.nx; }
  int ny() const { return spec_.ny; }
  int nz() const { return spec_.nz; }
  std::size_t cells() const { return ncell_; }
  std::size_t stride() const { return stride_; }  // elements between populations i and i + 1
  std::size_t cell(int x, int y, int z) const { return (std::size_t(z) * spec_.ny + y) * spec_.nx + x; }
  RelaxRates rates() const { return rates_; }

  void set_inlet_velocity(const Vec3& u) { u_in_ = u; }   // lattice units (u.y > 0 enters)
  void set_outlet_density(double drho) { drho_out_ = drho; }
  void set_body_force(const Vec3& f) { spec_.body_force = f; }
  // Reference density per layer d[y] (size ny, lattice units; see above); empty removes it.
  void set_reference_density(const std::vector<double>& d);
  // x-z mean of drho on each layer y (from the stored populations, = the last step's drho), size ny.
  void layer_mean_density(std::vector<double>& m) const;
  // g_i -= w_i d[y] on every node of layer y (the stored populations): removes a density d[y] from
  // the layer and leaves j and the non-equilibrium parts unchanged (He-Luo equilibrium).
  void shift_layer_density(const std::vector<double>& d);
  const Vec3& inlet_velocity() const { return u_in_; }

  // Every node at equilibrium with drho, u.
  void fill_equilibrium(double drho, const Vec3& u);

  void step() { stream_collide(); finish_step(); }
  // Split step for the particle coupling: stream_collide() marks the step as pending (no work
  // yet); psm_collide() then runs it as one sweep with the partially-saturated update fused in
  // (sweep_with), or finish_step() runs the plain fluid sweep if nothing did; finish_step() swaps.
  void stream_collide() { pending_ = true; }
  void finish_step();
  bool step_pending() const { return pending_; }
  // Runs the pending sweep with kernel K (see lattice_sweep.h, which defines it).
  template <class K>
  void sweep_with(const K& kern);
  // Sweep plan (decomposed_gas_solver.h): the stages in order, each sweeping the rows (y, z) of its
  // boxes and then, if it has one, running after() on the master thread once every thread has
  // finished the stage's rows (the other threads go on with the next stage meanwhile); rows in no
  // box are not updated. Without a plan (the default, or no stages) every row.
  struct RowBox {
    int y0, y1, z0, z1;  // rows y0 <= y < y1, z0 <= z < z1
  };
  struct SweepStage {
    std::vector<RowBox> rows;
    std::function<void()> after;  // may be empty
  };
  void set_sweep_plan(std::vector<SweepStage> stages) { plan_ = std::move(stages); }

  // Pre-collision populations of node (x, y, z) as the next step will see them (pull with all
  // boundary rules, Zou-He included), deviation form.
  void gather(int x, int y, int z, T* g) const {
    const std::size_t c = cell(x, y, z);
    const PullClass& pc = pull_class(x, y, z);
    T add[Q];
    const bool a = pull_source(pc, y, add);
    for (int i = 0; i < Q; ++i) g[i] = a ? cur_[std::ptrdiff_t(c) + pc.off[i]] + add[i] : cur_[std::ptrdiff_t(c) + pc.off[i]];
    if (pc.open) zou_he(g, pc.open, y == 0);
  }
  // drho and u (lattice units) of node (x, y, z), from gather() (so u includes the Guo shift).
  Moments<double> macroscopic(int x, int y, int z) const;
  // Mass crossing the plane between y and y + 1 in one step (exact, from the stored populations).
  double plane_flux_y(int y) const;
  double total_mass_deviation() const;  // sum of all g (conserved by periodic/no-slip lattices)
  // Largest |sum e_i g_i| over all nodes (the stored post-collision momentum, rho0 = 1): the gas's
  // peak lattice speed, for the Mach guard of the coupled run; `where` (if given) gets its cell.
  double max_speed(std::size_t* where = nullptr) const;
  // |sum e_i g_i|^2 of cell c of the post-collision populations (what max_speed maximises).
  double momentum2(std::size_t c) const {
    double jx = 0, jy = 0, jz = 0;  // in the order of i, the zero components skipped
#pragma GCC unroll 19
    for (int i = 1; i < Q; ++i) {
      const double g = double(cur_[std::size_t(i) * stride_ + c]);
      if (EX[i]) jx += EX[i] > 0 ? g : -g;
      if (EY[i]) jy += EY[i] > 0 ? g : -g;
      if (EZ[i]) jz += EZ[i] > 0 ? g : -g;
    }
    return jx * jx + jy * jy + jz * jz;
  }

  // Pull offsets (relative to cur_ + cell) of node (x, y, z)'s class; the interior class has no open face.
  const std::ptrdiff_t* pull_offsets(int x, int y, int z) const { return pull_class(x, y, z).off; }
  const T* post(int i) const { return cur_ + std::size_t(i) * stride_; }
  T* post(int i) { return cur_ + std::size_t(i) * stride_; }  // for a halo exchange (decomposed_gas_solver.h)
  T* next(int i) { return nxt_ + std::size_t(i) * stride_; }
  long long steps_done() const { return steps_; }
  // Checkpoint: the post-collision populations g_i of every cell (i-major, Q * cells() values,
  // exact for float and double) and the step count; import restores them bitwise.
  void export_state(std::vector<double>& g) const;
  void import_state(const std::vector<double>& g, long long steps);  // throws std::invalid_argument on a size mismatch
  // Non-temporal stores in the sweep (default on where compiled with AVX-512; results identical).
  void set_streaming_stores(bool on) { nt_stores_ = on; }

 private:
  // Pull table of one node class: population i of cell c comes from cur_[c + off[i]]; bit i of
  // `open` marks a population that enters through an open face (Zou-He replaces it).
  struct PullClass {
    std::ptrdiff_t off[Q];
    unsigned open = 0;
    std::int8_t dy[Q];  // layer of the source minus the node's layer
  };
  // The reference-density source of class pc on layer y into add (false, add untouched, if none).
  bool pull_source(const PullClass& pc, int y, T* add) const {
    if (dref_.empty()) return false;
    const double d0 = dref_[std::size_t(y)];
    for (int i = 0; i < Q; ++i) add[i] = T(W[i] * (dref_[std::size_t(y + pc.dy[i])] - d0));
    return true;
  }
  static int axis_class(int v, int n) { return v == 0 ? 0 : (v == n - 1 ? 2 : 1); }
  const PullClass& pull_class(int x, int y, int z) const {
    return cls_[axis_class(x, spec_.nx) + 3 * axis_class(y, spec_.ny) + 9 * axis_class(z, spec_.nz)];
  }
  struct FreeDeleter {
    void operator()(T* p) const;
  };
  // Source of population i at node (x, y, z): direction j, cell, and whether it enters through an
  // open face (then the value is a bounce-back placeholder that Zou-He replaces).
  int resolve(int x, int y, int z, int i, std::size_t& src_cell, bool& open) const;
  void zou_he(T* g, unsigned unknown, bool at_min) const;
  void fluid_sweep();
  // One node c of class pc through kern.node(), written to out[i * ostride].
  template <class K>
  void node_to(const K& kern, std::size_t c, const PullClass& pc, bool at_min, T* out, std::size_t ostride,
               const T* add) const;

  LatticeSpec spec_;
  std::size_t ncell_ = 0, stride_ = 0, pad_ = 0;
  RelaxRates rates_;
  std::unique_ptr<T[], FreeDeleter> mem_;
  PullClass cls_[27];
  bool nt_stores_ = true;
  bool pending_ = false;
  T* cur_ = nullptr;
  T* nxt_ = nullptr;
  std::vector<double> dref_;
  std::vector<SweepStage> plan_;
  Vec3 u_in_;
  double drho_out_ = 0;
  long long steps_ = 0;
};

extern template class Lattice<float>;
extern template class Lattice<double>;

}  // namespace bedlab::lbm
