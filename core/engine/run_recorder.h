// Records a run's diagnostics as time series and reduces them to the figures of summary.json:
// time averages over the declared window, the dP(U) table of a sweep and U_mf rising/falling.
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

#include "scene/fields.h"
#include "scene/scene.h"

namespace bedlab {

struct Sample {
  double time_s = 0;
  double inlet_velocity_m_per_s = 0;
  std::map<std::string, double> values;
};

class RunRecorder {
 public:
  explicit RunRecorder(const Scene& scene) : scene_(scene) {}
  void add(Sample s) {
    for (const auto& kv : s.values) keys_.insert(kv.first);
    samples_.push_back(std::move(s));
  }
  const std::vector<Sample>& samples() const { return samples_; }
  const Scene& scene() const { return scene_; }
  // Mean of `key` over samples with t >= from_s (NaN if none).
  double mean(const std::string& key, double from_s) const;
  // Column names (time, U, then every diagnostic seen), for CSV.
  std::vector<std::string> columns() const;
  // The figures: time averages, and for sweeps/steps the dP(U) table and U_mf.
  Json summary() const;

  // Bed weight minus buoyancy over the cross-section (x * z), Pa: the fluidised plateau.
  double weight_per_area_Pa() const;

 private:
  const Scene& scene_;
  std::vector<Sample> samples_;
  std::set<std::string> keys_;  // every diagnostic seen so far (columns() per sample stays O(keys))
};

// U_mf from a dP(U) branch: the U where dP first reaches `fraction` of the plateau, interpolated
// linearly between levels (rising: scanning upwards; falling: scanning downwards from the top).
double minimum_fluidisation_velocity(const std::vector<double>& u, const std::vector<double>& dp, double plateau_Pa,
                                     double fraction = 0.95);

}  // namespace bedlab
