// The progress line of long runs: speed = simulated time this process advanced / its wall time,
// ETA = simulated time left / speed. A resumed run starts at its checkpoint time, so its speed
// must not count the simulated time of the processes before it.
#include <gtest/gtest.h>

#include "progress.h"

using bedlab::cli::progress_estimate;

TEST(Progress, FreshRunSpeedAndEta) {
  // 0.1 of 1.25 simulated s in 1000 wall s: 1e-4 sim s per wall s, 11 500 wall s left.
  const auto e = progress_estimate(0.0, 0.1, 1.25, 1000.0);
  EXPECT_NEAR(e.fraction, 0.08, 1e-12);
  EXPECT_NEAR(e.speed, 1e-4, 1e-16);
  EXPECT_NEAR(e.eta_s, 11500.0, 1e-6);
}

TEST(Progress, ResumedRunCountsOnlyWhatThisProcessAdvanced) {
  // Resumed at 0.35 s: after 100 wall s it is at 0.358 s, so 8e-5 sim s per wall s and
  // (1.25 - 0.358) / 8e-5 = 11 150 wall s left (counting from t = 0 would claim 3.6e-3 and 249 s).
  const auto e = progress_estimate(0.35, 0.358, 1.25, 100.0);
  EXPECT_NEAR(e.fraction, 0.2864, 1e-12);
  EXPECT_NEAR(e.speed, 8e-5, 1e-15);
  EXPECT_NEAR(e.eta_s, 11150.0, 1e-6);
}

TEST(Progress, NoEstimateBeforeAnyProgress) {
  const auto e = progress_estimate(0.35, 0.35, 1.25, 0.0);
  EXPECT_EQ(e.speed, 0.0);
  EXPECT_EQ(e.eta_s, 0.0);
}
