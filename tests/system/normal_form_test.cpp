#include "allgrasp/system/NormalForm.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "allgrasp/system/AngleArc.hpp"
#include "allgrasp/system/InputError.hpp"
#include "system_test_support.hpp"

namespace allgrasp {
namespace {

using test::Rng;

Monomial mono(std::vector<Monomial::Factor> f) { return Monomial(std::move(f)); }

// A random system over `n` variables whose terms reach degree 3 to 6.
PolynomialSystem random_system(Rng& rng, int n, int constraints) {
  PolynomialSystem s;
  for (int i = 0; i < n; ++i) {
    const double a = test::uniform(rng, -3.0, 2.0);
    s.add_variable({"x" + std::to_string(i), Interval(a, a + test::uniform(rng, 0.1, 3.0))});
  }
  for (int k = 0; k < constraints; ++k) {
    Polynomial p;
    const int terms = test::uniform_int(rng, 2, 9);
    for (int t = 0; t < terms; ++t) {
      // Mostly degrees 3 and 4, some 5 and 6, some low-degree terms in between.
      static constexpr int kDegrees[] = {0, 1, 2, 3, 3, 3, 4, 4, 4, 5, 6};
      const int degree = kDegrees[test::uniform_int(rng, 0, 10)];
      p.add_term(test::random_coefficient(rng), test::random_monomial(rng, n, degree));
    }
    const Relation r = static_cast<Relation>(test::uniform_int(rng, 0, 2));
    s.add_constraint({std::move(p), r, k + 1});
  }
  return s;
}

// Distance between two intervals (0 when they meet).
double gap(const Interval& a, const Interval& b) {
  return std::max({0.0, a.lo() - b.hi(), b.lo() - a.hi()});
}

// Sum of |coefficient| * |monomial| at the point: the scale of rounding errors.
double scale_of(const Polynomial& p, const std::vector<double>& point) {
  double s = 0;
  for (const auto& [m, c] : p.terms()) s += c.magnitude() * m.evaluate(point).magnitude();
  return s;
}

// The constraint that defines auxiliary `variable`: the only one where it occurs linearly.
std::vector<std::size_t> definitions_of(const NormalForm& form, int variable) {
  std::vector<std::size_t> found;
  for (std::size_t k = 0; k < form.system.constraints().size(); ++k)
    if (form.system.constraints()[k].polynomial.terms().count(Monomial::variable(variable)))
      found.push_back(k);
  return found;
}

// The constraints of the normal form that are not auxiliary definitions, in order.
std::vector<std::size_t> rewritten_constraints(const NormalForm& form) {
  std::set<std::size_t> definitions;
  for (const auto& a : form.auxiliaries)
    for (std::size_t k : definitions_of(form, a.variable)) definitions.insert(k);
  std::vector<std::size_t> rest;
  for (std::size_t k = 0; k < form.system.constraints().size(); ++k)
    if (!definitions.count(k)) rest.push_back(k);
  return rest;
}

// Checks every structural and numerical property of `form` as the normal form of `original`.
void check_normal_form(const PolynomialSystem& original, const NormalForm& form, Rng& rng,
                       int points) {
  const std::size_t n = original.size();
  ASSERT_EQ(form.system.size(), n + form.auxiliaries.size());
  // Original variables unchanged, first; auxiliary ones after, marked as such.
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(form.system.variable(static_cast<int>(i)).name,
              original.variable(static_cast<int>(i)).name);
    EXPECT_TRUE(test::same_interval(form.system.variable(static_cast<int>(i)).domain,
                                    original.variable(static_cast<int>(i)).domain));
    EXPECT_EQ(form.system.variable(static_cast<int>(i)).role, VariableRole::kOriginal);
  }
  EXPECT_EQ(form.system.original_count(), n);
  std::set<std::string> names;
  for (const auto& v : form.system.variables())
    EXPECT_TRUE(names.insert(v.name).second) << "name reused: " << v.name;
  std::set<Monomial> monomials;
  std::set<int> aux_variables;
  for (const auto& a : form.auxiliaries) {
    EXPECT_GE(a.variable, static_cast<int>(n));
    EXPECT_LT(a.variable, static_cast<int>(form.system.size()));
    EXPECT_TRUE(aux_variables.insert(a.variable).second);
    EXPECT_EQ(form.system.variable(a.variable).role, VariableRole::kAuxiliary);
    EXPECT_GE(a.monomial.degree(), 2);
    for (const auto& f : a.monomial.factors())
      EXPECT_LT(f.first, static_cast<int>(n)) << "over original variables";
    EXPECT_TRUE(monomials.insert(a.monomial).second) << "two auxiliaries for one monomial";
    // Bounded originals give bounded auxiliaries.
    bool bounded = true;
    for (const auto& f : a.monomial.factors())
      bounded = bounded && original.variable(f.first).domain.is_bounded();
    if (bounded) {
      EXPECT_TRUE(form.system.variable(a.variable).domain.is_bounded());
    }
    // One definition each, an equation.
    const auto defs = definitions_of(form, a.variable);
    ASSERT_EQ(defs.size(), 1u) << "auxiliary " << a.variable;
    EXPECT_EQ(form.system.constraints()[defs[0]].relation, Relation::kEqual);
  }
  // (a) The normal form: degree at most 2 everywhere.
  for (const auto& c : form.system.constraints())
    EXPECT_LE(c.polynomial.degree(), 2)
        << c.polynomial.to_string([&](int i) { return form.system.name_of(i); });
  // The rewritten constraints correspond to the original ones, in order.
  const auto rest = rewritten_constraints(form);
  ASSERT_EQ(rest.size(), original.constraints().size());
  ASSERT_EQ(form.system.constraints().size(),
            original.constraints().size() + form.auxiliaries.size());
  for (std::size_t k = 0; k < rest.size(); ++k) {
    EXPECT_EQ(form.system.constraints()[rest[k]].relation, original.constraints()[k].relation);
    EXPECT_EQ(form.system.constraints()[rest[k]].line, original.constraints()[k].line);
  }
  const Box domain = original.domain();
  for (int trial = 0; trial < points; ++trial) {
    const std::vector<double> point = test::random_point(rng, domain);
    const std::vector<double> lifted = form.lift(point);
    ASSERT_EQ(lifted.size(), form.system.size());
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(lifted[i], point[i]);
    // (b) Same constraint values.
    for (std::size_t k = 0; k < rest.size(); ++k) {
      const Polynomial& p = original.constraints()[k].polynomial;
      const Polynomial& q = form.system.constraints()[rest[k]].polynomial;
      const Interval v = p.evaluate(point);
      const Interval w = q.evaluate(lifted);
      const double tolerance = 1e-12 * std::max(scale_of(p, point), scale_of(q, lifted)) + 1e-300;
      EXPECT_LE(gap(v, w), tolerance) << "constraint " << k << ": " << v << " vs " << w;
    }
    // ... and every definition holds at the lifted point.
    for (const auto& a : form.auxiliaries) {
      const Polynomial& d =
          form.system.constraints()[definitions_of(form, a.variable)[0]].polynomial;
      const Interval value = d.evaluate(lifted);
      EXPECT_LE(gap(value, Interval(0.0)), 1e-12 * scale_of(d, lifted) + 1e-300) << value;
      // The lifted value is the monomial's value.
      EXPECT_LE(gap(Interval(lifted[a.variable]), a.monomial.evaluate(point)),
                1e-13 * std::fabs(lifted[a.variable]) + 1e-300);
      // (c) Auxiliary domains contain the monomial's values.
      EXPECT_TRUE(form.system.variable(a.variable).domain.contains(a.monomial.evaluate(point)))
          << form.system.variable(a.variable).domain << " vs " << a.monomial.evaluate(point);
    }
    // The lifted point satisfies every auxiliary domain.
    for (std::size_t i = n; i < lifted.size(); ++i)
      EXPECT_TRUE(form.system.variable(static_cast<int>(i)).domain.contains(lifted[i]));
  }
  // The box lift contains the point lifts of the box's points.
  const Box lifted_domain = form.lift(domain);
  ASSERT_EQ(lifted_domain.size(), form.system.size());
  for (int trial = 0; trial < 5; ++trial) {
    const std::vector<double> point = test::random_point(rng, domain);
    EXPECT_TRUE(lifted_domain.contains(form.lift(point)));
  }
}

TEST(NormalForm, RandomSystemsOfDegreeThreeToSix) {
  Rng rng(314159);
  std::size_t total_auxiliaries = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = test::uniform_int(rng, 1, 5);
    const PolynomialSystem s = random_system(rng, n, test::uniform_int(rng, 1, 4));
    const NormalForm form = to_normal_form(s);
    total_auxiliaries += form.auxiliaries.size();
    SCOPED_TRACE("trial " + std::to_string(trial));
    check_normal_form(s, form, rng, 25);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(total_auxiliaries, 60u);  // the generator really makes high-degree terms
}

TEST(NormalForm, HighDegreeMonomialsAlone) {
  // Every monomial of degree 3..8 in two or three variables, one per constraint.
  PolynomialSystem s;
  s.add_variable({"a", Interval(-1.5, 2.0)});
  s.add_variable({"b", Interval(0.5, 1.25)});
  s.add_variable({"c", Interval(-2.0, -0.25)});
  int line = 1;
  for (int ea = 0; ea <= 4; ++ea)
    for (int eb = 0; eb <= 3; ++eb)
      for (int ec = 0; ec <= 2; ++ec)
        if (ea + eb + ec >= 3)
          s.add_constraint({Polynomial::term(Interval(1.0), mono({{0, ea}, {1, eb}, {2, ec}})) -
                                Polynomial(Interval(0.5)),
                            Relation::kEqual, line++});
  const NormalForm form = to_normal_form(s);
  Rng rng(7);
  check_normal_form(s, form, rng, 40);
}

TEST(NormalForm, LowDegreeSystemsAreUnchanged) {
  PolynomialSystem s;
  s.add_variable({"x", Interval(-1.0, 1.0)});
  s.add_variable({"y", Interval(0.0, 2.0)});
  const Polynomial p = Polynomial::term(Interval(2.0), mono({{0, 2}})) +
                       Polynomial::term(Interval(-3.0), mono({{0, 1}, {1, 1}})) +
                       Polynomial::variable(1) + Polynomial(Interval(0.25, 0.5));
  s.add_constraint({p, Relation::kLessEqual, 4});
  s.add_constraint({Polynomial::variable(0) - Polynomial::variable(1), Relation::kGreaterEqual, 5});
  const NormalForm form = to_normal_form(s, NormalFormOptions{0});
  EXPECT_TRUE(form.auxiliaries.empty());
  EXPECT_TRUE(test::same_system(form.system, s));
  EXPECT_EQ(form.system.constraints()[0].line, 4);
  EXPECT_EQ(form.lift(std::vector<double>{0.5, 1.5}), (std::vector<double>{0.5, 1.5}));
}

TEST(NormalForm, AnglesAndDomainsCarryOver) {
  PolynomialSystem s;
  s.add_variable({"x", Interval(-2.0, 2.0)});
  const AngleVariable angle = add_angle(s, "t", Interval(0.0, 1.0), "cos_t", "sin_t", 3);
  s.add_constraint(
      {Polynomial::variable(0).pow(3) - Polynomial::variable(angle.cosine), Relation::kEqual, 9});
  const NormalForm form = to_normal_form(s);
  ASSERT_EQ(form.system.angles().size(), 1u);
  EXPECT_EQ(form.system.angles()[0].name, "t");
  EXPECT_EQ(form.system.angles()[0].cosine, angle.cosine);
  EXPECT_EQ(form.system.angles()[0].sine, angle.sine);
  EXPECT_TRUE(test::same_interval(form.system.angles()[0].domain, Interval(0.0, 1.0)));
  EXPECT_EQ(form.auxiliaries.size(), 1u);
  Rng rng(3);
  check_normal_form(s, form, rng, 20);
}

TEST(NormalForm, AuxiliaryDomainsEncloseTheMonomialRange) {
  PolynomialSystem s;
  s.add_variable({"x", Interval(-1.0, 2.0)});
  s.add_variable({"y", Interval(-3.0, -1.0)});
  // x^4 needs x^2, whose range over [-1, 2] is [0, 4] (not [-2, 4]).
  s.add_constraint({Polynomial::term(Interval(1.0), mono({{0, 4}})), Relation::kEqual, 1});
  const NormalForm form = to_normal_form(s);
  ASSERT_EQ(form.auxiliaries.size(), 1u);
  EXPECT_EQ(form.auxiliaries[0].monomial, mono({{0, 2}}));
  EXPECT_EQ(form.system.variable(form.auxiliaries[0].variable).domain, Interval(0.0, 4.0));
  // Unbounded variables: the square of an unbounded variable is still non-negative.
  PolynomialSystem u;
  u.add_variable({"x", Interval::entire()});
  u.add_variable({"y", Interval(2.0, std::numeric_limits<double>::infinity())});
  u.add_constraint({Polynomial::term(Interval(1.0), mono({{0, 3}})) +
                        Polynomial::term(Interval(1.0), mono({{1, 3}})),
                    Relation::kEqual, 1});
  const NormalForm uf = to_normal_form(u);
  ASSERT_EQ(uf.auxiliaries.size(), 2u);
  Rng rng(17);
  for (const auto& a : uf.auxiliaries) {
    const Interval d = uf.system.variable(a.variable).domain;
    if (a.monomial == mono({{0, 2}})) {
      EXPECT_GE(d.lo(), 0.0) << d;
    }
    if (a.monomial == mono({{1, 2}})) {
      EXPECT_GE(d.lo(), 4.0) << d;
    }
    for (int k = 0; k < 100; ++k) {
      const std::vector<double> point = {test::uniform(rng, -1e6, 1e6),
                                         test::uniform(rng, 2.0, 1e6)};
      EXPECT_TRUE(d.contains(a.monomial.evaluate(point)));
      const std::vector<double> lifted = uf.lift(point);
      for (std::size_t k2 = 0; k2 < uf.system.constraints().size(); ++k2)
        EXPECT_LE(uf.system.constraints()[k2].polynomial.degree(), 2);
      EXPECT_TRUE(d.contains(lifted[a.variable]));
    }
  }
}

int auxiliaries_for(const std::vector<Monomial>& terms, std::size_t variables = 2) {
  PolynomialSystem s;
  for (std::size_t i = 0; i < variables; ++i)
    s.add_variable({"v" + std::to_string(i), Interval(-1.0, 1.0)});
  int line = 1;
  for (const Monomial& m : terms)
    s.add_constraint(
        {Polynomial::term(Interval(1.0), m) - Polynomial(Interval(0.5)), Relation::kEqual, line++});
  const NormalForm form = to_normal_form(s);
  Rng rng(99);
  check_normal_form(s, form, rng, 10);
  return static_cast<int>(form.auxiliaries.size());
}

TEST(NormalForm, SharesAuxiliaries) {
  const Monomial x4 = mono({{0, 4}}), x2y2 = mono({{0, 2}, {1, 2}}), x3 = mono({{0, 3}});
  const Monomial x3y = mono({{0, 3}, {1, 1}}), x2y = mono({{0, 2}, {1, 1}}),
                 xy2 = mono({{0, 1}, {1, 2}});
  // Degree 3 and 4 each need one auxiliary at least; repeats reuse it.
  EXPECT_EQ(auxiliaries_for({x3}), 1);
  EXPECT_EQ(auxiliaries_for({x4}), 1);
  EXPECT_EQ(auxiliaries_for({x4, x4, x4}), 1);
  EXPECT_EQ(auxiliaries_for({x2y2}), 1);
  EXPECT_EQ(auxiliaries_for({x2y2, x2y2}), 1);
  EXPECT_EQ(auxiliaries_for({x3, x4}), 1);
  // x^4 and x^2 y^2 cannot share a single auxiliary, but two serve both and every other
  // monomial of degree 3 or 4 in x and y built from x^2 and x y.
  EXPECT_EQ(auxiliaries_for({x4, x2y2}), 2);
  EXPECT_EQ(auxiliaries_for({x4, x2y2, x3, x3y, x2y, x4, x2y2}), 2);
  EXPECT_LE(auxiliaries_for({x4, x2y2, x3, x3y, x2y, xy2}), 3);
  // A term repeated inside one polynomial and across constraints.
  PolynomialSystem s;
  s.add_variable({"x", Interval(-1.0, 1.0)});
  s.add_variable({"y", Interval(-1.0, 1.0)});
  const Polynomial p = Polynomial::term(Interval(1.0), x4) + Polynomial::term(Interval(2.0), x2y2);
  for (int k = 0; k < 5; ++k) s.add_constraint({p, Relation::kEqual, k + 1});
  const NormalForm form = to_normal_form(s);
  EXPECT_EQ(form.auxiliaries.size(), 2u);
  EXPECT_EQ(form.system.constraints().size(), 7u);
  // Rewritten constraints are identical to each other.
  const auto rest = rewritten_constraints(form);
  ASSERT_EQ(rest.size(), 5u);
  for (std::size_t k = 1; k < rest.size(); ++k)
    EXPECT_TRUE(test::same_polynomial(form.system.constraints()[rest[k]].polynomial,
                                      form.system.constraints()[rest[0]].polynomial));
  // Degree six: x^6 through x^3 through x^2, and x^5 reuses them.
  EXPECT_LE(auxiliaries_for({mono({{0, 6}})}), 2);
  EXPECT_LE(auxiliaries_for({mono({{0, 6}}), mono({{0, 5}}), x4, x3}), 3);
}

TEST(NormalForm, AuxiliaryLimitThrowsInputError) {
  PolynomialSystem s;
  s.add_variable({"x", Interval(-1.0, 1.0)});
  s.add_variable({"y", Interval(-1.0, 1.0)});
  s.add_constraint({Polynomial::term(Interval(1.0), mono({{0, 4}})) +
                        Polynomial::term(Interval(1.0), mono({{0, 2}, {1, 2}})),
                    Relation::kEqual, 1});
  EXPECT_NO_THROW(to_normal_form(s, NormalFormOptions{2}));
  for (std::size_t limit : {std::size_t{0}, std::size_t{1}}) {
    try {
      to_normal_form(s, NormalFormOptions{limit});
      ADD_FAILURE() << "limit " << limit << " not enforced";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("auxiliary"), std::string::npos) << what;
      EXPECT_NE(what.find("more than " + std::to_string(limit)), std::string::npos) << what;
    }
  }
  // A large system hits a moderate limit.
  PolynomialSystem big;
  for (int i = 0; i < 6; ++i) big.add_variable({"v" + std::to_string(i), Interval(-1.0, 1.0)});
  Polynomial p = Polynomial(Interval(1.0));
  for (int i = 0; i < 6; ++i) p += Polynomial::variable(i);
  big.add_constraint({p.pow(6), Relation::kEqual, 1});
  EXPECT_THROW(to_normal_form(big, NormalFormOptions{10}), InputError);
}

}  // namespace
}  // namespace allgrasp
