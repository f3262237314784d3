// The first-void rule (core/metrics/first_void.h) on constructed sample sequences: the online
// detector and the list function, with the expected times read off each sequence by hand
// (threshold 0.05 of the area, void-free hold 0.005 s).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "metrics/first_void.h"

using namespace bedlab;

namespace {

// (t, present, area), shaped like a teach-bubbles run: the pour's gaps with two single-sample
// void-free flickers (0.011 s, 0.065 s), the landed bed void-free from 0.067 s (the hold is
// complete at 0.080 s), the bed rising (voids of 3 % and 4.9 %, then exactly 5 % at 0.095 s),
// bubbling on.
std::vector<VoidSample> pour_then_closed_then_void() {
  return {{0.000, 1, 0.036}, {0.011, 0, 0.0},  {0.012, 1, 0.03}, {0.025, 1, 0.20},  {0.050, 1, 0.08},
          {0.065, 0, 0.0},   {0.066, 1, 0.004}, {0.067, 0, 0.0},  {0.070, 0, 0.0},   {0.080, 0, 0.0},
          {0.085, 1, 0.03},  {0.090, 1, 0.049}, {0.095, 1, 0.05}, {0.125, 1, 0.21},  {0.150, 0, 0.0},
          {0.175, 1, 0.59}};
}

}  // namespace

TEST(FirstVoid, ThresholdAndHoldAreTheStatedConstants) {
  EXPECT_EQ(kFirstVoidMinAreaFraction, 0.05);
  EXPECT_EQ(kVoidFreeHoldS, 0.005);
}

TEST(FirstVoid, PourGapsAndFlickersDoNotCountTheFirstVoidFollowsTheClosedBed) {
  // By hand: the void-free samples at 0.011 and 0.065 are single (the next sample has a void),
  // so they span 0 s < 0.005 s; the stretch from 0.067 reaches 0.080 - 0.067 = 0.013 s >= 0.005 s.
  // After it: 0.03 and 0.049 < 0.05, then 0.05 >= 0.05 at t = 0.095.
  const FirstVoid f = first_void(pour_then_closed_then_void());
  EXPECT_EQ(f.state, FirstVoidState::Found);
  ASSERT_TRUE(f.void_free_time_s);
  EXPECT_DOUBLE_EQ(*f.void_free_time_s, 0.067);
  ASSERT_TRUE(f.first_void_time_s);
  EXPECT_DOUBLE_EQ(*f.first_void_time_s, 0.095);
}

TEST(FirstVoid, WithoutTheHoldAPourFlickerWouldArmTheRule) {
  // Hold 0: the flicker at 0.011 arms it, and the pour gap of 0.20 at 0.025 is taken for the void.
  const FirstVoid f = first_void(pour_then_closed_then_void(), kFirstVoidMinAreaFraction, 0.0);
  EXPECT_DOUBLE_EQ(*f.void_free_time_s, 0.011);
  EXPECT_DOUBLE_EQ(*f.first_void_time_s, 0.025);
}

TEST(FirstVoid, OnlineDetectorFiresOnceOnTheFirstVoidSample) {
  FirstVoidDetector d;
  std::vector<int> fired;
  const auto s = pour_then_closed_then_void();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (d.add(s[i])) fired.push_back(int(i));
    // The states by hand: PourOpen up to sample 8 (0.070 s), VoidFree from sample 9 (0.080 s,
    // the hold complete) to 11, Found from sample 12 (0.095 s) on.
    const FirstVoidState want = i < 9 ? FirstVoidState::PourOpen : i < 12 ? FirstVoidState::VoidFree : FirstVoidState::Found;
    EXPECT_EQ(d.state(), want) << "sample " << i;
  }
  EXPECT_EQ(fired, std::vector<int>{12});  // later voids (0.21, 0.59) and the re-closing at 0.15 change nothing
  EXPECT_DOUBLE_EQ(*d.first_void_time_s(), 0.095);
  EXPECT_DOUBLE_EQ(d.first_void().bubble_area_fraction, 0.05);
  EXPECT_DOUBLE_EQ(*d.void_free_time_s(), 0.067);
}

TEST(FirstVoid, NeverVoidFreeMeansNoFirstVoidAndSaysSo) {
  // Present in every sample, areas well above 5 %: the pour never closed, nothing counts.
  const FirstVoid a = first_void({{0.0, 1, 0.3}, {0.1, 1, 0.5}, {0.2, 1, 0.4}, {0.3, 1, 0.2}});
  EXPECT_EQ(a.state, FirstVoidState::PourOpen);
  EXPECT_FALSE(a.void_free_time_s);
  EXPECT_FALSE(a.first_void_time_s);
  // Single void-free samples between voids only (each stretch spans 0 s): never void-free either.
  const FirstVoid b = first_void({{0.0, 1, 0.3}, {0.01, 0, 0.0}, {0.02, 1, 0.3}, {0.03, 0, 0.0}, {0.04, 1, 0.5}});
  EXPECT_EQ(b.state, FirstVoidState::PourOpen);
  EXPECT_FALSE(b.void_free_time_s);
  EXPECT_FALSE(b.first_void_time_s);
  // The samples end inside a void-free stretch of 0.002 s < 0.005 s: still PourOpen.
  const FirstVoid c = first_void({{0.0, 1, 0.2}, {0.010, 0, 0.0}, {0.012, 0, 0.0}});
  EXPECT_EQ(c.state, FirstVoidState::PourOpen);
  EXPECT_FALSE(c.void_free_time_s);
}

TEST(FirstVoid, StartingClosedTheStretchStartsAtTheFirstSample) {
  // A settled packing: present 0 from t = 0; the hold is complete at 0.006 (>= 0.005), so the
  // void-free time is 0; 0.049 < 0.05 at 0.01, the first void is 0.07 at 0.02.
  const FirstVoid f =
      first_void({{0.0, 0, 0.0}, {0.002, 0, 0.0}, {0.006, 0, 0.0}, {0.01, 1, 0.049}, {0.02, 1, 0.07}, {0.03, 1, 0.1}});
  EXPECT_EQ(f.state, FirstVoidState::Found);
  EXPECT_DOUBLE_EQ(*f.void_free_time_s, 0.0);
  EXPECT_DOUBLE_EQ(*f.first_void_time_s, 0.02);
}

TEST(FirstVoid, VoidsBelowTheThresholdOnlyNeverCount) {
  // Void-free from 0.05 (hold complete at 0.06); afterwards voids of 1-4.9 % come and go: armed, never found.
  const FirstVoid f = first_void(
      {{0.0, 1, 0.2}, {0.05, 0, 0.0}, {0.06, 0, 0.0}, {0.1, 1, 0.01}, {0.15, 1, 0.049}, {0.2, 0, 0.0}, {0.25, 1, 0.04}});
  EXPECT_EQ(f.state, FirstVoidState::VoidFree);
  EXPECT_DOUBLE_EQ(*f.void_free_time_s, 0.05);
  EXPECT_FALSE(f.first_void_time_s);
}

TEST(FirstVoid, MissingValuesAreSkippedAndAnEarlierTimeStartsAgain) {
  FirstVoidDetector d;
  d.add({0.0, 1, 0.1});
  d.add({0.01, NAN, NAN});  // a sample without the metric neither closes the pour nor is a void
  EXPECT_EQ(d.state(), FirstVoidState::PourOpen);
  d.add({0.02, 0, 0.0});
  d.add({0.025, NAN, NAN});  // nor breaks a void-free stretch
  d.add({0.03, 0, 0.0});     // 0.03 - 0.02 = 0.01 >= 0.005
  EXPECT_EQ(d.state(), FirstVoidState::VoidFree);
  EXPECT_DOUBLE_EQ(*d.void_free_time_s(), 0.02);
  EXPECT_TRUE(d.add({0.04, 1, 0.06}));
  EXPECT_EQ(d.state(), FirstVoidState::Found);
  // A run reset to t = 0: the rule starts again from PourOpen.
  EXPECT_FALSE(d.add({0.0, 1, 0.3}));
  EXPECT_EQ(d.state(), FirstVoidState::PourOpen);
  EXPECT_FALSE(d.first_void_time_s());
  EXPECT_FALSE(d.void_free_time_s());
}

TEST(FirstVoid, EmptyListHasNothing) {
  const FirstVoid f = first_void({});
  EXPECT_EQ(f.state, FirstVoidState::PourOpen);
  EXPECT_FALSE(f.void_free_time_s);
  EXPECT_FALSE(f.first_void_time_s);
}
