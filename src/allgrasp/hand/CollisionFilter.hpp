// `grasp --collision-free` (issue 29): the search discards boxes in which every configuration
// collides (classify_box), and no other.
#pragma once

#include <memory>

#include "allgrasp/hand/CollisionScene.hpp"
#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/Contractor.hpp"

namespace allgrasp {

// Empties a box proven colliding; leaves every other box as it was.
class CollidingBoxFilter : public Contractor {
 public:
  CollidingBoxFilter(std::shared_ptr<const CollisionScene> scene,
                     std::shared_ptr<const GraspFormulation> formulation);
  void contract(Box& box) override;

 private:
  std::shared_ptr<const CollisionScene> scene_;
  std::shared_ptr<const GraspFormulation> formulation_;
};

// `options` (grasp_search_options) with the filter run after its problem contractor.
SolverOptions discard_colliding_boxes(SolverOptions options, const HandModel& hand,
                                      const Grasp& grasp, const GraspFormulation& formulation);

}  // namespace allgrasp
