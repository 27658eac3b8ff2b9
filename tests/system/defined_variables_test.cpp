// Variables that an equation defines from the others (with_defined_variables): which ones
// are, where they go, and that the system is the same but for the order of its variables.
#include <gtest/gtest.h>

#include "allgrasp/system/DefinedVariables.hpp"
#include "allgrasp/system/MinibexReader.hpp"

namespace allgrasp {
namespace {

PolynomialSystem read(const std::string& text, bool defined = true) {
  MinibexOptions options;
  options.defined_variables = defined;
  return read_minibex(text, "test.mbx", options);
}

VariableRole role(const PolynomialSystem& s, const char* name) {
  return s.variable(*s.find(name)).role;
}

TEST(DefinedVariables, NamedMonomialsAreDefinedAndFollowTheOthers) {
  // As IBEX's Fourbar-icse.bch names its monomials: s and t (from s) are defined, declared
  // first or not; x + y = 1 (linear) and x^2 + y^2 = 1 define nothing.
  const std::string text = R"(Variables
  s in [-10, 10]; x in [-2, 2]; t in [-10, 10]; y in [-2, 2];
Constraints
  s = x*y;
  t = y*s;
  x^2 + y^2 = 1;
  t + s = 0.5;
end)";
  const PolynomialSystem s = read(text);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s.original_count(), 2u);
  EXPECT_EQ(s.reported_count(), 4u);
  EXPECT_EQ(s.name_of(0), "x");
  EXPECT_EQ(s.name_of(1), "y");
  EXPECT_EQ(s.name_of(2), "s");
  EXPECT_EQ(s.name_of(3), "t");
  EXPECT_EQ(role(s, "s"), VariableRole::kDefined);
  EXPECT_EQ(role(s, "t"), VariableRole::kDefined);
  // The same constraints over the renumbered variables: at x = 0.6, y = 0.8, s = x y and
  // t = y s, both systems' residuals agree constraint by constraint.
  const PolynomialSystem declared = read(text, false);
  EXPECT_EQ(declared.original_count(), 4u);
  const double x = 0.6, y = 0.8, sv = x * y, tv = y * sv;
  const auto r = s.evaluate(std::vector<double>{x, y, sv, tv});
  const auto d = declared.evaluate(std::vector<double>{sv, x, tv, y});
  ASSERT_EQ(r.size(), d.size());
  for (std::size_t k = 0; k < r.size(); ++k) EXPECT_NEAR(r[k].mid(), d[k].mid(), 1e-15) << k;
  EXPECT_NEAR(r[0].mid(), 0, 1e-15);
  EXPECT_NEAR(r[2].mid(), 0, 1e-15);
}

TEST(DefinedVariables, LinearEquationsAndNonUnitOccurrencesDefineNothing) {
  const PolynomialSystem s = read(R"(Variables x in [-2, 2]; y in [-2, 2]; z in [-2, 2];
Constraints
  x + y - z = 0;     // linear
  y^2 + x*y = 1;     // y not alone
  z*x + x^2 = 0.5;   // x not alone either, z in a product
end)");
  EXPECT_EQ(s.original_count(), 3u);
  EXPECT_EQ(s.reported_count(), 3u);
}

TEST(DefinedVariables, DefinitionsStayAcyclic) {
  // a = b c would define a, and then b = a c would define b from a: only one of the two.
  const PolynomialSystem s = read(R"(Variables a in [-2, 2]; b in [-2, 2]; c in [-2, 2];
Constraints
  a = b*c;
  b = a*c + 0.1;
  c^2 = 0.25;
end)");
  EXPECT_EQ(s.original_count(), 2u);
  EXPECT_EQ(role(s, "a"), VariableRole::kDefined);
  EXPECT_EQ(role(s, "b"), VariableRole::kOriginal);
  EXPECT_EQ(role(s, "c"), VariableRole::kOriginal);
}

TEST(DefinedVariables, AnglesKeepTheirCosinesAndSines) {
  // cos(t) alone in x y - cos(t) = 0 is an angle's cosine: never defined; y, alone and unit in
  // y = x sin(t), is.
  const PolynomialSystem s = read(R"(Variables t in [0, 1]; x in [-2, 2]; y in [-2, 2];
Constraints
  x*y - cos(t) = 0;
  y = x*sin(t);
end)");
  ASSERT_EQ(s.angles().size(), 1u);
  EXPECT_EQ(s.variable(s.angles()[0].cosine).role, VariableRole::kOriginal);
  EXPECT_EQ(s.variable(s.angles()[0].sine).role, VariableRole::kOriginal);
  EXPECT_EQ(role(s, "y"), VariableRole::kDefined);
  EXPECT_EQ(s.name_of(s.angles()[0].cosine), "cos_t");
  EXPECT_LT(s.angles()[0].cosine, static_cast<int>(s.original_count()));
}

}  // namespace
}  // namespace allgrasp
