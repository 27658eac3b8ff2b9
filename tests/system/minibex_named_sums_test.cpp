// Powers of sums over several variables read as powers of auxiliary variables
// (MinibexOptions::name_powered_sums), and where they stay expanded.
#include <gtest/gtest.h>

#include <string>

#include "allgrasp/system/MinibexReader.hpp"
#include "system_test_support.hpp"

namespace allgrasp {
namespace {

PolynomialSystem read(const std::string& constraints, bool named = true) {
  MinibexOptions options;
  options.name_powered_sums = named;
  options.defined_variables = false;  // the constraints' own variables stay as declared
  return read_minibex("Variables x in [-1, 2]; y in [0, 3]; z in [-1, 1]; w;\nConstraints\n" +
                          constraints + "\nend",
                      "test.mbx", options);
}

int auxiliaries(const PolynomialSystem& s) {
  return static_cast<int>(s.size() - s.original_count());
}

// The system's constraints at (x, y, z, w), each named sum at its sum's value there.
std::vector<Interval> at(const PolynomialSystem& s, const std::vector<double>& xyzw) {
  std::vector<double> point = xyzw;
  point.resize(s.size(), 0.0);
  // Each definition u - sum = 0 is the constraint with u as its one auxiliary variable; the
  // sum's value is minus its value at u = 0.
  for (const auto& c : s.constraints()) {
    std::vector<int> named;
    for (int v : c.polynomial.variables())
      if (v >= static_cast<int>(s.original_count())) named.push_back(v);
    if (named.size() == 1) point[named[0]] = -c.polynomial.evaluate(point).mid();
  }
  return s.evaluate(point);
}

TEST(MinibexNamedSums, ASumOfSquaresGetsAVariablePerSum) {
  const PolynomialSystem s = read("(x*y + z)^2 + (y*z - x)^2 = 1;");
  ASSERT_EQ(auxiliaries(s), 2);
  EXPECT_EQ(s.original_count(), 4u);
  EXPECT_EQ(s.name_of(4), "_sum0");
  EXPECT_EQ(s.name_of(5), "_sum1");
  EXPECT_EQ(s.variable(4).role, VariableRole::kAuxiliary);
  // Domains: the sums' ranges over the box, x y + z in [-4, 7], y z - x in [-5, 4].
  EXPECT_TRUE(s.variable(4).domain.contains(Interval(-4, 7)));
  EXPECT_LT(s.variable(4).domain.width(), 11 + 1e-9);
  EXPECT_TRUE(s.variable(5).domain.contains(Interval(-5, 4)));
  EXPECT_LT(s.variable(5).domain.width(), 9 + 1e-9);
  // Two definitions and the constraint, now of degree 2 in the sums.
  ASSERT_EQ(s.constraints().size(), 3u);
  EXPECT_EQ(s.constraints().back().polynomial.degree(), 2);
  EXPECT_EQ(s.constraints().back().polynomial.variables(), (std::vector<int>{4, 5}));
  // The same values as the expanded form at any point.
  const PolynomialSystem expanded = read("(x*y + z)^2 + (y*z - x)^2 = 1;", false);
  ASSERT_EQ(auxiliaries(expanded), 0);
  for (const auto& p : std::vector<std::vector<double>>{
           {0.5, 1.25, -0.75, 0}, {2, 0, 1, 0}, {-1, 3, 0.5, 0}, {0.125, 2.5, -1, 0}}) {
    const auto named = at(s, p);
    const auto plain = expanded.evaluate(p);
    EXPECT_TRUE(named[0].contains(0.0));
    EXPECT_TRUE(named[1].contains(0.0));
    EXPECT_NEAR(named[2].mid(), plain[0].mid(), 1e-12);
  }
}

TEST(MinibexNamedSums, OneSumNamedOnceAndSqrAlike) {
  const PolynomialSystem s = read("(x*y + z)^2 + sqr(x*y + z) + 3*(x*y + z)^4 = 1;");
  EXPECT_EQ(auxiliaries(s), 1);
  EXPECT_EQ(s.constraints().size(), 2u);
}

TEST(MinibexNamedSums, DifferencesOfSquaresAndOddPowersStayExpanded) {
  for (const std::string c : {"(x*y + z)^2 - (y*z - x)^2 = 1;", "(x*y + z)^3 + (y*z - x)^2 = 1;",
                              "(x*y + z)^2 * x = 1;", "(x*y + z)^2 + (y*z - x)^2 * [-1, 1] = 1;"}) {
    const PolynomialSystem s = read(c);
    EXPECT_EQ(auxiliaries(s), 0) << c;
    ASSERT_EQ(s.constraints().size(), 1u) << c;
    EXPECT_EQ(s.constraints()[0].polynomial.terms(),
              read(c, false).constraints()[0].polynomial.terms())
        << c;
  }
}

TEST(MinibexNamedSums, OnlySumsOfSeveralBoundedVariablesOfDegreeTwo) {
  // Linear (shared squares cancel between constraints), one variable, one term, and a variable
  // without a domain (an equation linear in it would hide the bounds its squares give).
  for (const std::string c : {"(x + y)^2 + z^2 = 1;", "(x^2 - 1)^2 + y^2 = 1;",
                              "(x*y)^2 + z^2 = 1;", "(x*w + 1)^2 + y^2 = 1;"}) {
    const PolynomialSystem s = read(c);
    EXPECT_EQ(auxiliaries(s), 0) << c;
  }
  EXPECT_EQ(auxiliaries(read("(x*y + z)^2 + y^2 = 1;")), 1);
  EXPECT_EQ(auxiliaries(read("(x*y + z)^2 + y^2 = 1;", false)), 0);
}

TEST(MinibexNamedSums, ASumExpandedEverywhereIsDropped) {
  // Named in the first constraint, expanded again in the second: kept for the first.
  PolynomialSystem s = read("(x*y + z)^2 + y^2 = 1; (x*y + z)^2 - (y*z - x)^2 = 0;");
  EXPECT_EQ(auxiliaries(s), 1);
  EXPECT_EQ(s.constraints().size(), 3u);
  // Expanded in its only constraint: neither the variable nor its definition remains.
  s = read("(x*y + z)^2 - (y*z - x)^2 = 0; x + y = 1;");
  EXPECT_EQ(auxiliaries(s), 0);
  EXPECT_EQ(s.constraints().size(), 2u);
}

}  // namespace
}  // namespace allgrasp
