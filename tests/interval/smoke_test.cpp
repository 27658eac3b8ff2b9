#include <gtest/gtest.h>
#include "allgrasp/interval/Interval.hpp"
#include "allgrasp/interval/DecimalConversion.hpp"
using namespace allgrasp;
TEST(Smoke, Add) {
  Interval a = *parse_decimal("0.1");
  EXPECT_LT(a.lo(), a.hi());
  EXPECT_EQ(format_lower_bound(a.lo()), "0.1");
  EXPECT_EQ(format_upper_bound(a.hi()), "0.1");
  EXPECT_TRUE((Interval(1.0) / Interval(3.0)).width() > 0);
  EXPECT_TRUE((Interval(1.0) + Interval(2.0)).is_point());
}
