// Krawczyk's operator in midpoint-radius arithmetic (KrawczykOperator::apply) keeps every
// solution in the box: on random square and under-determined systems built around a known
// point, boxes wide enough that K only narrows them (most are not certified), and the
// solutions in each box found by Newton's method from random points of it. A radius without the
// Jacobian's spread cuts such solutions off near the boundary of the image (terms at rounding
// level, such as that of C f(y), are below what solutions found in floating point can show).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "allgrasp/solver/Krawczyk.hpp"
#include "solver_test_support.hpp"

namespace allgrasp {
namespace {

using test::Rng;

TEST(KrawczykEnclosure, ImageKeepsEverySolutionInTheBox) {
  Rng rng(2026);
  int solutions = 0, narrowed = 0, near_edge = 0;
  for (int k = 0; k < 90; ++k) {
    test::PlantedOptions o;
    o.variables = 3 + k % 4;
    o.equations = o.variables - (k / 4) % 3;  // points, curves and surfaces
    if (o.equations < 1) o.equations = 1;
    o.degree = 2;
    const test::Planted planted = test::planted_system(rng, o);
    const KrawczykOperator op(planted.system);
    ASSERT_TRUE(op.contracts());
    for (double width : {0.02, 0.1, 0.3}) {
      std::vector<Interval> v;
      for (double p : planted.point) {
        const double a = test::uniform(rng, 0.05, 0.95) * width;
        v.emplace_back(p - a, p + width - a);
      }
      const Box box(v);
      const auto result = op.apply(box);
      if (!result.image.is_empty() && result.image.max_width() < 0.999 * box.max_width())
        ++narrowed;
      const std::vector<int> dependent = test::dependent_variables(o.variables, result.parameters);
      for (int trial = 0; trial < 30; ++trial) {
        std::vector<double> x(planted.point.size());
        for (std::size_t j = 0; j < x.size(); ++j)
          x[j] = test::uniform(rng, box[j].lo(), box[j].hi());
        const auto solution = test::solve_for_dependent(planted.system, x, dependent, 50, 1e-14);
        if (!solution || !box.contains(*solution)) continue;
        ++solutions;
        ASSERT_FALSE(result.image.is_empty()) << k << ": K emptied a box holding a solution";
        for (int j : dependent) {
          const Interval& image = result.image[j];
          // Newton's solution is exact to a few units in the last place.
          const double slack = 1e-14 * (1 + std::fabs((*solution)[j]));
          EXPECT_TRUE(Interval(image.lo() - slack, image.hi() + slack).contains((*solution)[j]))
              << k << ": a solution outside K's image in x" << j;
          if (std::min((*solution)[j] - image.lo(), image.hi() - (*solution)[j]) <
              0.05 * image.width())
            ++near_edge;
        }
      }
    }
  }
  // The test has teeth: many solutions, images narrower than the boxes, and solutions close to
  // the images' edges, where a radius too small would show.
  EXPECT_GT(solutions, 1000);
  EXPECT_GT(narrowed, 60);
  EXPECT_GT(near_edge, 50);
}

}  // namespace
}  // namespace allgrasp
