// What a planner asks of a grasp's set of configurations (issue 26): the one nearest given
// joint values, the one farthest from the joint limits, the one that puts the object nearest a
// given point or pose. Each objective is minimised (the limit margin as its negative) and has two
// evaluations: at a point of the formulation's variables, and over a box of them in outward
// rounded interval arithmetic, which bounds it below over every configuration in the box (what
// BestConfiguration's branch-and-bound prunes with).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <functional>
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
    // |object origin - point|, or with a target orientation R0 the pose distance
    // sqrt(|origin - point|^2 + (2 radius sin(angle / 2))^2), angle that of R0^T R: the second
    // term is how far a point at `radius` from the origin moves by the rotation (squared, it is
    // radius^2 (3 - trace(R0^T R)), linear in the frame). In the grasp file's length unit.
    kObject,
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
  // The pose distance to (rotation, point): rotation orthonormal (palm frame), point and radius
  // in metres.
  static GraspObjective object_pose(const GraspFormulation& formulation,
                                    const Eigen::Matrix3d& rotation, const Eigen::Vector3d& point,
                                    double radius, double length_unit);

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

  // The function g that linear_minorant bounds: the minimised objective itself, or for
  // `object` its square (a polynomial). A lower bound of the minimised objective from one of g.
  double from_squared(double lower) const;

  // A linear function of the variables at most g at every configuration in the box (tangent
  // to it near the box's middle, its constant a rigorous lower bound of the remainder): its
  // least value over the box's linear relaxation bounds g below over the box's configurations
  // with a slack of the order of the box's width squared. None for `limits`, or where no joint
  // angle of the box lies in its limits.
  struct LinearMinorant {
    std::vector<std::pair<int, double>> terms;
    double constant = 0;
  };
  std::optional<LinearMinorant> linear_minorant(const Box& box) const;

 private:
  struct Joint {
    int cosine = -1, sine = -1;
    Interval limits;
    Target target;
  };
  Kind kind_ = Kind::kNearest;
  std::vector<Joint> joints_;
  // The object: origin's squared distance in the reported unit, and the rotation's term.
  Interval object_squared(const std::function<Interval(int)>& variable) const;

  std::array<int, 3> origin_{};
  std::array<std::array<int, 3>, 3> frame_{};        // o1, o2, o3
  double origin_scale_ = 1;                          // system origin variables to reported length
  Eigen::Vector3d point_ = Eigen::Vector3d::Zero();  // reported length unit
  bool oriented_ = false;                            // a target orientation is given
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  double radius_ = 0;  // reported length unit
};

}  // namespace allgrasp
