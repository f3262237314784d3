// The first-void rule (metrics/first_void.h): PourOpen -> VoidFree (after the hold) -> Found, one
// sample at a time.
#include "metrics/first_void.h"

#include <cmath>

namespace bedlab {

void FirstVoidDetector::reset() {
  state_ = FirstVoidState::PourOpen;
  void_free_s_.reset();
  void_s_.reset();
  last_time_s_.reset();
  stretch_start_s_.reset();
  void_sample_ = {};
}

bool FirstVoidDetector::add(const VoidSample& s) {
  if (last_time_s_ && s.time_s < *last_time_s_) reset();  // a run reset to an earlier time
  last_time_s_ = s.time_s;
  if (!std::isfinite(s.bubble_present) || !std::isfinite(s.bubble_area_fraction)) return false;
  switch (state_) {
    case FirstVoidState::PourOpen:
      if (s.bubble_present >= 0.5) {
        stretch_start_s_.reset();  // a void: the stretch (if any) was too short
        return false;
      }
      if (!stretch_start_s_) stretch_start_s_ = s.time_s;
      if (s.time_s - *stretch_start_s_ >= hold_s_) {
        state_ = FirstVoidState::VoidFree;
        void_free_s_ = stretch_start_s_;
      }
      return false;
    case FirstVoidState::VoidFree:
      if (s.bubble_area_fraction >= min_area_) {
        state_ = FirstVoidState::Found;
        void_s_ = s.time_s;
        void_sample_ = s;
        return true;
      }
      return false;
    case FirstVoidState::Found:
      return false;
  }
  return false;
}

FirstVoid first_void(const std::vector<VoidSample>& samples, double min_area_fraction, double hold_s) {
  FirstVoidDetector d(min_area_fraction, hold_s);
  for (const auto& s : samples)
    if (d.add(s)) break;
  return {d.state(), d.void_free_time_s(), d.first_void_time_s()};
}

}  // namespace bedlab
