// Helpers shared by the tests of the system layer: random polynomials and systems with a fixed
// seed, exact comparison of systems, and checks on InputError messages.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "allgrasp/interval/Box.hpp"
#include "allgrasp/interval/Interval.hpp"
#include "allgrasp/system/InputError.hpp"
#include "allgrasp/system/MinibexReader.hpp"
#include "allgrasp/system/Polynomial.hpp"
#include "allgrasp/system/PolynomialSystem.hpp"
#include "support/random.hpp"

namespace allgrasp::test {

// A random monomial over variables [0, variables) of total degree `degree`.
inline Monomial random_monomial(Rng& rng, int variables, int degree) {
  std::vector<Monomial::Factor> factors;
  for (int k = 0; k < degree; ++k) factors.emplace_back(uniform_int(rng, 0, variables - 1), 1);
  return Monomial(std::move(factors));
}

// A random coefficient: mostly points, sometimes a thin interval (like a decimal enclosure).
inline Interval random_coefficient(Rng& rng) {
  const double c = uniform(rng, -4.0, 4.0);
  if (uniform_int(rng, 0, 3) == 0) return Interval(c, std::nextafter(c, 10.0));
  return Interval(c);
}

// A random polynomial with `terms` terms of degree at most `max_degree`.
inline Polynomial random_polynomial(Rng& rng, int variables, int terms, int max_degree) {
  Polynomial p;
  for (int k = 0; k < terms; ++k)
    p.add_term(random_coefficient(rng),
               random_monomial(rng, variables, uniform_int(rng, 0, max_degree)));
  return p;
}

// A random bounded box; each interval inside [-3, 3].
inline Box random_box(Rng& rng, int variables) {
  Box box(static_cast<std::size_t>(variables));
  for (int i = 0; i < variables; ++i) {
    const double a = uniform(rng, -3.0, 3.0), b = uniform(rng, -3.0, 3.0);
    box[static_cast<std::size_t>(i)] = Interval(std::min(a, b), std::max(a, b));
  }
  return box;
}

// A random point of a bounded box.
inline std::vector<double> random_point(Rng& rng, const Box& box) {
  std::vector<double> x;
  for (const Interval& d : box) x.push_back(d.is_point() ? d.lo() : uniform(rng, d.lo(), d.hi()));
  return x;
}

// Bitwise identity of doubles (distinguishes -0 from +0).
inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
inline bool same_interval(const Interval& a, const Interval& b) {
  if (a.is_empty() || b.is_empty()) return a.is_empty() && b.is_empty();
  return same_bits(a.lo(), b.lo()) && same_bits(a.hi(), b.hi());
}

inline ::testing::AssertionResult same_polynomial(const Polynomial& a, const Polynomial& b) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure()
           << "term counts differ: " << a.size() << " vs " << b.size();
  auto ia = a.terms().begin();
  auto ib = b.terms().begin();
  for (; ia != a.terms().end(); ++ia, ++ib) {
    if (!(ia->first == ib->first)) return ::testing::AssertionFailure() << "monomials differ";
    if (!same_interval(ia->second, ib->second))
      return ::testing::AssertionFailure()
             << "coefficients differ: " << ia->second << " vs " << ib->second;
  }
  return ::testing::AssertionSuccess();
}

// Same variables (names, domains bit for bit, roles), constraints (relation, terms,
// coefficients bit for bit; the line is not compared) and angles.
inline ::testing::AssertionResult same_system(const PolynomialSystem& a,
                                              const PolynomialSystem& b) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure()
           << "variable counts differ: " << a.size() << " vs " << b.size();
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Variable& va = a.variables()[i];
    const Variable& vb = b.variables()[i];
    if (va.name != vb.name)
      return ::testing::AssertionFailure()
             << "variable " << i << ": '" << va.name << "' vs '" << vb.name << "'";
    if (!same_interval(va.domain, vb.domain))
      return ::testing::AssertionFailure()
             << "domain of " << va.name << ": " << va.domain << " vs " << vb.domain;
  }
  if (a.constraints().size() != b.constraints().size())
    return ::testing::AssertionFailure() << "constraint counts differ: " << a.constraints().size()
                                         << " vs " << b.constraints().size();
  for (std::size_t k = 0; k < a.constraints().size(); ++k) {
    const Constraint& ca = a.constraints()[k];
    const Constraint& cb = b.constraints()[k];
    if (ca.relation != cb.relation)
      return ::testing::AssertionFailure() << "constraint " << k << ": relations differ";
    if (auto r = same_polynomial(ca.polynomial, cb.polynomial); !r)
      return ::testing::AssertionFailure() << "constraint " << k << ": " << r.message();
  }
  if (a.angles().size() != b.angles().size())
    return ::testing::AssertionFailure()
           << "angle counts differ: " << a.angles().size() << " vs " << b.angles().size();
  for (std::size_t k = 0; k < a.angles().size(); ++k) {
    const AngleVariable& x = a.angles()[k];
    const AngleVariable& y = b.angles()[k];
    if (x.name != y.name || x.cosine != y.cosine || x.sine != y.sine ||
        !same_interval(x.domain, y.domain))
      return ::testing::AssertionFailure() << "angle " << k << " differs: " << x.name << " "
                                           << x.domain << " vs " << y.name << " " << y.domain;
  }
  return ::testing::AssertionSuccess();
}

// Runs read_minibex on `text` and checks that it throws an InputError whose message names
// `file`, the line (when line > 0) and contains `phrase`.
inline ::testing::AssertionResult refuses(const std::string& text, int line,
                                          const std::string& phrase,
                                          const MinibexOptions& options = {}) {
  const std::string file = "case.mbx";
  try {
    read_minibex(text, file, options);
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.find(file) == std::string::npos)
      return ::testing::AssertionFailure() << "no file name in: " << what;
    if (line > 0 && what.find(file + ":" + std::to_string(line) + ":") == std::string::npos)
      return ::testing::AssertionFailure() << "expected line " << line << " in: " << what;
    if (what.find(phrase) == std::string::npos)
      return ::testing::AssertionFailure() << "expected '" << phrase << "' in: " << what;
    return ::testing::AssertionSuccess() << what;
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "not an InputError: " << e.what();
  }
  return ::testing::AssertionFailure() << "accepted:\n" << text;
}

// The folder of peer Minibex files, or "" when the shared data is not installed.
inline std::filesystem::path ibex_folder() {
  const std::filesystem::path folder = std::filesystem::path(ALLGRASP_SHARED_DATA) / "ibex";
  std::error_code error;
  return std::filesystem::is_directory(folder, error) ? folder : std::filesystem::path();
}

}  // namespace allgrasp::test
