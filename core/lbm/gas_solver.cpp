// GasSolver for float and double lattices.
#include "lbm/gas_solver.h"

#include <array>
#include <optional>
#include <stdexcept>

#include "lbm/block_decomposition.h"
#include "lbm/decomposed_gas_solver.h"
#include "parallel/comm.h"

namespace bedlab::lbm {
namespace {

template <class T>
class GasSolverT final : public GasSolver {
 public:
  GasSolverT(const LatticeSpec& spec, const SolidMapOptions& fr, const PsmOptions& psm, bool split)
      : lat_(spec), fraction_(fr), psm_(psm) {
    lat_.fill_equilibrium(0, {});
    if (split) split_.emplace(spec.ny);
  }
  void advance(const std::vector<ParticleState>& parts, const Vec3& u_in, std::vector<Vec3>& force,
               std::vector<Vec3>& torque) override {
    lat_.set_inlet_velocity(u_in);
    map(parts);
    lat_.stream_collide();
    psm_collide(lat_, nodes_, parts, psm_, force, torque);
    lat_.finish_step();
    if (split_ && split_->step()) {
      lat_.layer_mean_density(layer_drho_);
      split_->transfer(layer_drho_);
      lat_.shift_layer_density(split_->shift());
      lat_.set_reference_density(split_->reference_density());
    }
  }
  void probe_forces(const std::vector<ParticleState>& parts, const Vec3& u_in, std::vector<Vec3>& force,
                    std::vector<Vec3>& torque) override {
    // psm_collide reads the current populations (gather) and writes only next() at solid nodes;
    // next() is fully rewritten by the following stream_collide(), so nothing the lattice will
    // read is touched.
    lat_.set_inlet_velocity(u_in);
    map(parts);
    psm_collide(lat_, nodes_, parts, psm_, force, torque);
  }
  Vec3 mean_velocity() const override {
    const LatticeSpec& s = lat_.spec();
    double ux = 0, uy = 0, uz = 0;
#pragma omp parallel for collapse(2) reduction(+ : ux, uy, uz) schedule(static) if (lat_.cells() >= kParallelCells)
    for (int z = 0; z < s.nz; ++z)
      for (int y = 0; y < s.ny; ++y)
        for (int x = 0; x < s.nx; ++x) {
          Moments<double> m = lat_.macroscopic(x, y, z);
          ux += m.ux; uy += m.uy; uz += m.uz;
        }
    const double n = double(lat_.cells());
    return {ux / n, uy / n, uz / n};
  }
  double max_speed(std::size_t* where) const override { return lat_.max_speed(where); }
  long long steps_done() const override { return lat_.steps_done(); }
  Moments<double> macroscopic(int x, int y, int z) const override { return lat_.macroscopic(x, y, z); }
  void sample(const std::vector<NodeIndex>& at, std::vector<Moments<double>>& out) const override {
    out.resize(at.size());
    const long long n = (long long)at.size();
#pragma omp parallel for schedule(static) if (n >= 4096)
    for (long long k = 0; k < n; ++k) out[std::size_t(k)] = lat_.macroscopic(at[std::size_t(k)].x, at[std::size_t(k)].y, at[std::size_t(k)].z);
  }
  SolidSums solid_sums(Weighting w) const override {
    SolidSums s;
    s.nodes = double(nodes_.size());
    for (const SolidNode& nd : nodes_.nodes)
      for (int q = 0; q < nd.count; ++q) {
        s.eps += nd.eps[q];
        s.b += psm_weight(nd.eps[q], lat_.spec().tau, w);
      }
    return s;
  }
  void plane_solid_fraction(int kz, int y0, std::vector<float>& sf) const override {
    const LatticeSpec& s = lat_.spec();
    sf.assign(std::size_t(s.nx) * std::size_t(s.ny - y0), 0.f);
    const std::size_t nxy = std::size_t(s.nx) * s.ny;  // node record: cell only (x fastest)
    const std::size_t below = std::size_t(y0) * s.nx;
    for (const SolidNode& nd : nodes_.nodes)
      if (nd.cell / nxy == std::size_t(kz) && nd.cell % nxy >= below)
        for (int q = 0; q < int(nd.count); ++q) sf[nd.cell % nxy - below] += nd.eps[q];
  }
  const SolidNodes& solids() const override { return nodes_; }
  long long map_count() const override { return maps_; }
  const LatticeSpec& spec() const override { return lat_.spec(); }
  void export_state(std::vector<double>& g, long long& steps) const override {
    lat_.export_state(g);
    steps = lat_.steps_done();
  }
  void import_state(const std::vector<double>& g, long long steps) override { lat_.import_state(g, steps); }
  void remap(const std::vector<ParticleState>& parts) override { map(parts); }
  const std::vector<ParticleState>& mapped_particles() const override { return mapper_.last_mapped(); }
  const PressureSplit* pressure_split() const override { return split_ ? &*split_ : nullptr; }
  void import_split_state(const std::vector<double>& s) override {
    if (!split_) throw std::invalid_argument("the lattice has no pressure split");
    split_->import_state(s);
    lat_.set_reference_density(split_->reference_density());
  }

 private:
  // The solid fractions depend only on the centres and radii: the map is rebuilt only when they
  // changed (by more than gas.lbm.remap_distance_cells, default 0 = any change; identical result).
  void map(const std::vector<ParticleState>& parts) {
    if (mapper_.map_if_moved(lat_.spec(), parts, fraction_, nodes_)) ++maps_;
  }
  Lattice<T> lat_;
  SolidMapOptions fraction_;
  PsmOptions psm_;
  SolidMapper mapper_;
  SolidNodes nodes_;
  std::optional<PressureSplit> split_;
  std::vector<double> layer_drho_;
  long long maps_ = 0;
};

}  // namespace

std::unique_ptr<GasSolver> make_serial_gas_solver(const LatticeSpec& spec, bool single_precision,
                                                  const SolidMapOptions& fraction, const PsmOptions& psm,
                                                  bool pressure_split) {
  if (pressure_split && (spec.bc[2] != Bc::VelocityInlet || spec.bc[3] != Bc::PressureOutlet))
    throw std::invalid_argument("the pressure split needs a y inlet and a y outlet");
  if (single_precision) return std::make_unique<GasSolverT<float>>(spec, fraction, psm, pressure_split);
  return std::make_unique<GasSolverT<double>>(spec, fraction, psm, pressure_split);
}

std::unique_ptr<GasSolver> make_gas_solver(const LatticeSpec& spec, bool single_precision,
                                           const SolidMapOptions& fraction, const PsmOptions& psm,
                                           bool pressure_split, const std::vector<double>& layer_load) {
  const std::array<int, 3> g = parallel::requested_grid();
  if (parallel::size() == 1 || (g[0] == 1 && g[1] == 1 && g[2] == 1))
    return make_serial_gas_solver(spec, single_precision, fraction, psm, pressure_split);
  if (pressure_split && (spec.bc[2] != Bc::VelocityInlet || spec.bc[3] != Bc::PressureOutlet))
    throw std::invalid_argument("the pressure split needs a y inlet and a y outlet");
  const BlockDecomposition d = decompose({spec.nx, spec.ny, spec.nz}, parallel::size(), g, layer_load);
  return make_decomposed_gas_solver(spec, d, single_precision, fraction, psm, pressure_split);
}

}  // namespace bedlab::lbm
