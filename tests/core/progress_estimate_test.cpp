// The time a stage still needs, from its own rate: exact at a constant rate, measured from the
// stage's first report, silent where it cannot know, afresh when the stage runs again.
#include "core/progress_estimate.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

TEST(ProgressEstimate, AConstantRateGivesTheExactTimeLeft) {
  ProgressEstimate e;
  EXPECT_FALSE(e.remaining(100, 0, 1000));   // the first report: no rate yet
  EXPECT_FALSE(e.remaining(101, 10, 1000));  // under two seconds of it
  ASSERT_TRUE(e.remaining(104, 40, 1000));   // 40 in 4 s: 960 more take 96 s
  EXPECT_DOUBLE_EQ(*e.remaining(104, 40, 1000), 96);
  EXPECT_DOUBLE_EQ(*e.remaining(110, 100, 1000), 90);
  EXPECT_FALSE(e.remaining(200, 1000, 1000));  // done
}

TEST(ProgressEstimate, SilentWithoutATotalOrWithoutProgress) {
  ProgressEstimate unknown, stuck;
  unknown.remaining(0, 0, 0);
  EXPECT_FALSE(unknown.remaining(10, 50, 0));
  stuck.remaining(0, 5, 100);
  EXPECT_FALSE(stuck.remaining(60, 5, 100));  // nothing done since the first report
}

TEST(ProgressEstimate, TheStageRunAgainStartsAfresh) {
  ProgressEstimate e;
  e.remaining(0, 0, 10);
  EXPECT_DOUBLE_EQ(*e.remaining(5, 5, 10), 5);
  EXPECT_FALSE(e.remaining(100, 1, 10));       // the next run of the stage: its first report
  EXPECT_DOUBLE_EQ(*e.remaining(104, 3, 10), 14);  // 2 in 4 s: 7 more take 14 s
}

TEST(ProgressEstimate, SaysItInSecondsMinutesOrHours) {
  EXPECT_EQ(ProgressEstimate::text(39.2), "about 40 s left");
  EXPECT_EQ(ProgressEstimate::text(700), "about 12 min left");
  EXPECT_EQ(ProgressEstimate::text(12600), "about 3.5 h left");
}

}  // namespace
}  // namespace apart
