#include "allgrasp/system/NormalForm.hpp"

#include <map>
#include <string>

#include "allgrasp/system/DomainBounds.hpp"
#include "allgrasp/system/InputError.hpp"

namespace allgrasp {

namespace {

class Reducer {
 public:
  Reducer(PolynomialSystem& system, std::vector<AuxiliaryDefinition>& auxiliaries,
          std::size_t max_auxiliaries)
      : system_(system),
        auxiliaries_(auxiliaries),
        max_(max_auxiliaries),
        domain_(system.domain()) {}

  // A monomial of degree <= 2 over system variables equal to `m` on solutions.
  Monomial reduce(const Monomial& m) {
    if (m.degree() <= 2) return m;
    auto [left, right] = split(m);
    return Monomial(std::vector<Monomial::Factor>{as_factor(left), as_factor(right)});
  }

 private:
  // Interleaves the factors (x, x, x, y -> {x, x}, {x, y}) so that repeated halves such as
  // x^4 = (x^2)^2 and x^2 y^2 = (x y)^2 share one auxiliary variable.
  // Counted per factor, not per unit of degree: a fuzzed term of degree thousands made the
  // flattened interleaving the normal form's main cost.
  static std::pair<Monomial, Monomial> split(const Monomial& m) {
    std::vector<Monomial::Factor> a, b;
    int position = 0;  // of the factor's first unit in the flattened sequence
    for (const auto& [v, e] : m.factors()) {
      const int to_a = (e + (position % 2 == 0 ? 1 : 0)) / 2;  // even positions among e
      if (to_a > 0) a.emplace_back(v, to_a);
      if (e - to_a > 0) b.emplace_back(v, e - to_a);
      position += e;
    }
    return {Monomial(a), Monomial(b)};
  }

  // A single variable standing for m (m itself when it is one variable).
  Monomial::Factor as_factor(const Monomial& m) {
    if (m.degree() == 1) return m.factors().front();
    return {auxiliary_for(m), 1};
  }

  int auxiliary_for(const Monomial& m) {
    if (auto it = cache_.find(m); it != cache_.end()) return it->second;
    if (auxiliaries_.size() >= max_)
      throw InputError("", "the normal form needs more than " + std::to_string(max_) +
                               " auxiliary variables for terms of high degree");
    const Monomial reduced = reduce(m);
    std::string name = "_aux" + std::to_string(auxiliaries_.size());
    const Interval range = reduced.evaluate(domain_);
    const int index = system_.add_variable({name, range, VariableRole::kAuxiliary});
    domain_.push_back(range);
    // aux - reduced = 0
    Polynomial definition = Polynomial::variable(index);
    definition.add_term(Interval(-1.0), reduced);
    system_.add_constraint({std::move(definition), Relation::kEqual, 0});
    auxiliaries_.push_back({index, m});
    cache_.emplace(m, index);
    return index;
  }

  PolynomialSystem& system_;
  std::vector<AuxiliaryDefinition>& auxiliaries_;
  std::size_t max_;
  std::map<Monomial, int> cache_;
  // The system's domain kept up to date here: rebuilding it for each auxiliary made the normal
  // form quadratic in their number (fuzz/regressions/minibex/minibex-timeout-normal-form).
  Box domain_;
};

}  // namespace

NormalForm to_normal_form(const PolynomialSystem& system, const NormalFormOptions& options) {
  NormalForm form;
  // Variables and angles carry over (a variable given no domain with the bounds its
  // constraints imply, before the auxiliary domains are computed from them); constraints are
  // rewritten.
  const std::vector<Interval> domains = domains_bounded_by_constraints(system);
  for (std::size_t i = 0; i < system.size(); ++i) {
    Variable v = system.variable(static_cast<int>(i));
    v.domain = domains[i];
    form.system.add_variable(v);
  }
  for (const auto& a : system.angles()) form.system.add_angle(a);
  Reducer reducer(form.system, form.auxiliaries, options.max_auxiliaries);
  for (const auto& c : system.constraints()) {
    Polynomial p;
    for (const auto& [m, coefficient] : c.polynomial.terms())
      p.add_term(coefficient, reducer.reduce(m));
    form.system.add_constraint({std::move(p), c.relation, c.line});
  }
  return form;
}

std::vector<double> NormalForm::lift(const std::vector<double>& original_point) const {
  std::vector<double> point = original_point;
  point.resize(system.size(), 0.0);
  for (const auto& a : auxiliaries) point[a.variable] = a.monomial.evaluate(point).mid();
  return point;
}

Box NormalForm::lift(const Box& original_box) const {
  std::vector<Interval> intervals(original_box.begin(), original_box.end());
  intervals.resize(system.size(), Interval::entire());
  Box box(std::move(intervals));
  for (const auto& a : auxiliaries)
    box[a.variable] = intersect(system.variable(a.variable).domain, a.monomial.evaluate(box));
  return box;
}

}  // namespace allgrasp
