// GasSolver for float and double lattices.
#include "lbm/gas_solver.h"

namespace bedlab::lbm {
namespace {

template <class T>
class GasSolverT final : public GasSolver {
 public:
  GasSolverT(const LatticeSpec& spec, const SolidMapOptions& fr, const PsmOptions& psm)
      : lat_(spec), fraction_(fr), psm_(psm) {
    lat_.fill_equilibrium(0, {});
  }
  void advance(const std::vector<ParticleState>& parts, const Vec3& u_in, std::vector<Vec3>& force,
               std::vector<Vec3>& torque) override {
    lat_.set_inlet_velocity(u_in);
    mapper_.map(lat_.spec(), parts, fraction_, nodes_);
    lat_.stream_collide();
    psm_collide(lat_, nodes_, parts, psm_, force, torque);
    lat_.finish_step();
  }
  Moments<double> macroscopic(int x, int y, int z) const override { return lat_.macroscopic(x, y, z); }
  const SolidNodes& solids() const override { return nodes_; }
  const LatticeSpec& spec() const override { return lat_.spec(); }

 private:
  Lattice<T> lat_;
  SolidMapOptions fraction_;
  PsmOptions psm_;
  SolidMapper mapper_;
  SolidNodes nodes_;
};

}  // namespace

std::unique_ptr<GasSolver> make_gas_solver(const LatticeSpec& spec, bool single_precision,
                                           const SolidMapOptions& fraction, const PsmOptions& psm) {
  if (single_precision) return std::make_unique<GasSolverT<float>>(spec, fraction, psm);
  return std::make_unique<GasSolverT<double>>(spec, fraction, psm);
}

}  // namespace bedlab::lbm
