// A saved HDF5 run (core/io SnapshotReader) as a list of frames for the replay scrubber.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "model/frame.h"
#include "views/chart_scene.h"

namespace bedlab {
class SnapshotReader;
}

namespace bedlab::gui {

class ReplaySource {
 public:
  explicit ReplaySource(const std::string& path);  // throws InputError (see SnapshotReader)
  ~ReplaySource();
  std::size_t count() const;
  double time_s(std::size_t i) const { return times_[i]; }
  std::shared_ptr<const Frame> frame(std::size_t i) const;  // caches the last one read
  // Pressure drop vs time over all snapshots (empty series when the run had no gas).
  const views::Series& pressure_series() const { return dp_; }
  const std::string& path() const { return path_; }
  std::string note() const;  // salvage note, if the file was torn

 private:
  std::string path_;
  std::unique_ptr<SnapshotReader> reader_;
  std::vector<double> times_;
  views::Series dp_;
  mutable std::size_t cached_index_ = std::size_t(-1);
  mutable std::shared_ptr<const Frame> cached_;
};

}  // namespace bedlab::gui
