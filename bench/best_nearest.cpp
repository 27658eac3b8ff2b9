// `--best nearest` against a local solver started at q0 (issue 26, item 6): for seeded random
// planted grasps (jittered MA-I-like hands, four fingers, two couplings, so isolated
// configurations; with --curves one coupling, so a curve, searched at sigma 0.05), q0 is the
// planted configuration with every joint moved by a uniform amount in [-R, R] radians (kept in its
// limits), as a hand's current pose near a grasp. The complete search and BestConfiguration give
// the configuration nearest q0 (squared joint distance) with a proven bound; Levenberg-Marquardt
// (LocalGraspSolver) starts at q0 with the planted object pose (the local solver's most favourable
// start) and, where it fails, from up to `restarts` random starts (TRAC-IK style: the first
// accepted answer). Prints, per grasp, both distances and the seconds, then how often the local
// answer is none or farther than the nearest, and the median extra distance (radians, Euclidean
// over the joints) where it is farther.
//
//   best_nearest [--planted N] [--seed S] [--perturbation R] [--restarts K] [--threads T]
//                [--curves]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "allgrasp/hand/BestConfiguration.hpp"
#include "allgrasp/hand/GraspObjective.hpp"
#include "allgrasp/hand/GraspSearch.hpp"
#include "allgrasp/hand/LocalGraspSolver.hpp"
#include "allgrasp/hand/PlantedGrasp.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/system/NormalForm.hpp"

using namespace allgrasp;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double squared_distance(const HandConfiguration& c, const HandConfiguration& q0) {
  double d = 0;
  for (std::size_t i = 0; i < c.joints.size(); ++i)
    for (std::size_t q = 0; q < c.joints[i].size(); ++q)
      d += std::pow(c.joints[i][q] - q0.joints[i][q], 2);
  return d;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

}  // namespace

int main(int argc, char** argv) {
  int planted = 6, restarts = 10, threads = 2;
  unsigned seed = 26;
  double perturbation = 0.3;
  bool curves = false;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--curves") {
      curves = true;
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "%s needs a value\n", argv[i]);
      return 2;
    }
    const char* value = argv[++i];
    if (flag == "--planted") {
      planted = std::atoi(value);
    } else if (flag == "--seed") {
      seed = static_cast<unsigned>(std::atoi(value));
    } else if (flag == "--perturbation") {
      perturbation = std::atof(value);
    } else if (flag == "--restarts") {
      restarts = std::atoi(value);
    } else if (flag == "--threads") {
      threads = std::atoi(value);
    } else {
      std::fprintf(stderr, "unknown option %s\n", flag.c_str());
      return 2;
    }
  }
  std::mt19937_64 rng(seed);
  std::printf(
      "grasp  configurations  best_distance  certified  search_s  best_s  "
      "local_distance  local_from  local_s\n");
  int none = 0, farther = 0, counted = 0;
  std::vector<double> extra;
  for (int trial = 0; trial < planted; ++trial) {
    const HandModel hand = random_ma1_like_hand(rng);
    std::vector<Coupling> couplings = {paper_coupling("ring", 3, 4)};
    if (!curves) couplings.push_back(paper_coupling("middle", 3, 4));
    const PlantedGrasp p = plant_grasp(hand, rng, 4, couplings);
    const GraspFormulation f = formulate_grasp(hand, p.grasp);
    const LiftedSystem lifted = lift(to_normal_form(f.system));
    SolverOptions options;
    options.search.sigma = curves ? 0.05 : 1e-6;
    options.search.threads = threads;
    options = grasp_search_options(hand, p.grasp, f, options);
    // q0: the plant moved within its limits; coupled joints moved together.
    HandConfiguration q0 = p.configuration;
    std::map<std::string, GraspObjective::Target> targets;
    for (std::size_t i = 0; i < f.fingers.size(); ++i) {
      const FingerModel& m = hand.fingers[f.fingers[i].finger];
      for (int q = 0; q < m.joint_count(); ++q) {
        double& phi = q0.joints[i][q];
        phi = std::uniform_real_distribution<double>(phi - perturbation, phi + perturbation)(rng);
        phi = std::clamp(phi, m.joints[q].limits.lo(), m.joints[q].limits.hi());
        targets[m.joints[q].name] = {phi, 1};
      }
    }
    const auto search_start = std::chrono::steady_clock::now();
    const SolveResult result = solve(lifted, options);
    const double search_seconds = seconds_since(search_start);
    const auto best_start = std::chrono::steady_clock::now();
    const BestConfiguration best = best_configuration(
        lifted, options, result, GraspObjective::nearest(hand, f, targets), BestOptions{});
    const double best_seconds = seconds_since(best_start);

    const LocalGraspSolver local(hand, p.grasp);
    const auto local_start = std::chrono::steady_clock::now();
    HandConfiguration start = q0;
    start.object_pose = p.configuration.object_pose;
    LocalSolveResult r = local.solve(start);
    std::string from = "q0";
    for (int k = 0; k < restarts && !r.accepted(); ++k) {
      r = local.solve(local.random_start(rng, StartPose::kBestFit));
      from = "restart " + std::to_string(k + 1);
    }
    const double local_seconds = seconds_since(local_start);
    const double best_distance = best.found ? std::sqrt(best.value) : NAN;
    const double local_distance =
        r.accepted() ? std::sqrt(squared_distance(r.configuration, q0)) : NAN;
    std::printf("%5d  %14zu  %13.6f  %9s  %8.2f  %6.2f  %14.6f  %10s  %7.3f\n", trial,
                result.solutions.size(), best_distance, best.certified ? "yes" : "no",
                search_seconds, best_seconds, local_distance, r.accepted() ? from.c_str() : "none",
                local_seconds);
    if (!best.found) continue;
    ++counted;
    if (!r.accepted()) {
      ++none;
    } else if (local_distance > best_distance + 1e-6) {
      ++farther;
      extra.push_back(local_distance - best_distance);
    }
  }
  std::printf(
      "\n%d planted grasps with a best configuration; the local answer was none on %d, "
      "farther than the nearest on %d; median extra distance where farther %.4f rad\n",
      counted, none, farther, median(extra));
  return 0;
}
