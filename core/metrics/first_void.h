// The "first void" of a run: the first sample at which the bed shows a void of at least
// kFirstVoidMinAreaFraction of its area, after the bed has first been void-free for
// kVoidFreeHoldS of simulated time.
//
// Why the void-free condition. A scene that pours its particles (random fill) starts with gaps
// between the falling particles that the bubble metric (metrics/bubble_metric.h) counts as voids,
// so bubble_present is 1 at t = 0. Those gaps are not gas voids; they close when the pour lands.
// The rule therefore waits until the bed is void-free (bubble_present == 0: the pour's gaps have
// closed) and only counts voids after that. A falling pour is void-free for an instant now and
// then too (a moment with no dense layer above its gaps, so no window counts), hence the hold:
// the void-free stretch must last kVoidFreeHoldS. A scene that starts from a settled packing has
// bubble_present == 0 at t = 0, so its stretch starts at the first sample. A bed that is never
// void-free for the hold (the pour's gaps never close, or a void is present in every sample) has
// no first void: the state stays PourOpen and both times are empty.
//
// The rule, sample by sample (in time order):
//   PourOpen  -> VoidFree  when samples with bubble_present == 0, with no sample with
//                          bubble_present == 1 between them, span at least the hold (so at least
//                          two samples unless the hold is 0); void_free_time_s is the first of them;
//   VoidFree  -> Found     at the first later sample with bubble_area_fraction >= the threshold;
//   Found is final: later samples change nothing.
// Edge cases:
//   - A sample with a non-finite (NaN, missing) bubble_present or bubble_area_fraction is
//     skipped: it neither extends nor breaks a void-free stretch and is never a void.
//   - bubble_present is 0 or 1 in the diagnostics; a value below 0.5 counts as 0.
//   - The void-free samples never count as the void (their area is 0); the first void is always
//     after the sample that completes the hold.
//   - Voids with an area fraction below the threshold (however long they last) do not count.
//   - Samples that end inside a void-free stretch shorter than the hold leave the state PourOpen.
//   - A sample whose time is earlier than the previous sample's starts the rule again from
//     PourOpen (a run reset to an earlier time is a new run).
#pragma once
#include <optional>
#include <vector>

namespace bedlab {

// 5 % of the bed's area (L_x x bed height). A void window covers 1 d x 1 d, so in the teaching
// bed (16 d wide, 15-25 d high while it rises) one window is 0.25-0.4 % and 5 % is 12-20 d^2
// of void windows: as one void, about 4 d across, a gap a viewer sees in the particle view
// rather than a single window at the threshold of the metric.
inline constexpr double kFirstVoidMinAreaFraction = 0.05;

// 5 ms of simulated time. In teach-bubbles (sampled every 0.3 ms) the falling pour is void-free
// for single samples only (< 0.6 ms, at t = 0.011 s and 0.065 s, with gaps of up to 9 % of the
// area before and after), while the landed bed stays void-free for about 20 ms (0.066 to
// 0.087 s) before the gas opens it: 5 ms is well above the first and well below the second.
inline constexpr double kVoidFreeHoldS = 0.005;

struct VoidSample {
  double time_s = 0;
  double bubble_present = 0;        // 0 or 1 (metrics/bubble_metric.h)
  double bubble_area_fraction = 0;  // void-window area / (L_x * bed height)
};

enum class FirstVoidState {
  PourOpen,  // no void-free sample yet: nothing counts
  VoidFree,  // the bed has been void-free; waiting for a void >= the threshold
  Found,     // the first void has been found
};

// Online form: feed the samples one at a time, in time order.
class FirstVoidDetector {
 public:
  explicit FirstVoidDetector(double min_area_fraction = kFirstVoidMinAreaFraction, double hold_s = kVoidFreeHoldS)
      : min_area_(min_area_fraction), hold_s_(hold_s) {}
  // Feeds one sample; returns true exactly once, on the sample that is the first void.
  bool add(const VoidSample& s);
  void reset();

  FirstVoidState state() const { return state_; }
  // Time of the first sample of the void-free stretch that completed the hold (empty while PourOpen).
  std::optional<double> void_free_time_s() const { return void_free_s_; }
  // Time of the first void (empty unless Found).
  std::optional<double> first_void_time_s() const { return void_s_; }
  // The sample that was the first void (meaningful only when Found).
  const VoidSample& first_void() const { return void_sample_; }
  double min_area_fraction() const { return min_area_; }
  double hold_s() const { return hold_s_; }

 private:
  double min_area_, hold_s_;
  FirstVoidState state_ = FirstVoidState::PourOpen;
  std::optional<double> void_free_s_, void_s_;
  std::optional<double> last_time_s_, stretch_start_s_;  // the void-free stretch under way (PourOpen)
  VoidSample void_sample_;
};

struct FirstVoid {
  FirstVoidState state = FirstVoidState::PourOpen;
  std::optional<double> void_free_time_s;  // empty: the bed was never void-free for the hold
  std::optional<double> first_void_time_s; // empty: no first void
};

// The rule over a whole sample list (in time order).
FirstVoid first_void(const std::vector<VoidSample>& samples, double min_area_fraction = kFirstVoidMinAreaFraction,
                     double hold_s = kVoidFreeHoldS);

}  // namespace bedlab
