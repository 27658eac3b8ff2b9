// The benchmark systems of bench/systems: each returns its published number of real solutions,
// each certified in one box, and three of them are checked against the mechanism itself rather
// than the equations as written (the planar platform against its univariate reduction, the
// Stewart-Gough platform against its legs, the 6R arm by forward kinematics).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/system/MinibexReader.hpp"
#include "allgrasp/system/NormalForm.hpp"

namespace allgrasp {
namespace {

namespace fs = std::filesystem;

fs::path systems_folder() { return fs::path(ALLGRASP_SOURCE_DIR) / "bench" / "systems"; }

std::vector<std::string> system_names() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(systems_folder()))
    if (entry.path().extension() == ".mbx") names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

struct Solved {
  PolynomialSystem system;
  SolveResult result;
};

Solved solved(const std::string& name) {
  PolynomialSystem system = read_minibex_file((systems_folder() / name).string());
  SolverOptions options;
  options.search.threads = 2;
  SolveResult result = solve(lift(to_normal_form(system)), options);
  return {std::move(system), std::move(result)};
}

// The midpoint of a solution box at the named original variable.
double value(const Solved& s, const SolutionBox& solution, const std::string& name) {
  const auto index = s.system.find(name);
  if (!index) ADD_FAILURE() << "no variable " << name;
  return index ? solution.box[*index].mid() : NAN;
}

// planar-3rpr-forward-kinematics.mbx's design (the file's constants).
struct PlanarPlatform {
  double a2 = 1.2827, a3x = 0.0086, a3y = 0.713;
  double b2 = 0.7721, b3x = 0.6215, b3y = 0.9525;
  double rho1 = 0.7126, rho2 = 1.3589, rho3 = 1.1245;

  // Legs 2 and 3 minus leg 1 are linear in p = (x, y) for a given angle: M p = e. Then
  // leg 1, |p|^2 = rho1^2, times det(M)^2 is a continuous function of the angle alone whose
  // zeros are the assembly modes (with det M != 0).
  struct Position {
    Eigen::Matrix2d m;
    Eigen::Vector2d e;
  };
  Position linear_legs(double phi) const {
    const double c = std::cos(phi), s = std::sin(phi);
    Position p;
    const double legs[2][5] = {{a2, 0, b2, 0, rho2}, {a3x, a3y, b3x, b3y, rho3}};
    for (int i = 0; i < 2; ++i) {
      const auto& [ax, ay, bx, by, rho] = legs[i];
      const double ux = c * bx - s * by - ax, uy = s * bx + c * by - ay;
      p.m.row(i) << 2 * ux, 2 * uy;
      p.e(i) = rho * rho - rho1 * rho1 - ux * ux - uy * uy;
    }
    return p;
  }
  double reduced(double phi) const {
    const Position p = linear_legs(phi);
    const double det = p.m.determinant();
    const Eigen::Vector2d adjugate_e(p.m(1, 1) * p.e(0) - p.m(0, 1) * p.e(1),
                                     p.m(0, 0) * p.e(1) - p.m(1, 0) * p.e(0));
    return adjugate_e.squaredNorm() - rho1 * rho1 * det * det;
  }
};

// Every assembly mode is a root of the reduction, and every root is one of the solutions.
void check_planar_platform(const Solved& s) {
  const PlanarPlatform platform;
  // The roots of the reduction: sign changes over a fine grid of angles, then bisection.
  std::vector<double> roots;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    double a = 2 * M_PI * k / n, b = 2 * M_PI * (k + 1) / n;
    if ((platform.reduced(a) > 0) == (platform.reduced(b) > 0)) continue;
    for (int i = 0; i < 60; ++i) {
      const double m = (a + b) / 2;
      ((platform.reduced(a) > 0) != (platform.reduced(m) > 0) ? b : a) = m;
    }
    roots.push_back(a);
  }
  ASSERT_EQ(roots.size(), s.result.solutions.size());
  for (double phi : roots) {
    const auto legs = platform.linear_legs(phi);
    ASSERT_GT(std::fabs(legs.m.determinant()), 0.1) << "a singular assembly mode at " << phi;
    const Eigen::Vector2d p = legs.m.lu().solve(legs.e);
    int matched = 0;
    for (const auto& solution : s.result.solutions)
      matched += std::fabs(value(s, solution, "x") - p.x()) < 1e-8 &&
                 std::fabs(value(s, solution, "y") - p.y()) < 1e-8 &&
                 std::fabs(value(s, solution, "c") - std::cos(phi)) < 1e-8 &&
                 std::fabs(value(s, solution, "s") - std::sin(phi)) < 1e-8;
    EXPECT_EQ(matched, 1) << "the assembly mode at phi = " << phi;
  }
}

// Each solution is a proper rotation and a position that meet the six legs of Dietmaier's
// platform, and no two are the same posture.
void check_stewart_gough_platform(const Solved& s) {
  // Base points a_i, platform points b_i (a_1 = b_1 = 0), leg lengths l_i.
  const double a[6][3] = {{0, 0, 0},
                          {1.107915, 0, 0},
                          {0.549094, 0.756063, 0},
                          {0.735077, -0.223935, 0.525991},
                          {0.514188, -0.526063, -0.368418},
                          {0.590473, 0.094733, -0.205018}};
  const double b[6][3] = {{0, 0, 0},
                          {0.542805, 0, 0},
                          {0.956919, -0.528915, 0},
                          {0.665885, -0.353482, 1.402538},
                          {0.478359, 1.158742, 0.107672},
                          {-0.137087, -0.235121, 0.353913}};
  const double l[6] = {1, 0.645275, 1.086284, 1.503439, 1.281933, 0.771071};
  ASSERT_EQ(s.result.solutions.size(), 40u);
  std::vector<Eigen::Matrix<double, 12, 1>> postures;
  for (const auto& solution : s.result.solutions) {
    Eigen::Vector3d p;
    Eigen::Matrix3d rotation;
    for (int i = 0; i < 3; ++i) {
      const std::string k = "[" + std::to_string(i) + "]";
      p(i) = value(s, solution, "p" + k);
      for (int column = 0; column < 3; ++column)
        rotation(i, column) = value(s, solution, "r" + std::to_string(column + 1) + k);
    }
    EXPECT_LT((rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm(), 1e-9);
    EXPECT_NEAR(rotation.determinant(), 1, 1e-9);
    for (int i = 0; i < 6; ++i) {
      const Eigen::Vector3d leg = p + rotation * Eigen::Vector3d(b[i]) - Eigen::Vector3d(a[i]);
      EXPECT_NEAR(leg.norm(), l[i], 1e-9) << "leg " << i + 1;
    }
    Eigen::Matrix<double, 12, 1> posture;
    posture << p, rotation.reshaped();
    for (const auto& other : postures) EXPECT_GT((posture - other).norm(), 1e-6);
    postures.push_back(posture);
  }
}

// Each solution of a 6R arm's inverse kinematics (the file's "// dh i" and "// target row r"
// lines: cos and sin of each twist, a, d; the target pose) puts the arm's end at the target
// by forward kinematics, and no two are the same posture.
void check_6r_arm(const Solved& s, const std::string& name) {
  std::ifstream in(systems_folder() / name);
  std::vector<std::array<double, 4>> dh;
  Eigen::Matrix4d target = Eigen::Matrix4d::Identity();
  int rows = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string slashes, key, index;
    words >> slashes >> key >> index;
    if (slashes != "//") continue;
    if (key == "dh") {
      std::string skip;
      for (int k = 0; k < 6; ++k) words >> skip;  // "(cos alpha, sin alpha, a, d):"
      std::array<double, 4> p{};
      for (double& x : p) words >> x;
      dh.push_back(p);
    } else if (key == "target") {
      std::string r;
      words >> r;  // "N:"
      for (int c = 0; c < 4; ++c) words >> target(rows, c);
      ++rows;
    }
  }
  ASSERT_EQ(dh.size(), 6u);
  ASSERT_EQ(rows, 3);
  std::vector<Eigen::Matrix<double, 12, 1>> postures;
  for (const auto& solution : s.result.solutions) {
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    Eigen::Matrix<double, 12, 1> posture;
    for (int i = 0; i < 6; ++i) {
      const std::string k = "[" + std::to_string(i) + "]";
      const double c = value(s, solution, "c" + k), si = value(s, solution, "s" + k);
      EXPECT_NEAR(c * c + si * si, 1, 1e-9);
      const auto& [lambda, mu, a, d] = dh[static_cast<std::size_t>(i)];
      Eigen::Matrix4d A;
      A << c, -si * lambda, si * mu, a * c, si, c * lambda, -c * mu, a * si, 0, mu, lambda, d, 0, 0,
          0, 1;
      pose = pose * A;
      posture(i) = c;
      posture(6 + i) = si;
    }
    EXPECT_LT((pose - target).norm(), 1e-9) << "forward kinematics misses the target";
    for (const auto& other : postures) EXPECT_GT((posture - other).norm(), 1e-6);
    postures.push_back(posture);
  }
}

class BenchSystem : public ::testing::TestWithParam<std::string> {};

TEST_P(BenchSystem, ReturnsItsKnownCountEachCertified) {
  const auto expected = expected_solutions_in_file((systems_folder() / GetParam()).string());
  ASSERT_TRUE(expected) << GetParam() << " states no expected-solutions count";
  const Solved s = solved(GetParam());
  const SolveResult& r = s.result;
  ASSERT_EQ(r.status, SolveStatus::kComplete);
  EXPECT_EQ(static_cast<int>(r.solutions.size()), *expected);
  for (const auto& s : r.solutions) EXPECT_TRUE(s.certified);
  // One box per solution: no two overlap.
  for (std::size_t i = 0; i < r.solutions.size(); ++i)
    for (std::size_t j = i + 1; j < r.solutions.size(); ++j)
      EXPECT_FALSE(r.solutions[i].box.intersects(r.solutions[j].box)) << i << ", " << j;
  // Checks against the mechanism rather than the equations as the file writes them.
  if (GetParam() == "planar-3rpr-forward-kinematics.mbx") check_planar_platform(s);
  if (GetParam() == "stewart-gough-dietmaier-40.mbx") check_stewart_gough_platform(s);
  if (GetParam().rfind("6r-ik-", 0) == 0) check_6r_arm(s, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Files, BenchSystem, ::testing::ValuesIn(system_names()),
                         [](const auto& info) {
                           std::string n = info.param.substr(0, info.param.size() - 4);
                           std::replace_if(
                               n.begin(), n.end(), [](char c) { return !std::isalnum(c); }, '_');
                           return n;
                         });

}  // namespace
}  // namespace allgrasp
