// Which trigonometric variables the LPs may leave out (redundant_trigonometry).
#include <gtest/gtest.h>

#include <cmath>

#include "allgrasp/system/AngleArc.hpp"

namespace allgrasp {
namespace {

TEST(AngleObjectives, MonotoneRanges) {
  EXPECT_TRUE(sine_monotone_over(Interval(-M_PI / 2, M_PI / 2)));
  EXPECT_TRUE(sine_monotone_over(Interval(-1.570796327, 1.570796327)));  // nine decimals
  EXPECT_TRUE(sine_monotone_over(Interval(2, 4)));                       // within [pi/2, 3 pi/2]
  EXPECT_FALSE(sine_monotone_over(Interval(1, 2)));                      // across pi/2
  EXPECT_FALSE(sine_monotone_over(Interval(-4, -1)));                    // across -pi/2
  EXPECT_TRUE(cosine_monotone_over(Interval(0, M_PI)));
  EXPECT_TRUE(cosine_monotone_over(Interval(-3, -0.5)));
  EXPECT_FALSE(cosine_monotone_over(Interval(-0.5, 0.5)));
  EXPECT_FALSE(sine_monotone_over(Interval(0, 2 * M_PI)));
  EXPECT_FALSE(cosine_monotone_over(Interval(0, 2 * M_PI)));
  EXPECT_FALSE(sine_monotone_over(Interval::entire()));
}

TEST(AngleObjectives, TheFlatterOfTwoMonotoneOnesIsLeftOut) {
  using R = RedundantTrigonometry;
  EXPECT_EQ(redundant_trigonometry(Interval(-M_PI / 2, M_PI / 2)), R::kCosine);  // sine only
  EXPECT_EQ(redundant_trigonometry(Interval(0.5, 3)), R::kSine);                 // cosine only
  EXPECT_EQ(redundant_trigonometry(Interval(0, 6.3)), R::kNeither);              // a full turn
  EXPECT_EQ(redundant_trigonometry(Interval(-1, 1.8)), R::kNeither);             // across 0, pi/2
  // Both monotone: near 0 the cosine is flat, near pi/2 the sine.
  EXPECT_EQ(redundant_trigonometry(Interval(0.1, 0.3)), R::kCosine);
  EXPECT_EQ(redundant_trigonometry(Interval(1.3, 1.5)), R::kSine);
  EXPECT_EQ(redundant_trigonometry(Interval(3.3, 3.5)), R::kCosine);  // just past pi
  EXPECT_EQ(redundant_trigonometry(Interval(-1.5, -1.3)), R::kSine);
  EXPECT_EQ(redundant_trigonometry(Interval(0, M_PI / 2)), R::kCosine);  // a tie
  EXPECT_EQ(redundant_trigonometry(Interval(-M_PI / 2, 0)), R::kCosine);
}

TEST(AngleObjectives, AtMostOneOfAPairIsLeftOut) {
  std::vector<char> objectives(4, 1);
  EXPECT_TRUE(leave_out_redundant_trigonometry(objectives, 1, 2, Interval(0.1, 0.3)));
  EXPECT_EQ(objectives, (std::vector<char>{1, 0, 1, 1}));
  // The same pair again (a coupled joint), over a range where the sine would go: kept.
  EXPECT_FALSE(leave_out_redundant_trigonometry(objectives, 1, 2, Interval(1.3, 1.5)));
  EXPECT_EQ(objectives, (std::vector<char>{1, 0, 1, 1}));
  EXPECT_FALSE(leave_out_redundant_trigonometry(objectives, 0, 3, Interval(0, 6.3)));
  EXPECT_FALSE(leave_out_redundant_trigonometry(objectives, 0, 4, Interval(0.1, 0.3)));
  EXPECT_EQ(objectives, (std::vector<char>{1, 0, 1, 1}));
}

}  // namespace
}  // namespace allgrasp
