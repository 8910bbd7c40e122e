#include "studies/optimisation_resume.hpp"

#include <fmt/format.h>

namespace labrador::studies {

std::size_t evaluation_budget(const StudySpec& spec) {
  if (spec.kind == StudyKind::calibration) {
    // The start, then per iteration a Jacobian (2 runs a key) and a step; a Jacobian and the fit at the end.
    const std::size_t jacobian = 2 * spec.variables.size();
    return 1 + spec.calibration.max_iterations * (jacobian + 1) + jacobian + 1;
  }
  const OptimisationSettings& o = spec.optimisation;
  return o.method == Method::nsga2 ? o.population * (o.generations + 1) : o.max_evaluations;
}

std::string incomplete_search_text(std::size_t evaluations, const std::string& resume) {
  return fmt::format(
      "{} evaluations finished, the best so far in best_so_far.toml; to go on with the search "
      "(the evaluations above are not run again):\n{}\n",
      evaluations, resume);
}

}  // namespace labrador::studies
