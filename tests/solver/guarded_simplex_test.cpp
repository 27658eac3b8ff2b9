// GuardedSimplex: an abort inside CLP's dual simplex (Debian's CLP keeps its assertions, and
// one fired on a badly scaled planted system of bench/stress) returns to the caller as an LP
// that gave nothing; an abort anywhere else still ends the process.
#include "allgrasp/solver/GuardedSimplex.hpp"

#include <gtest/gtest.h>
#include <ClpEventHandler.hpp>
#include <ClpSimplex.hpp>

#include <csignal>
#include <cstdlib>
#include <thread>
#include <vector>

namespace allgrasp {
namespace {

// min x + y subject to x + 2 y >= 2, 3 x + y >= 3, 0 <= x, y <= 10: optimum 1.4 at (0.8, 0.6).
void load_small_lp(ClpSimplex& lp) {
  lp.setLogLevel(0);
  lp.resize(0, 2);
  lp.setColumnBounds(0, 0, 10);
  lp.setColumnBounds(1, 0, 10);
  lp.setObjectiveCoefficient(0, 1);
  lp.setObjectiveCoefficient(1, 1);
  const int columns[2] = {0, 1};
  const double first[2] = {1, 2}, second[2] = {3, 1};
  lp.addRow(2, columns, first, 2, COIN_DBL_MAX);
  lp.addRow(2, columns, second, 3, COIN_DBL_MAX);
}

// Calls abort() from inside CLP's iterations, as its failed assertions do.
class AbortingHandler : public ClpEventHandler {
 public:
  int event(Event) override {
    std::abort();
    return -1;
  }
  ClpEventHandler* clone() const override { return new AbortingHandler(*this); }
};

TEST(GuardedSimplex, SolvesAnLpAsDualDoes) {
  ClpSimplex lp;
  load_small_lp(lp);
  ASSERT_TRUE(guarded_dual(lp, 0, 0));
  ASSERT_TRUE(lp.isProvenOptimal());
  EXPECT_NEAR(lp.objectiveValue(), 1.4, 1e-9);
}

TEST(GuardedSimplex, AnAbortInsideTheSimplexReturnsFalseAndTheProcessGoesOn) {
  if (!simplex_aborts_are_contained()) GTEST_SKIP() << "a sanitized build keeps aborts fatal";
  const long before = contained_simplex_aborts();
  // Each of two threads loses several LPs at once; the others go on solving.
  auto lose_and_solve = [] {
    for (int k = 0; k < 5; ++k) {
      auto* lost = new ClpSimplex;  // left, as the solver leaves a lost LP
      load_small_lp(*lost);
      AbortingHandler handler;
      lost->passInEventHandler(&handler);
      EXPECT_FALSE(guarded_dual(*lost, 0, 0));
      ClpSimplex fresh;
      load_small_lp(fresh);
      EXPECT_TRUE(guarded_dual(fresh, 0, 0));
      EXPECT_NEAR(fresh.objectiveValue(), 1.4, 1e-9);
    }
  };
  std::thread a(lose_and_solve), b(lose_and_solve);
  a.join();
  b.join();
  EXPECT_EQ(contained_simplex_aborts() - before, 10);
}

TEST(GuardedSimplexDeathTest, AnAbortOutsideAGuardedCallStillEndsTheProcess) {
  if (!simplex_aborts_are_contained()) GTEST_SKIP() << "a sanitized build keeps aborts fatal";
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  ClpSimplex lp;
  load_small_lp(lp);
  ASSERT_TRUE(guarded_dual(lp, 0, 0));  // the handler is installed
  EXPECT_EXIT(std::abort(), ::testing::KilledBySignal(SIGABRT), "");
  // Also after a contained abort.
  EXPECT_EXIT(
      {
        ClpSimplex lost;
        load_small_lp(lost);
        AbortingHandler handler;
        lost.passInEventHandler(&handler);
        if (guarded_dual(lost, 0, 0)) std::exit(3);
        std::abort();
      },
      ::testing::KilledBySignal(SIGABRT), "");
}

}  // namespace
}  // namespace allgrasp
