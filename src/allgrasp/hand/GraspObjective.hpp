// What a planner asks of a grasp's set of configurations (issue 26): the one nearest given
// joint values, the one farthest from the joint limits, the one that puts the object nearest a
// given point. Each objective is minimised (the limit margin as its negative) and has two
// evaluations: at a point of the formulation's variables, and over a box of them in outward
// rounded interval arithmetic, which bounds it below over every configuration in the box (what
// BestConfiguration's branch-and-bound prunes with).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/interval/Box.hpp"

namespace allgrasp {

class GraspObjective {
 public:
  enum class Kind {
    kNearest,  // sum over the named joints of weight * (theta - target)^2, radians
    kLimits,   // maximise min over joints of min(theta - lo, hi - theta) / (hi - lo)
    kObject,   // |object origin - point|, in the grasp file's length unit
  };
  struct Target {
    double angle = 0;   // radians
    double weight = 1;  // >= 0
  };

  // targets: by joint name (HandModel joint names, e.g. `ring_phi2`); every name must be a joint
  // of one of the grasp's fingers (std::invalid_argument naming it otherwise).
  static GraspObjective nearest(const HandModel& hand, const GraspFormulation& formulation,
                                const std::map<std::string, Target>& targets);
  static GraspObjective limits(const HandModel& hand, const GraspFormulation& formulation);
  // point: in the palm frame, metres; length_unit: metres per reported unit.
  static GraspObjective object(const GraspFormulation& formulation, const Eigen::Vector3d& point,
                               double length_unit);

  Kind kind() const { return kind_; }
  bool maximised() const { return kind_ == Kind::kLimits; }
  // The objective as the user sees it from the minimised one (the margin is maximised).
  double reported(double minimised) const { return maximised() ? -minimised : minimised; }

  // The minimised objective at a point of the formulation's variables, its joints moved into
  // their limits by whole turns; none where a joint lies outside its limits by more than 1e-6.
  std::optional<double> at(const std::vector<double>& point) const;
  // A lower bound of the minimised objective over every point of the box whose joints lie in
  // their limits (+infinity when no joint angle of the box does).
  double lower_bound(const Box& box) const;
  // Its gradient at a point (for a local descent; zero where it has none).
  std::vector<double> gradient(const std::vector<double>& point) const;

 private:
  struct Joint {
    int cosine = -1, sine = -1;
    Interval limits;
    Target target;
  };
  Kind kind_ = Kind::kNearest;
  std::vector<Joint> joints_;
  std::array<int, 3> origin_{};
  double origin_scale_ = 1;                          // system origin variables to reported length
  Eigen::Vector3d point_ = Eigen::Vector3d::Zero();  // reported length unit
};

}  // namespace allgrasp
