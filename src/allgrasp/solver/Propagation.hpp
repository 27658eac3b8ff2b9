// Interval constraint propagation (forward-backward, as HC4 of Benhamou et al. 1999) over the
// lifted system: each linear row, each q = x^2 and each b = x y narrows the variables it links,
// repeated until a pass gains less than a set fraction or a pass limit.
#pragma once

#include "allgrasp/solver/Contractor.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"

namespace allgrasp {

class PropagationContractor : public Contractor {
 public:
  struct Options {
    double min_reduction = 0.01;  // stop when a pass narrows no variable by more than this
    int max_passes = 30;
  };
  explicit PropagationContractor(const LiftedSystem& system)
      : PropagationContractor(system, Options{}) {}
  PropagationContractor(const LiftedSystem& system, Options options)
      : system_(system), options_(options) {}
  void contract(Box& box) override;

 private:
  // One pass; false as soon as the box is empty.
  bool pass(Box& box) const;
  bool revise_row(const LinearRow& row, Box& box) const;

  const LiftedSystem& system_;
  Options options_;
};

}  // namespace allgrasp
