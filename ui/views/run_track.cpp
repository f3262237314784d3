#include "views/run_track.h"

#include <cstdio>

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
    add_metrics(metrics_, f.time_s, f.diagnostics);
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
  CompareSide s = metrics_;
  s.title = compare_title(frame_at(t_s), name_);
  // Past the run's last snapshot the bed stays at it: say so, or it reads as the clock's time.
  if (count() > 0 && t_s > end_time_s() + 1e-9) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "   [ends at t = %.3f s]", end_time_s());
    s.title += buf;
  }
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
