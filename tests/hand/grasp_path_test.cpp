// A curve of grasp configurations through the MA-I "curve" grasp (one coupling: dimension 1):
// traced from its planted configuration by predictor-corrector steps, covered by sigma-grid
// boxes as the solver would leave it, then found again as one curve component whose path
// points are real grasps (fingertips on the contacts, normals opposed) and written to JSON.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/io/GraspJson.hpp"
#include "allgrasp/solver/SolutionPath.hpp"
#include "ma1_test_support.hpp"

namespace allgrasp {
namespace {

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

// Points along the solution curve through x0, `step` apart, in both directions, while they
// stay in the domain and satisfy the inequalities (joint limits).
std::vector<std::vector<double>> continuation(const PolynomialSystem& system,
                                              const std::vector<double>& x0, double step,
                                              int most_points) {
  const EquationProjector projector(system);
  const Box domain = system.domain();
  auto admissible = [&](const EquationProjector::Result& r) {
    if (!r.converged || !domain.contains(r.point)) return false;
    for (const auto& c : system.constraints())
      if (!c.may_hold(c.polynomial.evaluate(r.point) + Interval(-1e-9, 1e-9))) return false;
    return true;
  };
  // A first tangent: a tiny move, projected back (the normal part is undone; tiny, so that
  // the curvature does not swamp the tangent part).
  std::vector<double> nudged = x0;
  for (std::size_t i = 0; i < nudged.size(); ++i) nudged[i] += 1e-6 * std::sin(1.7 * i + 0.3);
  const auto first = projector.project(nudged);
  std::vector<std::vector<double>> forward{x0}, backward;
  for (int direction : {1, -1}) {
    auto& out = direction > 0 ? forward : backward;
    std::vector<double> previous = x0;
    std::vector<double> tangent(x0.size());
    for (std::size_t i = 0; i < x0.size(); ++i) tangent[i] = direction * (first.point[i] - x0[i]);
    for (int k = 0; k < most_points; ++k) {
      const double norm =
          std::sqrt(std::inner_product(tangent.begin(), tangent.end(), tangent.begin(), 0.0));
      std::vector<double> guess = previous;
      for (std::size_t i = 0; i < guess.size(); ++i) guess[i] += step * tangent[i] / norm;
      const auto r = projector.project_across(guess, tangent);
      if (!admissible(r) || distance(r.point, previous) < 0.3 * step) break;
      for (std::size_t i = 0; i < tangent.size(); ++i) tangent[i] = r.point[i] - previous[i];
      previous = r.point;
      out.push_back(r.point);
    }
  }
  std::vector<std::vector<double>> curve(backward.rbegin(), backward.rend());
  curve.insert(curve.end(), forward.begin(), forward.end());
  return curve;
}

TEST(GraspPath, CurveThroughThePlantIsOneComponentOfRealGrasps) {
  if (!std::filesystem::exists(test::kMa1Data)) GTEST_SKIP() << test::kMa1Data << " is absent";
  const auto [grasp, hand, plant] = test::read_ma1_grasp("grasp-curve");
  const GraspFormulation f = formulate_grasp(hand, grasp);
  ASSERT_EQ(f.expected_dimension, 1);
  const std::vector<double> x0 = configuration_point(f, hand, plant);

  const double sigma = 0.02;
  const auto curve = continuation(f.system, x0, sigma / 5, 400);
  ASSERT_GT(curve.size(), 40u) << "the continuation stalled";
  // The sigma-grid cells the curve passes through (consecutive points are closer than sigma,
  // so consecutive cells touch).
  std::set<std::vector<long>> cells;
  for (const auto& p : curve) {
    std::vector<long> k;
    for (double v : p) k.push_back(static_cast<long>(std::floor(v / sigma)));
    cells.insert(k);
  }
  SolveResult result;
  std::vector<Box> boxes;
  for (const auto& k : cells) {
    std::vector<Interval> v;
    for (long i : k) v.emplace_back(i * sigma, (i + 1) * sigma);
    boxes.emplace_back(v);
    result.solutions.push_back({Box(v), false});
  }
  const SolutionAnalysis analysis =
      analyse_solutions(f.system, boxes, f.system.size(), true, sigma);
  ASSERT_EQ(analysis.components.size(), 1u);
  EXPECT_EQ(analysis.components[0].kind, ComponentKind::kCurve);
  const SolutionPath& path = analysis.paths[0];
  EXPECT_FALSE(path.closed);
  EXPECT_LT(path.largest_residual, 1e-9);
  double traced = 0;
  for (std::size_t k = 1; k < curve.size(); ++k) traced += distance(curve[k - 1], curve[k]);
  EXPECT_NEAR(path.length, traced, 0.15 * traced);
  ASSERT_GT(path.points.size(), 5u);
  // In order along the curve, about one spacing apart (no back-and-forth).
  for (std::size_t k = 1; k < path.points.size(); ++k) {
    const double gap = distance(path.points[k - 1], path.points[k]);
    EXPECT_LT(gap, 2 * sigma) << "points " << k - 1 << " and " << k;
    EXPECT_GT(gap, 0.3 * sigma) << "points " << k - 1 << " and " << k;
  }
  for (const auto& p : path.points) {
    std::vector<Interval> v;
    for (double x : p) v.emplace_back(x);
    const GraspResidual r = grasp_residual(hand, grasp, decode_configuration(f, Box(v)));
    EXPECT_LT(r.distance, 1e-7) << "metres";
    EXPECT_LT(r.normal_angle, 1e-6) << "radians";
  }

  // The JSON: the component with its path, each point with every finger's joints.
  nlohmann::json solve_json = {{"status", "complete"}, {"stats", nlohmann::json::object()}};
  solve_json["solutions"] = nlohmann::json::array();
  for (std::size_t k = 0; k < boxes.size(); ++k)
    solve_json["solutions"].push_back({{"box", nlohmann::json::object()}});
  const auto j = grasp_json(hand, grasp, f, result, solve_json, analysis, 2 * sigma);
  ASSERT_EQ(j.at("components").size(), 1u);
  const auto& component = j["components"][0];
  EXPECT_EQ(component.at("kind"), "curve");
  EXPECT_TRUE(component.at("matches_dimension").get<bool>());
  ASSERT_EQ(component.at("path").size(), path.points.size());
  // The sections walk the boxes in path order: each touches the next.
  const auto& sections = component.at("sections");
  ASSERT_GT(sections.size(), 3u);
  for (std::size_t k = 1; k < sections.size(); ++k) {
    bool touch = false;
    for (int a : sections[k - 1])
      for (int b : sections[k]) touch = touch || boxes_touch(boxes[a], boxes[b]);
    EXPECT_TRUE(touch) << "sections " << k - 1 << " and " << k;
  }
  for (const auto& c : grasp.contacts)
    EXPECT_EQ(component["path"][0].at("joints").at(c.finger).size(), 4u);
  // The continuation stopped where the curve leaves the joint limits: an end is at a limit.
  const auto& points = component["path"];
  // Every point within the limits: one piece, the whole path.
  for (const auto& point : points) EXPECT_TRUE(point.at("within_limits").get<bool>());
  ASSERT_EQ(component.at("pieces").size(), 1u);
  EXPECT_EQ(component["pieces"][0][0], 0);
  EXPECT_EQ(component["pieces"][0][1], static_cast<int>(points.size()) - 1);
  EXPECT_TRUE(!points.front().at("at_limit").empty() || !points.back().at("at_limit").empty());
  // The extent: every path point's joints and the plant's lie within each joint's range over
  // the component, and the ranges within the limits (the file's units: degrees, mm).
  const auto& extent = component.at("extent");
  const double degree = grasp.units.radians_per_angle(), mm = grasp.units.metres_per_length();
  for (std::size_t i = 0; i < f.fingers.size(); ++i) {
    const FingerModel& m = hand.fingers[f.fingers[i].finger];
    const auto& ranges = extent.at("joints").at(m.name);
    ASSERT_EQ(ranges.size(), 4u);
    for (int q = 0; q < 4; ++q) {
      const double lo = ranges[q][0].get<double>(), hi = ranges[q][1].get<double>();
      EXPECT_GE(lo, m.joints[q].limits.lo() / degree - 1e-6) << m.name << " joint " << q + 1;
      EXPECT_LE(hi, m.joints[q].limits.hi() / degree + 1e-6) << m.name << " joint " << q + 1;
      EXPECT_LT(lo, hi) << m.name << " joint " << q + 1 << ": a curve moves every joint here";
      for (const auto& point : points) {
        const double phi = point.at("joints").at(m.name)[q].get<double>();
        // Within the limits (a path ends where it meets one, not past it), and within the
        // cover's range up to the continuation's step (this cover stops at the continuation's
        // last point, up to a step short of the limit the path's end now reaches).
        const double step = sigma / 5 / degree;
        EXPECT_TRUE(phi >= lo - step && phi <= hi + step)
            << m.name << " joint " << q + 1 << " " << phi << " [" << lo << ", " << hi << "]";
        EXPECT_TRUE(phi >= m.joints[q].limits.lo() / degree - 1e-6 &&
                    phi <= m.joints[q].limits.hi() / degree + 1e-6)
            << m.name << " joint " << q + 1 << " " << phi;
      }
      const double planted = plant.joints[i][q] / degree;
      EXPECT_TRUE(planted >= lo - 1e-6 && planted <= hi + 1e-6) << m.name << " joint " << q + 1;
    }
  }
  for (int k = 0; k < 3; ++k) {
    const double o = plant.object_pose(k, 3) / mm;
    EXPECT_GE(o, extent.at("object_origin")[k][0].get<double>() - 1e-6);
    EXPECT_LE(o, extent.at("object_origin")[k][1].get<double>() + 1e-6);
  }
  EXPECT_EQ(j.at("hand").at("fingers").size(), hand.fingers.size());
  EXPECT_EQ(j.at("contacts").size(), grasp.contacts.size());
  for (const auto& s : j["solutions"]) EXPECT_EQ(s.at("component"), 0);
  const std::string csv = path_csv(j);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')),
            path.points.size() + 1);
  if (const char* out = std::getenv("ALLGRASP_WRITE_CURVE_RESULT"))
    std::ofstream(out) << j.dump(1) << "\n";  // a real curve result, e.g. for `allgrasp view`
}

}  // namespace
}  // namespace allgrasp
