// Why LP bounds must be made rigorous: on badly scaled linear rows (coefficients from 1e-9 to
// 1e9, domains from 1e-3 to 1e8) CLP's floating-point optimum and its infeasibility verdict
// (tolerances 1e-7) cut off true solutions. A deterministic search finds such instances; on
// every instance the rigorous contractor (Neumaier-Shcherbina bounds, checked Farkas rays)
// keeps the planted solution, and on some the unsafe one loses it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LinearRelaxation.hpp"
#include "solver_test_support.hpp"

namespace allgrasp {
namespace {

using test::Rng;

// Linear rows through p: g(x) - g(p) (relation) 0 with g(p) an interval enclosure. Some
// coordinates of p are at a bound of the domain, so that rows and bounds are active at p.
struct Instance {
  PolynomialSystem system;
  std::vector<double> point;
};

// `square`: as many equations as variables (isolated solutions for the whole solver) and one
// inequality active at p; otherwise 1 to 4 rows of random relations.
Instance badly_scaled_instance(Rng& rng, bool square) {
  Instance instance;
  const int n = test::uniform_int(rng, 2, 4);
  const int m = square ? n + 1 : test::uniform_int(rng, 1, 4);
  for (int i = 0; i < n; ++i) {
    const double r = std::pow(10.0, test::uniform(rng, -3, 8));
    instance.system.add_variable(
        {"x" + std::to_string(i), Interval(-r, r), VariableRole::kOriginal});
    const int where = test::uniform_int(rng, 0, 2);
    instance.point.push_back(where == 0 ? -r : where == 1 ? r : test::uniform(rng, -r, r));
  }
  for (int k = 0; k < m; ++k) {
    Polynomial g;
    for (int i = 0; i < n; ++i)
      if (square || test::uniform_int(rng, 0, 3) != 0)
        g += Polynomial(
                 Interval(test::uniform(rng, -1, 1) * std::pow(10.0, test::uniform(rng, -9, 9)))) *
             Polynomial::variable(i);
    const int kind = square ? (k < n ? 0 : 1) : test::uniform_int(rng, 0, 2);
    const Relation relation = kind == 0   ? Relation::kEqual
                              : kind == 1 ? Relation::kLessEqual
                                          : Relation::kGreaterEqual;
    instance.system.add_constraint({g - Polynomial(g.evaluate(instance.point)), relation, 0});
  }
  return instance;
}

TEST(RigorousBound, ContractorSearch) {
  Rng rng(31337);
  int unsafe_emptied = 0, unsafe_cut = 0;
  std::string example;
  for (int k = 0; k < 1500; ++k) {
    const Instance instance = badly_scaled_instance(rng, false);
    const LiftedSystem lifted = lift(to_normal_form(instance.system));
    LinearRelaxationContractor::Options unsafe_options;
    unsafe_options.rigorous = false;
    LinearRelaxationContractor rigorous(lifted);
    LinearRelaxationContractor unsafe(lifted, unsafe_options);
    Box safe_box = lifted.initial_box(), unsafe_box = lifted.initial_box();
    ASSERT_TRUE(test::head_contains(safe_box, instance.point));
    rigorous.contract(safe_box);
    unsafe.contract(unsafe_box);
    ASSERT_TRUE(test::head_contains(safe_box, instance.point))
        << "case " << k << ": the rigorous relaxation lost " << test::describe_point(instance.point)
        << "\n"
        << test::describe_system(instance.system) << "box " << safe_box;
    if (!test::head_contains(unsafe_box, instance.point)) {
      if (unsafe_box.is_empty())
        ++unsafe_emptied;
      else
        ++unsafe_cut;
      if (example.empty())
        example = "case " + std::to_string(k) + ": " + test::describe_point(instance.point) + "\n" +
                  test::describe_system(instance.system);
    }
  }
  // The unsafe contractor trusted an infeasibility verdict and an optimum it should not have.
  EXPECT_GT(unsafe_emptied, 0);
  EXPECT_GT(unsafe_cut, 0);
  std::printf("unsafe relaxation lost the planted point: %d emptied, %d cut; first:\n%s",
              unsafe_emptied, unsafe_cut, example.c_str());
}

// The same at the level of the whole solver: square linear systems (plus an inequality active
// at the planted solution); relaxation.rigorous_bounds = false makes solve() miss the solution on
// some of them, the default never does.
TEST(RigorousBound, SolverSearch) {
  Rng rng(4711);
  int lost = 0, tried = 0;
  std::string example;
  for (int k = 0; k < 60 && lost < 3; ++k, ++tried) {
    const Instance instance = badly_scaled_instance(rng, true);
    const LiftedSystem lifted = lift(to_normal_form(instance.system));
    SolverOptions options;
    options.search.max_boxes = 5000;
    const SolveResult rigorous = solve(lifted, options);
    ASSERT_TRUE(test::result_contains(rigorous, instance.point, true))
        << "case " << k << ": the rigorous solver lost " << test::describe_point(instance.point)
        << "\n"
        << test::describe_system(instance.system);
    options.relaxation.rigorous_bounds = false;
    const SolveResult unsafe = solve(lifted, options);
    if (!test::result_contains(unsafe, instance.point, true)) {
      ++lost;
      if (example.empty())
        example = "case " + std::to_string(k) + ": " + test::describe_point(instance.point) + "\n" +
                  test::describe_system(instance.system);
    }
  }
  EXPECT_GT(lost, 0) << "no instance found in " << tried << " tries";
  std::printf("unsafe solver lost the planted solution on %d of %d systems; first:\n%s", lost,
              tried, example.c_str());
}

// A hand-made instance: x >= 2^-25 y with y in [-32, 32] is feasible at y = 32, x = 1 and at
// y = -32, x = -2^-20. The rigorous bounds keep both ends.
TEST(RigorousBound, TinyCoefficientKeepsEnds) {
  PolynomialSystem s;
  s.add_variable({"x", Interval(-1, 1), VariableRole::kOriginal});
  s.add_variable({"y", Interval(-32, 32), VariableRole::kOriginal});
  const double e = std::ldexp(1.0, -25);
  s.add_constraint({Polynomial::variable(0) - Polynomial(Interval(e)) * Polynomial::variable(1),
                    Relation::kGreaterEqual, 0});
  const LiftedSystem lifted = lift(to_normal_form(s));
  LinearRelaxationContractor rigorous(lifted);
  Box box = lifted.initial_box();
  rigorous.contract(box);
  EXPECT_TRUE(box.contains(std::vector<double>{-e * 32, -32})) << box;
  EXPECT_TRUE(box.contains(std::vector<double>{1, 32})) << box;
  EXPECT_TRUE(box.contains(std::vector<double>{1, -32})) << box;
}

}  // namespace
}  // namespace allgrasp
