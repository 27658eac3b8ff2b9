// The solver settings grasps run with (grasp_search_options): which LPs a curve or surface
// search leaves to propagation.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "allgrasp/hand/GraspFormulation.hpp"
#include "allgrasp/hand/GraspSearch.hpp"
#include "allgrasp/hand/PlantedGrasp.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"
#include "allgrasp/solver/Propagation.hpp"
#include "allgrasp/system/AngleArc.hpp"
#include "allgrasp/system/NormalForm.hpp"
#include "support/random.hpp"

namespace allgrasp {
namespace {

using test::Rng;

// A four-finger grasp of a random MA-I-like hand without couplings (a surface), the joint
// ranges the MA-I hand's ([-15, 15], [-90, 0], [0, 90], [0, 90] degrees; the thumb's second
// [90, 270]), except the first finger's second joint: `lo` to `hi` degrees.
struct Surface {
  HandModel hand;
  Grasp grasp;
  GraspFormulation formulation;
};
Interval degrees(double lo, double hi) { return Interval(lo, hi) * (Interval(M_PI) / 180.0); }
Surface surface_with_range(double lo, double hi) {
  Rng rng(7);
  Surface s;
  s.hand = random_ma1_like_hand(rng);
  for (std::size_t j = 0; j < s.hand.fingers.size(); ++j) {
    PaperFinger paper = *s.hand.fingers[j].paper;
    paper.limits = {degrees(-15, 15), j == 3 ? degrees(90, 270) : degrees(-90, 0), degrees(0, 90),
                    degrees(0, 90)};
    if (j == 0) paper.limits[1] = degrees(lo, hi);
    s.hand.fingers[j] = paper_finger_model(s.hand.fingers[j].name, paper);
  }
  const PlantedGrasp p = plant_grasp(s.hand, rng, 4, {});
  s.grasp = p.grasp;
  s.formulation = formulate_grasp(s.hand, s.grasp);
  return s;
}

TEST(GraspSearchOptions, SurfacesListEveryJointForTheLpsToLeaveOut) {
  const Surface s = surface_with_range(-90, 0);
  ASSERT_EQ(s.formulation.expected_dimension, 2);
  const SolverOptions o = grasp_search_options(s.hand, s.grasp, s.formulation, {});
  EXPECT_TRUE(o.relaxation.objectives.empty());
  ASSERT_EQ(o.relaxation.angles.size(), 16u);
  std::size_t k = 0;
  for (const auto& v : s.formulation.fingers)
    for (int i = 0; i < 4; ++i, ++k) {
      const AngleVariable& a = o.relaxation.angles[k];
      EXPECT_EQ(a.cosine, v.cosine[i]);
      EXPECT_EQ(a.sine, v.sine[i]);
      EXPECT_EQ(a.domain.lo(), s.hand.fingers[v.finger].joints[i].limits.lo());
      EXPECT_EQ(a.domain.hi(), s.hand.fingers[v.finger].joints[i].limits.hi());
      // Joint variables only, never the pose (the formulation's first nine).
      EXPECT_GE(a.cosine, 9);
      EXPECT_GE(a.sine, 9);
    }
}

TEST(GraspSearchOptions, TheLpsLeaveOutTheCosineOrSineTheJointsRangeAllows) {
  // At the start each box is the joints' whole range. [-90, 0] and [-15, 15]: the sine is
  // monotone, the cosine's LPs go; [-120, 60]: neither; [60, 120] and [-92, 0]: the cosine.
  for (auto [lo, hi, cosine_lp, sine_lp] :
       {std::tuple{-90.0, 0.0, false, true}, std::tuple{-120.0, 60.0, true, true},
        std::tuple{60.0, 120.0, true, false}, std::tuple{-92.0, 0.0, true, false}}) {
    const Surface s = surface_with_range(lo, hi);
    const SolverOptions o = grasp_search_options(s.hand, s.grasp, s.formulation, {});
    const FingerVariables& v = s.formulation.fingers[0];
    ASSERT_EQ(v.finger, 0) << "the grasp's first contact is no longer the hand's first finger";
    std::vector<char> objectives(s.formulation.system.original_count(), 1);
    for (const auto& a : o.relaxation.angles)
      leave_out_redundant_trigonometry(objectives, a.cosine, a.sine, a.domain);
    EXPECT_EQ(bool(objectives[v.cosine[1]]), cosine_lp) << lo << " " << hi;
    EXPECT_EQ(bool(objectives[v.sine[1]]), sine_lp) << lo << " " << hi;
    EXPECT_FALSE(objectives[v.cosine[0]]);  // [-15, 15]
    EXPECT_TRUE(objectives[v.sine[0]]);
  }
}

TEST(GraspSearchOptions, PropagationBoundsALeftOutCosineFromItsSine) {
  // What leaving the cosine's LPs out relies on: over a range where the sine fixes the angle,
  // narrowing the sine narrows the cosine by propagation (c^2 + s^2 = 1 and its sign) to the
  // cosines of the sine's angles.
  const Surface s = surface_with_range(-90, 0);
  const LiftedSystem lifted = lift(to_normal_form(s.formulation.system));
  const FingerVariables& v = s.formulation.fingers[0];
  Box box = lifted.initial_box();
  box[v.sine[1]] = intersect(box[v.sine[1]], Interval(-0.6, -0.5));
  PropagationContractor(lifted).contract(box);
  ASSERT_FALSE(box.is_empty());
  // cos(asin(-0.6)) = 0.8, cos(asin(-0.5)) = 0.866...
  EXPECT_NEAR(box[v.cosine[1]].lo(), 0.8, 1e-6);
  EXPECT_NEAR(box[v.cosine[1]].hi(), std::sqrt(0.75), 1e-6);
}

TEST(GraspSearchOptions, IsolatedGraspsKeepEveryLp) {
  Rng rng(3);
  const HandModel hand = random_ma1_like_hand(rng);
  const PlantedGrasp p = plant_grasp(
      hand, rng, 4,
      {paper_coupling(hand.fingers[0].name, 3, 4), paper_coupling(hand.fingers[1].name, 3, 4)});
  const GraspFormulation f = formulate_grasp(hand, p.grasp);
  ASSERT_EQ(f.expected_dimension, 0);
  const SolverOptions o = grasp_search_options(hand, p.grasp, f, {});
  EXPECT_TRUE(o.relaxation.objectives.empty());
  EXPECT_TRUE(o.relaxation.angles.empty());
  EXPECT_EQ(o.relaxation.narrow_enough, 0);
}

TEST(GraspSearchOptions, OnlyCurvesLeaveOutTheLpsOfNarrowVariables) {
  // A tenth of sigma on curves (one coupling of four fingers); surfaces keep every LP.
  Rng rng(3);
  const HandModel hand = random_ma1_like_hand(rng);
  const PlantedGrasp p = plant_grasp(hand, rng, 4, {paper_coupling(hand.fingers[0].name, 3, 4)});
  const GraspFormulation f = formulate_grasp(hand, p.grasp);
  ASSERT_EQ(f.expected_dimension, 1);
  SolverOptions given;
  given.search.sigma = 0.04;
  EXPECT_DOUBLE_EQ(grasp_search_options(hand, p.grasp, f, given).relaxation.narrow_enough, 0.004);
  const Surface surface = surface_with_range(-90, 0);
  EXPECT_EQ(grasp_search_options(surface.hand, surface.grasp, surface.formulation, given)
                .relaxation.narrow_enough,
            0);
}

TEST(GraspSearchOptions, KeepTheCallersSearchAndOutputAndTakeTheKindsSettings) {
  // What `allgrasp grasp` relies on: its command line fills the search group; every setting
  // of the other groups is the grasp kind's (default_solver_options), whatever was given.
  Rng rng(3);
  const HandModel hand = random_ma1_like_hand(rng);
  const PlantedGrasp p = plant_grasp(hand, rng, 4, {paper_coupling(hand.fingers[0].name, 3, 4)});
  const GraspFormulation f = formulate_grasp(hand, p.grasp);
  ASSERT_EQ(grasp_problem_kind(f), ProblemKind::kGraspCurve);
  SolverOptions given;
  given.search.sigma = 0.03;
  given.search.threads = 3;
  given.search.max_boxes = 7;
  given.search.time_limit = 9;
  given.search.max_open_boxes = 11;
  given.output.checkpoint_interval = 13;
  given.relaxation.square_tangents = 9;
  given.contraction.min_reduction = 0.5;
  const SolverOptions o = grasp_search_options(hand, p.grasp, f, given);
  const SolverOptions kind = default_solver_options(ProblemKind::kGraspCurve, 0.03);
  EXPECT_EQ(o.search.sigma, 0.03);
  EXPECT_EQ(o.search.threads, 3);
  EXPECT_EQ(o.search.max_boxes, 7);
  EXPECT_EQ(o.search.time_limit, 9);
  EXPECT_EQ(o.search.max_open_boxes, 11);
  EXPECT_EQ(o.output.checkpoint_interval, 13);
  EXPECT_EQ(o.relaxation.square_tangents, kind.relaxation.square_tangents);
  EXPECT_NE(o.relaxation.square_tangents, 9);
  EXPECT_EQ(o.contraction.min_reduction, kind.contraction.min_reduction);
  EXPECT_EQ(o.relaxation.narrow_enough, kind.relaxation.narrow_enough);
  EXPECT_EQ(o.splitting.first_fraction, kind.splitting.first_fraction);
  EXPECT_EQ(o.splitting.first_variables, 9u);  // the object pose
  EXPECT_TRUE(o.contraction.problem_contractor);
}

}  // namespace
}  // namespace allgrasp
