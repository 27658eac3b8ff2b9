#include "allgrasp/system/Polynomial.hpp"

#include <algorithm>
#include <cassert>
#include <set>

#include "allgrasp/interval/DecimalConversion.hpp"

namespace allgrasp {

Monomial Monomial::variable(int index, int exponent) {
  assert(exponent >= 1);
  return Monomial(std::vector<Factor>{{index, exponent}});
}

Monomial::Monomial(std::vector<Factor> factors) : factors_(std::move(factors)) {
  std::sort(factors_.begin(), factors_.end());
  // Merge repeated variables and drop zero exponents.
  std::vector<Factor> merged;
  for (const auto& [v, e] : factors_) {
    if (e == 0) continue;
    if (!merged.empty() && merged.back().first == v)
      merged.back().second += e;
    else
      merged.emplace_back(v, e);
  }
  factors_ = std::move(merged);
}

int Monomial::degree() const {
  int d = 0;
  for (const auto& f : factors_) d += f.second;
  return d;
}

int Monomial::exponent_of(int variable) const {
  for (const auto& [v, e] : factors_)
    if (v == variable) return e;
  return 0;
}

Monomial Monomial::operator*(const Monomial& other) const {
  std::vector<Factor> all = factors_;
  all.insert(all.end(), other.factors_.begin(), other.factors_.end());
  return Monomial(std::move(all));
}

Interval Monomial::evaluate(const Box& box) const {
  Interval value(1.0);
  for (const auto& [v, e] : factors_) value *= pow(box[v], e);
  return value;
}

Interval Monomial::evaluate(const std::vector<double>& point) const {
  Interval value(1.0);
  for (const auto& [v, e] : factors_) value *= pow(Interval(point[v]), e);
  return value;
}

Polynomial::Polynomial(Interval constant) {
  if (!(constant.is_point() && constant.lo() == 0.0)) terms_.emplace(Monomial(), constant);
}

Polynomial Polynomial::variable(int index) {
  return term(Interval(1.0), Monomial::variable(index));
}

Polynomial Polynomial::term(Interval coefficient, Monomial monomial) {
  Polynomial p;
  p.add_term(coefficient, monomial);
  return p;
}

bool Polynomial::is_constant() const {
  return terms_.empty() || (terms_.size() == 1 && terms_.begin()->first.is_constant());
}

Interval Polynomial::constant() const {
  const auto it = terms_.find(Monomial());
  return it == terms_.end() ? Interval(0.0) : it->second;
}

int Polynomial::degree() const {
  int d = 0;
  for (const auto& [m, c] : terms_) d = std::max(d, m.degree());
  return d;
}

std::vector<int> Polynomial::variables() const {
  std::set<int> vars;
  for (const auto& [m, c] : terms_)
    for (const auto& f : m.factors()) vars.insert(f.first);
  return {vars.begin(), vars.end()};
}

void Polynomial::add_term(const Interval& coefficient, const Monomial& monomial) {
  if (coefficient.is_point() && coefficient.lo() == 0.0) return;
  auto [it, inserted] = terms_.emplace(monomial, coefficient);
  if (!inserted) {
    it->second += coefficient;
    // Exact cancellation removes the term; an interval around 0 stays (it is not known to
    // vanish).
    if (it->second.is_point() && it->second.lo() == 0.0) terms_.erase(it);
  }
}

Polynomial& Polynomial::operator+=(const Polynomial& p) {
  for (const auto& [m, c] : p.terms_) add_term(c, m);
  return *this;
}

Polynomial& Polynomial::operator-=(const Polynomial& p) {
  for (const auto& [m, c] : p.terms_) add_term(-c, m);
  return *this;
}

Polynomial Polynomial::operator-() const {
  Polynomial r;
  for (const auto& [m, c] : terms_) r.terms_.emplace(m, -c);
  return r;
}

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  Polynomial r;
  const Interval one(1.0);
  for (const auto& [ma, ca] : a.terms_)
    for (const auto& [mb, cb] : b.terms_) {
      // A factor 1 (a coefficient times a variable) keeps the other exactly: interval products
      // of tiny magnitude (below 2^-969) step outward even when exact.
      r.add_term(cb == one ? ca : ca == one ? cb : ca * cb, ma * mb);
    }
  return r;
}

Polynomial& Polynomial::operator*=(const Polynomial& p) { return *this = *this * p; }

Polynomial Polynomial::pow(int n) const {
  assert(n >= 0);
  Polynomial result(Interval(1.0)), base = *this;
  // Binary powering keeps the expansion count low for large exponents.
  while (n > 0) {
    if (n & 1) result *= base;
    n >>= 1;
    if (n > 0) base *= base;
  }
  return result;
}

Interval Polynomial::evaluate(const Box& box) const {
  Interval value(0.0);
  for (const auto& [m, c] : terms_) value += c * m.evaluate(box);
  return value;
}

Interval Polynomial::evaluate(const std::vector<double>& point) const {
  Interval value(0.0);
  for (const auto& [m, c] : terms_) value += c * m.evaluate(point);
  return value;
}

std::string Polynomial::to_string(const std::function<std::string(int)>& name) const {
  if (terms_.empty()) return "0";
  std::string out;
  for (const auto& [m, c] : terms_) {
    std::string coefficient;
    bool negative = false;
    Interval magnitude = c;
    if (c.hi() < 0) {
      negative = true;
      magnitude = -c;
    }
    const auto [lo, hi] = format_bounds(magnitude);
    if (lo == hi) {
      coefficient = lo;
    } else {
      coefficient.append("[").append(lo).append(", ").append(hi).append("]");
    }
    const char* sign = out.empty() ? (negative ? "-" : "") : (negative ? " - " : " + ");
    out.append(sign);
    std::string factors;
    for (const auto& [v, e] : m.factors()) {
      if (!factors.empty()) factors += "*";
      factors += name(v);
      if (e > 1) factors.append("^").append(std::to_string(e));
    }
    if (factors.empty())
      out += coefficient;
    else if (coefficient == "1")
      out += factors;
    else
      out.append(coefficient).append("*").append(factors);
  }
  return out;
}

Polynomial derivative(const Polynomial& p, int variable) {
  Polynomial d;
  for (const auto& [m, c] : p.terms()) {
    const int e = m.exponent_of(variable);
    if (e == 0) continue;
    std::vector<Monomial::Factor> f;
    for (const auto& [v, k] : m.factors()) f.emplace_back(v, v == variable ? k - 1 : k);
    d.add_term(c * Interval(static_cast<double>(e)), Monomial(std::move(f)));
  }
  return d;
}

Polynomial renumbered(const Polynomial& p, const std::vector<int>& new_index) {
  Polynomial q;
  for (const auto& [m, c] : p.terms()) {
    std::vector<Monomial::Factor> factors;
    for (const auto& [v, e] : m.factors())
      factors.emplace_back(new_index[static_cast<std::size_t>(v)], e);
    q.add_term(c, Monomial(std::move(factors)));
  }
  return q;
}

}  // namespace allgrasp
