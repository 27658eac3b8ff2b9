// The solver refuses input it cannot search, with an InputError instead of running forever.
#include <gtest/gtest.h>

#include <string>

#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/system/InputError.hpp"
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
