// The allgrasp command line, run as a program on temporary files: `solve` writes the JSON of
// design.md section 4 and exits 0 for any complete or stopped search; bad input exits 2 with one
// line on stderr naming the file (and the line where there is one); `normal-form` prints
// Minibex that reads back.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "allgrasp/system/MinibexReader.hpp"
#include "allgrasp/system/PolynomialSystem.hpp"

#include "app/program_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using allgrasp::test::Outcome;
using allgrasp::test::quoted;
using allgrasp::test::read_text;

class Cli : public allgrasp::test::ProgramTest {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  Outcome solve(const fs::path& file, const std::string& options = "") {
    return run("solve " + quoted(file.string()) + (options.empty() ? "" : " " + options));
  }

  // Exit status 2, nothing on stdout, one line on stderr naming the file (and "file:line:"
  // when line > 0) and containing `phrase`.
  ::testing::AssertionResult refused(const std::string& name, const std::string& text, int line,
                                     const std::string& phrase) {
    const fs::path file = write(name, text);
    const Outcome r = solve(file);
    auto failure = [&]() {
      return ::testing::AssertionFailure() << name << ": exit " << r.status << ", stderr '" << r.err
                                           << "', stdout '" << r.out.substr(0, 200) << "': ";
    };
    if (r.status != 2) return failure() << "expected exit status 2";
    if (!r.out.empty()) return failure() << "expected nothing on stdout";
    if (r.err.empty() || r.err.back() != '\n' || r.err.find('\n') != r.err.size() - 1)
      return failure() << "expected exactly one line on stderr";
    if (r.err.find(name) == std::string::npos)
      return failure() << "the message lacks the file name";
    if (line > 0 && r.err.find(name + ":" + std::to_string(line) + ":") == std::string::npos)
      return failure() << "the message lacks '" << name << ":" << line << ":'";
    if (!phrase.empty() && r.err.find(phrase) == std::string::npos)
      return failure() << "the message lacks '" << phrase << "'";
    return ::testing::AssertionSuccess();
  }
};

// [lo, hi] of a JSON bound pair (numbers; "oo" / "-oo" for infinities).
std::pair<double, double> bounds(const json& pair) {
  auto value = [](const json& v) {
    if (v.is_string()) return v.get<std::string>() == "oo" ? HUGE_VAL : -HUGE_VAL;
    return v.get<double>();
  };
  return {value(pair.at(0)), value(pair.at(1))};
}

const char* kCircleLine =
    "// The unit circle and the diagonal: two solutions (+-1/sqrt 2, +-1/sqrt 2).\n"
    "Variables\n"
    "  x in [-2, 2];\n"
    "  y in [-2, 2];\n"
    "Constraints\n"
    "  x^2 + y^2 = 1;\n"
    "  x - y = 0;\n"
    "end\n";

TEST_F(Cli, SolvePrintsJson) {
  const Outcome r = solve(write("circle.mbx", kCircleLine));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.at("status"), "complete");
  EXPECT_EQ(j.at("variables"), json::array({"x", "y"}));
  ASSERT_EQ(j.at("solutions").size(), 2u) << r.out;
  EXPECT_FALSE(j.contains("open_boxes"));
  const double s = std::sqrt(0.5);
  std::vector<bool> seen(2, false);
  for (const auto& sol : j.at("solutions")) {
    EXPECT_EQ(sol.at("certified"), true);
    const auto [xl, xh] = bounds(sol.at("box").at("x"));
    const auto [yl, yh] = bounds(sol.at("box").at("y"));
    EXPECT_LE(xl, xh);
    EXPECT_LT(xh - xl, 1e-6);
    for (int k = 0; k < 2; ++k) {
      const double v = k == 0 ? s : -s;
      if (xl <= v && v <= xh && yl <= v && v <= yh) seen[k] = true;
    }
  }
  EXPECT_TRUE(seen[0] && seen[1]) << r.out;
  const json& stats = j.at("stats");
  for (const char* key : {"boxes_processed", "lp_solved", "lp_pivots", "wall_seconds", "certified"})
    EXPECT_TRUE(stats.contains(key)) << key;
  EXPECT_EQ(stats.at("certified"), 2);
  // A summary line on stderr (not a terminal: no progress line).
  EXPECT_NE(r.err.find("complete"), std::string::npos) << r.err;
}

TEST_F(Cli, SolveWritesJsonFile) {
  const fs::path system = write("circle.mbx", kCircleLine);
  const fs::path out = dir_ / "result.json";
  const Outcome r = solve(system, "--json " + quoted(out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  const json j = json::parse(read_text(out));
  EXPECT_EQ(j.at("status"), "complete");
  EXPECT_EQ(j.at("solutions").size(), 2u);
}

TEST_F(Cli, SolveExampleFile) {
  const fs::path example = fs::path(ALLGRASP_SOURCE_DIR) / "examples" / "planar-2r-ik.mbx";
  const Outcome r = solve(example);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.at("status"), "complete");
  ASSERT_EQ(j.at("solutions").size(), 2u);
  for (const auto& sol : j.at("solutions")) {
    EXPECT_EQ(sol.at("certified"), true);
    ASSERT_TRUE(sol.contains("angles"));
    const auto [lo, hi] = bounds(sol.at("angles").at("t2"));
    EXPECT_NEAR(std::fabs(0.5 * (lo + hi)), std::acos(0.1), 1e-9);
  }
}

TEST_F(Cli, MalformedMinibex) {
  EXPECT_TRUE(refused("unknown.mbx", "Variables\n  x in [0, 1];\nConstraints\n  x + z = 1;\nend\n",
                      4, "'z'"));
  EXPECT_TRUE(refused("semicolon.mbx",
                      "Variables\n  x in [0, 1]\n  y in [0, 1];\nConstraints\n  x = y;\nend\n", 2,
                      "';'"));
  EXPECT_TRUE(refused("domain.mbx", "Variables\n  x in [2, 1];\nConstraints\n  x = 1;\nend\n", 2,
                      "[2, 1]"));
  EXPECT_TRUE(refused("unsupported.mbx",
                      "Variables\n  x in [0, 1];\nConstraints\n\n  exp(x) = 1;\nend\n", 5, ""));
  EXPECT_TRUE(refused("empty.mbx", "", 0, "empty"));
  std::string garbage;
  for (int k = 0; k < 300; ++k) garbage += static_cast<char>((k * 151 + 7) % 256);
  EXPECT_TRUE(refused("garbage.mbx", garbage, 0, ""));
  // A line for the garbage too: "garbage.mbx:<n>:".
  const Outcome r = solve(dir_ / "garbage.mbx");
  EXPECT_TRUE(std::regex_search(r.err, std::regex("garbage\\.mbx:[0-9]+:"))) << r.err;
}

TEST_F(Cli, MissingFile) {
  const Outcome r = solve(dir_ / "absent.mbx");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("absent.mbx"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST_F(Cli, NoConstraints) {
  EXPECT_TRUE(
      refused("free.mbx", "Variables\n  x in [0, 1];\n  y in [0, 1];\nend\n", 0, "no constraints"));
}

TEST_F(Cli, UnboundedVariable) {
  // x y = 0 with y in [0, 1] holds for every x when y = 0: nothing bounds x.
  EXPECT_TRUE(refused("unbounded.mbx",
                      "Variables\n  x;\n  y in [0, 1];\nConstraints\n  x*y = 0;\nend\n", 0, "'x'"));
}

TEST_F(Cli, UnboundedVariableThatPropagationBounds) {
  // x has no domain but x + y = 1 with y in [0, 1] bounds it: solved, exit 0.
  const Outcome r = solve(write("bounded.mbx",
                                "Variables\n  x;\n  y in [0, 1];\nConstraints\n  x + y = 1;\n"
                                "  x - y = 0.5;\nend\n"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.at("status"), "complete");
  ASSERT_EQ(j.at("solutions").size(), 1u);
  const auto [lo, hi] = bounds(j.at("solutions")[0].at("box").at("x"));
  EXPECT_LE(lo, 0.75);
  EXPECT_GE(hi, 0.75);
}

TEST_F(Cli, MaxBoxesStops) {
  const Outcome r = solve(write("circle.mbx", kCircleLine), "--max-boxes 1");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.at("status"), "stopped");
  ASSERT_TRUE(j.contains("open_boxes")) << r.out;
  EXPECT_GE(j.at("open_boxes").size(), 1u);
  EXPECT_LE(j.at("stats").at("boxes_processed").get<long>(), 1);
  // The open boxes and the solutions still cover both solutions.
  const double s = std::sqrt(0.5);
  for (double v : {s, -s}) {
    bool covered = false;
    auto holds = [&](const json& box) {
      const auto [xl, xh] = bounds(box.at("x"));
      const auto [yl, yh] = bounds(box.at("y"));
      return xl <= v && v <= xh && yl <= v && v <= yh;
    };
    for (const auto& b : j.at("open_boxes")) covered = covered || holds(b);
    for (const auto& sol : j.at("solutions")) covered = covered || holds(sol.at("box"));
    EXPECT_TRUE(covered) << v << " lost: " << r.out;
  }
  EXPECT_NE(r.err.find("stopped"), std::string::npos) << r.err;
}

TEST_F(Cli, InfeasibleSystemIsComplete) {
  for (const char* text : {"Variables\n  x in [-2, 2];\nConstraints\n  x^2 = -1;\nend\n",
                           "Variables\n  x in [-2, 2];\n  y in [-2, 2];\nConstraints\n"
                           "  x^2 + y^2 = 1;\n  x^2 + y^2 = 4;\nend\n",
                           "Variables\n  x in [-2, 2];\n  y in [-2, 2];\nConstraints\n"
                           "  x^2 + y^2 = 1;\n  x + y = 1.5;\nend\n"}) {
    const Outcome r = solve(write("infeasible.mbx", text));
    ASSERT_EQ(r.status, 0) << text << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j.at("status"), "complete") << text;
    EXPECT_TRUE(j.at("solutions").empty()) << text << r.out;
  }
}

TEST_F(Cli, BadOptions) {
  const fs::path file = write("circle.mbx", kCircleLine);
  for (const char* option : {"--sigma 0", "--sigma -1", "--max-boxes -3", "--no-such-option"}) {
    const Outcome r = solve(file, option);
    EXPECT_NE(r.status, 0) << option;
    EXPECT_TRUE(r.out.empty() || r.out.find("\"solutions\"") == std::string::npos) << option;
  }
  EXPECT_NE(run("").status, 0);
  EXPECT_NE(run("frobnicate").status, 0);
}

TEST_F(Cli, NormalFormReadsBack) {
  const char* cubic =
      "Variables\n"
      "  x in [-2, 2];\n"
      "  y in [-2, 2];\n"
      "Constraints\n"
      "  x^3 - 2*x*y^2 + y = 0.5;\n"
      "  x^2 + y^2 = 1;\n"
      "end\n";
  const fs::path original = write("cubic.mbx", cubic);
  const Outcome r = run("normal-form " + quoted(original.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_FALSE(r.out.empty());
  allgrasp::PolynomialSystem normal;
  try {
    normal = allgrasp::read_minibex(r.out, "normal-form output");
  } catch (const std::exception& e) {
    FAIL() << "the normal form does not read back: " << e.what() << "\n" << r.out;
  }
  // More variables (auxiliaries) and constraints (their definitions), every term of degree
  // at most 2.
  EXPECT_GT(normal.size(), 2u);
  EXPECT_GT(normal.constraints().size(), 2u);
  for (const auto& c : normal.constraints()) EXPECT_LE(c.polynomial.degree(), 2) << r.out;
  ASSERT_TRUE(normal.find("x").has_value());
  ASSERT_TRUE(normal.find("y").has_value());

  // Solving the printed normal form finds the same solutions.
  const fs::path printed = write("cubic-normal.mbx", r.out);
  const Outcome a = solve(original), b = solve(printed);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const json ja = json::parse(a.out), jb = json::parse(b.out);
  EXPECT_EQ(ja.at("status"), "complete");
  EXPECT_EQ(jb.at("status"), "complete");
  ASSERT_GT(ja.at("solutions").size(), 0u);
  ASSERT_EQ(ja.at("solutions").size(), jb.at("solutions").size()) << a.out << b.out;
  for (const auto& sa : ja.at("solutions")) {
    const auto [xl, xh] = bounds(sa.at("box").at("x"));
    const auto [yl, yh] = bounds(sa.at("box").at("y"));
    bool found = false;
    for (const auto& sb : jb.at("solutions")) {
      const auto [ul, uh] = bounds(sb.at("box").at("x"));
      const auto [vl, vh] = bounds(sb.at("box").at("y"));
      if (ul <= xh && xl <= uh && vl <= yh && yl <= vh) found = true;
    }
    EXPECT_TRUE(found) << sa.dump();
  }
}

// Two squared sums of rotated coordinates equal to a distance: named by default (and shown by
// normal-form), expanded on request, the same certified roots either way.
TEST_F(Cli, PoweredSumsNamedOrExpanded) {
  const fs::path file =
      write("sums.mbx",
            "Variables\n  x in [-2, 2];\n  y in [-2, 2];\n  t in [-1.5, 1.5];\nConstraints\n"
            "  (cos(t)*x - sin(t)*y - 0.5)^2 + (sin(t)*x + cos(t)*y)^2 = 1;\n"
            "  x^2 + y^2 = 2;\n  x - y = 0.25;\nend\n");
  const Outcome named = run("normal-form " + quoted(file.string()));
  ASSERT_EQ(named.status, 0) << named.err;
  EXPECT_NE(named.out.find("_sum1 in"), std::string::npos) << named.out;
  const Outcome expanded = run("normal-form --expand-powered-sums " + quoted(file.string()));
  ASSERT_EQ(expanded.status, 0) << expanded.err;
  EXPECT_EQ(expanded.out.find("_sum"), std::string::npos) << expanded.out;
  std::size_t roots = 0;
  for (const std::string options :
       {"", "--expand-powered-sums", "--all-trigonometry-lps --expand-powered-sums"}) {
    const Outcome r = solve(file, options);
    ASSERT_EQ(r.status, 0) << options << ": " << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j.at("status"), "complete") << options;
    EXPECT_EQ(j.at("variables"), json::array({"x", "y", "cos_t", "sin_t"})) << options;
    for (const auto& sol : j.at("solutions")) EXPECT_EQ(sol.at("certified"), true) << options;
    if (options.empty()) roots = j.at("solutions").size();
    EXPECT_EQ(j.at("solutions").size(), roots) << options;
  }
  EXPECT_GE(roots, 1u);
}

TEST_F(Cli, NormalFormOfBadFile) {
  const fs::path file =
      write("bad.mbx", "Variables\n  x in [0, 1];\nConstraints\n  x + w = 1;\nend\n");
  const Outcome r = run("normal-form " + quoted(file.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.mbx:4:"), std::string::npos) << r.err;
}

}  // namespace

// A solution box with subnormal bounds (x * 1e-300 = 0 pins x to [-5e-324, 5e-324]) is written
// as JSON numbers that enclose it (this once crashed the writer: std::stod refuses subnormals).
TEST_F(Cli, SubnormalBoundsAreWritten) {
  const Outcome r =
      solve(write("tiny.mbx", "Variables\n  x in [-1, 1];\nConstraints\n  x*1e-300 = 0;\nend\n"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j.at("solutions").size(), 1u) << r.out;
  const auto [lo, hi] = bounds(j["solutions"][0]["box"]["x"]);
  EXPECT_LE(lo, 0.0);
  EXPECT_GE(hi, 0.0);
  EXPECT_LT(hi - lo, 1e-300);
}

TEST_F(Cli, SolveReportsComponents) {
  // Two isolated roots: two point components, each solution naming its own.
  const Outcome r = solve(write("circle.mbx", kCircleLine));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j.at("components").size(), 2u) << r.out;
  std::vector<int> owners;
  for (const auto& c : j["components"]) {
    EXPECT_EQ(c.at("kind"), "point");
    ASSERT_EQ(c.at("boxes").size(), 1u);
    owners.push_back(c["boxes"][0]);
  }
  for (int c = 0; c < 2; ++c) EXPECT_EQ(j["solutions"][owners[c]].at("component"), c);

  // The unit circle alone, covered by boxes of width 0.05: one closed curve.
  const Outcome curve = solve(write("ring.mbx",
                                    "Variables\n  x in [-2, 2];\n  y in [-2, 2];\n"
                                    "Constraints\n  x^2 + y^2 = 1;\nend\n"),
                              "--sigma 0.05");
  ASSERT_EQ(curve.status, 0) << curve.err;
  const json k = json::parse(curve.out);
  ASSERT_EQ(k.at("components").size(), 1u);
  EXPECT_EQ(k["components"][0].at("kind"), "curve");
  EXPECT_EQ(k["components"][0].at("boxes").size(), k.at("solutions").size());
}

// `view` refuses bad input with exit status 2 and one line naming the file (and the field).
TEST_F(Cli, ViewRefusesBadInput) {
  auto view = [&](const fs::path& file) {
    return run("view " + quoted(file.string()) + " -o " + quoted((dir_ / "page.html").string()));
  };
  auto check = [&](const Outcome& r, const std::string& file, const std::string& phrase) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(phrase), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  check(view(dir_ / "absent.json"), "absent.json", "cannot read");
  check(view(write("bad.json", "{\"hand\": [1, 2")), "bad.json", "malformed JSON");
  check(view(write("overflow.json", "{\"hand\": 1e999}")), "overflow.json", "malformed JSON");
  // A finger as `grasp` writes it: its joints at the zero configuration and its contact point.
  std::string finger = "{\"name\": \"index\", \"tip_point\": [0, 80, 0], \"joints\": [";
  for (int j = 0; j < 4; ++j)
    finger += std::string(j ? ", " : "") + "{\"point\": [0, " + std::to_string(20 * j) +
              ", 0], \"axis\": [" + (j ? "1, 0, 0" : "0, 0, 1") + "]}";
  finger += "]}";
  const std::string pose = "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]";
  check(view(write("nohand.json", "{\"solutions\": []}")), "nohand.json", "field 'hand': missing");
  check(view(write("nobase.json", "{\"hand\": {\"fingers\": [{\"name\": \"index\"}]}}")),
        "nobase.json", "field 'hand.fingers[0].tip_point'");
  check(view(write("nojoints.json", "{\"hand\": {\"fingers\": [" + finger +
                                        "]}, \"contacts\": [{\"finger\": \"index\", \"point\": "
                                        "[0,0,0], \"normal\": [0,0,1]}], \"solutions\": "
                                        "[{\"object_pose\": " +
                                        pose + ", \"joints\": {\"index\": [0, 1, 2]}}]}")),
        "nojoints.json", "field 'solutions[0].joints.index': expected 4 numbers");
  // A good file and a missing three.js.
  const fs::path good = write("good.json", "{\"hand\": {\"fingers\": [" + finger +
                                               "]}, \"contacts\": [{\"finger\": \"index\", "
                                               "\"point\": [0,0,0], \"normal\": [0,0,1]}], "
                                               "\"solutions\": [{\"object_pose\": " +
                                               pose + ", \"joints\": {\"index\": [0, 1, 2, 3]}}]}");
  // The planner's answers (grasp --best, --samples), each field the page reads.
  const json good_result = json::parse(read_text(good));
  const json configuration = good_result["solutions"][0];
  json sample = configuration;
  sample["component"] = 0;
  sample["residual"] = {{"equations", 1e-12}};
  json best = configuration;
  best.update(json{{"objective", "limits"},
                   {"found", true},
                   {"certified", true},
                   {"value", 0.25},
                   {"bound", 0.25}});
  auto with = [&](const std::string& key, const json& value) {
    json r = good_result;
    r[key] = value;
    return r.dump();
  };
  auto changed = [](json j, const json::json_pointer& at, const json& value) {
    json& parent = j[at.parent_pointer()];
    if (value.is_null() && parent.is_array())
      parent.erase(std::stoul(at.back()));
    else if (value.is_null())
      parent.erase(at.back());
    else
      j[at] = value;
    return j;
  };
  check(view(write("best-number.json", with("best", 3))), "best-number.json",
        "field 'best': expected an object");
  check(view(write("best-found.json", with("best", changed(best, "/found"_json_pointer, "yes")))),
        "best-found.json", "field 'best.found': expected true or false");
  check(view(write("best-joints.json",
                   with("best", changed(best, "/joints"_json_pointer, json::object())))),
        "best-joints.json", "field 'best.joints.index': missing");
  check(view(write("best-value.json", with("best", changed(best, "/value"_json_pointer, "0.2")))),
        "best-value.json", "field 'best.value': expected a number");
  check(view(write("best-bound.json", with("best", changed(best, "/bound"_json_pointer, "x")))),
        "best-bound.json", "field 'best.bound': expected a number");
  check(view(write("samples-object.json", with("samples", sample))), "samples-object.json",
        "field 'samples': expected an array");
  check(view(write(
            "samples-joints.json",
            with("samples",
                 json::array({sample, changed(sample, "/joints/index/3"_json_pointer, nullptr)})))),
        "samples-joints.json", "field 'samples[1].joints.index': expected 4 numbers");
  check(
      view(write("samples-component.json",
                 with("samples", json::array({changed(sample, "/component"_json_pointer, 0.5)})))),
      "samples-component.json", "field 'samples[0].component': expected an integer");
  check(view(write("samples-residual.json",
                   with("samples",
                        json::array({changed(sample, "/residual"_json_pointer, json::object())})))),
        "samples-residual.json", "field 'samples[0].residual.equations': missing");
  // Without a configuration, best needs none; with them all, the page is made.
  if (fs::exists("/usr/share/javascript/three/three.min.js")) {
    json none = {{"objective", "limits"}, {"found", false}, {"certified", false}};
    for (const std::string& text :
         {with("best", none), with("best", best), with("samples", json::array({sample, sample}))}) {
      const Outcome ok = view(write("planner.json", text));
      EXPECT_EQ(ok.status, 0) << ok.err << text;
    }
  }
  check(run("view " + quoted(good.string()) + " -o " + quoted((dir_ / "p.html").string()) +
            " --three " + quoted((dir_ / "no-three.js").string())),
        "no-three.js", "libjs-three");
  if (fs::exists("/usr/share/javascript/three/three.min.js")) {
    const Outcome ok = view(good);
    EXPECT_EQ(ok.status, 0) << ok.err;
    const std::string page = read_text(dir_ / "page.html");
    EXPECT_NE(page.find("REVISION"), std::string::npos);     // three.js is inlined
    EXPECT_EQ(page.find("<script src"), std::string::npos);  // and nothing is fetched
  }
}
