// Time-averaged particle vertical velocity across the bed thickness (definition in convection.h).
#include "metrics/convection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace bedlab {

ConvectionProfile::ConvectionProfile(double thickness_m, int bins, double y_lo_m, double y_hi_m)
    : L_(thickness_m), ylo_(y_lo_m), yhi_(y_hi_m), sum_(std::max(1, bins), 0.0), count_(std::max(1, bins), 0) {
  if (!(thickness_m > 0) || bins < 1) throw std::invalid_argument("ConvectionProfile: thickness > 0 and bins >= 1");
}

void ConvectionProfile::add(const Particles& p) {
  const int nb = bins();
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const Vec3& x = p.pos[i];
    if (x.y < ylo_ || x.y > yhi_) continue;
    const int b = std::clamp(int(std::floor(x.z / L_ * nb)), 0, nb - 1);
    sum_[b] += p.vel[i].y;
    ++count_[b];
  }
  ++samples_;
}

double ConvectionProfile::mean_vy(int b) const {
  return count_[b] > 0 ? sum_[b] / double(count_[b]) : std::numeric_limits<double>::quiet_NaN();
}

double ConvectionProfile::centre_vy() const {
  if (bins() != 3) throw std::logic_error("ConvectionProfile: centre/walls need 3 bins");
  return mean_vy(1);
}

double ConvectionProfile::walls_vy() const {
  if (bins() != 3) throw std::logic_error("ConvectionProfile: centre/walls need 3 bins");
  return 0.5 * (mean_vy(0) + mean_vy(2));
}

double ConvectionProfile::convection_index() const { return centre_vy() - walls_vy(); }

}  // namespace bedlab
