#include "views/figure1_chart.h"

#include <algorithm>
#include <cstdio>

#include "common/correlations.h"

namespace bedlab::views {

std::vector<Series> figure1_series(const std::vector<SweepPoint>& sweep, const std::vector<ErgunBed>& beds,
                                   const GasAndParticle& g, double weight_per_area_Pa) {
  Series up{"rising", {}, {}, series_colour(0), true}, down{"falling", {}, {}, series_colour(3), true};
  double u_max = 0;
  for (const auto& p : sweep) {
    auto& dst = p.rising ? up : down;
    dst.x.push_back(p.inlet_velocity_m_per_s);
    dst.y.push_back(p.pressure_drop_Pa);
    u_max = std::max(u_max, p.inlet_velocity_m_per_s);
  }
  std::vector<Series> all{up, down};
  int colour = 4;
  for (const auto& b : beds) {
    char name[96];
    std::snprintf(name, sizeof name, "Ergun, %s eps = %.3f, H = %.1f mm", b.label.c_str(), b.void_fraction, b.height_m * 1e3);
    Series c{name, {}, {}, series_colour(colour++), false};
    for (int k = 0; k <= 50; ++k) {
      const double u = u_max * k / 50.0;
      const double dp = b.height_m * ergun_pressure_gradient_Pa_per_m(u, b.void_fraction, g.diameter_m, g.viscosity_Pa_s,
                                                                      g.density_kg_per_m3);
      if (weight_per_area_Pa > 0 && dp > 2.5 * weight_per_area_Pa) break;
      c.x.push_back(u);
      c.y.push_back(dp);
    }
    all.push_back(c);
  }
  return all;
}

}  // namespace bedlab::views
