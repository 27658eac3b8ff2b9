// Which trigonometric variables the LPs may leave out (objectives_without_redundant_trigonometry).
#include <gtest/gtest.h>

#include <cmath>

#include "allgrasp/system/AngleArc.hpp"
#include "allgrasp/system/MinibexReader.hpp"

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

TEST(AngleObjectives, CosineOrSineLeftOutPerAngle) {
  const PolynomialSystem s = read_minibex(R"(Variables
  x in [-1, 1]; p in [-1.570796327, 1.570796327]; q in [0.5, 3]; r in [0, 6.3];
Constraints
  x*cos(p) + sin(q) + cos(r)*sin(r) + sin(p)*cos(q) + sin(r) = 0.5;
end)");
  ASSERT_EQ(s.angles().size(), 3u);
  const std::vector<char> objectives = objectives_without_redundant_trigonometry(s);
  ASSERT_EQ(objectives.size(), s.original_count());
  EXPECT_EQ(objectives[0], 1);                     // x
  EXPECT_EQ(objectives[s.angles()[0].cosine], 0);  // p: the sine is monotone
  EXPECT_EQ(objectives[s.angles()[0].sine], 1);
  EXPECT_EQ(objectives[s.angles()[1].cosine], 1);  // q: only the cosine is
  EXPECT_EQ(objectives[s.angles()[1].sine], 0);
  EXPECT_EQ(objectives[s.angles()[2].cosine], 1);  // r: a full turn, neither
  EXPECT_EQ(objectives[s.angles()[2].sine], 1);
}

TEST(AngleObjectives, NothingToLeaveOutGivesAnEmptyMask) {
  EXPECT_TRUE(objectives_without_redundant_trigonometry(
                  read_minibex("Variables x in [-1, 1]; t in [0, 6.3];\n"
                               "Constraints x*cos(t) + sin(t) = 0.5; end"))
                  .empty());
  EXPECT_TRUE(objectives_without_redundant_trigonometry(
                  read_minibex("Variables x in [-1, 1];\nConstraints x^2 = 0.5; end"))
                  .empty());
}

}  // namespace
}  // namespace allgrasp
