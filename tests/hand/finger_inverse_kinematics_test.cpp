// The fingers' inverse kinematics as a contractor: it must never remove a configuration that
// realises the grasp (checked on planted grasps, over boxes of every size placed anywhere
// around the plant), and it must do its job: a narrow pose gives narrow joints, and a pose
// that no finger can reach gives an empty box.
#include <gtest/gtest.h>

#include <cmath>

#include "allgrasp/hand/FingerInverseKinematics.hpp"
#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/PlantedGrasp.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/solver/Propagation.hpp"
#include "allgrasp/system/NormalForm.hpp"
#include "support/box_holds.hpp"
#include "support/random.hpp"

namespace allgrasp {
namespace {

using test::holds;
using test::Rng;
using test::uniform;

struct Problem {
  PlantedGrasp planted;
  GraspFormulation formulation;
  LiftedSystem lifted;
  std::vector<double> point;  // the planted configuration, every variable
};

Problem planted_problem(Rng& rng, int fingers, const std::vector<Coupling>& couplings) {
  const HandModel hand = random_ma1_like_hand(rng);
  PlantedGrasp p = plant_grasp(hand, rng, fingers, couplings);
  GraspFormulation f = formulate_grasp(hand, p.grasp);
  LiftedSystem lifted = lift(to_normal_form(f.system));
  std::vector<double> x = configuration_point(f, hand, p.configuration);
  return {std::move(p), std::move(f), std::move(lifted), std::move(x)};
}

// The initial box with the nine pose variables narrowed to `width` around the plant, the plant
// at a random place inside (or, with `shift`, the box moved by that much along o0).
Box pose_box(const Problem& problem, Rng& rng, double width, double shift = 0) {
  Box box = problem.lifted.initial_box();
  for (int i = 0; i < 9; ++i) {
    const double at = uniform(rng, 0.0, 1.0);
    const double lo = problem.point[i] - at * width + (i >= 6 ? shift : 0.0);
    box[i] = intersect(box[i], Interval(lo, lo + width));
  }
  problem.lifted.complete(box);
  return box;
}

TEST(FingerInverseKinematics, KeepsThePlantedConfigurationInEveryBox) {
  Rng rng(4242);
  int narrowed = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int fingers = 2 + trial % 3;
    std::vector<Coupling> couplings;
    if (trial % 2 == 0) couplings = {paper_coupling("ring", 3, 4), paper_coupling("middle", 3, 4)};
    const Problem problem = planted_problem(rng, fingers, couplings);
    ASSERT_TRUE(holds(problem.lifted.initial_box(), problem.point)) << "trial " << trial;
    FingerInverseKinematics contractor(problem.planted.hand, problem.planted.grasp,
                                       problem.formulation);
    PropagationContractor propagation(problem.lifted);
    for (double width : {2.0, 0.3, 0.05, 1e-2, 1e-3, 1e-6, 1e-10}) {
      Box box = pose_box(problem, rng, width);
      const double before = box.max_width(problem.lifted.original_count);
      for (int pass = 0; pass < 3; ++pass) {
        propagation.contract(box);
        ASSERT_TRUE(holds(box, problem.point)) << "trial " << trial << " width " << width;
        contractor.contract(box);
        ASSERT_TRUE(holds(box, problem.point)) << "trial " << trial << " width " << width;
        problem.lifted.complete(box);
      }
      if (width <= 1e-6 && box.max_width(problem.lifted.original_count) < 1e-3 * before) ++narrowed;
    }
  }
  // A narrow pose leaves narrow joints (without the contractor they stay at their ranges).
  EXPECT_GE(narrowed, 60);
}

TEST(FingerInverseKinematics, NarrowPoseGivesTheJoints) {
  Rng rng(99);
  const Problem problem =
      planted_problem(rng, 4, {paper_coupling("ring", 3, 4), paper_coupling("middle", 3, 4)});
  FingerInverseKinematics contractor(problem.planted.hand, problem.planted.grasp,
                                     problem.formulation);
  Box box = pose_box(problem, rng, 1e-9);
  PropagationContractor(problem.lifted).contract(box);  // o3 = o1 x o2, as in the solver
  contractor.contract(box);
  ASSERT_TRUE(holds(box, problem.point));
  for (const FingerVariables& v : problem.formulation.fingers)
    for (int i = 0; i < 4; ++i) {
      EXPECT_LT(box[v.cosine[i]].width(), 1e-6);
      EXPECT_LT(box[v.sine[i]].width(), 1e-6);
    }
}

TEST(FingerInverseKinematics, UnreachablePoseEmptiesTheBox) {
  Rng rng(7);
  int emptied = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const Problem problem = planted_problem(rng, 4, {});
    FingerInverseKinematics contractor(problem.planted.hand, problem.planted.grasp,
                                       problem.formulation);
    // The object moved 10 cm away from the plant (lengths are in units of the reach).
    const double shift = 0.1 / problem.formulation.length_scale;
    Box box = pose_box(problem, rng, 1e-3, shift);
    contractor.contract(box);
    emptied += box.is_empty();
  }
  EXPECT_GE(emptied, 9);
}

}  // namespace
}  // namespace allgrasp
