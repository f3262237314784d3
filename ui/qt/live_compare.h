// Two scenes run live side by side (bedlab --compare-live): each in its own SolverRunner, the
// two locked to the same simulated time (runner/lock_step.h: they meet every kMeetEvery_s), one
// inlet velocity sent to both. Picks the pair of snapshots to show (the same meeting point on
// both sides whenever both have published it), writes the one clock, and collects each bed's
// convection index and bubble metric over time from its runner's history. No widgets, no VTK:
// MainWindow draws what this picks with views::CompareScene.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "runner/solver_runner.h"
#include "scene/scene.h"
#include "views/compare_scene.h"

namespace bedlab::gui {

class LiveCompare {
 public:
  // Simulated time between the beds' meeting points (one shown frame each).
  static constexpr double kMeetEvery_s = 5e-4;
  static constexpr const char* kSideName[2] = {"left", "right"};

  // Builds both simulations on their threads, paused. `name`: what the titles call each bed.
  // Throws InputError naming the bed (SCENE_A / SCENE_B) when a scene cannot be built.
  LiveCompare(Scene a, Scene b, const std::array<std::string, 2>& name);
  ~LiveCompare();  // stops and joins both solver threads

  void play(bool on);
  void step();            // both beds on to their next meeting point, then paused
  void reset(double u);   // both scenes afresh, keeping the slider's U
  void set_inlet_velocity(double u);  // the same SI value to both
  // Slider range for both: the larger single-scene range (twice the scheduled U, at least
  // 1 m/s), at most kMaxInletVelocity_m_per_s. Values a scene refuses are reported by refusal().
  double u_max_m_per_s() const { return u_max_; }

  // Takes the runners' newest snapshots and history; true when the pair to show changed.
  bool poll();
  const runner::Published& shown(int i) const { return *side_[std::size_t(i)].shown; }
  double clock_s() const;           // the earlier of the two shown times
  std::string clock_text() const;   // "t = 0.0125 s (both beds)", or both times and who is ahead
  std::array<views::CompareSide, 2> sides() const;  // titles (model, U, name) and series
  // Empty, or which bed refused the last U and why (the field and its allowed range).
  const std::string& refusal() const { return refusal_; }
  runner::SolverRunner& runner(int i) { return *side_[std::size_t(i)].runner; }
  const std::string& name(int i) const { return side_[std::size_t(i)].name; }

 private:
  struct Side {
    std::string name;
    std::unique_ptr<runner::SolverRunner> runner;
    std::shared_ptr<const runner::Published> latest, shown;
    std::uint64_t serial = 0, cursor = 0, generation = 0;
    views::CompareSide metrics;
    std::uint64_t u_seq = 0;  // the last set-U command and its value
    double u_wanted = 0;
  };
  void take(Side& s);
  void check_u(int i);
  std::shared_ptr<runner::LockStep> lock_;
  std::array<Side, 2> side_;
  double u_max_ = 1;
  std::array<std::string, 2> refused_;
  std::string refusal_;
};

}  // namespace bedlab::gui
