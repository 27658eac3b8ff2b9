// Scale (issue #6), with the program run as a process: the MPI search (mpirun -np 3) finds
// what one process finds; a search killed with SIGKILL at random moments and resumed from its
// checkpoint each time ends with the uninterrupted answer; SIGINT stops with status stopped
// and a checkpoint that resumes to that answer; bad checkpoints are refused (exit 2, the file
// named); --max-open-boxes bounds the queue. Faults (issue #28): random kills and resumes, an
// unwritable checkpoint, a full disk, damaged checkpoints.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/io/ConfigurationJson.hpp"
#include "allgrasp/io/HandYaml.hpp"

extern char** environ;

#include "app/program_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kKin1 = std::string(ALLGRASP_SOURCE_DIR) + "/bench/systems/kin1-6r.mbx";
const std::string kCyclohexane =
    std::string(ALLGRASP_SOURCE_DIR) + "/bench/systems/cyclohexane.mbx";
const std::string kMa1 = std::string(ALLGRASP_SHARED_DATA) + "/ma1";

using allgrasp::test::read_text;

struct Outcome {
  int status = -1;  // exit status; -1 when killed by a signal
  std::string err;
};

class Scale : public allgrasp::test::ProgramTest {
 protected:
  // Starts `program arguments...` with stdout and stderr to files of the test folder.
  pid_t start(std::vector<std::string> arguments) {
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&files, 1, (dir_ / "stdout.txt").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&files, 2, (dir_ / "stderr.txt").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> argv;
    for (auto& a : arguments) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    const int error = posix_spawnp(&pid, argv[0], &files, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    EXPECT_EQ(error, 0) << "cannot start " << arguments[0];
    return pid;
  }
  Outcome wait(pid_t pid) {
    int raw = 0;
    waitpid(pid, &raw, 0);
    Outcome r;
    if (WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
    r.err = read_text(dir_ / "stderr.txt");
    return r;
  }
  Outcome run(std::vector<std::string> arguments) {
    arguments.insert(arguments.begin(), ALLGRASP_BINARY);
    arguments.insert(arguments.begin(), {"timeout", "120"});  // a hang fails instead of blocking
    return wait(start(arguments));
  }
  // `timeout 120 mpirun -np RANKS allgrasp arguments...`
  static std::vector<std::string> mpi_command(int ranks, std::vector<std::string> arguments) {
    // CI runs as root, which OpenMPI refuses unless told.
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    arguments.insert(arguments.begin(), {"timeout", "120", "mpirun", "-np", std::to_string(ranks),
                                         "--oversubscribe", ALLGRASP_BINARY});
    return arguments;
  }
  Outcome run_mpi(int ranks, std::vector<std::string> arguments) {
    return wait(start(mpi_command(ranks, std::move(arguments))));
  }
  json read_json(const std::string& name) { return json::parse(read_text(dir_ / name)); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // A search long enough to interrupt on a fast machine (kin1-6r.mbx takes 0.4 s): Dietmaier's
  // platform with its first point in the positive octant, 6 postures, about 1.8 s on two
  // threads and 3.5 s on one.
  std::string platform_octant() const {
    std::string text = read_text(std::string(ALLGRASP_SOURCE_DIR) +
                                 "/bench/systems/stewart-gough-dietmaier-40.mbx");
    const std::string whole = "p[3] in [-1, 1];", octant = "p[3] in [0, 1];";
    const auto at = text.find(whole);
    if (at == std::string::npos) {
      ADD_FAILURE() << "the platform file no longer declares " << whole;
      return {};
    }
    text.replace(at, whole.size(), octant);
    const std::string file = path("platform-octant.mbx");
    std::ofstream(file) << text;
    return file;
  }
};

bool box_intersects(const json& a, const json& b) {
  for (const auto& [name, x] : a.items()) {
    const auto& y = b.at(name);
    if (x[0].get<double>() > y[1].get<double>() || y[0].get<double>() > x[1].get<double>())
      return false;
  }
  return true;
}

// Same solution set: same count, same number certified, each box of one meeting a box of the
// other with the same certification.
void expect_same_solutions(const json& a, const json& b) {
  ASSERT_EQ(a.at("status"), "complete");
  ASSERT_EQ(b.at("status"), "complete");
  ASSERT_EQ(a.at("solutions").size(), b.at("solutions").size());
  EXPECT_EQ(a.at("stats").at("certified"), b.at("stats").at("certified"));
  for (const auto* pair : {&a, &b}) {
    const json& one = *pair;
    const json& other = pair == &a ? b : a;
    for (const auto& s : one.at("solutions")) {
      bool found = false;
      for (const auto& t : other.at("solutions"))
        found = found || (t.at("certified") == s.at("certified") &&
                          box_intersects(s.at("box"), t.at("box")));
      EXPECT_TRUE(found) << "a solution of one run is missing from the other: " << s.at("box");
    }
  }
}

TEST_F(Scale, MpiFindsWhatOneProcessFinds) {
  ASSERT_EQ(run({"solve", kKin1, "--threads", "1", "--json", path("one.json")}).status, 0);
  const Outcome r = run_mpi(3, {"solve", kKin1, "--threads", "1", "--json", path("mpi.json")});
  ASSERT_EQ(r.status, 0) << r.err;
  const json one = read_json("one.json"), mpi = read_json("mpi.json");
  EXPECT_EQ(mpi.at("solutions").size(), 16u);
  expect_same_solutions(one, mpi);
  // Statistics summed over the ranks: every box of the search is counted somewhere.
  EXPECT_GE(mpi.at("stats").at("boxes_processed").get<long>(),
            2 * mpi.at("stats").at("boxes_split").get<long>() + 1 - 16);
  EXPECT_GT(mpi.at("stats").at("lp_solved").get<long>(), 500);
}

TEST_F(Scale, GraspLpProductiveFlagChangesTheLpWork) {
  if (!fs::exists(kMa1)) GTEST_SKIP() << kMa1 << " is absent";
  // The same two boxes of MA-I with every LP rerun in each pass (0) and with the grasps'
  // default (0.01, fewer LPs after the first pass).
  const std::string grasp = kMa1 + "/grasp-points.yaml";
  ASSERT_EQ(run({"grasp", grasp, "--threads", "1", "--max-boxes", "2", "--lp-productive", "0",
                 "--json", path("all.json")})
                .status,
            0);
  ASSERT_EQ(
      run({"grasp", grasp, "--threads", "1", "--max-boxes", "2", "--json", path("default.json")})
          .status,
      0);
  const long all = read_json("all.json").at("stats").at("lp_solved").get<long>();
  const long productive = read_json("default.json").at("stats").at("lp_solved").get<long>();
  EXPECT_GT(all, productive);
  EXPECT_NE(run({"grasp", grasp, "--lp-productive", "2"}).status, 0) << "outside [0, 1]";
}

TEST_F(Scale, MpiStoppedGraspKeepsThePlantedConfiguration) {
  if (!fs::exists(kMa1)) GTEST_SKIP() << kMa1 << " is absent";
  // Stop both searches after a few boxes (the whole search is hand.Ma1Search's): each
  // stopped result must still hold the planted configuration in a solution or an open box.
  const std::string grasp = kMa1 + "/grasp-points.yaml";
  ASSERT_EQ(run({"grasp", grasp, "--threads", "1", "--max-boxes", "2", "--json", path("one.json")})
                .status,
            0);
  const Outcome r = run_mpi(
      3, {"grasp", grasp, "--threads", "1", "--max-boxes", "2", "--json", path("mpi.json")});
  ASSERT_EQ(r.status, 0) << r.err;
  using namespace allgrasp;
  const Grasp g = read_grasp_yaml(grasp);
  const HandModel hand = read_hand_yaml(g.hand);
  const GraspFormulation f = formulate_grasp(hand, g);
  const HandConfiguration plant = read_configuration_file(kMa1 + "/grasp-points.plant.json", g);
  const std::vector<double> x = configuration_point(f, hand, plant);
  auto holds = [&](const json& box) {
    for (std::size_t i = 0; i < f.system.original_count(); ++i) {
      const auto& b = box.at(f.system.name_of(static_cast<int>(i)));
      const double slack = 1e-9 * (1 + std::fabs(x[i]));
      if (x[i] < b[0].get<double>() - slack || x[i] > b[1].get<double>() + slack) return false;
    }
    return true;
  };
  for (const char* name : {"one.json", "mpi.json"}) {
    const json j = read_json(name);
    EXPECT_EQ(j.at("status"), "stopped") << name;
    bool covered = false;
    for (const auto& s : j.at("solutions")) covered = covered || holds(s.at("box"));
    for (const auto& b : j.value("open_boxes", json::array())) covered = covered || holds(b);
    EXPECT_TRUE(covered) << name << ": the planted configuration is in no box";
  }
}

TEST_F(Scale, KilledAndResumedSearchEndsWithTheUninterruptedAnswer) {
  const std::string system = platform_octant();
  ASSERT_EQ(run({"solve", system, "--threads", "1", "--json", path("full.json")}).status, 0);
  std::mt19937 rng(20261214);
  // Short enough that even a fast machine (the whole search in 3.5 s here) is killed several
  // times.
  std::uniform_int_distribution<int> delay_ms(40, 600);
  const std::string checkpoint = path("search.checkpoint");
  int kills = 0, resumed_kills = 0;
  for (int attempt = 0; attempt < 40; ++attempt) {
    std::vector<std::string> arguments = {ALLGRASP_BINARY,
                                          "solve",
                                          system,
                                          "--threads",
                                          "1",
                                          "--checkpoint",
                                          checkpoint,
                                          "--checkpoint-interval",
                                          "0.05",
                                          "--json",
                                          path("resumed.json")};
    const bool resuming = fs::exists(checkpoint);
    if (resuming) arguments.insert(arguments.end(), {"--resume", checkpoint});
    // The last attempts run to the end (the search must finish some day).
    const bool kill_it = attempt < 8;
    const pid_t pid = start(arguments);
    if (kill_it) {
      std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
      kill(pid, SIGKILL);
    }
    const Outcome r = wait(pid);
    if (r.status == 0) break;  // finished before the kill
    ASSERT_TRUE(kill_it) << r.err;
    ++kills;
    if (resuming) ++resumed_kills;
    // Whatever the moment of the kill, the checkpoint is whole (written by rename).
    if (fs::exists(checkpoint)) {
      ASSERT_TRUE(json::accept(read_text(checkpoint))) << "a torn checkpoint";
    }
  }
  EXPECT_GE(kills, 2);
  EXPECT_GE(resumed_kills, 1) << "resumed searches must be killed too";
  const json full = read_json("full.json"), resumed = read_json("resumed.json");
  expect_same_solutions(full, resumed);
  // Counts go on across runs: at least the boxes of one uninterrupted search.
  EXPECT_GE(resumed.at("stats").at("boxes_processed").get<long>(),
            full.at("stats").at("boxes_processed").get<long>() / 2);
}

TEST_F(Scale, InterruptStopsWithACheckpointThatResumes) {
  const std::string system = platform_octant();
  ASSERT_EQ(run({"solve", system, "--threads", "2", "--json", path("full.json")}).status, 0);
  for (const int signal : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(signal == SIGINT ? "SIGINT" : "SIGTERM");
    const std::string checkpoint = path("search.checkpoint");
    fs::remove(checkpoint);
    const pid_t pid = start({ALLGRASP_BINARY, "solve", system, "--threads", "2", "--checkpoint",
                             checkpoint, "--json", path("stopped.json")});
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    kill(pid, signal);
    const Outcome r = wait(pid);
    ASSERT_EQ(r.status, 0) << r.err;
    const json stopped = read_json("stopped.json");
    ASSERT_EQ(stopped.at("status"), "stopped");
    EXPECT_FALSE(stopped.at("open_boxes").empty());
    // The checkpoint holds the open boxes of the report (abandoned ones included).
    const json saved = json::parse(read_text(checkpoint));
    EXPECT_EQ(saved.at("open_boxes").size(), stopped.at("open_boxes").size());
    ASSERT_EQ(run({"solve", system, "--threads", "2", "--resume", checkpoint, "--json",
                   path("resumed.json")})
                  .status,
              0);
    expect_same_solutions(read_json("full.json"), read_json("resumed.json"));
  }
}

TEST_F(Scale, MpiCheckpointResumesInOneProcess) {
  const std::string checkpoint = path("search.checkpoint");
  const Outcome r = run_mpi(3, {"solve", kKin1, "--threads", "1", "--max-boxes", "10",
                                "--checkpoint", checkpoint, "--json", path("stopped.json")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_json("stopped.json").at("status"), "stopped");
  ASSERT_EQ(run({"solve", kKin1, "--threads", "2", "--resume", checkpoint, "--json",
                 path("resumed.json")})
                .status,
            0);
  ASSERT_EQ(run({"solve", kKin1, "--threads", "2", "--json", path("full.json")}).status, 0);
  expect_same_solutions(read_json("full.json"), read_json("resumed.json"));
}

// The process of MPI rank `rank` whose command line holds `marker` (mpirun gives each rank
// its number in the environment), or -1.
pid_t rank_process(const std::string& marker, int rank) {
  const std::string nul(1, '\0'),
      wanted = nul + "OMPI_COMM_WORLD_RANK=" + std::to_string(rank) + nul;
  std::error_code error;
  for (fs::directory_iterator it("/proc", error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    if (read_text(it->path() / "cmdline").find(marker) == std::string::npos) continue;
    if ((nul + read_text(it->path() / "environ")).find(wanted) != std::string::npos)
      return static_cast<pid_t>(std::stol(name));
  }
  return -1;
}

// Issue #28: an MPI rank killed mid-search (a worker, then rank 0, which writes the
// checkpoints) stops the run with an error instead of hanging, and the last checkpoint, whole,
// resumes in one process to the uninterrupted answer.
TEST_F(Scale, MpiRankKilledStopsTheRunAndTheCheckpointResumes) {
  const std::string system = platform_octant();
  ASSERT_EQ(run({"solve", system, "--threads", "2", "--json", path("full.json")}).status, 0);
  for (const int victim : {1, 0}) {
    SCOPED_TRACE("rank " + std::to_string(victim) + " killed");
    const std::string checkpoint = path("rank" + std::to_string(victim) + ".checkpoint");
    const std::string killed = path("killed" + std::to_string(victim) + ".json");
    const pid_t job =
        start(mpi_command(3, {"solve", system, "--threads", "1", "--checkpoint", checkpoint,
                              "--checkpoint-interval", "0.05", "--json", killed}));
    // Kill once a checkpoint written after the work began is there (its content is no longer
    // that of the first, written before any box was searched).
    std::string first;
    const auto begin = std::chrono::steady_clock::now();
    for (;;) {
      ASSERT_LT(std::chrono::steady_clock::now() - begin, std::chrono::seconds(60))
          << "no second checkpoint";
      const std::string now = fs::exists(checkpoint) ? read_text(checkpoint) : "";
      if (first.empty()) first = now;
      if (!now.empty() && now != first) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    const pid_t rank = rank_process(checkpoint, victim);
    ASSERT_GT(rank, 0) << "no process of rank " << victim;
    ASSERT_EQ(kill(rank, SIGKILL), 0);
    const Outcome r = wait(job);
    EXPECT_NE(r.status, 0) << "the run must stop with an error";
    EXPECT_NE(r.status, 124) << "the run hung after the kill";
    EXPECT_FALSE(r.err.empty());
    EXPECT_FALSE(fs::exists(killed)) << "a killed run wrote a result";
    ASSERT_TRUE(json::accept(read_text(checkpoint))) << "a torn checkpoint";
    ASSERT_EQ(run({"solve", system, "--threads", "2", "--resume", checkpoint, "--json",
                   path("resumed.json")})
                  .status,
              0);
    expect_same_solutions(read_json("full.json"), read_json("resumed.json"));
  }
}

TEST_F(Scale, BadCheckpointsAreRefusedNamingTheFile) {
  const std::string other = path("other.checkpoint");
  ASSERT_EQ(run({"solve", kCyclohexane, "--threads", "1", "--checkpoint", other, "--json",
                 path("c.json")})
                .status,
            0);
  std::string good = read_text(other);
  auto refused = [&](const std::string& name, const std::string& text, const std::string& why) {
    const std::string file = path(name);
    std::ofstream(file, std::ios::binary) << text;
    const Outcome r = run({"solve", kKin1, "--resume", file});
    EXPECT_EQ(r.status, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
  };
  refused("other.checkpoint", good, "different system");
  refused("truncated.checkpoint", good.substr(0, good.size() / 2), "malformed");
  refused("empty.checkpoint", "", "malformed");
  refused("list.checkpoint", "[1, 2]", "format");
  // A number beyond the double range is JSON that nlohmann refuses with out_of_range.
  refused("overflow.checkpoint", "{\"box_size\": 0.5e4339259}", "malformed");
  // Right format and system, wrong content.
  const std::string own = path("own.checkpoint");
  ASSERT_EQ(run({"solve", kKin1, "--threads", "1", "--max-boxes", "2", "--checkpoint", own,
                 "--json", path("k.json")})
                .status,
            0);
  json j = json::parse(read_text(own));
  ASSERT_FALSE(j.at("open_boxes").empty());
  // Any change to a checkpoint breaks its checksum.
  json edited = j;
  edited["open_boxes"][0][0] = "0x1p-1";
  refused("edited.checkpoint", edited.dump(), "checksum");
  // The content checks, on version-1 files (no checksum).
  j["version"] = 1;
  j.erase("checksum");
  json short_box = j;
  short_box["open_boxes"][0] = json::array({"0x1p+0", "0x1p+1"});
  refused("box.checkpoint", short_box.dump(), "open_boxes[0]");
  json bad_bound = j;
  bad_bound["open_boxes"][0][1] = "one";
  refused("bound.checkpoint", bad_bound.dump(), "not a number");
  json no_stats = j;
  no_stats.erase("stats");
  refused("stats.checkpoint", no_stats.dump(), "stats");
  EXPECT_EQ(run({"solve", kKin1, "--threads", "1", "--resume", own}).status, 0);
  const Outcome missing = run({"solve", kKin1, "--resume", path("absent.checkpoint")});
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find(path("absent.checkpoint")), std::string::npos) << missing.err;
}

TEST_F(Scale, OpenBoxLimitKeepsTheQueueShort) {
  ASSERT_EQ(run({"solve", kCyclohexane, "--threads", "1", "--json", path("wide.json")}).status, 0);
  ASSERT_EQ(run({"solve", kCyclohexane, "--threads", "1", "--max-open-boxes", "1", "--json",
                 path("deep.json")})
                .status,
            0);
  const json wide = read_json("wide.json"), deep = read_json("deep.json");
  expect_same_solutions(wide, deep);
  EXPECT_LT(deep.at("stats").at("peak_open_boxes").get<long>(),
            wide.at("stats").at("peak_open_boxes").get<long>());
  EXPECT_GT(wide.at("stats").at("peak_memory_mb").get<double>(), 0.0);
}

// Faults (issue #28, docs/reliability.md). Each trial is a fresh search with checkpoints,
// killed with SIGKILL at random moments (up to four times, resumed after each), then run to
// its end: it must end with the uninterrupted answer. ALLGRASP_FAULT_TRIALS sets the number
// of trials (3 here; the `long` test runs 100).
TEST_F(Scale, RandomKillsAndResumesLoseNothing) {
  const char* wanted = std::getenv("ALLGRASP_FAULT_TRIALS");
  const int trials = wanted ? std::max(1, std::atoi(wanted)) : 3;
  const std::vector<std::string> systems = {kKin1, kCyclohexane};
  // Kill moments up to the length of an uninterrupted run of the system here (start included).
  std::vector<int> longest_ms;
  for (std::size_t k = 0; k < systems.size(); ++k) {
    const auto begin = std::chrono::steady_clock::now();
    ASSERT_EQ(run({"solve", systems[k], "--threads", "2", "--json",
                   path("full" + std::to_string(k) + ".json")})
                  .status,
              0);
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::steady_clock::now() - begin);
    longest_ms.push_back(std::max(20, static_cast<int>(ms.count())));
  }
  std::mt19937 rng(28);
  int kills = 0, finished_before_the_kill = 0;
  for (int trial = 0; trial < trials; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const std::size_t which = static_cast<std::size_t>(trial) % systems.size();
    const std::string checkpoint = path("trial.checkpoint");
    fs::remove(checkpoint);
    std::uniform_int_distribution<int> delay_ms(5, longest_ms[which]), kill_count(1, 4);
    const int planned = kill_count(rng);
    for (int attempt = 0;; ++attempt) {
      ASSERT_LT(attempt, 50) << "the search never finished";
      std::vector<std::string> arguments = {
          ALLGRASP_BINARY,   "solve",    systems[which],          "--threads", "2",
          "--checkpoint",    checkpoint, "--checkpoint-interval", "0.02",      "--json",
          path("trial.json")};
      if (fs::exists(checkpoint)) arguments.insert(arguments.end(), {"--resume", checkpoint});
      const bool kill_it = attempt < planned;
      const pid_t pid = start(arguments);
      if (kill_it) {
        std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
        kill(pid, SIGKILL);
      }
      const Outcome r = wait(pid);
      if (r.status == 0) {
        finished_before_the_kill += kill_it;
        break;
      }
      ASSERT_TRUE(kill_it) << r.err;
      ++kills;
      if (fs::exists(checkpoint)) {
        ASSERT_TRUE(json::accept(read_text(checkpoint))) << "torn";
      }
    }
    expect_same_solutions(read_json("full" + std::to_string(which) + ".json"),
                          read_json("trial.json"));
    if (HasFailure()) return;
  }
  std::printf("kill-and-resume: %d trials, %d kills, %d searches finished before their kill\n",
              trials, kills, finished_before_the_kill);
  EXPECT_GE(kills, 1);
}

// A checkpoint folder that cannot be written is an error naming the file before the search
// starts (not after it, which would lose its result), and a resumed checkpoint is left whole.
TEST_F(Scale, UnwritableCheckpointIsRefusedBeforeTheSearch) {
  const std::string system = platform_octant();
  std::ofstream(path("plain-file")) << "not a folder\n";
  for (const std::string& checkpoint :
       {path("absent-folder/search.checkpoint"), path("plain-file/search.checkpoint")}) {
    const auto begin = std::chrono::steady_clock::now();
    const Outcome r = run({"solve", system, "--threads", "1", "--checkpoint", checkpoint, "--json",
                           path("out.json")});
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(checkpoint), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("cannot write the checkpoint"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("complete"), std::string::npos) << "searched first: " << r.err;
    EXPECT_FALSE(fs::exists(path("out.json")));
    std::printf("refused in %.2f s\n", seconds);
  }
  // Resuming a good checkpoint into an unwritable one: refused, the good one unchanged.
  const std::string good = path("good.checkpoint");
  ASSERT_EQ(run({"solve", kKin1, "--threads", "1", "--max-boxes", "3", "--checkpoint", good,
                 "--json", path("k.json")})
                .status,
            0);
  const std::string before = read_text(good);
  const Outcome r = run({"solve", kKin1, "--resume", good, "--checkpoint",
                         path("absent-folder/next.checkpoint"), "--json", path("k2.json")});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(read_text(good), before);
  ASSERT_EQ(run({"solve", kKin1, "--resume", good, "--json", path("k3.json")}).status, 0);
  ASSERT_EQ(run({"solve", kKin1, "--json", path("k4.json")}).status, 0);
  expect_same_solutions(read_json("k4.json"), read_json("k3.json"));
}

// A disk that fills during the search (here a file size limit, with SIGXFSZ ignored so that
// write() fails with EFBIG as on a full disk): a warning names the checkpoint, the search goes
// on to its whole answer, the last checkpoint written stays whole, and resuming it ends with
// the answer.
TEST_F(Scale, FullDiskKeepsTheLastCheckpoint) {
  const std::string system = platform_octant();
  ASSERT_EQ(run({"solve", system, "--threads", "1", "--json", path("full.json")}).status, 0);
  const std::string checkpoint = path("search.checkpoint");
  // 20 kB for the program's files: the first checkpoints fit (1 to 13 kB here), those with more
  // open boxes (up to 35 kB) do not. Its result goes through a pipe, beyond the limit.
  const std::string command = "set -o pipefail; trap '' XFSZ; (ulimit -f 20; exec '" +
                              std::string(ALLGRASP_BINARY) + "' solve '" + system +
                              "' --threads 1 --checkpoint '" + checkpoint +
                              "' --checkpoint-interval 0.02) | cat > '" + path("piped.json") + "'";
  const Outcome r = wait(start({"timeout", "120", "bash", "-c", command}));
  // The failed writes are reported and the search goes on to its answer.
  EXPECT_NE(r.err.find("warning: " + checkpoint), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cannot write the checkpoint"), std::string::npos) << r.err;
  expect_same_solutions(read_json("full.json"), read_json("piped.json"));
  // Exit status 2 when the last write failed too (the file then lags behind the answer).
  if (r.status == 2)
    EXPECT_NE(r.err.find("error: " + checkpoint), std::string::npos) << r.err;
  else
    EXPECT_EQ(r.status, 0) << r.err;
  // The file holds a whole checkpoint, which resumes to the answer.
  ASSERT_TRUE(fs::exists(checkpoint));
  ASSERT_TRUE(json::accept(read_text(checkpoint)));
  ASSERT_EQ(run({"solve", system, "--threads", "1", "--resume", checkpoint, "--json",
                 path("resumed.json")})
                .status,
            0);
  expect_same_solutions(read_json("full.json"), read_json("resumed.json"));
}

// Random damage to a checkpoint (a byte changed, or the file cut short) is refused with exit
// status 2 and the file named; none is taken for a search.
TEST_F(Scale, DamagedCheckpointsAreRefused) {
  const std::string own = path("own.checkpoint");
  ASSERT_EQ(run({"solve", kKin1, "--threads", "1", "--max-boxes", "6", "--checkpoint", own,
                 "--json", path("k.json")})
                .status,
            0);
  const std::string good = read_text(own);
  ASSERT_GT(good.size(), 100u);
  std::mt19937 rng(2028);
  std::uniform_int_distribution<std::size_t> at(0, good.size() - 1);
  std::uniform_int_distribution<int> byte(32, 126);
  int refused = 0;
  for (int k = 0; k < 24; ++k) {
    std::string damaged = good;
    if (k % 3 == 2) {
      damaged.resize(at(rng));
    } else {
      const std::size_t i = at(rng);
      char c = damaged[i];
      while (c == damaged[i] || (damaged[i] == '\n' && c == ' ')) c = static_cast<char>(byte(rng));
      damaged[i] = c;
    }
    // Changes outside the JSON value (trailing newline and space) cannot matter.
    const std::size_t last = damaged.find_last_not_of(" \n");
    if (damaged.substr(0, last + 1) == good.substr(0, good.find_last_not_of(" \n") + 1)) continue;
    const std::string file = path("damaged.checkpoint");
    std::ofstream(file, std::ios::binary) << damaged;
    const Outcome r = run({"solve", kKin1, "--threads", "1", "--resume", file});
    EXPECT_EQ(r.status, 2) << "damage " << k << " accepted";
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    refused += r.status == 2;
  }
  EXPECT_GE(refused, 20);
}

}  // namespace
