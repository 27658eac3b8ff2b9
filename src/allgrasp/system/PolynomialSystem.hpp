// A system of polynomial equations and inequalities over boxed variables.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "allgrasp/interval/Box.hpp"
#include "allgrasp/system/Polynomial.hpp"

namespace allgrasp {

enum class VariableRole {
  kOriginal,   // a variable of the problem: solution boxes are judged on these
  kAuxiliary,  // introduced by a transformation and defined by an equation
  // A variable of the problem that one of its equations defines from the others
  // (with_defined_variables): reported with the solutions, but solution boxes are judged,
  // split and bounded by LP on the original variables only.
  kDefined,
};

struct Variable {
  std::string name;
  Interval domain = Interval::entire();
  VariableRole role = VariableRole::kOriginal;
};

enum class Relation { kEqual, kLessEqual, kGreaterEqual };
const char* to_string(Relation relation);

// polynomial (relation) 0
struct Constraint {
  Polynomial polynomial;
  Relation relation = Relation::kEqual;
  int line = 0;  // where it came from in a file (0: made by the program)

  // Is `value` (an enclosure of the polynomial) compatible with the relation?
  bool may_hold(const Interval& value) const;
  // The interval the polynomial must lie in: [0,0], (-oo,0] or [0,+oo).
  Interval allowed_values() const;
};

// An angle t of the source text replaced by c = cos t, s = sin t (design.md section 2).
struct AngleVariable {
  std::string name;  // t
  Interval domain;   // t's domain in the source
  int cosine = -1;   // index of c
  int sine = -1;     // index of s
};

class PolynomialSystem {
 public:
  int add_variable(Variable variable);
  void add_constraint(Constraint constraint) { constraints_.push_back(std::move(constraint)); }
  void add_angle(AngleVariable angle) { angles_.push_back(std::move(angle)); }

  const std::vector<Variable>& variables() const { return variables_; }
  std::vector<Variable>& variables() { return variables_; }
  const Variable& variable(int i) const { return variables_[i]; }
  const std::vector<Constraint>& constraints() const { return constraints_; }
  std::vector<Constraint>& constraints() { return constraints_; }
  const std::vector<AngleVariable>& angles() const { return angles_; }

  std::size_t size() const { return variables_.size(); }
  std::optional<int> find(const std::string& name) const;
  // Number of variables with role kOriginal; they come first.
  std::size_t original_count() const;
  // Number of variables reported with a solution: the original ones, then those with role
  // kDefined, which follow them.
  std::size_t reported_count() const;
  // The domains as a box.
  Box domain() const;
  // Enclosure of each constraint's polynomial over the box.
  std::vector<Interval> evaluate(const Box& box) const;
  std::vector<Interval> evaluate(const std::vector<double>& point) const;
  // Every constraint may hold over the box (no proof of infeasibility by evaluation).
  bool may_be_feasible(const Box& box) const;
  std::string name_of(int i) const { return variables_[i].name; }

 private:
  std::vector<Variable> variables_;
  std::vector<Constraint> constraints_;
  std::vector<AngleVariable> angles_;
};

}  // namespace allgrasp
