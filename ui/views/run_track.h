// A saved run opened for the views: its snapshots, their times and the time series a
// comparison draws under the bed (convection index, bubble metric). Both hosts use it
// (bedlab-cli render --compare, bedlab --compare).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "model/frame.h"
#include "views/compare_scene.h"

namespace bedlab {
class SnapshotReader;
}

namespace bedlab::views {

class RunTrack {
 public:
  // `path`: a run directory or its snapshots.h5. Throws InputError(field) naming the path.
  RunTrack(const std::string& path, const std::string& field);
  ~RunTrack();
  std::size_t count() const { return times_.size(); }
  const std::vector<double>& times() const { return times_; }
  double end_time_s() const { return times_.empty() ? 0 : times_.back(); }
  const Frame& frame(std::size_t i) const;     // caches the last one read
  const Frame& frame_at(double t_s) const;      // the snapshot nearest t_s
  // Title (model, U of the snapshot nearest t_s, scene name; past the last snapshot also
  // "[ends at t = ...]") and the series under the bed.
  CompareSide side_at(double t_s) const;
  const std::string& file() const { return file_; }
  const std::string& scene_name() const { return name_; }

 private:
  std::string file_, name_;
  std::unique_ptr<SnapshotReader> reader_;
  std::vector<double> times_;
  CompareSide metrics_;  // the convection index and bubble metric of every snapshot
  mutable std::size_t cached_ = std::size_t(-1);
  mutable Frame frame_;
};

// Union of two runs' snapshot times, sorted, for one scrubber over both.
std::vector<double> merged_times(const RunTrack& a, const RunTrack& b);

}  // namespace bedlab::views
