#include "views/run_files.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/errors.h"
#include "views/frame_quantities.h"

namespace bedlab::views {

std::string run_snapshots_file(const std::string& path, const std::string& field) {
  namespace fs = std::filesystem;
  if (fs::is_directory(path)) {
    const fs::path f = fs::path(path) / "snapshots.h5";
    if (!fs::exists(f)) throw InputError(field, "\"" + path + "\" is a folder without snapshots.h5 (not a run directory)");
    return f.string();
  }
  if (!fs::exists(path)) throw InputError(field, "\"" + path + "\" does not exist (give a run directory or its snapshots.h5)");
  return path;
}

std::string run_directory(const std::string& snapshots_file) {
  const auto p = std::filesystem::path(snapshots_file).parent_path();
  return p.empty() ? "." : p.string();
}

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
void widen(std::optional<ColourRange>& acc, const std::optional<ColourRange>& r) {
  if (!r) return;
  if (!acc) acc = r;
  else acc = ColourRange{std::min(acc->lo, r->lo), std::max(acc->hi, r->hi)};
}
}  // namespace

void RangeAccumulator::add(const Frame& f, const ViewOptions& o) {
  if (o.colour_by != ColourBy::IdStripes)
    widen(particles_, robust_range(particle_values(f, o.colour_by, o.id_stripes), is_signed(o.colour_by)));
  if (auto s = slice_for(f, o)) widen(slice_, robust_range(slice_values(*s, o.slice_field), is_signed(o.slice_field)));
}

void RangeAccumulator::apply_to(ViewOptions& o) const {
  auto valid = [](const ColourRange& r) { return r.hi > r.lo; };
  if (!o.particle_range && particles_ && valid(*particles_)) o.particle_range = particles_;
  if (!o.slice_range && slice_ && valid(*slice_)) o.slice_range = slice_;
}

}  // namespace bedlab::views
