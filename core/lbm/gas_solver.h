// The LBM gas with its particle coupling, behind one precision-independent interface:
// map particles -> solid fractions, one stream-collide + partially-saturated step, forces out.
// Lattice units inside; the effect converts at its boundary (units.h).
#pragma once
#include <memory>
#include <vector>

#include "common/vec3.h"
#include "lbm/lattice.h"
#include "lbm/pressure_split.h"
#include "lbm/psm.h"
#include "lbm/solid_map.h"

namespace bedlab::lbm {

struct NodeIndex {  // a lattice node of the whole (global) lattice
  int x = 0, y = 0, z = 0;
};

struct CommStats {  // what a decomposed solver spent on its ranks' exchanges (zeros on one rank)
  double halo_bytes = 0;      // sent by this rank, all steps
  double halo_s = 0;          // wall seconds in the halo exchange (packing included)
  double reduce_s = 0;        // wall seconds in the force and layer reductions
  int halo_parts_in_sweep = 0;  // halo messages per neighbour posted inside the sweep (0: after it)
  int grid[3] = {1, 1, 1};    // ranks per axis
};

struct SolidSums {  // over all solid nodes: how many, the sum of eps and of B (psm_weight)
  double nodes = 0, eps = 0, b = 0;
};

// On a decomposed run (decomposed_gas_solver.h) every method is collective over the ranks and
// takes and returns global node indices; solids() is then this rank's part of the map.
class GasSolver {
 public:
  virtual ~GasSolver() = default;
  // One LBM step with the particles at `parts`; force/torque on each (lattice units).
  virtual void advance(const std::vector<ParticleState>& parts, const Vec3& inlet_velocity,
                       std::vector<Vec3>& force, std::vector<Vec3>& torque) = 0;
  // The force/torque the next advance() would return for particles at `parts`, without advancing
  // the lattice (maps the particles and runs the partially-saturated exchange on the current
  // populations; the lattice state that later steps read is unchanged).
  virtual void probe_forces(const std::vector<ParticleState>& parts, const Vec3& inlet_velocity,
                            std::vector<Vec3>& force, std::vector<Vec3>& torque) = 0;
  // Mean gas velocity over all nodes (lattice units, Guo-shifted), and the number of steps done.
  virtual Vec3 mean_velocity() const = 0;
  // Largest gas speed on any node (lattice units; Lattice::max_speed).
  virtual double max_speed(std::size_t* where = nullptr) const = 0;
  virtual long long steps_done() const = 0;
  virtual Moments<double> macroscopic(int x, int y, int z) const = 0;
  // macroscopic() at every node of `at`, into out (resized).
  virtual void sample(const std::vector<NodeIndex>& at, std::vector<Moments<double>>& out) const = 0;
  virtual SolidSums solid_sums(Weighting w) const = 0;
  // Sum of the solid fractions of each node (x, y) of the plane z = kz, layers y >= y0, into
  // sf[(y - y0) * nx + x] (resized and zeroed first).
  virtual void plane_solid_fraction(int kz, int y0, std::vector<float>& sf) const = 0;
  virtual const SolidNodes& solids() const = 0;
  // How many times the solid map has been built (solids() changes only when this does).
  virtual long long map_count() const = 0;
  virtual const LatticeSpec& spec() const = 0;
  // Checkpoint: populations + step count out / in (bitwise); remap() rebuilds the solid nodes for
  // `parts` without touching the lattice (after a restore, with mapped_particles() of the saved run).
  virtual void export_state(std::vector<double>& g, long long& steps) const = 0;
  virtual void import_state(const std::vector<double>& g, long long steps) = 0;
  virtual void remap(const std::vector<ParticleState>& parts) = 0;
  // The particles the current solid map was built from (what a checkpoint must restore).
  virtual const std::vector<ParticleState>& mapped_particles() const = 0;
  // The pressure split (pressure_split.h) when built with one, else null; its state restored
  // with import_split_state (which also puts G(y) back on the lattice).
  virtual const PressureSplit* pressure_split() const = 0;
  virtual void import_split_state(const std::vector<double>& s) = 0;
  virtual CommStats comm_stats() const { return {}; }
};

// pressure_split: carry the x-z-mean pressure gradient by a layer body force (needs the y inlet
// and outlet of a column). On more than one rank (parallel/comm.h) the lattice is decomposed
// (decomposed_gas_solver.h) unless the requested rank grid is 1x1x1 (every rank then holds the
// whole lattice); make_serial_gas_solver never decomposes.
std::unique_ptr<GasSolver> make_serial_gas_solver(const LatticeSpec& spec, bool single_precision,
                                                  const SolidMapOptions& fraction, const PsmOptions& psm,
                                                  bool pressure_split = false);
// layer_load: the work per y layer for the automatic rank grid (block_decomposition.h; empty: uniform).
std::unique_ptr<GasSolver> make_gas_solver(const LatticeSpec& spec, bool single_precision,
                                           const SolidMapOptions& fraction, const PsmOptions& psm,
                                           bool pressure_split = false, const std::vector<double>& layer_load = {});

}  // namespace bedlab::lbm
