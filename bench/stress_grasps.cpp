#include "stress_grasps.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/GraspSearch.hpp"
#include "allgrasp/hand/PlantedGrasp.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/system/NormalForm.hpp"

namespace allgrasp {

namespace {

// The largest joint difference between two configurations of the same fingers (radians,
// angles compared modulo a turn).
double joint_distance(const HandConfiguration& a, const HandConfiguration& b) {
  double worst = 0;
  for (std::size_t j = 0; j < a.joints.size() && j < b.joints.size(); ++j)
    for (std::size_t i = 0; i < a.joints[j].size(); ++i)
      worst = std::max(worst, std::fabs(std::remainder(a.joints[j][i] - b.joints[j][i], 2 * M_PI)));
  return worst;
}

}  // namespace

// Two-finger grasps with the flexions coupled (isolated configurations, seconds each), as in
// tests/hand/grasp_solve_test.cpp, on a new jittered hand each time. The planted configuration
// must be among the solutions; every certified one must be a grasp (contacts within 1e-9 m and
// 1e-9 rad: the Newton check of a grasp) and none found twice.
GraspStressCounts stress_grasps(long count, unsigned long seed, bool verbose) {
  GraspStressCounts counts;
  const auto start = std::chrono::steady_clock::now();
  std::mt19937_64 rng(seed ^ 0x6772617370ull);
  for (long trial = 0; trial < count; ++trial) {
    HandModel hand = random_ma1_like_hand(rng);
    // phi_2 = phi_3 = phi_4 needs flexion ranges that overlap.
    for (auto& finger : hand.fingers) {
      PaperFinger paper = *finger.paper;
      paper.limits[1] = paper.limits[2] = paper.limits[3] = Interval(0.0, 1.2);
      finger = paper_finger_model(finger.name, paper);
    }
    const PlantedGrasp p =
        plant_grasp(hand, rng, 2,
                    {paper_coupling("ring", 2, 3), paper_coupling("ring", 3, 4),
                     paper_coupling("middle", 2, 3), paper_coupling("middle", 3, 4)});
    const GraspFormulation f = formulate_grasp(hand, p.grasp);
    const LiftedSystem lifted = lift(to_normal_form(f.system));
    SolverOptions options;
    options.search.time_limit = 120;
    options = grasp_search_options(hand, p.grasp, f, options);
    const SolveResult result = solve(lifted, options);
    ++counts.tried;
    const bool complete = result.status == SolveStatus::kComplete;
    (complete ? counts.complete : counts.stopped) += 1;
    bool found = false;
    std::vector<HandConfiguration> certified;
    for (const auto& s : result.solutions) {
      const HandConfiguration c = decode_configuration(f, s.box);
      if (joint_distance(c, p.configuration) < 1e-6) found = true;
      if (!s.certified) continue;
      ++counts.certified;
      const GraspResidual r = grasp_residual(hand, p.grasp, c);
      if (!(r.distance < 1e-9 && r.normal_angle < 1e-9)) {
        ++counts.certified_not_grasp;
        std::printf("grasp %ld: CERTIFIED BUT NOT A GRASP (%.3g m, %.3g rad)\n", trial, r.distance,
                    r.normal_angle);
      }
      for (const auto& other : certified)
        if (joint_distance(other, c) < 1e-9) {
          ++counts.duplicates;
          std::printf("grasp %ld: CONFIGURATION CERTIFIED TWICE\n", trial);
        }
      certified.push_back(c);
    }
    // A stopped search keeps the planted configuration in an open box, which this check does
    // not decode: stopped grasps are counted, not judged.
    if (complete && !found) {
      ++counts.lost;
      std::printf("grasp %ld: PLANTED CONFIGURATION LOST\n", trial);
    }
    if (verbose)
      std::printf("grasp %ld: %s, %zu solutions (%zu certified)\n", trial,
                  complete ? "complete" : "stopped", result.solutions.size(), certified.size());
  }
  counts.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return counts;
}

}  // namespace allgrasp
