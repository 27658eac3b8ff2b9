#include "allgrasp/solver/LiftedSystem.hpp"

#include <map>

namespace allgrasp {

LiftedSystem lift(const NormalForm& form) {
  LiftedSystem lifted;
  lifted.form = form;
  const PolynomialSystem& system = form.system;
  lifted.original_count = system.original_count();
  lifted.form_count = system.size();
  for (const auto& v : system.variables()) lifted.names.push_back(v.name);
  int next = static_cast<int>(system.size());
  std::map<int, int> square_of;
  std::map<std::pair<int, int>, int> product_of;
  auto square = [&](int x) {
    auto [it, inserted] = square_of.try_emplace(x, next);
    if (inserted) {
      lifted.squares.push_back({next, x});
      lifted.names.push_back(system.name_of(x) + "^2");
      ++next;
    }
    return it->second;
  };
  auto product = [&](int x, int y) {
    auto [it, inserted] = product_of.try_emplace({x, y}, next);
    if (inserted) {
      lifted.products.push_back({next, x, y});
      lifted.names.push_back(system.name_of(x) + "*" + system.name_of(y));
      ++next;
    }
    return it->second;
  };
  for (std::size_t ci = 0; ci < system.constraints().size(); ++ci) {
    const Constraint& c = system.constraints()[ci];
    LinearRow row;
    row.allowed = c.allowed_values();
    row.source = static_cast<int>(ci);
    std::map<int, Interval> coefficients;
    for (const auto& [m, coefficient] : c.polynomial.terms()) {
      const auto& f = m.factors();
      if (f.empty()) {
        row.constant += coefficient;
      } else if (f.size() == 1 && f[0].second == 1) {
        coefficients[f[0].first] += coefficient;
      } else if (f.size() == 1 && f[0].second == 2) {
        coefficients[square(f[0].first)] += coefficient;
      } else {
        coefficients[product(f[0].first, f[1].first)] += coefficient;
      }
    }
    row.terms.assign(coefficients.begin(), coefficients.end());
    lifted.rows.push_back(std::move(row));
  }
  lifted.size = static_cast<std::size_t>(next);
  return lifted;
}

Box LiftedSystem::initial_box() const {
  Box box(size);
  const Box domain = form.system.domain();
  for (std::size_t i = 0; i < form_count; ++i) box[i] = domain[i];
  complete(box);
  return box;
}

void LiftedSystem::complete(Box& box) const {
  for (const auto& s : squares) box[s.square] = intersect(box[s.square], sqr(box[s.base]));
  for (const auto& p : products)
    box[p.product] = intersect(box[p.product], box[p.left] * box[p.right]);
}

}  // namespace allgrasp
