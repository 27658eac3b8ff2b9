// Powers of sums named by the Minibex reader (MinibexOptions::name_powered_sums) leave the
// solutions as they are: the same certified roots as the expanded system, and IBEX's
// Directkin, which the expanded form does not finish, complete (as `allgrasp solve` runs it).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "allgrasp/system/AngleArc.hpp"
#include "allgrasp/system/MinibexReader.hpp"
#include "solver_test_support.hpp"

namespace allgrasp {
namespace {

TEST(NamedSums, SameCertifiedSolutionsAsExpanded) {
  // Two circles of the rotated coordinates (x y - z, x + y z) and a plane: isolated roots.
  const std::string text = R"(Variables
  x in [-2, 2]; y in [-2, 2]; z in [-2, 2];
Constraints
  (x*y - z)^2 + (x + y*z - 0.5)^2 = 1;
  (x*z + y)^2 + (y*z - x)^2 = 2;
  x + 2*y - z = 0.25;
end)";
  MinibexOptions expand;
  expand.name_powered_sums = false;
  const PolynomialSystem named = read_minibex(text);
  const PolynomialSystem expanded = read_minibex(text, "<input>", expand);
  ASSERT_EQ(named.size(), 7u);  // four sums named
  ASSERT_EQ(expanded.size(), 3u);
  SolverOptions options;
  options.search.time_limit = 60;
  const SolveResult a = test::solve_system(named, options);
  const SolveResult b = test::solve_system(expanded, options);
  ASSERT_EQ(a.status, SolveStatus::kComplete);
  ASSERT_EQ(b.status, SolveStatus::kComplete);
  ASSERT_GE(b.solutions.size(), 2u);
  EXPECT_EQ(a.solutions.size(), b.solutions.size()) << b.solutions.size() << " roots expanded";
  for (const auto& s : b.solutions) {
    EXPECT_TRUE(s.certified) << s.box;
    // The expanded root's midpoint lies in a named-form solution box (within its width).
    const std::vector<double> point = test::head(s.box, 3).midpoint();
    bool found = false;
    for (const auto& t : a.solutions) {
      EXPECT_TRUE(t.certified) << t.box;
      bool inside = true;
      for (int i = 0; i < 3; ++i)
        inside = inside && std::fabs(t.box[i].mid() - point[i]) <= 1e-6 + t.box[i].width();
      found = found || inside;
    }
    EXPECT_TRUE(found) << "root near " << test::head(s.box, 3) << " lost when named";
  }
}

TEST(NamedSums, IbexDirectkinIsComplete) {
  const auto path = std::filesystem::path(ALLGRASP_SHARED_DATA) / "ibex" / "Directkin.bch";
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) GTEST_SKIP() << "no " << path;
  const PolynomialSystem system = read_minibex_file(path.string());
  SolverOptions options;
  options.search.time_limit = 400;
  options.search.threads = 2;
  // As `allgrasp solve` runs it: each box leaves out the LPs of a cosine or sine of its two
  // angles that the other one fixes.
  options.relaxation.angles = system.angles();
  ASSERT_EQ(options.relaxation.angles.size(), 2u);
  const SolveResult result = test::solve_system(system, options);
  ASSERT_EQ(result.status, SolveStatus::kComplete);
  ASSERT_EQ(result.solutions.size(), 2u);
  for (const auto& s : result.solutions) {
    EXPECT_TRUE(s.certified) << s.box;
    const Box original = test::head(s.box, system.original_count());
    for (const auto& c : system.constraints()) {
      if (c.polynomial.variables().back() >= static_cast<int>(system.original_count())) continue;
      EXPECT_TRUE(c.may_hold(c.polynomial.evaluate(original))) << original;
    }
  }
}

}  // namespace
}  // namespace allgrasp
