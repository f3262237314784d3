#include "engine/run_recorder.h"

#include <cmath>
#include <limits>

namespace bedlab {

double RunRecorder::mean(const std::string& key, double from_s) const {
  double sum = 0;
  long n = 0;
  for (const auto& s : samples_) {
    if (s.time_s < from_s) continue;
    auto it = s.values.find(key);
    if (it == s.values.end()) continue;
    sum += it->second;
    ++n;
  }
  return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

std::vector<std::string> RunRecorder::columns() const {
  std::vector<std::string> out{"time_s", "inlet_velocity_m_per_s"};
  out.insert(out.end(), keys_.begin(), keys_.end());
  return out;
}

double RunRecorder::weight_per_area_Pa() const {
  // Sum over the particles actually present would need them; use count * nominal mass
  // (the paper-distribution mean volume is within 0.1 % of the nominal one).
  const auto& p = scene_.particles;
  double g = norm(scene_.gravity_m_per_s2);
  double v = nominal_mass_kg(p) / p.density_kg_per_m3;
  double w = p.count * v * (p.density_kg_per_m3 - scene_.gas.density_kg_per_m3) * g;
  return w / (scene_.box_m.x * scene_.box_m.z);
}

double minimum_fluidisation_velocity(const std::vector<double>& u, const std::vector<double>& dp, double plateau_Pa,
                                     double fraction) {
  double target = fraction * plateau_Pa;
  for (std::size_t k = 0; k < u.size(); ++k) {
    if (dp[k] >= target) {
      if (k == 0) return u[0];
      double t = (target - dp[k - 1]) / (dp[k] - dp[k - 1]);
      return u[k - 1] + t * (u[k] - u[k - 1]);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

Json RunRecorder::summary() const {
  Json j = Json::object();
  double from = scene_.output.average_from_s;
  for (const auto& key : columns()) {
    if (key == "time_s" || key == "inlet_velocity_m_per_s") continue;
    double m = mean(key, from);
    if (std::isfinite(m)) j[key] = m;
  }
  j["averaging_window_s"] = {from, samples_.empty() ? 0.0 : samples_.back().time_s};
  if (j.contains("bubble_present")) {  // metrics/bubble_metric.h
    j["bubble_time_fraction"] = j["bubble_present"];
    j["bubble_definition"] =
        "fraction of sampled frames in the window with a void (eps > 0.8 over a 1 d x 1 d window through the full "
        "thickness, eps from the particle volumes) under dense bed (eps < 0.6 above it)";
  }
  if (scene_.gas.model == GasModel::None) return j;
  j["weight_per_area_Pa"] = weight_per_area_Pa();

  const auto& inlet = scene_.gas.inlet;
  if (inlet.kind == "constant") return j;
  // dP(U) table: each plateau averaged over its second half (the first half is the transient).
  Json table = Json::array();
  std::vector<double> u_up, dp_up, u_down, dp_down;
  double end = samples_.empty() ? 0 : samples_.back().time_s;
  auto plateaus = inlet.plateaus(end);
  double u_max = 0;
  for (const auto& p : plateaus) u_max = std::max(u_max, p.velocity_m_per_s);
  bool falling = false;
  for (const auto& p : plateaus) {
    double a = 0.5 * (p.start_s + p.end_s), sum = 0;
    long n = 0;
    for (const auto& s : samples_)
      if (s.time_s >= a && s.time_s < p.end_s && s.values.count("pressure_drop_Pa")) {
        sum += s.values.at("pressure_drop_Pa");
        ++n;
      }
    if (!n) continue;
    double dp = sum / n;
    table.push_back({{"inlet_velocity_m_per_s", p.velocity_m_per_s}, {"pressure_drop_Pa", dp},
                     {"branch", falling ? "falling" : "rising"}, {"samples", n}});
    if (!falling) { u_up.push_back(p.velocity_m_per_s); dp_up.push_back(dp); }
    else { u_down.push_back(p.velocity_m_per_s); dp_down.push_back(dp); }
    if (p.velocity_m_per_s >= u_max) falling = true;
  }
  j["pressure_drop_table"] = table;
  double plateau = weight_per_area_Pa();
  if (!u_up.empty()) j["umf_rising_m_per_s"] = minimum_fluidisation_velocity(u_up, dp_up, plateau);
  if (!u_down.empty()) {
    std::vector<double> u(u_down.rbegin(), u_down.rend()), dp(dp_down.rbegin(), dp_down.rend());
    j["umf_falling_m_per_s"] = minimum_fluidisation_velocity(u, dp, plateau);
  }
  j["umf_definition"] = "U where the plateau-averaged dP first reaches 0.95 x bed weight per area";
  return j;
}

}  // namespace bedlab
