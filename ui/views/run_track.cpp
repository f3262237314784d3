#include "views/run_track.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "io/hdf5_snapshots.h"
#include "views/run_files.h"

namespace bedlab::views {

RunTrack::RunTrack(const std::string& path, const std::string& field) : file_(run_snapshots_file(path, field)) {
  reader_ = std::make_unique<SnapshotReader>(file_);
  if (reader_->count() == 0) throw InputError(field, "\"" + file_ + "\" holds no snapshot");
  times_ = reader_->times();
  const Json scene = reader_->scene_json();
  if (scene.is_object() && scene.contains("name") && scene["name"].is_string()) name_ = scene["name"].get<std::string>();
  for (std::size_t i = 0; i < reader_->count(); ++i) {
    const Frame& f = frame(i);
    auto c = f.diagnostics.find("convection_index_m_per_s");
    if (c != f.diagnostics.end() && std::isfinite(c->second)) {
      convection_.x.push_back(f.time_s);
      convection_.y.push_back(1e3 * c->second);
    }
    auto b = f.diagnostics.find("bubble_area_fraction");
    if (b != f.diagnostics.end() && std::isfinite(b->second)) {
      bubbles_.x.push_back(f.time_s);
      bubbles_.y.push_back(100 * b->second);
    }
  }
}

RunTrack::~RunTrack() = default;

const Frame& RunTrack::frame(std::size_t i) const {
  if (i != cached_) {
    frame_ = reader_->frame(i);
    cached_ = i;
  }
  return frame_;
}

const Frame& RunTrack::frame_at(double t_s) const { return frame(reader_->index_at_time(t_s)); }

CompareSide RunTrack::side_at(double t_s) const {
  CompareSide s;
  s.title = compare_title(frame_at(t_s), name_);
  s.convection = convection_;
  s.bubbles = bubbles_;
  return s;
}

std::vector<double> merged_times(const RunTrack& a, const RunTrack& b) {
  std::vector<double> t = a.times();
  t.insert(t.end(), b.times().begin(), b.times().end());
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end(), [](double x, double y) { return std::abs(x - y) < 1e-9; }), t.end());
  return t;
}

}  // namespace bedlab::views
