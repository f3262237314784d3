#include "views/run_files.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/errors.h"
#include "views/frame_quantities.h"

namespace bedlab::views {

namespace {
// [lo, hi] of the central 98 % of v (|v| up to the 99th percentile when symmetric).
std::optional<ColourRange> robust_range(std::vector<float> v, bool symmetric) {
  v.erase(std::remove_if(v.begin(), v.end(), [](float x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::nullopt;
  auto quantile = [&](double q) {
    const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5));
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return double(v[k]);
  };
  if (symmetric) {
    for (float& x : v) x = std::abs(x);
    const double m = quantile(0.99);
    return ColourRange{-m, m};
  }
  const double lo = quantile(0.01), hi = quantile(0.99);
  return ColourRange{lo, hi};
}
double quantile_of(std::vector<double> v, double q) {
  const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}
std::optional<ColourRange> run_range(const std::vector<double>& lo, const std::vector<double>& hi) {
  if (lo.empty()) return std::nullopt;
  ColourRange r{quantile_of(lo, 0.2), quantile_of(hi, 0.8)};
  if (!(r.hi > r.lo)) return std::nullopt;
  return r;
}
}  // namespace

void RangeAccumulator::add(const Frame& f, const ViewOptions& o) {
  if (o.colour_by != ColourBy::IdStripes)
    if (auto r = robust_range(particle_values(f, o.colour_by, o.id_stripes), is_signed(o.colour_by))) {
      p_lo_.push_back(r->lo);
      p_hi_.push_back(r->hi);
    }
  if (auto s = slice_for(f, o))
    if (auto r = robust_range(slice_values(*s, o.slice_field), is_signed(o.slice_field))) {
      s_lo_.push_back(r->lo);
      s_hi_.push_back(r->hi);
    }
}

void RangeAccumulator::apply_to(ViewOptions& o) const {
  if (!o.particle_range) o.particle_range = run_range(p_lo_, p_hi_);
  if (!o.slice_range) o.slice_range = run_range(s_lo_, s_hi_);
}

}  // namespace bedlab::views
