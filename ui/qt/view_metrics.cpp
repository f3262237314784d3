#include "qt/view_metrics.h"

namespace bedlab::gui {

void ViewMetrics::frame_drawn(std::uint64_t commands_applied) {
  const auto now = Clock::now();
  ++frames_;
  ++window_frames_;
  const double w = std::chrono::duration<double>(now - window_start_).count();
  if (w >= 1.0) {
    fps_ = window_frames_ / w;
    window_frames_ = 0;
    window_start_ = now;
  }
  if (pending_seq_ != 0 && commands_applied >= pending_seq_) {
    latencies_ms_.push_back(std::chrono::duration<double, std::milli>(now - pending_since_).count());
    pending_seq_ = 0;
  }
}

void ViewMetrics::u_posted(std::uint64_t seq) {
  if (pending_seq_ == 0) pending_since_ = Clock::now();  // a drag: time from its first move
  pending_seq_ = seq;
}

}  // namespace bedlab::gui
