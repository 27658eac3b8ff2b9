#include "allgrasp/system/PolynomialSystem.hpp"

#include <algorithm>

namespace allgrasp {

const char* to_string(Relation relation) {
  switch (relation) {
    case Relation::kEqual:
      return "=";
    case Relation::kLessEqual:
      return "<=";
    case Relation::kGreaterEqual:
      return ">=";
  }
  return "?";
}

Interval Constraint::allowed_values() const {
  switch (relation) {
    case Relation::kEqual:
      return Interval(0.0);
    case Relation::kLessEqual:
      return Interval(-std::numeric_limits<double>::infinity(), 0.0);
    case Relation::kGreaterEqual:
      return Interval(0.0, std::numeric_limits<double>::infinity());
  }
  return Interval::entire();
}

bool Constraint::may_hold(const Interval& value) const {
  return value.intersects(allowed_values());
}

int PolynomialSystem::add_variable(Variable variable) {
  variables_.push_back(std::move(variable));
  return static_cast<int>(variables_.size()) - 1;
}

std::optional<int> PolynomialSystem::find(const std::string& name) const {
  for (std::size_t i = 0; i < variables_.size(); ++i)
    if (variables_[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

std::size_t PolynomialSystem::original_count() const {
  return static_cast<std::size_t>(
      std::count_if(variables_.begin(), variables_.end(),
                    [](const Variable& v) { return v.role == VariableRole::kOriginal; }));
}

std::size_t PolynomialSystem::reported_count() const {
  return static_cast<std::size_t>(
      std::count_if(variables_.begin(), variables_.end(), [](const Variable& v) {
        return v.role == VariableRole::kOriginal || v.role == VariableRole::kDefined;
      }));
}

Box PolynomialSystem::domain() const {
  std::vector<Interval> d;
  d.reserve(variables_.size());
  for (const auto& v : variables_) d.push_back(v.domain);
  return Box(std::move(d));
}

std::vector<Interval> PolynomialSystem::evaluate(const Box& box) const {
  std::vector<Interval> values;
  values.reserve(constraints_.size());
  for (const auto& c : constraints_) values.push_back(c.polynomial.evaluate(box));
  return values;
}

std::vector<Interval> PolynomialSystem::evaluate(const std::vector<double>& point) const {
  std::vector<Interval> values;
  values.reserve(constraints_.size());
  for (const auto& c : constraints_) values.push_back(c.polynomial.evaluate(point));
  return values;
}

bool PolynomialSystem::may_be_feasible(const Box& box) const {
  for (const auto& c : constraints_)
    if (!c.may_hold(c.polynomial.evaluate(box))) return false;
  return true;
}

}  // namespace allgrasp
