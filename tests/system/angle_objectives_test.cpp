// Which trigonometric variables the LPs may leave out (redundant_trigonometry).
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

TEST(AngleObjectives, UnitCirclesCountAsAngles) {
  // u as declared: the last equation would define it from the others (with_defined_variables).
  MinibexOptions as_declared;
  as_declared.defined_variables = false;
  const PolynomialSystem s = read_minibex(R"(Variables
  c in [-1, 1]; s in [-1, 1]; u in [-2, 2]; v in [-2, 2]; w in [-2, 2]; t in [0, 1];
  p in [-1, 1]; q in [-1, 1];
Constraints
  c^2 + s^2 = 1;       // a circle
  u^2 + v^2 = 2;       // radius sqrt(2): not
  2*p^2 + 2*q^2 = 2;   // a circle, scaled
  u^2 + w^2 = 1;       // a circle, but u is taken by none yet: counts
  c^2 + w^2 = 1;       // c and w are taken
  c*s + u + w*cos(t) = 0.5;
end)",
                                          "test.mbx", as_declared);
  const std::vector<AngleVariable> pairs = trigonometric_pairs(s);
  ASSERT_EQ(pairs.size(), 4u);
  EXPECT_EQ(pairs[0].name, "t");  // the system's own angle first
  const auto index = [&](const char* name) { return *s.find(name); };
  EXPECT_EQ(pairs[1].cosine, index("c"));
  EXPECT_EQ(pairs[1].sine, index("s"));
  EXPECT_FALSE(pairs[1].domain.is_bounded());
  EXPECT_EQ(pairs[2].cosine, index("p"));
  EXPECT_EQ(pairs[2].sine, index("q"));
  EXPECT_EQ(pairs[3].cosine, index("u"));
  EXPECT_EQ(pairs[3].sine, index("w"));
}

}  // namespace
}  // namespace allgrasp
