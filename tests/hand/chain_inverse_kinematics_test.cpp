// A general finger's inverse kinematics as a contractor (ChainInverseKinematics, through
// FingerInverseKinematics): it must never remove a configuration that realises the grasp
// (planted grasps on random chains of every structure the real hands have, over boxes of every
// size placed anywhere around the plant), and it must do its job: a narrow pose narrows the
// joints of a chain whose last two runs follow two turns (the Allegro thumb, every LEAP
// finger), and a pose no finger reaches empties the box.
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

Problem planted_problem(const HandModel& hand, Rng& rng, int fingers) {
  PlantedGrasp p = plant_grasp(hand, rng, fingers, {});
  GraspFormulation f = formulate_grasp(hand, p.grasp);
  LiftedSystem lifted = lift(to_normal_form(f.system));
  std::vector<double> x = configuration_point(f, hand, p.configuration);
  return {std::move(p), std::move(f), std::move(lifted), std::move(x)};
}

// The initial box with the pose narrowed to `width` around the plant (at a random place inside,
// or moved by `shift` along o0), and with `joint_width` > 0 every joint cosine and sine too.
Box planted_box(const Problem& problem, Rng& rng, double width, double joint_width = 0,
                double shift = 0) {
  Box box = problem.lifted.initial_box();
  auto around = [&](int i, double w, double by) {
    const double lo = problem.point[i] - uniform(rng, 0.0, 1.0) * w + by;
    box[i] = intersect(box[i], Interval(lo, lo + w));
  };
  for (int i = 0; i < 9; ++i) around(i, width, i >= 6 ? shift : 0.0);
  if (joint_width > 0)
    for (const auto& v : problem.formulation.fingers)
      for (std::size_t k = 0; k < v.cosine.size(); ++k) {
        around(v.cosine[k], joint_width, 0);
        around(v.sine[k], joint_width, 0);
      }
  problem.lifted.complete(box);
  return box;
}

TEST(ChainInverseKinematics, KeepsThePlantedConfigurationInEveryBox) {
  Rng rng(2026);
  int contracted = 0, boxes = 0;
  for (int trial = 0; trial < 36; ++trial) {
    const HandModel hand = random_general_hand(rng, 4, trial % 6);
    const Problem problem = planted_problem(hand, rng, 2 + trial % 3);
    ASSERT_TRUE(holds(problem.lifted.initial_box(), problem.point)) << "trial " << trial;
    FingerInverseKinematics contractor(hand, problem.planted.grasp, problem.formulation);
    PropagationContractor propagation(problem.lifted);
    for (double width : {2.0, 0.3, 0.05, 1e-2, 1e-3, 1e-6, 1e-10})
      for (double joint_width : {0.0, 0.5, 1e-3}) {
        Box box = planted_box(problem, rng, width, joint_width);
        const Box start = box;
        for (int pass = 0; pass < 3; ++pass) {
          contractor.contract(box);
          ASSERT_TRUE(holds(box, problem.point))
              << "trial " << trial << " width " << width << " joints " << joint_width;
          propagation.contract(box);
          ASSERT_TRUE(holds(box, problem.point))
              << "trial " << trial << " width " << width << " joints " << joint_width;
        }
        ++boxes;
        if (!(box == start)) ++contracted;
      }
  }
  // The test must exercise the contractor: it narrows most boxes.
  EXPECT_GT(contracted, boxes / 2);
}

// Chains whose last run follows two single turns ({1, 1, 2}: the Allegro thumb, the LEAP
// fingers): over a pose known to 1e-9 the contractor alone (no propagation, no LP) narrows
// every joint to a few small pieces of its range.
TEST(ChainInverseKinematics, NarrowPoseNarrowsTheJointsOfTwoTurnsAndAPlanarPair) {
  Rng rng(77);
  double total = 0, before = 0;
  int joints = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const HandModel hand = random_general_hand(rng, 2, 0);  // {1, 1, 2} and {1, 3}
    const Problem problem = planted_problem(hand, rng, 1);
    FingerInverseKinematics contractor(hand, problem.planted.grasp, problem.formulation);
    PropagationContractor propagation(problem.lifted);
    Box box = planted_box(problem, rng, 1e-9);
    propagation.contract(box);  // o3 = o1 x o2, which places the contact
    Box placed = box;
    for (int pass = 0; pass < 4; ++pass) contractor.contract(box);
    ASSERT_TRUE(holds(box, problem.point)) << "trial " << trial;
    const FingerVariables& v = problem.formulation.fingers[0];
    for (std::size_t k = 0; k < v.cosine.size(); ++k) {
      const double width = std::max(box[v.cosine[k]].width(), box[v.sine[k]].width());
      total += width;
      before += std::max(placed[v.cosine[k]].width(), placed[v.sine[k]].width());
      ++joints;
    }
  }
  // Cosines and sines start 2 wide, and propagation leaves them about as wide.
  std::printf("average joint cosine or sine width %.3g after propagation, %.3g after\n",
              before / joints, total / joints);
  EXPECT_LT(total, 0.3 * before);
}

TEST(ChainInverseKinematics, UnreachablePoseEmptiesTheBox) {
  Rng rng(91);
  int emptied = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const HandModel hand = random_general_hand(rng, 3, trial % 6);
    const Problem problem = planted_problem(hand, rng, 3);
    FingerInverseKinematics contractor(hand, problem.planted.grasp, problem.formulation);
    // The object a metre away along o0: no finger reaches it.
    Box box = planted_box(problem, rng, 1e-3, 0, 1.0);
    contractor.contract(box);
    if (box.is_empty()) ++emptied;
  }
  EXPECT_EQ(emptied, 12);
}

}  // namespace
}  // namespace allgrasp
