#include "allgrasp/system/MinibexReader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <string>

#include "allgrasp/interval/DecimalConversion.hpp"
#include "allgrasp/system/AngleArc.hpp"
#include "system_test_support.hpp"

namespace allgrasp {
namespace {

using test::Rng;
using test::same_interval;

constexpr double kInf = std::numeric_limits<double>::infinity();

Monomial mono(std::vector<Monomial::Factor> f) { return Monomial(std::move(f)); }
Monomial var(int i, int e = 1) { return Monomial::variable(i, e); }

Interval coefficient(const Polynomial& p, const Monomial& m) {
  const auto it = p.terms().find(m);
  return it == p.terms().end() ? Interval::empty() : it->second;
}

PolynomialSystem read(const std::string& text, const MinibexOptions& options = {}) {
  return read_minibex(text, "test.mbx", options);
}

// The single constraint of "Variables <vars> Constraints <constraint> end".
Constraint only_constraint(const std::string& vars, const std::string& constraint,
                           const std::string& constants = "") {
  const PolynomialSystem s =
      read((constants.empty() ? "" : "Constants\n" + constants + "\n") + "Variables\n" + vars +
           "\nConstraints\n" + constraint + "\nend\n");
  EXPECT_EQ(s.constraints().size(), 1u);
  return s.constraints().at(0);
}

// The enclosure of a decimal, as the reader should produce it.
Interval decimal(const char* text) { return *parse_decimal(text); }

TEST(MinibexReader, MinimalSystem) {
  const PolynomialSystem s = read("Variables\n  x in [-1, 2];\nConstraints\n  x^2 = 1;\nend\n");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s.variable(0).name, "x");
  EXPECT_TRUE(same_interval(s.variable(0).domain, Interval(-1.0, 2.0)));
  EXPECT_EQ(s.variable(0).role, VariableRole::kOriginal);
  ASSERT_EQ(s.constraints().size(), 1u);
  const Constraint& c = s.constraints()[0];
  EXPECT_EQ(c.relation, Relation::kEqual);
  EXPECT_EQ(c.line, 4);
  EXPECT_EQ(c.polynomial.size(), 2u);
  EXPECT_EQ(coefficient(c.polynomial, var(0, 2)), Interval(1.0));
  EXPECT_EQ(c.polynomial.constant(), Interval(-1.0));
  EXPECT_TRUE(s.angles().empty());
}

TEST(MinibexReader, SystemWithoutConstraints) {
  const PolynomialSystem s = read("Variables x in [0, 1]; end");
  EXPECT_EQ(s.size(), 1u);
  EXPECT_TRUE(s.constraints().empty());
}

TEST(MinibexReader, Constants) {
  const PolynomialSystem s = read(
      "Constants\n"
      "  a = 2;\n"
      "  b in [1, 3];\n"
      "  c in 0.5;\n"
      "  d = 2^3;\n"
      "  e = -a^2 + d;\n"  // -(a^2) + 8 = 4
      "  f = [-1, 1] * 2;\n"
      "  g = pi;\n"
      "Variables\n  x;\n"
      "Constraints\n"
      "  a*x + b*x^2 + c*x^3 + d*x^4 + e*x^5 + f*x^6 + g*x^7 = 0;\n"
      "end\n");
  const Polynomial& p = s.constraints().at(0).polynomial;
  EXPECT_EQ(coefficient(p, var(0, 1)), Interval(2.0));
  EXPECT_EQ(coefficient(p, var(0, 2)), Interval(1.0, 3.0));
  EXPECT_EQ(coefficient(p, var(0, 3)), Interval(0.5));
  EXPECT_EQ(coefficient(p, var(0, 4)), Interval(8.0));
  EXPECT_EQ(coefficient(p, var(0, 5)), Interval(4.0));
  EXPECT_EQ(coefficient(p, var(0, 6)), Interval(-2.0, 2.0));
  EXPECT_EQ(coefficient(p, var(0, 7)), Interval::pi());
  EXPECT_EQ(p.size(), 7u);
  // A constant does not become a variable.
  EXPECT_EQ(s.size(), 1u);
}

TEST(MinibexReader, DecimalConstantsAreEnclosed) {
  const Constraint c = only_constraint("x;", "0.1*x = 0.5;");
  const Interval tenth = coefficient(c.polynomial, var(0));
  // The two doubles around 1/10: one ulp wide.
  EXPECT_EQ(tenth.lo(), std::nextafter(0.1, 0.0));
  EXPECT_EQ(tenth.hi(), 0.1);
  EXPECT_EQ(std::nextafter(tenth.lo(), 1.0), tenth.hi());
  EXPECT_EQ(c.polynomial.constant(), Interval(-0.5));  // 0.5 is a double: a point
  // Domains too: x in [0.1, 0.3] contains [1/10, 3/10] (outward: the double 0.1 lies above
  // 1/10, the double 0.3 below 3/10).
  const PolynomialSystem s = read("Variables x in [0.1, 0.3]; end");
  EXPECT_EQ(s.variable(0).domain.lo(), std::nextafter(0.1, 0.0));
  EXPECT_EQ(s.variable(0).domain.hi(), std::nextafter(0.3, 1.0));
  EXPECT_EQ(decimal("0.3"), Interval(0.3, std::nextafter(0.3, 1.0)));
  // A decimal that is a double is a point.
  EXPECT_EQ(decimal("0.375"), Interval(0.375));
  // Scientific notation and tiny numbers.
  const Constraint d = only_constraint("x;", "1e-320*x + 2.5E3 = 0;");
  EXPECT_TRUE(coefficient(d.polynomial, var(0)).contains(1e-320));
  EXPECT_GT(coefficient(d.polynomial, var(0)).lo(), 0.0);
  EXPECT_EQ(d.polynomial.constant(), Interval(2500.0));
  const Constraint e = only_constraint("x;", "x - 60. + .5 = 0;");
  EXPECT_EQ(e.polynomial.constant(), Interval(-59.5));
}

TEST(MinibexReader, VariableDomains) {
  const PolynomialSystem s = read(
      "Variables\n"
      "  a;\n"
      "  b in [-oo, oo];\n"
      "  c in [-oo, 3];\n"
      "  d in [-2, +oo];\n"
      "  e in [1e8, 2e8];\n"
      "  f in [-1e2, 1e2];\n"
      "  g in 5;\n"
      "  h in [2*pi, 3*pi];\n"
      "  k in [-1, -1];\n"
      "end\n");
  ASSERT_EQ(s.size(), 9u);
  EXPECT_EQ(s.variable(0).domain, Interval::entire());
  EXPECT_EQ(s.variable(1).domain, Interval::entire());
  EXPECT_EQ(s.variable(2).domain, Interval(-kInf, 3.0));
  EXPECT_EQ(s.variable(3).domain, Interval(-2.0, kInf));
  EXPECT_EQ(s.variable(4).domain, Interval(1e8, 2e8));
  EXPECT_EQ(s.variable(5).domain, Interval(-100.0, 100.0));
  EXPECT_EQ(s.variable(6).domain, Interval(5.0));
  // The domain encloses [2 pi, 3 pi] outward.
  EXPECT_EQ(s.variable(7).domain.lo(), (Interval(2.0) * Interval::pi()).lo());
  EXPECT_EQ(s.variable(7).domain.hi(), (Interval(3.0) * Interval::pi()).hi());
  EXPECT_EQ(s.variable(8).domain, Interval(-1.0));
  const char* names[] = {"a", "b", "c", "d", "e", "f", "g", "h", "k"};
  for (int i = 0; i < 9; ++i) EXPECT_EQ(s.variable(i).name, names[i]);
  EXPECT_EQ(s.find("e"), 4);
  EXPECT_FALSE(s.find("z").has_value());
}

TEST(MinibexReader, VectorsAndArrays) {
  const PolynomialSystem s = read(
      "Constants n = 2;\n"
      "Variables\n"
      "  x[3] in [0, 1];\n"
      "  y;\n"
      "  A[2][n+1] in [-1, 1];\n"
      "Constraints\n"
      "  x[0] + x(2) + x[2] = 1;\n"          // x(2) is x[1]
      "  A[1][2] - A(1,1) + A[0][1] = y;\n"  // A(1,1) is A[0][0]
      "  x(1)*x(3) = A(2,3);\n"
      "end\n");
  ASSERT_EQ(s.size(), 10u);
  const char* names[] = {"x[0]",    "x[1]",    "x[2]",    "y",       "A[0][0]",
                         "A[0][1]", "A[0][2]", "A[1][0]", "A[1][1]", "A[1][2]"};
  for (int i = 0; i < 10; ++i) EXPECT_EQ(s.variable(i).name, names[i]);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(s.variable(i).domain, Interval(0.0, 1.0));
  EXPECT_EQ(s.variable(3).domain, Interval::entire());
  for (int i = 4; i < 10; ++i) EXPECT_EQ(s.variable(i).domain, Interval(-1.0, 1.0));
  const Polynomial& p0 = s.constraints()[0].polynomial;
  EXPECT_EQ(coefficient(p0, var(0)), Interval(1.0));
  EXPECT_EQ(coefficient(p0, var(1)), Interval(1.0));
  EXPECT_EQ(coefficient(p0, var(2)), Interval(1.0));
  EXPECT_EQ(p0.constant(), Interval(-1.0));
  const Polynomial& p1 = s.constraints()[1].polynomial;
  EXPECT_EQ(p1.size(), 4u);
  EXPECT_EQ(coefficient(p1, var(9)), Interval(1.0));
  EXPECT_EQ(coefficient(p1, var(4)), Interval(-1.0));
  EXPECT_EQ(coefficient(p1, var(5)), Interval(1.0));
  EXPECT_EQ(coefficient(p1, var(3)), Interval(-1.0));
  const Polynomial& p2 = s.constraints()[2].polynomial;
  EXPECT_EQ(p2.size(), 2u);
  EXPECT_EQ(coefficient(p2, mono({{0, 1}, {2, 1}})), Interval(1.0));
  EXPECT_EQ(coefficient(p2, var(9)), Interval(-1.0));
}

TEST(MinibexReader, Relations) {
  const PolynomialSystem s = read(
      "Variables x; y;\n"
      "Constraints\n"
      "  x + y = 1;\n"
      "  x <= 2*y;\n"
      "  x >= y - 3;\n"
      "  3 = x;\n"
      "end\n");
  ASSERT_EQ(s.constraints().size(), 4u);
  EXPECT_EQ(s.constraints()[0].relation, Relation::kEqual);
  EXPECT_EQ(s.constraints()[1].relation, Relation::kLessEqual);
  EXPECT_EQ(s.constraints()[2].relation, Relation::kGreaterEqual);
  EXPECT_EQ(s.constraints()[3].relation, Relation::kEqual);
  // lhs - rhs
  const Polynomial& p1 = s.constraints()[1].polynomial;
  EXPECT_EQ(coefficient(p1, var(0)), Interval(1.0));
  EXPECT_EQ(coefficient(p1, var(1)), Interval(-2.0));
  const Polynomial& p2 = s.constraints()[2].polynomial;
  EXPECT_EQ(coefficient(p2, var(1)), Interval(-1.0));
  EXPECT_EQ(p2.constant(), Interval(3.0));
  const Polynomial& p3 = s.constraints()[3].polynomial;
  EXPECT_EQ(coefficient(p3, var(0)), Interval(-1.0));
  EXPECT_EQ(p3.constant(), Interval(3.0));
  // Lines of the constraints.
  for (int k = 0; k < 4; ++k) EXPECT_EQ(s.constraints()[k].line, 3 + k);
  // Meaning: x <= 2y holds at (1, 1), not at (3, 1).
  EXPECT_TRUE(s.constraints()[1].may_hold(p1.evaluate(std::vector<double>{1.0, 1.0})));
  EXPECT_FALSE(s.constraints()[1].may_hold(p1.evaluate(std::vector<double>{3.0, 1.0})));
  EXPECT_TRUE(s.constraints()[2].may_hold(p2.evaluate(std::vector<double>{0.0, 1.0})));
  EXPECT_FALSE(s.constraints()[2].may_hold(p2.evaluate(std::vector<double>{-5.0, 1.0})));
}

TEST(MinibexReader, UnaryMinusAndPrecedence) {
  // -x^2 is -(x^2).
  Constraint c = only_constraint("x;", "-x^2 + 4 = 0;");
  EXPECT_EQ(coefficient(c.polynomial, var(0, 2)), Interval(-1.0));
  EXPECT_EQ(c.polynomial.constant(), Interval(4.0));
  // (-x)^2 is x^2; - -x is x.
  c = only_constraint("x;", "(-x)^2 - -x = 0;");
  EXPECT_EQ(coefficient(c.polynomial, var(0, 2)), Interval(1.0));
  EXPECT_EQ(coefficient(c.polynomial, var(0)), Interval(1.0));
  // Powers bind tighter than products; products than sums; left associativity.
  c = only_constraint("x; y; z;", "x - y - z + 2*x*y^2 - 6/2/3*z^3 = 0;");
  EXPECT_EQ(coefficient(c.polynomial, var(0)), Interval(1.0));
  EXPECT_EQ(coefficient(c.polynomial, var(1)), Interval(-1.0));
  EXPECT_EQ(coefficient(c.polynomial, var(2)), Interval(-1.0));
  EXPECT_EQ(coefficient(c.polynomial, mono({{0, 1}, {1, 2}})), Interval(2.0));
  EXPECT_EQ(coefficient(c.polynomial, var(2, 3)), Interval(-1.0));
  EXPECT_EQ(c.polynomial.size(), 5u);
  // 2^3 and -2^2 and 2^-1 are constants.
  c = only_constraint("x;", "2^3*x + -2^2 + 2^-1 + (1+1)^(1+1)*x^2 = 0;");
  EXPECT_EQ(coefficient(c.polynomial, var(0)), Interval(8.0));
  EXPECT_EQ(c.polynomial.constant(), Interval(-3.5));
  EXPECT_EQ(coefficient(c.polynomial, var(0, 2)), Interval(4.0));
  // Division by a constant and expansion of products.
  c = only_constraint("x; y;", "(x + y)*(x - y)/4 = 0;");
  EXPECT_EQ(c.polynomial.size(), 2u);
  EXPECT_EQ(coefficient(c.polynomial, var(0, 2)), Interval(0.25));
  EXPECT_EQ(coefficient(c.polynomial, var(1, 2)), Interval(-0.25));
  // A unary plus.
  c = only_constraint("x;", "+x = +1;");
  EXPECT_EQ(coefficient(c.polynomial, var(0)), Interval(1.0));
  EXPECT_EQ(c.polynomial.constant(), Interval(-1.0));
  // x^0 is 1; x^1 is x.
  c = only_constraint("x;", "x^0 + x^1 = 0;");
  EXPECT_EQ(c.polynomial.constant(), Interval(1.0));
  EXPECT_EQ(coefficient(c.polynomial, var(0)), Interval(1.0));
}

TEST(MinibexReader, PiAndSqr) {
  Constraint c = only_constraint("x;", "pi*x + sqr(x + 1) = 2*pi;");
  EXPECT_EQ(coefficient(c.polynomial, var(0)), Interval::pi() + Interval(2.0));
  EXPECT_EQ(coefficient(c.polynomial, var(0, 2)), Interval(1.0));
  EXPECT_EQ(c.polynomial.constant(), Interval(1.0) - Interval(2.0) * Interval::pi());
  EXPECT_TRUE(c.polynomial.constant().contains(1.0 - 2 * M_PI));
  c = only_constraint("x;", "sqr(3) * x = 0;");
  EXPECT_EQ(coefficient(c.polynomial, var(0)), Interval(9.0));
}

TEST(MinibexReader, CommentsAndLineNumbers) {
  const PolynomialSystem s = read(
      "// a title\n"                  // 1
      "Variables /* inline */ x;\n"   // 2
      "  y in [0, 1]; // trailing\n"  // 3
      "/* a comment\n"                // 4
      "   over lines; x = y;\n"       // 5
      "*/\n"                          // 6
      "Constraints\n"                 // 7
      "  x = 1; /* more */ y = 0;\n"  // 8
      "  // x = 2;\n"                 // 9
      "\n"                            // 10
      "  x +\n"                       // 11
      "  y = 3;\n"                    // 12
      "end // done\n");
  ASSERT_EQ(s.size(), 2u);
  ASSERT_EQ(s.constraints().size(), 3u);
  EXPECT_EQ(s.constraints()[0].line, 8);
  EXPECT_EQ(s.constraints()[1].line, 8);
  EXPECT_EQ(s.constraints()[2].line, 11);
  EXPECT_EQ(s.constraints()[2].polynomial.constant(), Interval(-3.0));
}

TEST(MinibexReader, KeywordsInEitherCaseAndCommaSeparators) {
  const PolynomialSystem s = read(
      "CONSTANTS a = 1, b = 2;\n"
      "variables x IN [0, 1], y in [-1, 1],\n  z;\n"
      "constraints x + y + z = a;\n"
      "  x = b;\n"
      "END\n");
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.variable(0).domain, Interval(0.0, 1.0));
  EXPECT_EQ(s.variable(1).domain, Interval(-1.0, 1.0));
  EXPECT_EQ(s.variable(2).domain, Interval::entire());
  ASSERT_EQ(s.constraints().size(), 2u);
  EXPECT_EQ(s.constraints()[1].polynomial.constant(), Interval(-2.0));
  const PolynomialSystem t = read("Variables x; Constraints x = 0; End");
  EXPECT_EQ(t.constraints().size(), 1u);
}

TEST(MinibexReader, TrigonometryOfConstantsIsConstant) {
  const Constraint c = only_constraint("x;", "cos(0.5)*x + sin(a) = 0;", "a = 1;");
  const Interval k = coefficient(c.polynomial, var(0));
  EXPECT_TRUE(k.contains(std::cos(0.5)));
  EXPECT_LT(k.width(), 1e-14);
  EXPECT_TRUE(c.polynomial.constant().contains(std::sin(1.0)));
  EXPECT_LT(c.polynomial.constant().width(), 1e-14);
  // Rigorous: the true cos(0.5) (to 1e-19 in long double) lies strictly inside, so the
  // coefficient cannot be a rounded point.
  EXPECT_GT(k.width(), 0.0);
  EXPECT_LT(static_cast<long double>(k.lo()), std::cos(0.5L));
  EXPECT_GT(static_cast<long double>(k.hi()), std::cos(0.5L));
  EXPECT_LT(static_cast<long double>(c.polynomial.constant().lo()), std::sin(1.0L));
  EXPECT_GT(static_cast<long double>(c.polynomial.constant().hi()), std::sin(1.0L));
  // pi too.
  const Constraint p = only_constraint("x;", "pi*x = 0;");
  const long double pi = 3.141592653589793238462643383279502884L;
  EXPECT_LT(static_cast<long double>(coefficient(p.polynomial, var(0)).lo()), pi);
  EXPECT_GT(static_cast<long double>(coefficient(p.polynomial, var(0)).hi()), pi);
  // The decimal argument is enclosed first: cos(0.1) contains cos of both neighbours of 1/10.
  const Constraint d = only_constraint("x;", "cos(0.1)*x = 0;");
  EXPECT_TRUE(coefficient(d.polynomial, var(0)).contains(std::cos(std::nextafter(0.1, 0.0))));
  EXPECT_TRUE(coefficient(d.polynomial, var(0)).contains(std::cos(0.1)));
}

// The chord cut of an angle: a linear constraint of `s` with relation >= on (cosine, sine)
// (one of the two may have a zero coefficient).
const Constraint* chord_of(const PolynomialSystem& s, int cosine, int sine) {
  for (const auto& c : s.constraints()) {
    if (c.relation != Relation::kGreaterEqual || c.polynomial.degree() != 1) continue;
    const auto vars = c.polynomial.variables();
    if (!vars.empty() &&
        std::all_of(vars.begin(), vars.end(), [&](int v) { return v == cosine || v == sine; }))
      return &c;
  }
  return nullptr;
}

bool point_allowed(const PolynomialSystem& s, const AngleVariable& a, double angle) {
  std::vector<double> point(s.size(), 0.0);
  point[a.cosine] = std::cos(angle);
  point[a.sine] = std::sin(angle);
  const Interval c = Interval(point[a.cosine]), sn = Interval(point[a.sine]);
  if (!s.variable(a.cosine).domain.intersects(c) || !s.variable(a.sine).domain.intersects(sn))
    return false;
  for (const auto& con : s.constraints()) {
    const auto vars = con.polynomial.variables();
    const bool only_angle =
        std::all_of(vars.begin(), vars.end(), [&](int v) { return v == a.cosine || v == a.sine; });
    // The circle holds only up to rounding at (cos a, sin a): check the inequalities.
    if (only_angle && con.relation != Relation::kEqual &&
        !con.may_hold(con.polynomial.evaluate(point)))
      return false;
  }
  return true;
}

TEST(MinibexReader, CosAndSinOfAVariableBecomeAnAngle) {
  const PolynomialSystem s = read(
      "Variables\n"
      "  x in [-1, 1];\n"
      "  t in [0, 1];\n"
      "  y;\n"
      "Constraints\n"
      "  x*cos(t) + sin(t)^2 = y;\n"
      "  cos(t) - x = 0;\n"
      "end\n");
  // t is replaced in place by its cosine and sine.
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s.variable(0).name, "x");
  EXPECT_EQ(s.variable(1).name, "cos_t");
  EXPECT_EQ(s.variable(2).name, "sin_t");
  EXPECT_EQ(s.variable(3).name, "y");
  EXPECT_FALSE(s.find("t").has_value());
  ASSERT_EQ(s.angles().size(), 1u);
  const AngleVariable& a = s.angles()[0];
  EXPECT_EQ(a.name, "t");
  EXPECT_EQ(a.cosine, 1);
  EXPECT_EQ(a.sine, 2);
  EXPECT_TRUE(same_interval(a.domain, Interval(0.0, 1.0)));
  // Bounds of c and s: the images of [0, 1], except that cos's maximum 1 (at t = 0, inside the
  // range) is implied by the circle and moved out by 1e-9, so that a root at t = 0 can be
  // certified inside the domain.
  EXPECT_EQ(s.variable(1).domain.lo(), cos(Interval(0.0, 1.0)).lo());
  EXPECT_EQ(s.variable(1).domain.hi(), 1.0 + 1e-9);
  EXPECT_TRUE(same_interval(s.variable(2).domain, sin(Interval(0.0, 1.0))));
  EXPECT_TRUE(s.variable(1).domain.contains(Interval(std::cos(1.0), 1.0)));
  EXPECT_LT(s.variable(1).domain.lo(), std::cos(1.0) + 1e-12);
  EXPECT_TRUE(s.variable(2).domain.contains(Interval(0.0, std::sin(1.0))));
  EXPECT_GT(s.variable(2).domain.hi(), std::sin(1.0) - 1e-12);
  // The circle c^2 + s^2 = 1.
  bool circle = false;
  for (const auto& c : s.constraints()) {
    if (c.relation == Relation::kEqual && c.polynomial.size() == 3 &&
        coefficient(c.polynomial, var(1, 2)) == Interval(1.0) &&
        coefficient(c.polynomial, var(2, 2)) == Interval(1.0) &&
        c.polynomial.constant() == Interval(-1.0))
      circle = true;
  }
  EXPECT_TRUE(circle);
  // The substituted constraints.
  bool first = false, second = false;
  for (const auto& c : s.constraints()) {
    if (c.line == 6 && c.polynomial.terms().count(var(3))) {
      first = true;
      EXPECT_EQ(coefficient(c.polynomial, mono({{0, 1}, {1, 1}})), Interval(1.0));
      EXPECT_EQ(coefficient(c.polynomial, var(2, 2)), Interval(1.0));
      EXPECT_EQ(coefficient(c.polynomial, var(3)), Interval(-1.0));
      EXPECT_EQ(c.polynomial.size(), 3u);
    }
    if (c.line == 7 && c.polynomial.terms().count(var(0))) {
      second = true;
      EXPECT_EQ(coefficient(c.polynomial, var(1)), Interval(1.0));
      EXPECT_EQ(coefficient(c.polynomial, var(0)), Interval(-1.0));
    }
  }
  EXPECT_TRUE(first && second);
  // The chord half-plane: satisfied on the arc, violated elsewhere on the circle.
  const Constraint* chord = chord_of(s, a.cosine, a.sine);
  ASSERT_NE(chord, nullptr);
  for (int k = 0; k <= 1000; ++k) {
    const double angle = k / 1000.0;
    std::vector<double> point(s.size(), 0.0);
    point[1] = std::cos(angle);
    point[2] = std::sin(angle);
    EXPECT_TRUE(chord->may_hold(chord->polynomial.evaluate(point))) << angle;
    EXPECT_TRUE(point_allowed(s, a, angle)) << angle;
  }
  for (double angle : {-0.5, 1.5, -0.01, 1.01, 3.0, -2.0})
    EXPECT_FALSE(point_allowed(s, a, angle)) << angle;
  // The endpoints themselves pass the cut (it is computed outward).
  std::vector<double> end(s.size(), 0.0);
  end[1] = 1.0;
  end[2] = 0.0;
  EXPECT_TRUE(chord->may_hold(chord->polynomial.evaluate(end)));
}

TEST(MinibexReader, ChordCutExcludesWhatBoundsAdmit) {
  // [0.5, 5]: the bounds c in [-1, cos 0.5], s in [-1, 1] admit the circle point at angle -1
  // (= 5.28, outside the range); only the chord removes it.
  const PolynomialSystem s = read("Variables t in [0.5, 5]; Constraints cos(t) + sin(t) = 0; end");
  ASSERT_EQ(s.angles().size(), 1u);
  const AngleVariable& a = s.angles()[0];
  EXPECT_TRUE(s.variable(a.cosine).domain.contains(std::cos(-1.0)));
  EXPECT_TRUE(s.variable(a.sine).domain.contains(std::sin(-1.0)));
  EXPECT_FALSE(point_allowed(s, a, -1.0));
  EXPECT_FALSE(point_allowed(s, a, -0.5));
  for (int k = 0; k <= 1000; ++k) {
    const double angle = 0.5 + 4.5 * k / 1000.0;
    EXPECT_TRUE(point_allowed(s, a, angle)) << angle;
  }
  // [-2.5, 2.5], wider than pi: the point at angle 3 is cut off (so is pi). Here the range is
  // symmetric about 0, so the chord is the line c = cos 2.5 and the bound on c cuts as much.
  const PolynomialSystem w = read("Variables t in [-2.5, 2.5]; Constraints cos(t) = sin(t); end");
  const AngleVariable& b = w.angles()[0];
  EXPECT_FALSE(w.variable(b.cosine).domain.contains(std::cos(3.0)));
  EXPECT_TRUE(w.variable(b.sine).domain.contains(std::sin(3.0)));
  const Constraint* chord = chord_of(w, b.cosine, b.sine);
  ASSERT_NE(chord, nullptr);
  for (double angle : {3.0, M_PI, -3.0, 2.6}) {
    std::vector<double> point(w.size(), 0.0);
    point[b.cosine] = std::cos(angle);
    point[b.sine] = std::sin(angle);
    EXPECT_FALSE(chord->may_hold(chord->polynomial.evaluate(point))) << angle;
  }
  for (int k = 0; k <= 1000; ++k) EXPECT_TRUE(point_allowed(w, b, -2.5 + 5.0 * k / 1000.0));
}

TEST(AngleArc, LimitsContainTheWholeArcAndCutTheRest) {
  // The bounds and the chord of add_arc_limits, checked in long double (about 1e-19 accurate,
  // far below the outward margins): every point of the arc passes, points of the circle
  // clearly off the arc fail.
  Rng rng(1618);
  int chords = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double lo = test::uniform(rng, -7.0, 7.0);
    const double width =
        trial % 3 == 0 ? test::uniform(rng, 1e-6, 0.1) : test::uniform(rng, 0.01, 6.2);
    const Interval domain(lo, lo + width);
    PolynomialSystem s;
    s.add_variable({"c", Interval(-1.0, 1.0)});
    s.add_variable({"s", Interval(-1.0, 1.0)});
    add_arc_limits(s, 0, 1, domain, 1);
    ASSERT_LE(s.constraints().size(), 1u);
    const Constraint* chord = s.constraints().empty() ? nullptr : &s.constraints()[0];
    if (chord) {
      ++chords;
      EXPECT_EQ(chord->relation, Relation::kGreaterEqual);
      EXPECT_EQ(chord->polynomial.degree(), 1);
    }
    // The value of the chord polynomial at (cos a, sin a), in long double.
    auto chord_value = [&](long double a) {
      long double v = 0;
      for (const auto& [m, k] : chord->polynomial.terms()) {
        long double term = static_cast<long double>(k.mid());
        if (!k.is_point()) return std::numeric_limits<long double>::quiet_NaN();
        if (m.exponent_of(0) == 1) term *= std::cos(a);
        if (m.exponent_of(1) == 1) term *= std::sin(a);
        v += term;
      }
      return v;
    };
    for (int k = 0; k <= 200; ++k) {
      const long double a =
          k == 200 ? static_cast<long double>(domain.hi())
                   : static_cast<long double>(lo) + static_cast<long double>(width) * k / 200;
      const Interval& cd = s.variable(0).domain;
      const Interval& sd = s.variable(1).domain;
      EXPECT_LE(static_cast<long double>(cd.lo()), std::cos(a));
      EXPECT_GE(static_cast<long double>(cd.hi()), std::cos(a));
      EXPECT_LE(static_cast<long double>(sd.lo()), std::sin(a));
      EXPECT_GE(static_cast<long double>(sd.hi()), std::sin(a));
      if (chord) {
        EXPECT_GE(chord_value(a), 0.0L)
            << "domain " << domain << " angle " << static_cast<double>(a);
      }
    }
    if (chord && width < 6.0) {
      // Off the arc by 0.05 or more (and at the middle of the excluded arc): cut.
      const long double gap = 2 * 3.141592653589793238L - width;
      for (const long double off : {0.05L, gap / 2, gap - 0.05L})
        EXPECT_LT(chord_value(static_cast<long double>(domain.hi()) + off), 0.0L)
            << "domain " << domain << " off " << static_cast<double>(off);
    }
  }
  EXPECT_GT(chords, 250);
}

TEST(MinibexReader, FullTurnAnglesHaveNoChord) {
  const PolynomialSystem s =
      read("Variables t in [0, 2*pi]; u in [-pi, pi]; Constraints cos(t) = sin(u); end");
  ASSERT_EQ(s.angles().size(), 2u);
  for (const auto& a : s.angles()) {
    EXPECT_EQ(chord_of(s, a.cosine, a.sine), nullptr);
    EXPECT_EQ(s.variable(a.cosine).domain, Interval(-1.0 - 1e-9, 1.0 + 1e-9));
    EXPECT_EQ(s.variable(a.sine).domain, Interval(-1.0 - 1e-9, 1.0 + 1e-9));
    for (int k = 0; k < 100; ++k) EXPECT_TRUE(point_allowed(s, a, k * 0.0628));
  }
  // One circle each, plus the constraint.
  EXPECT_EQ(s.constraints().size(), 3u);
  EXPECT_EQ(s.angles()[0].name, "t");
  EXPECT_EQ(s.angles()[1].name, "u");
}

TEST(MinibexReader, AngleNamesAvoidCollisionsAndVectorsWork) {
  const PolynomialSystem s = read(
      "Variables cos_t; t in [0, 1]; q[2] in [0, 1];\n"
      "Constraints cos(t) + cos_t = sin(q[0]) + cos(q(2)); end");
  ASSERT_EQ(s.angles().size(), 3u);
  std::set<std::string> names;
  for (const auto& v : s.variables()) EXPECT_TRUE(names.insert(v.name).second) << v.name;
  EXPECT_EQ(s.variable(0).name, "cos_t");
  EXPECT_NE(s.name_of(s.angles()[0].cosine), "cos_t");
  EXPECT_EQ(s.angles()[0].name, "t");
  EXPECT_EQ(s.angles()[1].name, "q[0]");
  EXPECT_EQ(s.angles()[2].name, "q[1]");
  // Every recorded angle has its own cosine and sine variables.
  std::set<int> used;
  for (const auto& a : s.angles()) {
    EXPECT_TRUE(used.insert(a.cosine).second);
    EXPECT_TRUE(used.insert(a.sine).second);
    EXPECT_TRUE(same_interval(a.domain, Interval(a.name == "t" ? 0.0 : 0.0, 1.0)));
  }
}

TEST(MinibexReader, AnglesOfUnusedTrigonometryAreNotCreated) {
  // t never appears inside cos/sin: a plain variable.
  const PolynomialSystem s = read("Variables t in [0, 1]; Constraints t^2 = 0.5; end");
  EXPECT_TRUE(s.angles().empty());
  EXPECT_EQ(s.size(), 1u);
  EXPECT_EQ(s.variable(0).name, "t");
}

TEST(MinibexReader, NamePragmasRenameVariables) {
  const PolynomialSystem s =
      read("Variables q_2 in [0, 1];\n//@name q_2 q[2]\nx;\nConstraints q_2 = x; end");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.variable(0).name, "q[2]");
  EXPECT_EQ(s.find("q[2]"), 0);
  EXPECT_FALSE(s.find("q_2").has_value());
  EXPECT_EQ(s.constraints().at(0).polynomial.variables(), (std::vector<int>{0, 1}));
}

TEST(MinibexReader, ReadsFiles) {
  const std::string path = ::testing::TempDir() + "/allgrasp_reader_test.mbx";
  {
    std::ofstream out(path, std::ios::binary);
    out << "Variables x in [0, 1];\nConstraints x = 0.5;\nend\n";
  }
  const PolynomialSystem s = read_minibex_file(path);
  EXPECT_EQ(s.size(), 1u);
  std::remove(path.c_str());
  try {
    read_minibex_file(path);
    ADD_FAILURE() << "missing file accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

// --- angle_enclosure ---------------------------------------------------------------------

TEST(AngleEnclosure, ContainsTheTrueAngle) {
  Rng rng(8128);
  const Interval domains[] = {Interval(-M_PI, M_PI), Interval(0.0, 2 * M_PI),
                              Interval(-0.5, 2.0),   Interval(1.0, 6.0),
                              Interval(-7.0, -1.0),  Interval(-10.0, 10.0)};
  int tight = 0;
  for (const Interval& domain : domains) {
    for (int trial = 0; trial < 4000; ++trial) {
      double angle = test::uniform(rng, domain.lo(), domain.hi());
      // Also the ends and the branch points of atan2.
      if (trial % 10 == 0) angle = domain.lo() + (trial % 20 == 0 ? 0.0 : 1e-9);
      if (trial % 10 == 1) angle = domain.hi() - (trial % 20 == 1 ? 0.0 : 1e-9);
      if (trial % 10 == 2)
        angle = M_PI * std::round(angle / M_PI) + test::uniform(rng, -1e-6, 1e-6);
      if (!domain.contains(angle)) continue;
      const double c = std::cos(angle), s = std::sin(angle);
      const double width = std::pow(10.0, test::uniform(rng, -15.0, -1.0));
      const Interval cb(c - width * test::uniform(rng, 0, 1), c + width * test::uniform(rng, 0, 1));
      const Interval sb(s - width * test::uniform(rng, 0, 1), s + width * test::uniform(rng, 0, 1));
      const Interval e = angle_enclosure(cb, sb, domain);
      ASSERT_TRUE(e.contains(angle))
          << "angle " << angle << " box " << cb << " x " << sb << " domain " << domain << ": " << e;
      EXPECT_TRUE(domain.contains(e)) << e;
      // Where only one branch of the angle comes near the domain, the enclosure is narrow
      // (not the whole domain).
      bool one_branch = true;
      for (int k = -3; k <= 3; ++k)
        if (k != 0 && Interval(domain.lo() - 0.5, domain.hi() + 0.5).contains(angle + 2 * M_PI * k))
          one_branch = false;
      if (one_branch) {
        ++tight;
        EXPECT_LT(e.width(), 10 * width + 1e-12)
            << "angle " << angle << " in " << domain << ": " << e;
      }
    }
  }
  EXPECT_GT(tight, 4000);
}

TEST(AngleEnclosure, ContainsEveryAngleOfTheBox) {
  Rng rng(271828);
  for (int trial = 0; trial < 3000; ++trial) {
    const Interval domain = trial % 2 ? Interval(0.0, 2 * M_PI) : Interval(-M_PI, M_PI);
    const double a = test::uniform(rng, -1.0, 1.0), b = test::uniform(rng, -1.0, 1.0);
    const double w = test::uniform(rng, 0.0, 0.3), h = test::uniform(rng, 0.0, 0.3);
    const Interval cb(a, a + w), sb(b, b + h);
    const Interval e = angle_enclosure(cb, sb, domain);
    for (int k = 0; k < 10; ++k) {
      const double c = test::uniform(rng, cb.lo(), cb.hi()),
                   s = test::uniform(rng, sb.lo(), sb.hi());
      if (c == 0 && s == 0) continue;
      double angle = std::atan2(s, c);
      if (!domain.contains(angle)) angle += 2 * M_PI;
      if (!domain.contains(angle)) continue;  // the rounding edge of the domain
      ASSERT_TRUE(e.contains(angle))
          << cb << " x " << sb << " in " << domain << ": " << e << " misses " << angle;
    }
  }
}

TEST(AngleEnclosure, SpecialCases) {
  const Interval domain(-1.0, 4.0);
  // A box around the origin: the whole domain.
  EXPECT_EQ(angle_enclosure(Interval(-0.1, 0.1), Interval(-0.1, 0.1), domain), domain);
  EXPECT_TRUE(angle_enclosure(Interval::empty(), Interval(0.0, 1.0), domain).is_empty());
  // The point (0, 1) is at pi/2.
  const Interval e = angle_enclosure(Interval(0.0), Interval(1.0), domain);
  EXPECT_TRUE(e.contains(M_PI / 2));
  EXPECT_LT(e.width(), 1e-14);
  // (-1, 0) is pi, placed in [-1, 4].
  const Interval p = angle_enclosure(Interval(-1.0), Interval(0.0), domain);
  EXPECT_TRUE(p.contains(M_PI));
  // In [-4, 1], the same point is -pi.
  const Interval q = angle_enclosure(Interval(-1.0), Interval(0.0), Interval(-4.0, 1.0));
  EXPECT_TRUE(q.contains(-M_PI));
  EXPECT_LT(q.width(), 1e-14);
  // An unbounded domain: the principal branch.
  const Interval r = angle_enclosure(Interval(1.0), Interval(1.0), Interval::entire());
  EXPECT_TRUE(r.contains(M_PI / 4));
  EXPECT_LT(r.width(), 1e-14);
}

}  // namespace
}  // namespace allgrasp
