// Measures what the GUI delivers: view frames per second and the latency from a U-slider
// change to the first drawn frame that reflects it (the runner applied the command). Qt-free.
#pragma once
#include <chrono>
#include <cstdint>
#include <vector>

namespace bedlab::gui {

class ViewMetrics {
 public:
  using Clock = std::chrono::steady_clock;
  void frame_drawn(std::uint64_t commands_applied);  // call after each paint with the shown snapshot's seq
  void u_posted(std::uint64_t seq);                   // the U command's sequence number
  double fps() const { return fps_; }                 // over the last window of >= 1 s
  double mean_render_ms() const { return render_ms_; }
  void render_took(double ms) { render_ms_ = render_ms_ == 0 ? ms : 0.9 * render_ms_ + 0.1 * ms; }
  const std::vector<double>& latencies_ms() const { return latencies_ms_; }
  long long frames() const { return frames_; }

 private:
  long long frames_ = 0, window_frames_ = 0;
  Clock::time_point window_start_ = Clock::now();
  double fps_ = 0, render_ms_ = 0;
  std::uint64_t pending_seq_ = 0;
  Clock::time_point pending_since_{};
  std::vector<double> latencies_ms_;
};

}  // namespace bedlab::gui
