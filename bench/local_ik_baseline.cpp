// The local baseline against the complete solver (issue #4, the paper's comparison): for the
// MA-I grasp with its planted configuration and for seeded random planted grasps (jittered
// MA-I-like hands, two couplings so that solutions are isolated), how many distinct
// configurations Levenberg-Marquardt finds from 1, 10 and 100 random starts, how often it
// finds none although one is known to exist, the fraction of starts that converge within the
// limits, and the seconds of each method; allgrasp's count comes from its JSON output.
//
//   local_ik_baseline [--allgrasp PATH | --skip-allgrasp] [--time-limit T] [--planted N]
//                     [--seed S] [--ma1 DIR] [--start-pose best-fit|random] [--work DIR]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "allgrasp/hand/LocalGraspSolver.hpp"
#include "allgrasp/hand/PlantedGrasp.hpp"
#include "allgrasp/io/ConfigurationJson.hpp"
#include "allgrasp/io/HandYaml.hpp"
#include "allgrasp/solver/ProcessMemory.hpp"

namespace fs = std::filesystem;
using namespace allgrasp;

namespace {

// Converged local results are exact to rounding, so they are told apart finely; allgrasp's
// configurations are decoded at box centres (boxes of width 1e-6 in cosines and sines), and
// neighbouring boxes of one solution must count once, so its comparisons are coarser.
constexpr double kLocalTolerance = 1e-6;
constexpr double kCompleteTolerance = 1e-4;
constexpr int kStarts[] = {1, 10, 100};

struct Case {
  std::string name;
  HandModel hand;
  Grasp grasp;
  std::string grasp_file;  // as allgrasp reads it
  std::optional<HandConfiguration> planted;
};

struct CompleteRun {
  std::string status = "skipped";
  std::vector<HandConfiguration> distinct;
  double seconds = 0;
};

struct LocalRun {
  std::array<std::size_t, 3> distinct{};     // after 1, 10, 100 starts
  std::vector<HandConfiguration> solutions;  // distinct, after all starts
  int accepted = 0, outside_limits = 0, starts = 0;
  double seconds = 0;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

CompleteRun run_allgrasp(const std::string& binary, const Case& c, double time_limit,
                         const fs::path& work) {
  CompleteRun run;
  const fs::path out = work / (c.name + ".allgrasp.json");
  fs::remove(out);
  char limit[32];
  std::snprintf(limit, sizeof limit, "%g", time_limit);
  const std::string command = "'" + binary + "' grasp '" + c.grasp_file + "' --json '" +
                              out.string() + "' --threads 1 --time-limit " + limit + " 2>/dev/null";
  const auto start = std::chrono::steady_clock::now();
  const int code = std::system(command.c_str());
  run.seconds = seconds_since(start);
  if (code != 0 || !fs::exists(out)) {
    run.status = "failed";
    return run;
  }
  const auto json = nlohmann::json::parse(std::ifstream(out));
  run.status = json["status"].get<std::string>();
  const Units units = units_from_json(json, out.string());
  std::vector<HandConfiguration> all;
  for (const auto& s : json["solutions"])
    all.push_back(
        configuration_from_json(s["joints"], s["object_pose"], c.grasp, units, out.string()));
  // allgrasp decodes angles by atan2, in (-pi, pi]; a joint whose range reaches past pi (the
  // MA-I thumb's) is compared in its limits' turn, as the local results are.
  for (HandConfiguration& configuration : all)
    for (std::size_t j = 0; j < c.grasp.contacts.size(); ++j)
      for (int i = 0; i < 4; ++i) {
        const Interval& limit =
            c.hand.fingers[c.hand.find(c.grasp.contacts[j].finger)].joints[i].limits;
        double& phi = configuration.joints[j][i];
        while (phi < limit.lo()) phi += 2 * M_PI;
        while (phi - 2 * M_PI >= limit.lo()) phi -= 2 * M_PI;
      }
  run.distinct = distinct_configurations(all, kCompleteTolerance, kCompleteTolerance);
  return run;
}

LocalRun run_local(const Case& c, StartPose pose, std::uint64_t seed) {
  LocalRun run;
  std::mt19937_64 rng(seed);
  const auto start = std::chrono::steady_clock::now();
  const LocalGraspSolver solver(c.hand, c.grasp);
  std::vector<HandConfiguration> found;
  std::size_t stage = 0;
  for (int k = 1; k <= kStarts[2]; ++k) {
    const LocalSolveResult r = solver.solve(solver.random_start(rng, pose));
    ++run.starts;
    if (r.accepted()) {
      ++run.accepted;
      bool repeat = false;
      for (const auto& f : found)
        repeat = repeat || same_configuration(f, r.configuration, kLocalTolerance, kLocalTolerance);
      if (!repeat) found.push_back(r.configuration);
    } else if (r.converged) {
      ++run.outside_limits;
    }
    if (k == kStarts[stage]) run.distinct[stage++] = found.size();
  }
  run.seconds = seconds_since(start);
  run.solutions = found;
  return run;
}

bool contains(const std::vector<HandConfiguration>& set, const HandConfiguration& c) {
  for (const auto& s : set)
    if (same_configuration(s, c, kCompleteTolerance, kCompleteTolerance)) return true;
  return false;
}

Case ma1_case(const fs::path& folder) {
  Case c;
  c.name = "ma1-points";
  c.grasp_file = (folder / "grasp-points.yaml").string();
  c.grasp = read_grasp_yaml(c.grasp_file);
  c.hand = read_hand_yaml(c.grasp.hand);
  check_grasp_against_hand(c.grasp, c.hand);
  const fs::path plant = folder / "grasp-points.plant.json";
  if (fs::exists(plant)) {
    c.planted = read_configuration_file(plant.string(), c.grasp);
  }
  return c;
}

Case planted_case(int index, std::mt19937_64& rng, const fs::path& work) {
  const std::vector<Coupling> couplings = {paper_coupling("ring", 3, 4),
                                           paper_coupling("middle", 3, 4)};
  const PlantedGrasp p = plant_grasp(random_ma1_like_hand(rng), rng, 4, couplings);
  Case c;
  c.name = "planted-" + std::to_string(index);
  c.hand = p.hand;
  c.grasp = p.grasp;
  c.planted = p.configuration;
  const fs::path hand_file = work / (c.name + ".hand.yaml");
  c.grasp_file = (work / (c.name + ".grasp.yaml")).string();
  write_hand_yaml(c.hand, hand_file.string());
  write_grasp_yaml(c.grasp, hand_file.string(), c.grasp_file);
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  allgrasp::keep_freed_memory_for_reuse();
  std::string binary;
  bool skip_allgrasp = false;
  double time_limit = 60;
  int planted = 20;
  std::uint64_t seed = 1;
  fs::path ma1 = fs::path(ALLGRASP_SHARED_DATA) / "ma1";
  fs::path work = fs::temp_directory_path() / "allgrasp-local-ik";
  StartPose pose = StartPose::kBestFit;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool value = i + 1 < argc;
    if (a == "--allgrasp" && value) {
      binary = argv[++i];
    } else if (a == "--skip-allgrasp") {
      skip_allgrasp = true;
    } else if (a == "--time-limit" && value) {
      time_limit = std::stod(argv[++i]);
    } else if (a == "--planted" && value) {
      planted = std::stoi(argv[++i]);
    } else if (a == "--seed" && value) {
      seed = std::stoull(argv[++i]);
    } else if (a == "--ma1" && value) {
      ma1 = argv[++i];
    } else if (a == "--work" && value) {
      work = argv[++i];
    } else if (a == "--start-pose" && value) {
      const std::string p = argv[++i];
      pose = p == "random" ? StartPose::kRandomRotation : StartPose::kBestFit;
    } else {
      std::fprintf(stderr,
                   "usage: %s [--allgrasp PATH | --skip-allgrasp] [--time-limit T] [--planted N] "
                   "[--seed S] [--ma1 DIR] [--start-pose best-fit|random] [--work DIR]\n",
                   argv[0]);
      return 2;
    }
  }
  if (binary.empty()) skip_allgrasp = true;
  fs::create_directories(work);

  std::vector<Case> cases;
  if (fs::exists(ma1 / "grasp-points.yaml")) cases.push_back(ma1_case(ma1));
  std::mt19937_64 rng(seed);
  for (int k = 0; k < planted; ++k) cases.push_back(planted_case(k, rng, work));

  std::printf("start pose: %s; allgrasp: %s, --threads 1 --time-limit %g\n\n",
              pose == StartPose::kBestFit ? "best-fit (Kabsch)" : "random rotation",
              skip_allgrasp ? "skipped" : binary.c_str(), time_limit);
  std::printf(
      "| grasp | allgrasp status | allgrasp | allgrasp s | LM 1 | LM 10 | LM 100 | "
      "converged in limits | converged outside | LM s (100 starts) | LM not in allgrasp "
      "| plant found (allgrasp / LM) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::array<int, 3> misses{};
  int planted_cases = 0;
  double accepted_fraction = 0, local_seconds = 0, complete_seconds = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    const LocalRun local = run_local(c, pose, seed + 1000 * (k + 1));
    const CompleteRun complete =
        skip_allgrasp ? CompleteRun{} : run_allgrasp(binary, c, time_limit, work);
    std::string complete_count = "-", complete_time = "-", not_in_complete = "-";
    if (complete.status != "skipped" && complete.status != "failed") {
      complete_count = std::to_string(complete.distinct.size());
      char t[32];
      std::snprintf(t, sizeof t, "%.2f", complete.seconds);
      complete_time = t;
      int outside = 0;
      for (const auto& s : local.solutions)
        if (!contains(complete.distinct, s)) ++outside;
      not_in_complete = std::to_string(outside) + (complete.status == "complete" ? "" : " (open)");
    }
    std::string plant_found = "-";
    if (c.planted) {
      ++planted_cases;
      plant_found = std::string(complete.status == "skipped" || complete.status == "failed" ? "-"
                                : contains(complete.distinct, *c.planted)                   ? "yes"
                                : complete.status == "complete"                             ? "no"
                                                                : "open") +
                    " / " + (contains(local.solutions, *c.planted) ? "yes" : "no");
      for (int s = 0; s < 3; ++s)
        if (local.distinct[s] == 0) ++misses[s];
    }
    accepted_fraction += static_cast<double>(local.accepted) / local.starts;
    local_seconds += local.seconds;
    complete_seconds += complete.seconds;
    std::printf("| %s | %s | %s | %s | %zu | %zu | %zu | %.0f%% | %.0f%% | %.3f | %s | %s |\n",
                c.name.c_str(), complete.status.c_str(), complete_count.c_str(),
                complete_time.c_str(), local.distinct[0], local.distinct[1], local.distinct[2],
                100.0 * local.accepted / local.starts, 100.0 * local.outside_limits / local.starts,
                local.seconds, not_in_complete.c_str(), plant_found.c_str());
    std::fflush(stdout);
  }
  std::printf(
      "\nGrasps with a known solution where LM found none: %d/%d (1 start), %d/%d (10), "
      "%d/%d (100)\n",
      misses[0], planted_cases, misses[1], planted_cases, misses[2], planted_cases);
  std::printf("Mean fraction of starts converging within the limits: %.1f%%\n",
              100.0 * accepted_fraction / static_cast<double>(cases.size()));
  std::printf("Total seconds: LM (100 starts each) %.3f, allgrasp %.2f\n", local_seconds,
              complete_seconds);
  return 0;
}
