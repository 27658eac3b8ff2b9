// Several workers over one queue must return what one worker returns (up to order): the same
// certified solutions, the same count, and a stopped search must still account for every box.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/solver/ProcessMemory.hpp"
#include "allgrasp/system/MinibexReader.hpp"
#include "allgrasp/system/NormalForm.hpp"

namespace allgrasp {
namespace {

std::vector<std::vector<double>> centres(const SolveResult& r) {
  std::vector<std::vector<double>> c;
  for (const auto& s : r.solutions) c.push_back(s.box.midpoint());
  return c;
}

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::fabs(a[k] - b[k]));
  return d;
}

void expect_same_solutions(const std::string& file) {
  const LiftedSystem lifted = lift(to_normal_form(read_minibex_file(file)));
  SolverOptions one, many;
  many.search.threads = 3;  // more workers than cores: contention on the queue is exercised too
  const SolveResult a = solve(lifted, one), b = solve(lifted, many);
  ASSERT_EQ(a.status, SolveStatus::kComplete);
  ASSERT_EQ(b.status, SolveStatus::kComplete);
  ASSERT_EQ(a.solutions.size(), b.solutions.size()) << file;
  // One to one: every solution of one worker has exactly one counterpart among many workers'
  // (order differs, and solutions can share coordinates, so match by distance).
  const auto ca = centres(a), cb = centres(b);
  std::vector<char> used(cb.size(), 0);
  for (const auto& p : ca) {
    int match = -1;
    for (std::size_t j = 0; j < cb.size(); ++j)
      if (!used[j] && distance(p, cb[j]) < 1e-9) match = static_cast<int>(j);
    ASSERT_GE(match, 0) << file << ": a solution of one worker is missing with several";
    used[match] = 1;
  }
  for (const auto& s : b.solutions) EXPECT_TRUE(s.certified) << file;
}

TEST(Threads, SameSolutionsAsOneWorker) {
  expect_same_solutions(std::string(ALLGRASP_SOURCE_DIR) + "/bench/systems/kin1-6r.mbx");
  expect_same_solutions(std::string(ALLGRASP_SOURCE_DIR) + "/bench/systems/cyclohexane.mbx");
  expect_same_solutions(std::string(ALLGRASP_SOURCE_DIR) + "/examples/planar-2r-ik.mbx");
}

TEST(Threads, StoppedSearchKeepsEveryOpenBox) {
  const LiftedSystem lifted = lift(to_normal_form(
      read_minibex_file(std::string(ALLGRASP_SOURCE_DIR) + "/bench/systems/kin1-6r.mbx")));
  SolverOptions options;
  options.search.threads = 2;
  options.search.max_boxes = 5;
  const SolveResult r = solve(lifted, options);
  EXPECT_EQ(r.status, SolveStatus::kStopped);
  EXPECT_FALSE(r.open_boxes.empty());
  // Every solution of the complete run lies in a solution box or an open box of the stopped one.
  const SolveResult full = solve(lifted, SolverOptions{});
  for (const auto& s : full.solutions) {
    const auto p = s.box.midpoint();
    bool covered = false;
    for (const auto& b : r.open_boxes) covered = covered || b.contains(p);
    for (const auto& b : r.solutions) covered = covered || b.box.intersects(s.box);
    EXPECT_TRUE(covered);
  }
}

TEST(Threads, CheckpointsWhileWorkersRunResumeToTheSameSolutions) {
  // Snapshots taken every 10 ms while three workers split and solve boxes (what --checkpoint
  // writes; the ThreadSanitizer build runs this): each one resumes to the whole answer.
  const LiftedSystem lifted = lift(to_normal_form(
      read_minibex_file(std::string(ALLGRASP_SOURCE_DIR) + "/bench/systems/kin1-6r.mbx")));
  SolverOptions options;
  options.search.threads = 3;
  options.output.checkpoint_interval = 0.01;
  std::vector<SearchState> states;
  options.output.checkpoint = [&](const SearchState& state) { states.push_back(state); };
  const SolveResult full = solve(lifted, options);
  ASSERT_EQ(full.status, SolveStatus::kComplete);
  ASSERT_GE(states.size(), 2u);  // the first, before any work, and the last
  EXPECT_EQ(states.front().open_boxes.size(), 1u);
  EXPECT_TRUE(states.back().open_boxes.empty());
  SolverOptions again;
  again.search.threads = 2;
  for (const std::size_t k : {std::size_t{0}, states.size() / 2, states.size() - 1}) {
    const SolveResult r = resume(lifted, states[k], again);
    ASSERT_EQ(r.status, SolveStatus::kComplete);
    EXPECT_EQ(r.solutions.size(), full.solutions.size()) << "from snapshot " << k;
  }
}

TEST(ProcessMemory, AllocatorKeepsFreedMemoryOnGlibc) {
#if defined(__GLIBC__)
  EXPECT_TRUE(keep_freed_memory_for_reuse());  // both settings within glibc's ranges
#else
  EXPECT_FALSE(keep_freed_memory_for_reuse());
#endif
}

}  // namespace
}  // namespace allgrasp
