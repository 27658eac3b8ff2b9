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

bool holds_point(const Box& box, const std::vector<double>& point, double relative_slack) {
  if (box.is_empty() || box.size() < point.size()) return false;
  for (std::size_t i = 0; i < point.size(); ++i) {
    const double slack = relative_slack * (1 + std::fabs(point[i]));
    if (point[i] < box[i].lo() - slack || point[i] > box[i].hi() + slack) return false;
  }
  return true;
}

namespace {

// The checks of one planted grasp's search: the planted configuration among the solutions of a
// complete search; every certified one a grasp (contacts within 1e-9 m and 1e-9 rad: the
// Newton check of a grasp), none found twice. A stopped search must hold the plant's point of
// the formulation's variables in a solution or an open box.
void judge(const SolveResult& result, const GraspFormulation& f, const PlantedGrasp& p, long trial,
           bool verbose, GraspStressCounts& counts) {
  const std::vector<double> x = configuration_point(f, p.hand, p.configuration);
  auto holds = [&](const Box& box) { return holds_point(box, x, 1e-9); };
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
    const GraspResidual r = grasp_residual(p.hand, p.grasp, c);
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
  if (!complete) {
    found = false;
    for (const auto& s : result.solutions) found = found || holds(s.box);
    for (const auto& b : result.open_boxes) found = found || holds(b);
  }
  if (!found) {
    ++counts.lost;
    std::printf("grasp %ld: PLANTED CONFIGURATION LOST\n", trial);
  }
  if (verbose)
    std::printf("grasp %ld: %s, %zu solutions (%zu certified)\n", trial,
                complete ? "complete" : "stopped", result.solutions.size(), certified.size());
}

double at_limit_chance(long trial) { return trial % 3 == 2 ? 0.5 : 0.0; }

// Whether a joint of the plant lies exactly at one of its limits.
bool at_limits(const PlantedGrasp& p) {
  for (std::size_t j = 0; j < p.configuration.joints.size(); ++j)
    for (std::size_t i = 0; i < p.configuration.joints[j].size(); ++i) {
      const Interval& limits = p.hand.fingers[j].joints[i].limits;
      const double theta = p.configuration.joints[j][i];
      if (theta == limits.lo() || theta == limits.hi()) return true;
    }
  return false;
}

}  // namespace

// Two-finger grasps with the flexions coupled (isolated configurations, seconds each), as in
// tests/hand/grasp_solve_test.cpp, on a new jittered hand each time.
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
                     paper_coupling("middle", 2, 3), paper_coupling("middle", 3, 4)},
                    at_limit_chance(trial));
    counts.at_limits += at_limits(p);
    const GraspFormulation f = formulate_grasp(hand, p.grasp);
    const LiftedSystem lifted = lift(to_normal_form(f.system));
    SolverOptions options;
    options.search.time_limit = 120;
    options = grasp_search_options(hand, p.grasp, f, options);
    judge(solve(lifted, options), f, p, trial, verbose, counts);
  }
  counts.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return counts;
}

GraspStressCounts stress_general_grasps(long count, unsigned long seed, bool verbose) {
  GraspStressCounts counts;
  const auto start = std::chrono::steady_clock::now();
  std::mt19937_64 rng(seed ^ 0x67656e6572616cull);
  for (long trial = 0; trial < count; ++trial) {
    const int fingers = 2 + static_cast<int>(trial % 2);
    HandModel hand = random_general_hand(rng, fingers, static_cast<int>(trial % 6));
    // Joint q + 1 follows joint q (the same limits, so that the plant stays inside them), finger
    // by finger, until the joints less the grasp's 5 equations per finger leave no freedom
    // beyond the pose's 6.
    int free = 6 - 5 * fingers;
    for (const FingerModel& m : hand.fingers) free += m.joint_count();
    std::vector<Coupling> couplings;
    for (FingerModel& m : hand.fingers)
      for (int q = 0; q + 1 < m.joint_count() && free > 0; ++q, --free) {
        Coupling c;
        c.first = m.joints[static_cast<std::size_t>(q)].name;
        c.second = m.joints[static_cast<std::size_t>(q) + 1].name;
        m.joints[static_cast<std::size_t>(q) + 1].limits =
            m.joints[static_cast<std::size_t>(q)].limits;
        couplings.push_back(c);
      }
    const PlantedGrasp p = plant_grasp(hand, rng, fingers, couplings, at_limit_chance(trial));
    GraspFormulation f = formulate_grasp(hand, p.grasp);
    if (f.expected_dimension != 0) {
      ++counts.not_isolated;
      continue;
    }
    counts.at_limits += at_limits(p);
    const std::vector<double> x = configuration_point(f, hand, p.configuration);
    std::uniform_real_distribution<double> where(0.0, 1.0);
    for (std::size_t i = 0; i < 9; ++i) {  // the pose: o1, o2 (unit vectors) and o0
      auto& variable = f.system.variables()[i];
      const double lo = x[i] - 0.02 * where(rng);
      variable.domain = intersect(variable.domain, Interval(lo, lo + 0.02));
    }
    SolverOptions options;
    options.search.time_limit = 20;  // a stopped search is judged on its open boxes
    options = grasp_search_options(hand, p.grasp, f, options);
    judge(solve(lift(to_normal_form(f.system)), options), f, p, trial, verbose, counts);
  }
  counts.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return counts;
}

}  // namespace allgrasp
