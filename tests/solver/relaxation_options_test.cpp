// Options that change how much LP work the solver does must not change what it returns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/solver/LinearRelaxation.hpp"
#include "allgrasp/solver/Propagation.hpp"
#include "allgrasp/system/MinibexReader.hpp"
#include "allgrasp/system/NormalForm.hpp"

namespace allgrasp {
namespace {

// Both searches complete with as many solutions, each of b's certified and meeting one of a's.
void expect_same_solutions(const SolveResult& a, const SolveResult& b, const std::string& what) {
  ASSERT_EQ(a.status, SolveStatus::kComplete) << what;
  ASSERT_EQ(b.status, SolveStatus::kComplete) << what;
  ASSERT_EQ(a.solutions.size(), b.solutions.size()) << what;
  for (const auto& s : b.solutions) {
    EXPECT_TRUE(s.certified) << what << ": " << s.box;
    EXPECT_TRUE(std::any_of(a.solutions.begin(), a.solutions.end(),
                            [&](const auto& t) { return t.box.intersects(s.box); }))
        << what << ": a solution the other search does not find, " << s.box;
  }
}

TEST(ProductiveLps, SameCertifiedSolutionsWithFewerLps) {
  // Only the LPs that narrowed their bound last time run again on a box: fewer LPs on these
  // (a 3R arm, a planar 2R arm: same boxes), the same solutions, each one in one certified box.
  int compared = 0;
  for (const char* name : {"/bench/systems/arm-3r-offset-position-ik.mbx",
                           "/examples/planar-2r-ik.mbx", "/bench/systems/cyclohexane.mbx"}) {
    const std::string file = std::string(ALLGRASP_SOURCE_DIR) + name;
    const LiftedSystem lifted = lift(to_normal_form(read_minibex_file(file)));
    SolverOptions all, productive;
    all.relaxation.productive_fraction = 0;
    productive.relaxation.productive_fraction = 0.01;
    // Five tangents: with seven only the 3R arm's two searches split the same boxes.
    all.relaxation.square_tangents = productive.relaxation.square_tangents = 5;
    const SolveResult a = solve(lifted, all), b = solve(lifted, productive);
    expect_same_solutions(a, b, file);
    if (a.statistics.boxes_processed == b.statistics.boxes_processed) {
      EXPECT_LT(b.statistics.lp_solved, a.statistics.lp_solved) << file;
      ++compared;
    }
  }
  EXPECT_GE(compared, 2) << "the arms' searches no longer split the same boxes both ways";
}

TEST(InheritedBases, SameCertifiedSolutionsWithFewerPivots) {
  // The halves of a split box start their LPs from the bases the box's LPs ended in: on the 6R
  // and the 3-RPR platform, one thread and two, fewer simplex pivots per LP than from the
  // worker's last LP of each objective, and the same certified solutions. With no room for
  // the bases (SolverOptions::Relaxation::inherited_bases_budget 0), exactly the LPs without them.
  for (const char* name :
       {"/bench/systems/kin1-6r.mbx", "/bench/systems/planar-3rpr-forward-kinematics.mbx"}) {
    const std::string file = std::string(ALLGRASP_SOURCE_DIR) + name;
    const LiftedSystem lifted = lift(to_normal_form(read_minibex_file(file)));
    for (int threads : {1, 2}) {
      SolverOptions last, inherited;
      last.relaxation.inherit_objective_bases = false;
      last.search.threads = inherited.search.threads = threads;
      const SolveResult a = solve(lifted, last), b = solve(lifted, inherited);
      expect_same_solutions(a, b, file);
      ASSERT_GT(a.statistics.lp_solved, 0) << file;
      ASSERT_GT(b.statistics.lp_solved, 0) << file;
      const double per_lp_a = double(a.statistics.lp_pivots) / a.statistics.lp_solved;
      const double per_lp_b = double(b.statistics.lp_pivots) / b.statistics.lp_solved;
      EXPECT_LT(per_lp_b, 0.95 * per_lp_a) << file << ", threads " << threads;
    }
    // No room for any bases (budget 0): one thread does exactly the LPs without them.
    SolverOptions last, no_room;
    last.relaxation.inherit_objective_bases = false;
    last.search.threads = no_room.search.threads = 1;
    no_room.relaxation.inherited_bases_budget = 0;
    const SolveResult a = solve(lifted, last), b = solve(lifted, no_room);
    EXPECT_EQ(a.statistics.lp_solved, b.statistics.lp_solved) << file;
    EXPECT_EQ(a.statistics.lp_pivots, b.statistics.lp_pivots) << file;
  }
}

TEST(DefinedVariables, SameCertifiedSolutionsWithFewerLps) {
  // s and t defined from x and y (named monomials, as in IBEX's Fourbar-icse.bch): judged,
  // split and bounded by LP only on x and y, the search finds the same certified solutions of
  // x^2 + y^2 = 1, x y + x = 0.9 with fewer LPs.
  const std::string text = R"(Variables x in [-2, 2]; y in [-2, 2]; s in [-10, 10]; t in [-10, 10];
Constraints
  s = x*y;
  t = x^2;
  t + y^2 = 1;
  s + x = 0.9;
end)";
  MinibexOptions keep;
  keep.defined_variables = false;
  const LiftedSystem all = lift(to_normal_form(read_minibex(text, "test.mbx", keep)));
  const LiftedSystem defined = lift(to_normal_form(read_minibex(text, "test.mbx")));
  ASSERT_EQ(all.original_count, 4u);
  ASSERT_EQ(defined.original_count, 2u);
  const SolveResult a = solve(all), b = solve(defined);
  ASSERT_GE(b.solutions.size(), 2u);
  expect_same_solutions(a, b, "defined variables");
  EXPECT_LT(b.statistics.lp_solved, a.statistics.lp_solved);
  // s and t are narrow in each solution box all the same (propagation through their
  // definitions), and hold x y and x^2.
  for (const auto& sol : b.solutions) {
    EXPECT_TRUE(sol.box[2].intersects(sol.box[0] * sol.box[1])) << sol.box;
    EXPECT_TRUE(sol.box[3].intersects(sqr(sol.box[0]))) << sol.box;
    EXPECT_LT(sol.box[2].width(), 1e-6) << sol.box;
    EXPECT_LT(sol.box[3].width(), 1e-6) << sol.box;
  }
}

TEST(ObjectiveBases, LaterPassesPivotLessForTheSameBounds) {
  // A second LP pass on a box, each LP started from its own objective's last basis, must pivot
  // less than one started from the previous objective's optimum, and end at the same bounds.
  const std::string file = std::string(ALLGRASP_SOURCE_DIR) + "/bench/systems/kin1-6r.mbx";
  const LiftedSystem lifted = lift(to_normal_form(read_minibex_file(file)));
  Box start = lifted.initial_box();
  PropagationContractor(lifted).contract(start);
  ASSERT_FALSE(start.is_empty());
  Box result[2];
  long second_pass_pivots[2];
  for (int bases = 0; bases < 2; ++bases) {
    LinearRelaxationContractor::Options options;
    options.objective_bases = bases == 1;
    LinearRelaxationContractor relaxation(lifted, options);
    Box box = start;
    relaxation.contract(box);  // the first pass: no saved basis either way
    ASSERT_FALSE(box.is_empty());
    const long first = relaxation.statistics().pivots;
    relaxation.contract(box);
    ASSERT_FALSE(box.is_empty());
    second_pass_pivots[bases] = relaxation.statistics().pivots - first;
    result[bases] = box;
  }
  // Measured: 153 pivots against 317 (restoring the opposite direction's basis: 408).
  EXPECT_LT(second_pass_pivots[1], second_pass_pivots[0]);
  for (std::size_t j = 0; j < lifted.original_count; ++j) {
    const double tolerance = 1e-9 * (1 + start[j].width());
    EXPECT_NEAR(result[1][j].lo(), result[0][j].lo(), tolerance) << lifted.names[j];
    EXPECT_NEAR(result[1][j].hi(), result[0][j].hi(), tolerance) << lifted.names[j];
  }
}

TEST(RelaxationObjectives, AVariableLeftOutIsNotBoundedByLps) {
  // kin1-6r after propagation, on one half of its box: a variable that an LP pass narrows
  // keeps its bounds once its objectives are left out, and two LPs fewer run.
  const std::string file = std::string(ALLGRASP_SOURCE_DIR) + "/bench/systems/kin1-6r.mbx";
  const LiftedSystem lifted = lift(to_normal_form(read_minibex_file(file)));
  Box start = lifted.initial_box().bisect(0).first;
  lifted.complete(start);
  PropagationContractor(lifted).contract(start);
  ASSERT_FALSE(start.is_empty());
  LinearRelaxationContractor all(lifted);
  Box a = start;
  all.contract(a);
  ASSERT_FALSE(a.is_empty());
  std::size_t narrowed = 0;
  while (narrowed < lifted.original_count && !(a[narrowed].width() < start[narrowed].width()))
    ++narrowed;
  ASSERT_LT(narrowed, lifted.original_count) << "the LPs narrow no variable here any more";

  LinearRelaxationContractor::Options options;
  options.objectives.assign(lifted.original_count, 1);
  options.objectives[narrowed] = 0;
  LinearRelaxationContractor without(lifted, options);
  Box b = start;
  without.contract(b);
  ASSERT_FALSE(b.is_empty());
  EXPECT_EQ(b[narrowed].lo(), start[narrowed].lo()) << lifted.names[narrowed];
  EXPECT_EQ(b[narrowed].hi(), start[narrowed].hi()) << lifted.names[narrowed];
  EXPECT_LT(without.statistics().lp_solved, all.statistics().lp_solved);

  options.objectives.assign(lifted.original_count + 1, 1);
  EXPECT_THROW(LinearRelaxationContractor(lifted, options), std::invalid_argument);
}

// A planar two-link arm written with its absolute angles over a full turn: two postures.
constexpr const char* kTwoLinkArm = R"(Variables
  a in [0, 6.3]; b in [0, 6.3];
Constraints
  cos(a) + 0.8*cos(b) = 1.1;
  sin(a) + 0.8*sin(b) = 0.9;
end)";

TEST(RelaxationAngles, ABoxWithinAQuarterLeavesOutTheFlatterOne) {
  const PolynomialSystem system = read_minibex(kTwoLinkArm);
  ASSERT_EQ(system.angles().size(), 2u);
  const LiftedSystem lifted = lift(to_normal_form(system));
  const AngleVariable& a = system.angles()[0];
  LinearRelaxationContractor::Options options;
  options.angles = system.angles();
  // Over the whole turn neither can go: the same LPs with the angles as without.
  {
    LinearRelaxationContractor all(lifted), per_box(lifted, options);
    Box x = lifted.initial_box(), y = x;
    all.contract(x);
    per_box.contract(y);
    EXPECT_EQ(per_box.statistics().lp_solved, all.statistics().lp_solved);
  }
  // a within [0.1, 0.45]: the cosine is the flatter, its LPs go; bounds stay sound.
  Box start = lifted.initial_box();
  start[a.cosine] = Interval(std::cos(0.45), std::cos(0.1));
  start[a.sine] = Interval(std::sin(0.1), std::sin(0.45));
  lifted.complete(start);
  LinearRelaxationContractor all(lifted), per_box(lifted, options);
  Box x = start, y = start;
  all.contract(x);
  per_box.contract(y);
  EXPECT_LT(per_box.statistics().lp_solved, all.statistics().lp_solved);
  EXPECT_EQ(y[a.cosine].lo(), start[a.cosine].lo());
  EXPECT_EQ(y[a.cosine].hi(), start[a.cosine].hi());

  options.angles[0].cosine = static_cast<int>(lifted.original_count);
  EXPECT_THROW(LinearRelaxationContractor(lifted, options), std::invalid_argument);
}

TEST(RelaxationAngles, SameCertifiedSolutionsWithFewerLps) {
  const PolynomialSystem system = read_minibex(kTwoLinkArm);
  const LiftedSystem lifted = lift(to_normal_form(system));
  SolverOptions all, per_box;
  per_box.relaxation.angles = system.angles();
  const SolveResult a = solve(lifted, all), b = solve(lifted, per_box);
  EXPECT_EQ(a.solutions.size(), 2u);
  expect_same_solutions(a, b, "two-link arm");
  EXPECT_LT(b.statistics.lp_solved, a.statistics.lp_solved);
}

TEST(SquareTangents, SameCertifiedSolutionsWithThreeOrSeven) {
  for (const char* name :
       {"/bench/systems/cyclohexane.mbx", "/bench/systems/arm-3r-offset-position-ik.mbx"}) {
    const std::string file = std::string(ALLGRASP_SOURCE_DIR) + name;
    const LiftedSystem lifted = lift(to_normal_form(read_minibex_file(file)));
    SolverOptions three, seven;
    three.relaxation.square_tangents = 3;
    seven.relaxation.square_tangents = 7;
    expect_same_solutions(solve(lifted, three), solve(lifted, seven), file);
  }
  LinearRelaxationContractor::Options options;
  options.square_tangents = 1;
  const LiftedSystem lifted =
      lift(to_normal_form(read_minibex("Variables x in [0, 1];\nConstraints x^2 = 0.5; end")));
  EXPECT_THROW(LinearRelaxationContractor(lifted, options), std::invalid_argument);
}

}  // namespace
}  // namespace allgrasp
