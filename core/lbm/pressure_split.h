// Pressure split for a gas column (gas.lbm.pressure_split = "feedback"): p = p_ref(y, t) + p'.
//
// The lattice gas is compressible (p' = c_s^2 drho, c_s^2 = 1/3), so a bed held up by the gas
// stores its pressure drop as a lattice density change of up to W / (A rho c_s^2)
// (lbm_density_swing), beyond the small-deviation regime of He & Luo's model once that nears 1.
// Here the x-z-mean pressure is carried by a reference profile p_ref(y) that the lattice does not
// store: with d(y) = 3 p_ref(y), every pulled population gets + w_i (d(y_src) - d(y))
// (Lattice::set_reference_density). Every collision here is affine in drho with offset w_i, so the
// lattice then evolves exactly as one whose density held d(y) as well: the gradient force
// -dp_ref/dy acts on every node, and the particles feel it through the partially saturated
// exchange as they feel p' (no separate particle term is needed, nor consistent).
//
// Feedback (every kTransferEvery LBM steps): the layer-mean lattice density dbar(y), less the
// outlet layer's (Zou-He fixes drho_out there), is moved into p_ref, p_ref(y) += dbar(y) / 3, and
// removed from the populations, g_i -= w_i dbar(y) (Lattice::shift_layer_density; this leaves j and
// the non-equilibrium parts unchanged). The flow is unchanged by the transfer, and the x-z-mean
// lattice pressure gradient returns to zero whatever holds the bed up; at U = 0 nothing builds up,
// so p_ref stays 0. p_ref(0) is the pressure drop the reference carries (lbm_pressure_ref_Pa).
#pragma once
#include <vector>

namespace bedlab::lbm {

class PressureSplit {
 public:
  static constexpr int kTransferEvery = 16;  // LBM steps between transfers (a read + a write pass each)

  explicit PressureSplit(int ny);

  // Called after every LBM step; true when this step transfers (the caller then passes the layer
  // means to transfer() and shifts the lattice by shift()).
  bool step() { return ++steps_ % kTransferEvery == 0; }
  // Moves the layer means dbar (size ny, Lattice::layer_mean_density) into p_ref; shift() then
  // holds the density to remove per layer.
  void transfer(const std::vector<double>& dbar);

  const std::vector<double>& shift() const { return shift_; }
  // d(y) = 3 p_ref(y), the lattice density the reference stands for (Lattice::set_reference_density).
  const std::vector<double>& reference_density() const { return dref_; }
  double p_ref(int y) const { return dref_[std::size_t(y)] / 3; }  // lattice pressure carried at layer y
  // Range (max - min over y) of the layer-mean lattice density found at the last transfer.
  double lattice_density_range() const { return range_; }

  // Checkpoint: d per layer, the step counter and the last range (bitwise).
  void export_state(std::vector<double>& s) const;
  void import_state(const std::vector<double>& s);  // throws std::invalid_argument on a size mismatch

 private:
  int ny_;
  long long steps_ = 0;
  double range_ = 0;
  std::vector<double> dref_, shift_;
};

}  // namespace bedlab::lbm
