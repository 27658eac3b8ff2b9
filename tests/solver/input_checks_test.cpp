// The solver refuses input it cannot search, with an InputError instead of running forever.
#include <gtest/gtest.h>

#include <string>

#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/system/InputError.hpp"
#include "allgrasp/system/MinibexReader.hpp"
#include "allgrasp/system/NormalForm.hpp"

namespace allgrasp {
namespace {

TEST(Solve, RefusesASystemWithoutConstraints) {
  PolynomialSystem s;
  s.add_variable({"x", Interval(0, 1), VariableRole::kOriginal});
  const LiftedSystem lifted = lift(to_normal_form(s));
  try {
    solve(lifted);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no constraints"), std::string::npos) << e.what();
  }
}

TEST(Solve, BoundsAVariableWithoutDomainThroughItsQuadraticConstraints) {
  // The cyclohexane benchmark as IBEX ships it (cyclohexan3D.bch): x has no domain, and
  // propagation over the normal form cannot bound it (x^2 and x y are auxiliaries there); the
  // constraints quadratic in x with 1 + y^2 > 0 do. All 16 conformations, certified.
  const PolynomialSystem s = read_minibex(R"(Variables
  x;
  y in [-1e8, 1e8];
  z in [-1e8, 1e8];
Constraints
  y^2*(1 + z^2) + z*(z - 24*y) = -13;
  x^2*(1 + y^2) + y*(y - 24*x) = -13;
  z^2*(1 + x^2) + x*(x - 24*z) = -13;
end
)",
                                          "cyclohexan3D.mbx");
  SolverOptions options;
  options.search.threads = 1;
  const SolveResult r = solve(lift(to_normal_form(s)), options);
  EXPECT_EQ(r.status, SolveStatus::kComplete);
  ASSERT_EQ(r.solutions.size(), 16u);
  for (const auto& solution : r.solutions) EXPECT_TRUE(solution.certified);
}

}  // namespace
}  // namespace allgrasp

namespace allgrasp {
namespace {

TEST(Solve, RefusesAVariableThatNothingBounds) {
  PolynomialSystem s;
  const int x = s.add_variable({"x", Interval::entire(), VariableRole::kOriginal});
  const int y = s.add_variable({"y", Interval(0, 1), VariableRole::kOriginal});
  s.add_constraint({Polynomial::variable(x) * Polynomial::variable(y), Relation::kEqual, 0});
  try {
    solve(lift(to_normal_form(s)));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unbounded"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace allgrasp
