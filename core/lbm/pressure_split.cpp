// Pressure split feedback (behaviour and equations in pressure_split.h).
#include "lbm/pressure_split.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace bedlab::lbm {

PressureSplit::PressureSplit(int ny)
    : ny_(ny), dref_(std::size_t(ny), 0.0), shift_(std::size_t(ny), 0.0) {
  if (ny < 3) throw std::invalid_argument("pressure split needs at least 3 layers");
}

void PressureSplit::transfer(const std::vector<double>& dbar) {
  if (dbar.size() != std::size_t(ny_))
    throw std::invalid_argument("pressure split: " + std::to_string(dbar.size()) + " layer means for " +
                                std::to_string(ny_) + " layers");
  const auto [mn, mx] = std::minmax_element(dbar.begin(), dbar.end());
  range_ = *mx - *mn;
  // The outlet layer's density is Zou-He's drho_out: left on the lattice (p_ref = 0 there).
  for (int y = 0; y < ny_; ++y) {
    shift_[y] = y == ny_ - 1 ? 0.0 : dbar[y] - dbar[ny_ - 1];
    dref_[y] += shift_[y];
  }
}

void PressureSplit::export_state(std::vector<double>& s) const {
  s.assign(dref_.begin(), dref_.end());
  s.push_back(double(steps_));
  s.push_back(range_);
}

void PressureSplit::import_state(const std::vector<double>& s) {
  const std::size_t n = std::size_t(ny_);
  if (s.size() != n + 2)
    throw std::invalid_argument("pressure split state holds " + std::to_string(s.size()) + " values, expected " +
                                std::to_string(n + 2));
  std::copy(s.begin(), s.begin() + long(n), dref_.begin());
  steps_ = (long long)s[n];
  range_ = s[n + 1];
  std::fill(shift_.begin(), shift_.end(), 0.0);
}

}  // namespace bedlab::lbm
