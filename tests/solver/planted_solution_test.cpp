// The complete solver finds planted solutions: random square systems (isolated solutions,
// certified enclosures that must hold the planted point) and under-determined ones (a curve
// covered by solution boxes), and two Minibex files with known solution sets.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/Krawczyk.hpp"
#include "allgrasp/system/AngleArc.hpp"
#include "allgrasp/system/MinibexReader.hpp"
#include "solver_test_support.hpp"

namespace allgrasp {
namespace {

using test::Rng;

// Checks on a complete result of a square system: the planted point is in some solution box;
// a certified box near it must hold it (an enclosure is tight: nothing close is accepted);
// certified enclosures are narrow, feasible and pairwise disjoint.
void check_square_result(const test::Planted& planted, const SolveResult& result,
                         const SolverOptions& options, const std::string& label) {
  const std::vector<double>& p = planted.point;
  const std::size_t n = p.size();
  ASSERT_EQ(result.status, SolveStatus::kComplete) << label;
  EXPECT_TRUE(result.square) << label;
  EXPECT_TRUE(result.open_boxes.empty()) << label;
  EXPECT_TRUE(test::result_contains(result, p))
      << label << ": no solution box holds the planted point " << test::describe_point(p) << "\n"
      << test::describe_system(planted.system);
  int holding = 0;
  for (std::size_t k = 0; k < result.solutions.size(); ++k) {
    const SolutionBox& s = result.solutions[k];
    if (test::head_contains(s.box, p)) ++holding;
    if (!s.certified) continue;
    // Narrow: a certified enclosure is a tight box around one solution.
    EXPECT_LT(s.box.max_width(n), options.search.sigma)
        << label << ": wide certified box " << s.box;
    // The planted point is near this enclosure only if it is in it.
    bool near = true;
    for (std::size_t i = 0; i < n; ++i)
      if (std::fabs(s.box[i].mid() - p[i]) > 1e-4) near = false;
    if (near) {
      EXPECT_TRUE(test::head_contains(s.box, p))
          << label << ": certified box " << test::head(s.box, n) << " misses the planted point "
          << test::describe_point(p) << " next to it";
    }
    // Inside the domain, and every constraint may hold over the enclosure.
    const Box original = test::head(s.box, n);
    EXPECT_TRUE(planted.system.domain().contains(original))
        << label << ": certified box " << original << " outside the domain";
    for (const auto& c : planted.system.constraints()) {
      const Interval value = c.polynomial.evaluate(original);
      EXPECT_TRUE(c.may_hold(value))
          << label << ": certified box " << original << " violates a constraint";
      // A certified solution satisfies the inequalities for sure.
      if (c.relation != Relation::kEqual) {
        EXPECT_TRUE(c.allowed_values().contains(value))
            << label << ": certified box " << original << " may violate an inequality";
      }
    }
    for (std::size_t j = k + 1; j < result.solutions.size(); ++j) {
      if (result.solutions[j].certified) {
        EXPECT_FALSE(result.solutions[j].box.intersects(s.box))
            << label << ": certified boxes " << k << " and " << j << " overlap";
      }
    }
  }
  EXPECT_GE(holding, 1) << label;
}

TEST(PlantedSolution, SquareSystems) {
  Rng rng(2024);
  int certified_holding = 0;
  for (int k = 0; k < 40; ++k) {
    test::PlantedOptions o;
    o.variables = 2 + k % 3;
    o.equations = o.variables;
    o.degree = 2 + (k / 3) % 2;
    const test::Planted planted = test::planted_system(rng, o);
    SolverOptions options;
    options.search.time_limit = 20;  // a guard: the test fails as "stopped" rather than hanging
    const SolveResult result = test::solve_system(planted.system, options);
    const std::string label = "square system " + std::to_string(k);
    check_square_result(planted, result, options, label);
    for (const auto& s : result.solutions)
      if (s.certified && test::head_contains(s.box, planted.point)) ++certified_holding;
  }
  // Random systems are regular at the planted point: nearly always it is certified.
  EXPECT_GE(certified_holding, 36);
}

TEST(PlantedSolution, SquareSystemsWithTheGraspSettings) {
  // `allgrasp grasp` splits by smear and tries Krawczyk on every box: neither may lose a root.
  Rng rng(2025);
  for (int k = 0; k < 30; ++k) {
    test::PlantedOptions o;
    o.variables = 2 + k % 3;
    o.equations = o.variables;
    o.degree = 2 + (k / 3) % 2;
    o.inequalities = k % 2;
    const test::Planted planted = test::planted_system(rng, o);
    SolverOptions options;
    options.search.time_limit = 20;
    options.splitting.by_smear = true;
    options.certification.krawczyk_width = INFINITY;
    const SolveResult result = test::solve_system(planted.system, options);
    check_square_result(planted, result, options, "grasp settings, system " + std::to_string(k));
  }
}

TEST(PlantedSolution, SmearPicksTheVariableThatSpreadsTheEquations) {
  // f = x + 100 y - 1 over x in [-2, 2], y in [-1, 1]: x is wider, y spreads f 50 times more.
  PolynomialSystem system;
  const int x = system.add_variable({"x", Interval(-2.0, 2.0)});
  const int y = system.add_variable({"y", Interval(-1.0, 1.0)});
  system.add_constraint({Polynomial::variable(x) +
                             Polynomial(Interval(100.0)) * Polynomial::variable(y) -
                             Polynomial(Interval(1.0)),
                         Relation::kEqual, 0});
  const KrawczykOperator k(system);
  EXPECT_EQ(k.largest_smear(system.domain(), 2), y);
  EXPECT_EQ(system.domain().widest(2), static_cast<std::size_t>(x));
  // Only x may be chosen: then it is x.
  EXPECT_EQ(k.largest_smear(system.domain(), 1), x);
  // Nothing of nonzero width: no choice.
  Box point = system.domain();
  point[x] = Interval(0.5);
  EXPECT_EQ(k.largest_smear(point, 1), -1);
}

TEST(PlantedSolution, SquareSystemsWithInequalities) {
  // Inequalities active at the planted point (or with slack) do not lose it.
  Rng rng(77);
  for (int k = 0; k < 15; ++k) {
    test::PlantedOptions o;
    o.variables = 2 + k % 2;
    o.equations = o.variables;
    o.degree = 2 + k % 2;
    o.inequalities = 1 + k % 2;
    const test::Planted planted = test::planted_system(rng, o);
    SolverOptions options;
    options.search.time_limit = 20;
    const SolveResult result = test::solve_system(planted.system, options);
    check_square_result(planted, result, options, "system with inequalities " + std::to_string(k));
  }
}

TEST(PlantedSolution, UnderdeterminedSystems) {
  // One equation fewer than variables: a curve through p, covered by boxes of width sigma.
  Rng rng(4242);
  for (int k = 0; k < 20; ++k) {
    test::PlantedOptions o;
    o.variables = 2 + k % 3;
    o.equations = o.variables - 1;
    o.degree = 2 + (k / 3) % 2;
    o.half_width = 1.0;
    const test::Planted planted = test::planted_system(rng, o);
    SolverOptions options;
    options.search.sigma = 0.05;
    options.search.max_boxes = 4000;
    const SolveResult result = test::solve_system(planted.system, options);
    EXPECT_FALSE(result.square);
    const std::string label = "under-determined system " + std::to_string(k);
    if (result.status == SolveStatus::kComplete) {
      EXPECT_TRUE(result.open_boxes.empty()) << label;
      EXPECT_TRUE(test::result_contains(result, planted.point))
          << label << ": no box holds " << test::describe_point(planted.point) << "\n"
          << test::describe_system(planted.system);
    } else {
      EXPECT_FALSE(result.open_boxes.empty()) << label << ": stopped without open boxes";
      EXPECT_TRUE(test::result_contains(result, planted.point, true))
          << label << ": neither solutions nor open boxes hold "
          << test::describe_point(planted.point) << "\n"
          << test::describe_system(planted.system);
    }
    for (const auto& s : result.solutions) {
      EXPECT_FALSE(s.certified) << label << ": a curve has no isolated solution";
      EXPECT_LT(s.box.max_width(o.variables), options.search.sigma) << label;
    }
  }
}

TEST(PlantedSolution, StoppedSearchKeepsEverythingOpen) {
  // However early the search stops, the planted point is in a solution or an open box.
  Rng rng(99);
  for (int k = 0; k < 10; ++k) {
    test::PlantedOptions o;
    o.variables = 3;
    o.equations = 3;
    o.degree = 2 + k % 2;
    const test::Planted planted = test::planted_system(rng, o);
    for (long limit : {1L, 2L, 5L, 17L}) {
      SolverOptions options;
      options.search.max_boxes = limit;
      const SolveResult result = test::solve_system(planted.system, options);
      EXPECT_LE(result.statistics.boxes_processed, limit);
      // Stopped exactly when boxes are left open; never "complete" with work left.
      EXPECT_EQ(result.status == SolveStatus::kStopped, !result.open_boxes.empty())
          << "system " << k << ", limit " << limit;
      if (limit == 1 && result.statistics.boxes_split > 0) {
        EXPECT_EQ(result.status, SolveStatus::kStopped) << "system " << k;
      }
      EXPECT_TRUE(test::result_contains(result, planted.point, true))
          << "system " << k << ", limit " << limit;
    }
  }
}

// A root just beyond the domain's bound (by less than one ulp) or just beyond an inequality:
// the solver may report a box it cannot exclude, but no certified solution, which would claim
// a solution in the domain that satisfies every constraint.
TEST(PlantedSolution, RootJustOutsideTheDomainIsNotCertified) {
  const double above = std::sqrt(2.0);              // 1.41421356237309514547... > sqrt 2
  const double below = std::nextafter(above, 0.0);  // 1.41421356237309492343... < sqrt 2
  ASSERT_GT(above * above, 2.0);                    // in floating point: the sides of the real root
  const Polynomial x = Polynomial::variable(0);
  for (int c = 0; c < 2; ++c) {
    PolynomialSystem s;
    s.add_variable({"x", Interval(1, c == 0 ? below : 2.0), VariableRole::kOriginal});
    s.add_constraint({x * x - Polynomial(2.0), Relation::kEqual, 0});
    if (c == 1) s.add_constraint({x - Polynomial(below), Relation::kLessEqual, 0});
    const SolveResult result = test::solve_system(s, {});
    EXPECT_EQ(result.status, SolveStatus::kComplete);
    for (const auto& sol : result.solutions) {
      EXPECT_FALSE(sol.certified) << "case " << c << ": certified " << sol.box
                                  << " but sqrt 2 is not in the domain";
      EXPECT_TRUE(s.domain().contains(test::head(sol.box, 1))) << sol.box;
    }
  }
  // x^2 = [2 - 1e-10, 2 + 1e-10] on [1, sqrt 2]: the solutions of the members straddle the
  // bound; their certified enclosure would stick out of the domain, so it is not reported.
  {
    PolynomialSystem s;
    s.add_variable({"x", Interval(1, above), VariableRole::kOriginal});
    s.add_constraint({x * x - Polynomial(Interval(2 - 1e-10, 2 + 1e-10)), Relation::kEqual, 0});
    const SolveResult result = test::solve_system(s, {});
    EXPECT_EQ(result.status, SolveStatus::kComplete);
    EXPECT_FALSE(result.solutions.empty());
    for (const auto& sol : result.solutions) {
      EXPECT_TRUE(s.domain().contains(test::head(sol.box, 1))) << sol.box << " outside";
      EXPECT_FALSE(sol.certified) << sol.box << " certified but partly outside the domain";
    }
    // The member x^2 = 2 - 1e-10 has its root inside: some box holds it.
    EXPECT_TRUE(test::result_contains(result, {std::sqrt(2 - 1e-10)}));
  }
  // With the bound just above the root, the root is in the domain and must be found.
  PolynomialSystem s;
  s.add_variable({"x", Interval(1, above), VariableRole::kOriginal});
  s.add_constraint({x * x - Polynomial(2.0), Relation::kEqual, 0});
  const SolveResult result = test::solve_system(s, {});
  EXPECT_EQ(result.status, SolveStatus::kComplete);
  ASSERT_EQ(result.solutions.size(), 1u);
  EXPECT_TRUE(result.solutions[0].box[0].contains(above) ||
              result.solutions[0].box[0].contains(below))
      << result.solutions[0].box;
}

std::filesystem::path source_file(const std::string& relative) {
  return std::filesystem::path(ALLGRASP_SOURCE_DIR) / relative;
}

TEST(PlantedSolution, Planar2rInverseKinematics) {
  const PolynomialSystem system =
      read_minibex_file(source_file("examples/planar-2r-ik.mbx").string());
  ASSERT_EQ(system.angles().size(), 2u);
  const NormalForm form = to_normal_form(system);
  const SolveResult result = solve(lift(form));
  ASSERT_EQ(result.status, SolveStatus::kComplete);
  ASSERT_EQ(result.solutions.size(), 2u);
  // Analytic: cos t2 = (px^2 + py^2 - l1^2 - l2^2) / (2 l1 l2) = 0.1, t2 = +-acos(0.1),
  // t1 = atan2(py, px) - atan2(l2 sin t2, l1 + l2 cos t2).
  const double l1 = 1, l2 = 0.8, px = 1.2, py = 0.6;
  const double c2 = (px * px + py * py - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  std::vector<std::pair<double, double>> expected;
  for (double sign : {1.0, -1.0}) {
    const double t2 = sign * std::acos(c2);
    expected.emplace_back(
        std::atan2(py, px) - std::atan2(l2 * std::sin(t2), l1 + l2 * std::cos(t2)), t2);
  }
  std::vector<bool> matched(2, false);
  const AngleVariable& a1 = form.system.angles()[0];
  const AngleVariable& a2 = form.system.angles()[1];
  for (const auto& s : result.solutions) {
    EXPECT_TRUE(s.certified);
    const Interval t1 = angle_enclosure(s.box[a1.cosine], s.box[a1.sine], a1.domain);
    const Interval t2 = angle_enclosure(s.box[a2.cosine], s.box[a2.sine], a2.domain);
    EXPECT_LT(t1.width(), 1e-6);
    EXPECT_LT(t2.width(), 1e-6);
    bool found = false;
    for (std::size_t e = 0; e < 2; ++e)
      if (std::fabs(t1.mid() - expected[e].first) < 1e-9 &&
          std::fabs(t2.mid() - expected[e].second) < 1e-9) {
        EXPECT_FALSE(matched[e]) << "the same solution twice";
        matched[e] = true;
        found = true;
      }
    EXPECT_TRUE(found) << "unexpected solution t1 " << t1 << ", t2 " << t2;
  }
  EXPECT_TRUE(matched[0] && matched[1]);
}

TEST(PlantedSolution, Kin1SixteenCertifiedSolutions) {
  const PolynomialSystem system =
      read_minibex_file(source_file("bench/systems/kin1-6r.mbx").string());
  const NormalForm form = to_normal_form(system);
  SolverOptions options;
  options.search.time_limit = 30;
  const SolveResult result = solve(lift(form), options);
  ASSERT_EQ(result.status, SolveStatus::kComplete);
  ASSERT_EQ(result.solutions.size(), 16u);
  const std::size_t n = system.size();
  for (std::size_t k = 0; k < result.solutions.size(); ++k) {
    const SolutionBox& s = result.solutions[k];
    EXPECT_TRUE(s.certified) << k;
    EXPECT_LT(s.box.max_width(n), options.search.sigma) << k;
    const Box original = test::head(s.box, n);
    for (const auto& c : system.constraints())
      EXPECT_TRUE(c.may_hold(c.polynomial.evaluate(original))) << "solution " << k;
    for (std::size_t j = k + 1; j < result.solutions.size(); ++j)
      EXPECT_FALSE(result.solutions[j].box.intersects(s.box)) << k << " and " << j;
  }
}

// The peer benchmark files (IBEX, ../shared/data/ibex), when installed: solution counts from
// the data's README (ibexsolve runs and PHCpack real root counts).
std::filesystem::path ibex_file(const std::string& name) {
  const auto path = std::filesystem::path(ALLGRASP_SHARED_DATA) / "ibex" / name;
  std::error_code error;
  return std::filesystem::is_regular_file(path, error) ? path : std::filesystem::path();
}

TEST(PlantedSolution, IbexKin1AndBellido) {
  for (const auto& [name, count] : {std::pair<std::string, std::size_t>{"Kin1.bch", 16},
                                    std::pair<std::string, std::size_t>{"Bellido.bch", 8}}) {
    const auto path = ibex_file(name);
    if (path.empty()) GTEST_SKIP() << "shared data not installed (" << name << ")";
    const PolynomialSystem system = read_minibex_file(path.string());
    SolverOptions options;
    options.search.time_limit = 30;
    const SolveResult result = test::solve_system(system, options);
    ASSERT_EQ(result.status, SolveStatus::kComplete) << name;
    EXPECT_EQ(result.solutions.size(), count) << name;
    for (const auto& sol : result.solutions) {
      EXPECT_TRUE(sol.certified) << name << ": " << sol.box;
      const Box original = test::head(sol.box, system.size());
      for (const auto& c : system.constraints())
        EXPECT_TRUE(c.may_hold(c.polynomial.evaluate(original))) << name << ": " << original;
    }
  }
}

TEST(PlantedSolution, IbexCircleIsCovered) {
  // x^2 + y^2 = 1 in [-2, 2]^2: the boxes of width sigma cover every point of the circle, and
  // each of them meets it.
  const auto path = ibex_file("circle.mbx");
  if (path.empty()) GTEST_SKIP() << "shared data not installed (circle.mbx)";
  const PolynomialSystem system = read_minibex_file(path.string());
  SolverOptions options;
  options.search.sigma = 0.02;
  options.search.time_limit = 30;
  const SolveResult result = test::solve_system(system, options);
  ASSERT_EQ(result.status, SolveStatus::kComplete);
  EXPECT_FALSE(result.square);
  for (int k = 0; k < 3600; ++k) {
    const double t = 2 * std::numbers::pi * k / 3600;
    // (cos t, sin t) in floating point is within 1e-16 of the circle: a box that holds it
    // within 1e-12 counts.
    const double x = std::cos(t), y = std::sin(t);
    bool covered = false;
    for (const auto& sol : result.solutions) {
      const Interval bx(sol.box[0].lo() - 1e-12, sol.box[0].hi() + 1e-12);
      const Interval by(sol.box[1].lo() - 1e-12, sol.box[1].hi() + 1e-12);
      if (bx.contains(x) && by.contains(y)) covered = true;
    }
    ASSERT_TRUE(covered) << "(" << x << ", " << y << ") on the circle is in no box";
  }
  for (const auto& sol : result.solutions) {
    EXPECT_FALSE(sol.certified);
    EXPECT_LT(sol.box.max_width(2), options.search.sigma) << sol.box;
    const Interval r = sqr(sol.box[0]) + sqr(sol.box[1]);
    EXPECT_TRUE(r.contains(1.0)) << sol.box << " does not meet the circle";
  }
}

}  // namespace
}  // namespace allgrasp
