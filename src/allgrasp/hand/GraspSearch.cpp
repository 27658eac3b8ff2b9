#include "allgrasp/hand/GraspSearch.hpp"

#include <memory>

#include "allgrasp/hand/FingerInverseKinematics.hpp"
#include "allgrasp/system/AngleArc.hpp"

namespace allgrasp {

namespace {

// The joints as angles for the LP contractor (LinearRelaxationContractor::Options::angles):
// each joint's cosine and sine, original variables (GraspFormulation), over its limits. A
// coupled pair is listed once per joint; the contractor leaves out at most one of the two.
std::vector<AngleVariable> grasp_angles(const HandModel& hand,
                                        const GraspFormulation& formulation) {
  std::vector<AngleVariable> angles;
  for (const auto& v : formulation.fingers) {
    const FingerModel& m = hand.fingers[v.finger];
    for (int i = 0; i < m.joint_count(); ++i) {
      // A joint coupled with a ratio or offset has auxiliary variables: not an LP objective.
      if (formulation.system.variable(v.cosine[i]).role != VariableRole::kOriginal) continue;
      angles.push_back({m.name + " joint " + std::to_string(i + 1),
                        m.paper ? m.paper->limits[i] : m.joints[i].limits, v.cosine[i], v.sine[i]});
    }
  }
  return angles;
}

}  // namespace

ProblemKind grasp_problem_kind(const GraspFormulation& formulation) {
  if (formulation.expected_dimension <= 0) return ProblemKind::kIsolatedGrasp;
  return formulation.expected_dimension == 1 ? ProblemKind::kGraspCurve
                                             : ProblemKind::kGraspSurface;
}

SolverOptions grasp_search_options(const HandModel& hand, const Grasp& grasp,
                                   const GraspFormulation& formulation,
                                   const SolverOptions& given) {
  const ProblemKind kind = grasp_problem_kind(formulation);
  SolverOptions options = default_solver_options(kind, given.search.sigma);
  options.search = given.search;
  options.output = given.output;
  const auto prototype = std::make_shared<const FingerInverseKinematics>(hand, grasp, formulation);
  options.contraction.problem_contractor = [prototype]() -> std::unique_ptr<Contractor> {
    return std::make_unique<FingerInverseKinematics>(*prototype);
  };
  // The object pose first: o1, o2 and o0 are the formulation's first nine variables, and the
  // joints follow from them, so the pose's width is what the contractor needs reduced
  // (docs/benchmarks.md, "Pose first").
  options.splitting.first_variables = 9;
  // Curves and surfaces: no LPs on a joint's cosine where its sine fixes the angle over the
  // box's arc (or on the sine where the cosine does); propagation bounds it from the other.
  // Not for isolated grasps, where the LPs' strength counts.
  if (kind != ProblemKind::kIsolatedGrasp)
    options.relaxation.angles = grasp_angles(hand, formulation);
  return options;
}

}  // namespace allgrasp
