// write_minibex then read_minibex gives back the same system, bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "allgrasp/interval/DecimalConversion.hpp"
#include "allgrasp/system/AngleArc.hpp"
#include "allgrasp/system/MinibexReader.hpp"
#include "allgrasp/system/MinibexWriter.hpp"
#include "allgrasp/system/NormalForm.hpp"
#include "system_test_support.hpp"

namespace allgrasp {
namespace {

using test::Rng;
using test::same_system;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Writes `s`, reads it back and checks both the system and the text (writing again is stable).
::testing::AssertionResult round_trips(const PolynomialSystem& s) {
  const std::string text = to_minibex(s, "round trip");
  PolynomialSystem back;
  // The written order as it is: no variable moved after the others for being defined.
  MinibexOptions as_written;
  as_written.defined_variables = false;
  try {
    back = read_minibex(text, "written.mbx", as_written);
  } catch (const InputError& e) {
    return ::testing::AssertionFailure() << "the written text does not read: " << e.what() << "\n"
                                         << text;
  }
  if (auto r = same_system(s, back); !r)
    return ::testing::AssertionFailure() << r.message() << "\n" << text;
  const std::string again = to_minibex(back, "round trip");
  if (again != text)
    return ::testing::AssertionFailure() << "writing again differs:\n"
                                         << text << "\n---\n"
                                         << again;
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult text_round_trips(const std::string& source) {
  PolynomialSystem s;
  try {
    s = read_minibex(source, "source.mbx");
  } catch (const InputError& e) {
    return ::testing::AssertionFailure() << "the source does not read: " << e.what();
  }
  return round_trips(s);
}

TEST(MinibexRoundTrip, HandWrittenSystems) {
  EXPECT_TRUE(
      text_round_trips("Variables x in [-2, 2]; y in [-2, 2]; Constraints x^2 + y^2 = 1; end"));
  EXPECT_TRUE(
      text_round_trips("Constants\n"
                       "  a = 0.1; b in [1.5, 2.25]; c = cos(0.5); d = -1e-7; e = 1/3;\n"
                       "Variables\n"
                       "  x in [-0.1, 0.3];\n"
                       "  y;\n"
                       "  z in [-oo, 1e300];\n"
                       "  w in [2.5, oo];\n"
                       "  p in [3, 3];\n"
                       "  v[4] in [0, 1];\n"
                       "  A[2][3] in [-1e8, 1e8];\n"
                       "Constraints\n"
                       "  a*x^3 - b*y^2*z + c = w;\n"
                       "  d*x*y <= e*v[0]*v(4) + pi;\n"
                       "  [-1, 2]*A[1][2] - A(1,1)*x >= [-0.5, -0.25] + [-oo, 1]*y + [2, oo]*x;\n"
                       "  x + y + z + w + p = 0;\n"
                       "  0.3*x^7*y^5 - 7.25e-300*z = 1e300;\n"
                       "  0 = 0;\n"
                       "  -x <= 0;\n"
                       "end\n"));
  // Angles: cos/sin of variables, with and without a chord, and cos of constants.
  EXPECT_TRUE(
      text_round_trips("Constants k = sin(1.25);\n"
                       "Variables\n"
                       "  t1 in [0, 2*pi];\n"
                       "  t2 in [-1.570796327, 1.570796327];\n"
                       "  t3 in [0.5, 5];\n"
                       "  x in [-10, 10];\n"
                       "Constraints\n"
                       "  cos(t1)*cos(t2) + sin(t1)*sin(t3) = k*x;\n"
                       "  sin(t2)^2 - cos(t3) >= x^2 - cos(1);\n"
                       "end\n"));
  // A file written by allgrasp keeps vector components with their own domains.
  EXPECT_TRUE(text_round_trips(
      "Variables v[3] in [0, 4];\n//@domain v[1] 1 2\nConstraints v[0] = v[1]; end"));
}

TEST(MinibexRoundTrip, WrittenTextShowsTheStructure) {
  const PolynomialSystem s = read_minibex(
      "Variables x in [0, 1]; v[3] in [-1, 1]; A[2][2]; t in [0, 1];\n"
      "Constraints x*v[2] + A[1][0] - cos(t) <= 0; end");
  const std::string text = to_minibex(s, "title");
  EXPECT_NE(text.find("// title"), std::string::npos) << text;
  EXPECT_NE(text.find("v[3] in [-1, 1];"), std::string::npos) << text;
  EXPECT_NE(text.find("A[2][2] in [-oo, oo];"), std::string::npos) << text;
  EXPECT_NE(text.find("//@angle t cos_t sin_t 0 1"), std::string::npos) << text;
  EXPECT_NE(text.find("<= 0;"), std::string::npos) << text;
  EXPECT_NE(text.find("end"), std::string::npos) << text;
}

TEST(MinibexRoundTrip, VectorsWithAnglesAmongTheirComponents) {
  // Some components of a vector are angles (replaced by cosine and sine), others are not.
  EXPECT_TRUE(text_round_trips("Variables q[2] in [0, 1]; Constraints cos(q[0]) = q[1]; end"));
  EXPECT_TRUE(
      text_round_trips("Variables q[3] in [0, 1]; Constraints cos(q(2)) = q(1) + q(3)^2; end"));
  EXPECT_TRUE(text_round_trips(
      "Variables q[2][2] in [0, 1]; Constraints sin(q[0][1]) = q[1][1]*q[0][0]; end"));
}

TEST(MinibexRoundTrip, NamesThatAreNotIdentifiers) {
  PolynomialSystem s;
  s.add_variable({"q[2]", Interval(0.0, 1.0)});
  s.add_variable({"q_2", Interval(-1.0, 1.0)});  // the natural alias is taken
  s.add_variable({"a b", Interval(2.0, 3.0)});
  s.add_variable({"x[0]", Interval(0.0, 1.0)});  // a proper vector of one component
  s.add_constraint({Polynomial::variable(0) * Polynomial::variable(1) + Polynomial::variable(2) -
                        Polynomial::variable(3),
                    Relation::kLessEqual, 0});
  EXPECT_TRUE(round_trips(s));
}

// A random coefficient of any shape that a file may hold.
Interval random_coefficient(Rng& rng) {
  const double c =
      test::uniform(rng, -10.0, 10.0) * std::pow(10.0, test::uniform_int(rng, -20, 20));
  switch (test::uniform_int(rng, 0, 9)) {
    case 0:
      return Interval(c, std::nextafter(c, kInf));  // one ulp
    case 1:
      return Interval(std::min(c, -c / 3), std::max(c, -c / 3));  // around zero
    case 2:
      return Interval(std::fabs(c), 2 * std::fabs(c) + 1);
    case 3:
      return Interval(test::uniform_int(rng, -9, 9) + 0.5 * test::uniform_int(rng, 1, 3));
    case 4:
      return Interval(1e-310 * test::uniform(rng, 1, 9));  // subnormal
    case 5:
      return Interval(-std::fabs(c), kInf);
    case 6:
      return Interval(-kInf, -std::fabs(c) - 1);
    default:
      return Interval(c);
  }
}

Interval random_domain(Rng& rng) {
  const double a = test::uniform(rng, -5, 5) * std::pow(10.0, test::uniform_int(rng, -3, 8));
  const double b =
      a + std::fabs(test::uniform(rng, 0, 5) * std::pow(10.0, test::uniform_int(rng, -3, 8)));
  switch (test::uniform_int(rng, 0, 7)) {
    case 0:
      return Interval::entire();
    case 1:
      return Interval(-kInf, b);
    case 2:
      return Interval(a, kInf);
    case 3:
      return Interval(a);
    default:
      return Interval(a, b);
  }
}

PolynomialSystem random_system(Rng& rng) {
  PolynomialSystem s;
  const int scalars = test::uniform_int(rng, 1, 4);
  for (int i = 0; i < scalars; ++i) s.add_variable({"x" + std::to_string(i), random_domain(rng)});
  if (test::uniform_int(rng, 0, 1)) {
    // A vector whose components may have their own domains.
    const int n = test::uniform_int(rng, 1, 4);
    const Interval d = random_domain(rng);
    for (int k = 0; k < n; ++k)
      s.add_variable(
          {"v[" + std::to_string(k) + "]", test::uniform_int(rng, 0, 2) ? d : random_domain(rng)});
  }
  if (test::uniform_int(rng, 0, 1)) {
    const int rows = test::uniform_int(rng, 1, 3), cols = test::uniform_int(rng, 1, 3);
    const Interval d = random_domain(rng);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c)
        s.add_variable({"A[" + std::to_string(r) + "][" + std::to_string(c) + "]", d});
  }
  const int angles = test::uniform_int(rng, 0, 2);
  for (int k = 0; k < angles; ++k) {
    const double lo = test::uniform(rng, -4, 4);
    const Interval domain(lo, lo + test::uniform(rng, 0.01, 7.0));
    const std::string t = "t" + std::to_string(k);
    add_angle(s, t, domain, "c_" + t, "s_" + t, 0);
  }
  const int n = static_cast<int>(s.size());
  const int constraints = test::uniform_int(rng, 0, 5);
  for (int k = 0; k < constraints; ++k) {
    Polynomial p;
    const int terms = test::uniform_int(rng, 0, 8);
    for (int t = 0; t < terms; ++t)
      p.add_term(random_coefficient(rng),
                 test::random_monomial(rng, n, test::uniform_int(rng, 0, 5)));
    s.add_constraint({std::move(p), static_cast<Relation>(test::uniform_int(rng, 0, 2)), 0});
  }
  return s;
}

TEST(MinibexRoundTrip, RandomSystems) {
  Rng rng(60221);
  for (int trial = 0; trial < 400; ++trial) {
    const PolynomialSystem s = random_system(rng);
    ASSERT_TRUE(round_trips(s)) << "trial " << trial;
  }
}

TEST(MinibexRoundTrip, NormalForms) {
  Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    PolynomialSystem s;
    for (int i = 0; i < 3; ++i) s.add_variable({"x" + std::to_string(i), Interval(-2.0, 3.0)});
    Polynomial p;
    for (int t = 0; t < 6; ++t)
      p.add_term(random_coefficient(rng),
                 test::random_monomial(rng, 3, test::uniform_int(rng, 0, 6)));
    s.add_constraint({p, Relation::kEqual, 1});
    const NormalForm form = to_normal_form(s);
    EXPECT_TRUE(round_trips(form.system));
  }
}

// What each peer file holds after reading: variables (angles replaced by cosine and sine),
// constraints (with the circle and chord of each angle) and angles.
struct Expected {
  std::size_t variables, constraints, angles;
  int degree;
};
const std::map<std::string, Expected> kPeerFiles = {
    {"Bellido.bch", {9, 9, 0, 2}},
    {"Dietmaier.bch", {12, 12, 0, 2}},
    // Its two squared sums of three rotated coordinates each named: six sums and their
    // definitions, degree 3 (6 expanded).
    {"Directkin.bch", {19, 21, 2, 3}},
    {"Fourbar-icse.bch", {35, 35, 0, 2}},
    {"Fourbar.bch", {4, 4, 0, 4}},
    {"Fourbarbis-1.bch", {8, 8, 0, 4}},
    {"Fourbarbis.bch", {8, 8, 0, 4}},
    {"Kin1.bch", {12, 12, 6, 3}},
    {"Pramanik.bch", {3, 3, 0, 6}},
    {"Synthesis.bch", {33, 33, 0, 2}},
    {"cyclohexan3D.bch", {3, 3, 0, 4}},
    {"circle.mbx", {2, 1, 0, 2}},
    {"fourbar_curve_poly.mbx", {6, 5, 0, 2}},
    {"fourbar_curve_trig.mbx", {6, 5, 3, 2}},
};

TEST(MinibexRoundTrip, PeerFiles) {
  const std::filesystem::path folder = test::ibex_folder();
  if (folder.empty()) GTEST_SKIP() << "no shared data at " << ALLGRASP_SHARED_DATA;
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".bch" && entry.path().extension() != ".mbx") continue;
    SCOPED_TRACE(name);
    ++files;
    PolynomialSystem s;
    try {
      s = read_minibex_file(entry.path().string());
    } catch (const InputError& e) {
      ADD_FAILURE() << "refused: " << e.what();
      continue;
    }
    EXPECT_TRUE(round_trips(s));
    if (const auto it = kPeerFiles.find(name); it != kPeerFiles.end()) {
      EXPECT_EQ(s.size(), it->second.variables);
      EXPECT_EQ(s.constraints().size(), it->second.constraints);
      EXPECT_EQ(s.angles().size(), it->second.angles);
      int degree = 0;
      for (const auto& c : s.constraints()) degree = std::max(degree, c.polynomial.degree());
      EXPECT_EQ(degree, it->second.degree);
    }
    // Every domain is a real interval and every coefficient a non-empty one.
    for (const auto& v : s.variables()) EXPECT_FALSE(v.domain.is_empty()) << v.name;
    for (const auto& c : s.constraints())
      for (const auto& [m, coefficient] : c.polynomial.terms())
        EXPECT_FALSE(coefficient.is_empty());
  }
  EXPECT_GE(files, kPeerFiles.size());
}

TEST(MinibexRoundTrip, PeerFileDetails) {
  const std::filesystem::path folder = test::ibex_folder();
  if (folder.empty()) GTEST_SKIP() << "no shared data at " << ALLGRASP_SHARED_DATA;
  // Kin1: six angles over a full turn, so no chord; one circle each.
  if (std::filesystem::exists(folder / "Kin1.bch")) {
    const PolynomialSystem s = read_minibex_file((folder / "Kin1.bch").string());
    for (int k = 0; k < 6; ++k) {
      const AngleVariable& a = s.angles()[static_cast<std::size_t>(k)];
      EXPECT_EQ(a.name, "t" + std::to_string(k + 1));
      EXPECT_EQ(s.name_of(a.cosine), "cos_t" + std::to_string(k + 1));
      EXPECT_EQ(s.name_of(a.sine), "sin_t" + std::to_string(k + 1));
      EXPECT_EQ(a.domain.lo(), 0.0);
      EXPECT_TRUE(a.domain.contains(2 * M_PI));
      EXPECT_LT(a.domain.width(), 2 * M_PI + 1e-14);
    }
  }
  // Directkin: p and t over [-pi/2, pi/2] (9 decimals): the chord is c >= cos(1.570796327).
  if (std::filesystem::exists(folder / "Directkin.bch")) {
    const PolynomialSystem s = read_minibex_file((folder / "Directkin.bch").string());
    ASSERT_EQ(s.angles().size(), 2u);
    EXPECT_EQ(s.angles()[0].name, "p");
    EXPECT_EQ(s.angles()[1].name, "t");
    for (const auto& a : s.angles()) {
      EXPECT_TRUE(s.variable(a.cosine).domain.contains(std::cos(1.570796327)));
      EXPECT_LT(s.variable(a.cosine).domain.lo(), 0.0);
    }
    // The constants f1..f11 are 0: the second equation keeps the enclosure of 304.0192.
    bool found = false;
    for (const auto& c : s.constraints())
      if (c.polynomial.constant() == *parse_decimal("304.0192")) found = true;
    EXPECT_TRUE(found);
  }
  // Pramanik: cos and sin of constants only; coefficients are thin intervals.
  if (std::filesystem::exists(folder / "Pramanik.bch")) {
    const PolynomialSystem s = read_minibex_file((folder / "Pramanik.bch").string());
    EXPECT_TRUE(s.angles().empty());
    for (const auto& c : s.constraints())
      for (const auto& [m, coefficient] : c.polynomial.terms())
        EXPECT_LT(coefficient.width(), 1e-9 * (1 + coefficient.magnitude())) << coefficient;
  }
}

}  // namespace
}  // namespace allgrasp
