// Boxes: emptiness, widths, midpoint, containment, bisection, hull and intersection.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <vector>

#include "allgrasp/interval/Box.hpp"
#include "test_support.hpp"

namespace allgrasp::test {
namespace {

Box random_box(Sampler& sampler, std::size_t size) {
  std::vector<Interval> intervals;
  for (std::size_t i = 0; i < size; ++i) intervals.push_back(sampler.interval());
  return Box(std::move(intervals));
}

TEST(Box, ConstructionAndEmptiness) {
  const Box entire(3);
  ASSERT_EQ(entire.size(), 3u);
  for (const Interval& x : entire) EXPECT_EQ(x, Interval::entire());
  EXPECT_FALSE(entire.is_empty());
  const Box unit(2, Interval(0.0, 1.0));
  EXPECT_EQ(unit[1], Interval(0.0, 1.0));
  EXPECT_FALSE(Box().is_empty());
  EXPECT_EQ(Box().size(), 0u);

  Box b({Interval(0.0, 1.0), Interval(2.0, 3.0), Interval(4.0, 5.0)});
  EXPECT_FALSE(b.is_empty());
  b[2] = Interval::empty();
  EXPECT_TRUE(b.is_empty());  // one empty component empties the box
  Box c = unit;
  c.set_empty();
  EXPECT_TRUE(c.is_empty());
  EXPECT_EQ(c.size(), 2u);
}

TEST(Box, WidthsAndWidest) {
  const Box b({Interval(0.0, 1.0), Interval(-3.0, 3.0), Interval(5.0), Interval(2.0, 8.0)});
  EXPECT_EQ(b.max_width(), 6.0);
  EXPECT_EQ(b.widest(), 1u);  // ties go to the first
  EXPECT_EQ(b.max_width(1), 1.0);
  EXPECT_EQ(b.widest(1), 0u);
  EXPECT_EQ(b.widest(3), 1u);
  EXPECT_EQ(b.max_width(100), 6.0);
  const Box point({Interval(1.0), Interval(2.0)});
  EXPECT_EQ(point.max_width(), 0.0);
  EXPECT_EQ(point.widest(), 0u);
  const Box unbounded({Interval(0.0, 1.0), Interval(0.0, kInf)});
  EXPECT_EQ(unbounded.max_width(), kInf);
  EXPECT_EQ(unbounded.widest(), 1u);
  EXPECT_EQ(Box().max_width(), 0.0);

  Sampler sampler(901);
  for (int i = 0; i < 5000; ++i) {
    const Box r = random_box(sampler, 1 + sampler.below(6));
    const std::size_t count = 1 + sampler.below(static_cast<int>(r.size()));
    double expected = 0.0;
    for (std::size_t k = 0; k < count; ++k) expected = std::max(expected, r[k].width());
    ASSERT_EQ(r.max_width(count), expected);
    const std::size_t w = r.widest(count);
    ASSERT_LT(w, count);
    ASSERT_EQ(r[w].width(), expected);
    for (std::size_t k = 0; k < w; ++k) ASSERT_LT(r[k].width(), expected);  // first widest
  }
}

TEST(Box, MidpointAndContainment) {
  Sampler sampler(902);
  for (int i = 0; i < 5000; ++i) {
    const Box b = random_box(sampler, 1 + sampler.below(6));
    const std::vector<double> m = b.midpoint();
    ASSERT_EQ(m.size(), b.size());
    for (std::size_t k = 0; k < b.size(); ++k) ASSERT_EQ(m[k], b[k].mid());
    ASSERT_TRUE(b.contains(m));
    std::vector<double> p(b.size());
    for (std::size_t k = 0; k < b.size(); ++k) p[k] = sampler.member(b[k]);
    ASSERT_TRUE(b.contains(p));
    // Moving one coordinate outside a bounded side leaves the box.
    const std::size_t k = sampler.below(static_cast<int>(b.size()));
    if (b[k].hi() < kMax) {
      std::vector<double> q = p;
      q[k] = next_up(b[k].hi());
      ASSERT_FALSE(b.contains(q));
    }
    ASSERT_TRUE(b.contains(b));
    ASSERT_TRUE(b.intersects(b));
  }
  const Box b({Interval(0.0, 1.0), Interval(2.0, 3.0)});
  EXPECT_EQ(b.midpoint(), (std::vector<double>{0.5, 2.5}));
  EXPECT_TRUE(b.contains(std::vector<double>{0.0, 3.0}));
  EXPECT_FALSE(b.contains(std::vector<double>{0.5, 3.5}));
  EXPECT_FALSE(b.contains(std::vector<double>{0.5, 2.5, 7.0}));  // wrong dimension
  EXPECT_FALSE(b.contains(std::vector<double>{}));
  EXPECT_FALSE(Box().contains(std::vector<double>{1.0}));
  EXPECT_TRUE(b.contains(Box({Interval(0.25, 0.5), Interval(2.0)})));
  EXPECT_FALSE(b.contains(Box({Interval(0.25, 1.5), Interval(2.0)})));
  EXPECT_FALSE(b.contains(Box({Interval(0.25, 0.5)})));
  EXPECT_TRUE(b.intersects(Box({Interval(1.0, 5.0), Interval(-1.0, 2.0)})));
  EXPECT_FALSE(b.intersects(Box({Interval(1.0, 5.0), Interval(-1.0, 1.5)})));
  EXPECT_FALSE(b.intersects(Box({Interval(0.0, 1.0), Interval::empty()})));
  EXPECT_FALSE(b.intersects(Box(3)));
}

TEST(Box, BisectionSplitsOneVariableAtItsMidpoint) {
  Sampler sampler(903);
  for (int i = 0; i < 5000; ++i) {
    const Box b = random_box(sampler, 1 + sampler.below(6));
    const std::size_t k = sampler.below(static_cast<int>(b.size()));
    const auto [left, right] = b.bisect(k);
    ASSERT_EQ(left.size(), b.size());
    ASSERT_EQ(right.size(), b.size());
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (j == k) continue;
      ASSERT_EQ(left[j], b[j]);
      ASSERT_EQ(right[j], b[j]);
    }
    const double m = b[k].mid();
    ASSERT_EQ(left[k], Interval(b[k].lo(), m));
    ASSERT_EQ(right[k], Interval(m, b[k].hi()));
    ASSERT_TRUE(b.contains(left) && b.contains(right));
    ASSERT_EQ(hull(left, right), b);
    // Every point of b is in one of the halves.
    std::vector<double> p(b.size());
    for (std::size_t j = 0; j < b.size(); ++j) p[j] = sampler.member(b[j]);
    ASSERT_TRUE(left.contains(p) || right.contains(p));
  }
  // Repeated bisection of the widest variable shrinks the box, also from half-lines.
  Box b({Interval(0.0, kInf), Interval(-1.0, 1.0), Interval(-kInf, kInf)});
  for (int i = 0; i < 120; ++i) {
    const std::size_t w = b.widest();
    const auto halves = b.bisect(w);
    ASSERT_NE(halves.first[w], b[w]) << i << " " << hex(b[w]);
    ASSERT_NE(halves.second[w], b[w]) << i << " " << hex(b[w]);
    b = i % 2 ? halves.first : halves.second;
  }
  EXPECT_LT(b.max_width(), 1e-6);
}

TEST(Box, HullIntersectAndEquality) {
  const Box a({Interval(0.0, 1.0), Interval(2.0, 3.0)});
  const Box b({Interval(0.5, 4.0), Interval(-1.0, 2.5)});
  EXPECT_EQ(hull(a, b), Box({Interval(0.0, 4.0), Interval(-1.0, 3.0)}));
  EXPECT_EQ(intersect(a, b), Box({Interval(0.5, 1.0), Interval(2.0, 2.5)}));
  const Box far({Interval(5.0, 6.0), Interval(2.0, 3.0)});
  EXPECT_TRUE(intersect(a, far).is_empty());
  EXPECT_EQ(hull(a, far), Box({Interval(0.0, 6.0), Interval(2.0, 3.0)}));
  EXPECT_NE(a, b);
  EXPECT_EQ(a, Box({Interval(0.0, 1.0), Interval(2.0, 3.0)}));

  Sampler sampler(904);
  for (int i = 0; i < 5000; ++i) {
    const std::size_t n = 1 + sampler.below(5);
    const Box x = random_box(sampler, n), y = random_box(sampler, n);
    const Box h = hull(x, y), m = intersect(x, y);
    ASSERT_TRUE(h.contains(x) && h.contains(y));
    ASSERT_EQ(m.is_empty(), !x.intersects(y));
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_EQ(h[k], hull(x[k], y[k]));
      ASSERT_EQ(m[k], intersect(x[k], y[k]));
    }
    if (!m.is_empty()) {
      ASSERT_TRUE(x.contains(m) && y.contains(m));
    }
  }
}

TEST(Box, TextForm) {
  std::ostringstream out;
  out << Box({Interval(1.0, 2.0), Interval::empty()});
  EXPECT_EQ(out.str(), "([1, 2], [empty])");
}

}  // namespace
}  // namespace allgrasp::test
