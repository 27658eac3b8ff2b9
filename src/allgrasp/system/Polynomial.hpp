// Multivariate polynomials with interval coefficients.
//
// Coefficients are intervals so that a decimal constant read from a file (0.1) is enclosed
// exactly and expanding products keeps every rounding error inside the coefficients: the
// polynomial stands for every real polynomial whose coefficients lie in them.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "allgrasp/interval/Box.hpp"
#include "allgrasp/interval/Interval.hpp"

namespace allgrasp {

// A product of variables with positive exponents, kept sorted by variable index.
class Monomial {
 public:
  using Factor = std::pair<int, int>;  // (variable index, exponent >= 1)
  Monomial() = default;                // the constant monomial 1
  static Monomial variable(int index, int exponent = 1);
  explicit Monomial(std::vector<Factor> factors);

  const std::vector<Factor>& factors() const { return factors_; }
  int degree() const;
  bool is_constant() const { return factors_.empty(); }
  int exponent_of(int variable) const;
  Monomial operator*(const Monomial& other) const;
  auto operator<=>(const Monomial& other) const = default;

  Interval evaluate(const Box& box) const;
  Interval evaluate(const std::vector<double>& point) const;

 private:
  std::vector<Factor> factors_;
};

class Polynomial {
 public:
  using Terms = std::map<Monomial, Interval>;
  Polynomial() = default;
  Polynomial(Interval constant);  // NOLINT: a constant is a polynomial
  static Polynomial variable(int index);
  static Polynomial term(Interval coefficient, Monomial monomial);

  const Terms& terms() const { return terms_; }
  std::size_t size() const { return terms_.size(); }
  bool is_zero() const { return terms_.empty(); }
  bool is_constant() const;
  // The constant term (0 when absent).
  Interval constant() const;
  int degree() const;
  // Every variable index that occurs.
  std::vector<int> variables() const;

  Polynomial& operator+=(const Polynomial& p);
  Polynomial& operator-=(const Polynomial& p);
  Polynomial& operator*=(const Polynomial& p);
  Polynomial operator-() const;
  friend Polynomial operator+(Polynomial a, const Polynomial& b) { return a += b; }
  friend Polynomial operator-(Polynomial a, const Polynomial& b) { return a -= b; }
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
  Polynomial pow(int n) const;
  // Adds coefficient * monomial.
  void add_term(const Interval& coefficient, const Monomial& monomial);

  // Interval evaluation term by term: contains the value of every polynomial the interval
  // coefficients stand for, at every point of the box.
  Interval evaluate(const Box& box) const;
  Interval evaluate(const std::vector<double>& point) const;

  // Text with the given variable names, e.g. "2*x^2 - 0.5*x*y + 1".
  std::string to_string(const std::function<std::string(int)>& name) const;

 private:
  Terms terms_;
};

// The partial derivative with respect to a variable (exact: the coefficients are scaled by
// the integer exponents in interval arithmetic).
Polynomial derivative(const Polynomial& p, int variable);

// p with each variable v renamed new_index[v] (a system's variables reordered).
Polynomial renumbered(const Polynomial& p, const std::vector<int>& new_index);

}  // namespace allgrasp
