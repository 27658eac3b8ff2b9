// The contractors remove no solution: around a planted solution of random systems, on random
// boxes that hold it, propagation and the linear relaxation (alone, and alternated as the
// solver does) keep the lifted point; and they do narrow boxes on easy cases.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "allgrasp/solver/Contractor.hpp"
#include "allgrasp/solver/LinearRelaxation.hpp"
#include "allgrasp/solver/Propagation.hpp"
#include "solver_test_support.hpp"

namespace allgrasp {
namespace {

using test::Rng;

PolynomialSystem linear_system(const std::vector<std::vector<double>>& rows,
                               const std::vector<double>& right, const Interval& domain) {
  PolynomialSystem s;
  for (std::size_t i = 0; i < rows.front().size(); ++i)
    s.add_variable({"x" + std::to_string(i), domain, VariableRole::kOriginal});
  for (std::size_t r = 0; r < rows.size(); ++r) {
    Polynomial p(Interval(-right[r]));
    for (std::size_t i = 0; i < rows[r].size(); ++i)
      if (rows[r][i] != 0)
        p += Polynomial(Interval(rows[r][i])) * Polynomial::variable(static_cast<int>(i));
    s.add_constraint({p, Relation::kEqual, 0});
  }
  return s;
}

// Builds a planted system, boxes around its point, and checks after each contraction that
// the box still holds the lifted point. `mode`: 0 propagation, 1 relaxation, 2 both alternated.
void check_keeps_planted_point(int mode, std::uint64_t seed, int systems, int boxes_per_system) {
  Rng rng(seed);
  long shrunk = 0, emptied = 0;
  for (int k = 0; k < systems; ++k) {
    test::PlantedOptions o;
    o.variables = test::uniform_int(rng, 2, 4);
    o.degree = test::uniform_int(rng, 2, 3);
    o.equations = test::uniform_int(rng, 1, o.variables);
    o.inequalities = test::uniform_int(rng, 0, 1);
    o.dyadic = true;
    const test::Planted planted = test::planted_system(rng, o);
    const LiftedSystem lifted = lift(to_normal_form(planted.system));
    const std::vector<double> point = test::lifted_point(lifted, planted.point);
    PropagationContractor propagation(lifted);
    LinearRelaxationContractor relaxation(lifted);
    for (int b = 0; b < boxes_per_system; ++b) {
      const Box original = test::random_box_around(rng, planted.point, planted.system.domain());
      Box box = test::lifted_box(lifted, original);
      ASSERT_TRUE(box.contains(point)) << "test setup: the lifted box misses the lifted point";
      const Box before = box;
      for (int round = 0; round < (mode == 2 ? 3 : 1); ++round) {
        if (mode != 1) propagation.contract(box);
        ASSERT_TRUE(box.contains(point))
            << "propagation lost the planted point " << test::describe_point(planted.point)
            << " (seed " << seed << ", system " << k << ", box " << b << ", round " << round
            << ")\nbefore: " << before << "\nafter: " << box << "\n"
            << test::describe_system(planted.system);
        if (mode != 0) relaxation.contract(box);
        ASSERT_TRUE(box.contains(point))
            << "linear relaxation lost the planted point " << test::describe_point(planted.point)
            << " (seed " << seed << ", system " << k << ", box " << b << ", round " << round
            << ")\nbefore: " << before << "\nafter: " << box << "\n"
            << test::describe_system(planted.system);
      }
      if (box.is_empty()) ++emptied;
      if (!(box == before)) ++shrunk;
    }
  }
  EXPECT_EQ(emptied, 0);
  // The boxes are mostly much larger than needed: a contractor that never narrows is useless.
  EXPECT_GT(shrunk, systems * boxes_per_system / 10) << "the contractor hardly ever narrowed";
}

TEST(Contractor, PropagationKeepsPlantedSolution) { check_keeps_planted_point(0, 101, 150, 20); }

TEST(Contractor, LinearRelaxationKeepsPlantedSolution) {
  check_keeps_planted_point(1, 202, 150, 20);
}

TEST(Contractor, AlternatedContractorsKeepPlantedSolution) {
  check_keeps_planted_point(2, 303, 150, 20);
}

// Badly scaled coefficients (1e-6 to 1e6) and domains (1e-3 to 1e3), where floating-point
// LP answers are least reliable: the rigorous relaxation still keeps the point.
TEST(Contractor, BadlyScaledSystemsKeepPlantedSolution) {
  Rng rng(404);
  for (int k = 0; k < 600; ++k) {
    const int n = test::uniform_int(rng, 2, 4);
    const double scale = std::ldexp(1.0, test::uniform_int(rng, -10, 10));
    PolynomialSystem s;
    std::vector<double> p;
    for (int i = 0; i < n; ++i) {
      s.add_variable({"x" + std::to_string(i), Interval(-scale, scale), VariableRole::kOriginal});
      p.push_back(std::round(test::uniform(rng, -1, 1) * 64) / 64 * scale);
    }
    const int m = test::uniform_int(rng, 1, 4);
    for (int r = 0; r < m; ++r) {
      Polynomial g;
      for (int t = test::uniform_int(rng, 1, 5); t > 0; --t) {
        const double c =
            test::uniform_int(rng, 0, 1)
                ? test::uniform_int(rng, -5, 5)
                : test::uniform(rng, -1, 1) * std::pow(10.0, test::uniform(rng, -6, 6));
        g += Polynomial(Interval(c)) * test::random_monomial(rng, n, test::uniform_int(rng, 1, 3));
      }
      const int rel = test::uniform_int(rng, 0, 3);
      s.add_constraint({g - Polynomial(g.evaluate(p)),
                        rel <= 1   ? Relation::kEqual
                        : rel == 2 ? Relation::kLessEqual
                                   : Relation::kGreaterEqual,
                        0});
    }
    const LiftedSystem lifted = lift(to_normal_form(s));
    const std::vector<double> point = test::lifted_point(lifted, p);
    PropagationContractor propagation(lifted);
    LinearRelaxationContractor relaxation(lifted);
    Box box = test::lifted_box(lifted, test::random_box_around(rng, p, s.domain()));
    ASSERT_TRUE(box.contains(point));
    const Box before = box;
    for (int round = 0; round < 3; ++round) {
      propagation.contract(box);
      ASSERT_TRUE(box.contains(point)) << "propagation, case " << k << ", round " << round
                                       << "\nbefore: " << before << "\nafter: " << box << "\n"
                                       << test::describe_system(s);
      relaxation.contract(box);
      ASSERT_TRUE(box.contains(point)) << "relaxation, case " << k << ", round " << round
                                       << "\nbefore: " << before << "\nafter: " << box << "\n"
                                       << test::describe_system(s);
    }
  }
}

// Wide interval coefficients stand for every real coefficient in them: the planted point solves
// the system of one member (coefficients drawn inside the intervals, often at an end), which
// neither contractor may lose although the member is not the midpoint system.
TEST(Contractor, IntervalCoefficientsKeepEveryMember) {
  Rng rng(606);
  for (int k = 0; k < 400; ++k) {
    const int n = test::uniform_int(rng, 2, 3);
    PolynomialSystem s;
    std::vector<double> p;
    for (int i = 0; i < n; ++i) {
      s.add_variable({"x" + std::to_string(i), Interval(-2, 2), VariableRole::kOriginal});
      p.push_back(test::uniform_int(rng, -96, 96) / 64.0);
    }
    for (int r = 0; r < n; ++r) {
      Polynomial wide, member;
      for (int t = test::uniform_int(rng, 2, 4); t > 0; --t) {
        const Polynomial m = test::random_monomial(rng, n, test::uniform_int(rng, 1, 2));
        const double c = test::uniform_int(rng, -12, 12) / 4.0;
        const double delta = test::uniform_int(rng, 1, 4) / 8.0;
        const int where = test::uniform_int(rng, 0, 2);
        const double chosen = where == 0 ? c - delta : where == 1 ? c + delta : c;
        wide += Polynomial(Interval(c - delta, c + delta)) * m;
        member += Polynomial(Interval(chosen)) * m;
      }
      // The member's value at p is exact (dyadic numbers): p solves member - member(p) = 0.
      s.add_constraint({wide - Polynomial(member.evaluate(p)), Relation::kEqual, 0});
    }
    const LiftedSystem lifted = lift(to_normal_form(s));
    const std::vector<double> point = test::lifted_point(lifted, p);
    PropagationContractor propagation(lifted);
    LinearRelaxationContractor relaxation(lifted);
    Box box = test::lifted_box(lifted, test::random_box_around(rng, p, s.domain()));
    ASSERT_TRUE(box.contains(point));
    const Box before = box;
    for (int round = 0; round < 3; ++round) {
      propagation.contract(box);
      ASSERT_TRUE(box.contains(point))
          << "propagation, case " << k << ", point " << test::describe_point(p) << "\nbefore "
          << before << "\nafter " << box << "\n"
          << test::describe_system(s);
      relaxation.contract(box);
      ASSERT_TRUE(box.contains(point))
          << "relaxation, case " << k << ", point " << test::describe_point(p) << "\nbefore "
          << before << "\nafter " << box << "\n"
          << test::describe_system(s);
    }
  }
}

// Every row of the relaxation holds at every point of the lifted surface over the box, with
// the default tangents under each square and with more.
TEST(Contractor, RelaxationRowsHoldOnTheSurface) {
  Rng rng(505);
  for (int k = 0; k < 300; ++k) {
    test::PlantedOptions o;
    o.variables = test::uniform_int(rng, 2, 4);
    o.degree = 3;
    o.equations = o.variables;
    o.dyadic = true;
    const test::Planted planted = test::planted_system(rng, o);
    const LiftedSystem lifted = lift(to_normal_form(planted.system));
    LinearRelaxationContractor::Options options;
    options.square_tangents = 3 + k % 3 * 2;  // 3, 5, 7
    LinearRelaxationContractor relaxation(lifted, options);
    const Box original = test::random_box_around(rng, planted.point, planted.system.domain());
    const Box box = test::lifted_box(lifted, original);
    const std::vector<LinearRow> rows = relaxation.relaxation(box);
    EXPECT_GE(rows.size(), lifted.rows.size());
    if (k % 3 != 0) {  // (square_tangents - 3) more rows per square of positive width
      LinearRelaxationContractor three(lifted);
      std::size_t wide = 0;
      for (const auto& s : lifted.squares)
        wide += box[s.base].is_bounded() && box[s.base].width() > 0;
      EXPECT_EQ(rows.size(), three.relaxation(box).size() +
                                 wide * static_cast<std::size_t>(options.square_tangents - 3));
    }
    for (int t = 0; t < 20; ++t) {
      // A dyadic point of the original box (its lift is exact) ...
      std::vector<double> x;
      for (std::size_t i = 0; i < original.size(); ++i) {
        const Interval d = original[i];
        double v = std::ldexp(std::round(std::ldexp(test::uniform(rng, d.lo(), d.hi()), 6)), -6);
        if (!d.contains(v)) v = test::uniform_int(rng, 0, 1) ? d.lo() : d.hi();
        x.push_back(v);
      }
      const std::vector<double> point = test::lifted_point(lifted, x);
      if (!box.contains(point)) continue;  // an auxiliary outside its domain
      // ... satisfies every cut (the system's own rows need not hold there).
      for (std::size_t r = lifted.rows.size(); r < rows.size(); ++r) {
        Interval value = rows[r].constant;
        for (const auto& [j, a] : rows[r].terms) value += a * Interval(point[j]);
        ASSERT_TRUE(value.intersects(rows[r].allowed))
            << "cut " << r << " = " << value << " outside " << rows[r].allowed << " at "
            << test::describe_point(point) << " over " << box;
      }
    }
  }
}

TEST(Contractor, LinearRelaxationSolvesLinearSystem) {
  // x + y = 1, x - y = 0 in [-10, 10]^2: the LP pins x = y = 0.5.
  const PolynomialSystem s = linear_system({{1, 1}, {1, -1}}, {1, 0}, Interval(-10, 10));
  const LiftedSystem lifted = lift(to_normal_form(s));
  Box box = lifted.initial_box();
  LinearRelaxationContractor relaxation(lifted);
  relaxation.contract(box);
  ASSERT_FALSE(box.is_empty());
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(box[i].contains(0.5)) << box;
    EXPECT_LT(box[i].width(), 1e-9) << box;
  }
  EXPECT_GT(relaxation.statistics().lp_solved, 0);
}

TEST(Contractor, NoLpOnAVariableNarrowEnoughAlready) {
  // x + y = 1, x - y = 0 over x in [0.4, 0.6], y in [-10, 10]: with narrow_enough 0.5 only y's
  // LPs run (x, 0.2 wide, keeps its bounds while y is pinned to 0.5); with 0.01 both are pinned.
  const PolynomialSystem s = linear_system({{1, 1}, {1, -1}}, {1, 0}, Interval(-10, 10));
  const LiftedSystem lifted = lift(to_normal_form(s));
  for (double narrow_enough : {0.5, 0.01}) {
    Box box = lifted.initial_box();
    box[0] = Interval(0.4, 0.6);
    LinearRelaxationContractor::Options options;
    options.narrow_enough = narrow_enough;
    LinearRelaxationContractor relaxation(lifted, options);
    relaxation.contract(box);
    ASSERT_FALSE(box.is_empty());
    EXPECT_TRUE(box[1].contains(0.5)) << box;
    EXPECT_LT(box[1].width(), 1e-9) << box;
    if (narrow_enough > 0.2) {
      EXPECT_EQ(box[0].lo(), 0.4) << box;
      EXPECT_EQ(box[0].hi(), 0.6) << box;
      EXPECT_EQ(relaxation.statistics().lp_solved, 2);
    } else {
      EXPECT_LT(box[0].width(), 1e-9) << box;
    }
  }
}

TEST(Contractor, PropagationNarrowsLinearSystem) {
  // x + y = 1, x - y = 0: forward-backward passes narrow both toward 0.5.
  const PolynomialSystem s = linear_system({{1, 1}, {1, -1}}, {1, 0}, Interval(-10, 10));
  const LiftedSystem lifted = lift(to_normal_form(s));
  Box box = lifted.initial_box();
  PropagationContractor propagation(lifted);
  propagation.contract(box);
  ASSERT_FALSE(box.is_empty());
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(box[i].contains(0.5)) << box;
    EXPECT_LT(box[i].width(), 20.0) << box;
  }
}

TEST(Contractor, PropagationOnSquaresAndProducts) {
  // x^2 = 4 with x in [0, 10] -> x = 2; x y = 1 with y in [-10, 10] -> y = 0.5.
  PolynomialSystem s;
  s.add_variable({"x", Interval(0, 10), VariableRole::kOriginal});
  s.add_variable({"y", Interval(-10, 10), VariableRole::kOriginal});
  const Polynomial x = Polynomial::variable(0), y = Polynomial::variable(1);
  s.add_constraint({x * x - Polynomial(4.0), Relation::kEqual, 0});
  s.add_constraint({x * y - Polynomial(1.0), Relation::kEqual, 0});
  const LiftedSystem lifted = lift(to_normal_form(s));
  Box box = lifted.initial_box();
  PropagationContractor(lifted).contract(box);
  ASSERT_FALSE(box.is_empty());
  EXPECT_TRUE(box[0].contains(2.0)) << box;
  EXPECT_TRUE(box[1].contains(0.5)) << box;
  EXPECT_LT(box[0].width(), 1e-9) << box;
  EXPECT_LT(box[1].width(), 1e-9) << box;
}

TEST(Contractor, InfeasibleBoxesAreEmptied) {
  // x + y = 30 has no solution in [-10, 10]^2.
  const PolynomialSystem s = linear_system({{1, 1}}, {30}, Interval(-10, 10));
  const LiftedSystem lifted = lift(to_normal_form(s));
  Box a = lifted.initial_box();
  PropagationContractor(lifted).contract(a);
  EXPECT_TRUE(a.is_empty()) << a;
  Box b = lifted.initial_box();
  LinearRelaxationContractor relaxation(lifted);
  relaxation.contract(b);
  EXPECT_TRUE(b.is_empty()) << b;

  // x^2 + y^2 = 1 and x + y = 1.5 do not meet (sqrt 2 < 1.5): the tangent cuts, refined as
  // the box narrows, prove it.
  PolynomialSystem c;
  c.add_variable({"x", Interval(-1, 1), VariableRole::kOriginal});
  c.add_variable({"y", Interval(-1, 1), VariableRole::kOriginal});
  const Polynomial x = Polynomial::variable(0), y = Polynomial::variable(1);
  c.add_constraint({x * x + y * y - Polynomial(1.0), Relation::kEqual, 0});
  c.add_constraint({x + y - Polynomial(1.5), Relation::kEqual, 0});
  const LiftedSystem circle = lift(to_normal_form(c));
  Box d = circle.initial_box();
  LinearRelaxationContractor circle_relaxation(circle);
  for (int k = 0; k < 10 && !d.is_empty(); ++k) {
    PropagationContractor(circle).contract(d);
    circle_relaxation.contract(d);
  }
  EXPECT_TRUE(d.is_empty()) << d;
}

TEST(Contractor, RelativeReduction) {
  const Box before(std::vector<Interval>{Interval(0, 10), Interval(0, 4)});
  const Box after(std::vector<Interval>{Interval(0, 5), Interval(1, 4)});
  EXPECT_DOUBLE_EQ(relative_reduction(before, after, 2), 0.5);
  EXPECT_DOUBLE_EQ(relative_reduction(before, after, 1), 0.5);
  EXPECT_DOUBLE_EQ(relative_reduction(before, before, 2), 0.0);
  Box empty = before;
  empty.set_empty();
  EXPECT_DOUBLE_EQ(relative_reduction(before, empty, 2), 1.0);
}

}  // namespace
}  // namespace allgrasp
