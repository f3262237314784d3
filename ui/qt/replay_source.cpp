#include "qt/replay_source.h"

#include "io/hdf5_snapshots.h"

namespace bedlab::gui {

ReplaySource::ReplaySource(const std::string& path)
    : path_(path), reader_(std::make_unique<SnapshotReader>(path)), times_(reader_->times()) {
  dp_.name = "pressure drop";
  constexpr std::size_t kMaxScan = 4000;  // diagnostics of every snapshot, for the chart
  for (std::size_t i = 0; i < reader_->count() && i < kMaxScan; ++i) {
    const Frame f = reader_->frame(i);
    auto it = f.diagnostics.find("pressure_drop_Pa");
    if (it == f.diagnostics.end()) continue;
    dp_.x.push_back(f.time_s);
    dp_.y.push_back(it->second);
  }
}

ReplaySource::~ReplaySource() = default;

std::size_t ReplaySource::count() const { return reader_->count(); }

std::shared_ptr<const Frame> ReplaySource::frame(std::size_t i) const {
  if (i != cached_index_) {
    cached_ = std::make_shared<const Frame>(reader_->frame(i));
    cached_index_ = i;
  }
  return cached_;
}

std::string ReplaySource::note() const { return reader_->salvage_note(); }

}  // namespace bedlab::gui
