// A contractor removes from a box parts that hold no solution, and nothing else: every
// solution in the box before contract() is in it after. An empty box means "no solution".
#pragma once

#include "allgrasp/interval/Box.hpp"

namespace allgrasp {

class Contractor {
 public:
  virtual ~Contractor() = default;
  virtual void contract(Box& box) = 0;
};

// Relative shrink of a box, 0 (unchanged) to 1 (emptied): the largest relative width loss
// over the first `count` variables. Used to decide whether another pass is worth it.
double relative_reduction(const Box& before, const Box& after, std::size_t count);

}  // namespace allgrasp
