#include "allgrasp/hand/CollisionFilter.hpp"

#include <utility>

#include "allgrasp/hand/BoxCollision.hpp"

namespace allgrasp {

CollidingBoxFilter::CollidingBoxFilter(std::shared_ptr<const CollisionScene> scene,
                                       std::shared_ptr<const GraspFormulation> formulation)
    : scene_(std::move(scene)), formulation_(std::move(formulation)) {}

void CollidingBoxFilter::contract(Box& box) {
  if (!box.is_empty() && classify_box(*scene_, *formulation_, box) == CollisionClass::kColliding)
    box.set_empty();
}

namespace {

// The problem's contractor, then the filter.
class Sequence : public Contractor {
 public:
  Sequence(std::unique_ptr<Contractor> first, std::unique_ptr<Contractor> second)
      : first_(std::move(first)), second_(std::move(second)) {}
  void contract(Box& box) override {
    if (first_) first_->contract(box);
    if (!box.is_empty()) second_->contract(box);
  }

 private:
  std::unique_ptr<Contractor> first_, second_;
};

}  // namespace

SolverOptions discard_colliding_boxes(SolverOptions options, const HandModel& hand,
                                      const Grasp& grasp, const GraspFormulation& formulation) {
  auto scene = std::make_shared<const CollisionScene>(hand, grasp);
  auto shared_formulation = std::make_shared<const GraspFormulation>(formulation);
  auto problem = options.contraction.problem_contractor;
  options.contraction.problem_contractor = [problem, scene,
                                            shared_formulation]() -> std::unique_ptr<Contractor> {
    return std::make_unique<Sequence>(
        problem ? problem() : nullptr,
        std::make_unique<CollidingBoxFilter>(scene, shared_formulation));
  };
  return options;
}

}  // namespace allgrasp
