#include "allgrasp/app/SearchRuns.hpp"

#include <algorithm>

#include "allgrasp/hand/GraspSearch.hpp"
#include "allgrasp/hand/SampleConfigurations.hpp"
#include "allgrasp/io/GraspJson.hpp"
#include "allgrasp/io/PlannerJson.hpp"
#include "allgrasp/io/SolutionJson.hpp"
#include "allgrasp/solver/SolutionPath.hpp"
#include "allgrasp/system/AngleArc.hpp"
#include "allgrasp/system/NormalForm.hpp"

namespace allgrasp {

std::vector<Box> solution_boxes(const SolveResult& result) {
  std::vector<Box> boxes;
  boxes.reserve(result.solutions.size());
  for (const auto& s : result.solutions) boxes.push_back(s.box);
  return boxes;
}

SystemSearch prepare_system_search(const PolynomialSystem& system, SolverOptions options,
                                   bool all_trigonometry_lps) {
  const NormalForm form = to_normal_form(system);
  // As `solve`: no LPs on a cosine its sine fixes over the box's arc of the angle, or the
  // reverse (docs/benchmarks.md, "Trigonometric LPs left out").
  if (!all_trigonometry_lps) options.relaxation.angles = trigonometric_pairs(form.system);
  return {lift(form), std::move(options)};
}

nlohmann::json system_search_json(const SystemSearch& search, const SolveResult& result) {
  const PolynomialSystem& system = search.lifted.form.system;
  auto json = solution_json(system, result);
  add_components(
      json, analyse_solutions(system, solution_boxes(result), system.original_count(), false, 0));
  return json;
}

GraspSearch prepare_grasp_search(const HandModel& hand, const Grasp& grasp, SolverOptions options,
                                 bool sigma_given) {
  GraspFormulation formulation = formulate_grasp(hand, grasp);
  if (!sigma_given)
    options.search.sigma = default_solver_options(grasp_problem_kind(formulation)).search.sigma;
  options = grasp_search_options(hand, grasp, formulation, options);
  LiftedSystem lifted = lift(to_normal_form(formulation.system));
  return {std::move(formulation), std::move(lifted), std::move(options)};
}

nlohmann::json grasp_search_json(const HandModel& hand, const Grasp& grasp,
                                 const GraspSearch& search, const SolveResult& result,
                                 double path_spacing, const CollisionScene* collisions) {
  const GraspFormulation& f = search.formulation;
  const PolynomialSystem& form = search.lifted.form.system;
  // As `grasp`: a curve's points every box width by default, and a joint at its limit within
  // one box width.
  const SolutionAnalysis analysis = analyse_solutions(
      f.system, solution_boxes(result), form.original_count(), f.expected_dimension == 1,
      path_spacing > 0 ? path_spacing : search.options.search.sigma);
  return grasp_json(hand, grasp, f, result, solution_json(form, result), analysis,
                    search.options.search.sigma, collisions);
}

std::optional<BestConfiguration> add_planner_answers(
    nlohmann::json& json, const HandModel& hand, const Grasp& grasp,
    const GraspFormulation& formulation, const LiftedSystem& lifted, const SolverOptions& options,
    const SolveResult& result, const GraspObjective* objective, const PlannerQueries& queries) {
  std::optional<BestConfiguration> best;
  if (objective) {
    // A time limit bounds the whole run: the refinement gets what the search left of it (and
    // with none left, the best of the cover as it stands, with its bound).
    BestOptions best_options = queries.best_options;
    if (options.search.time_limit > 0)
      best_options.time_limit =
          std::max(options.search.time_limit - result.statistics.seconds, 1e-3);
    best = best_configuration(lifted, options, result, *objective, best_options);
    json["best"] = best_json(hand, grasp, formulation, *objective, queries.best, *best,
                             queries.best_options.tolerance);
  }
  if (queries.samples > 0) {
    const PolynomialSystem& form = lifted.form.system;
    std::vector<int> component_of;
    for (const auto& s : json.at("solutions")) component_of.push_back(s.at("component").get<int>());
    json["samples"] = samples_json(
        hand, grasp, formulation,
        sample_configurations(form, form.original_count(), solution_boxes(result), queries.samples),
        component_of);
  }
  return best;
}

}  // namespace allgrasp
