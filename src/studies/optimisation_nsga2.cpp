#include "studies/optimisation_nsga2.hpp"

#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

namespace labrador::studies {
namespace {

using pagmo::vector_double;

struct StudyProblem {
  const Evaluate* evaluate = nullptr;
  std::size_t dimension = 0;
  std::size_t objectives = 0;

  [[nodiscard]] vector_double fitness(const vector_double& u) const { return (*evaluate)({u}).front(); }
  [[nodiscard]] std::pair<vector_double, vector_double> get_bounds() const {
    return {vector_double(dimension, 0.0), vector_double(dimension, 1.0)};
  }
  [[nodiscard]] vector_double::size_type get_nobj() const { return objectives; }
};

// pagmo's batch fitness evaluator: the decision vectors laid end to end.
struct StudyBatch {
  const Evaluate* evaluate = nullptr;

  vector_double operator()(const pagmo::problem& p, const vector_double& dvs) const {
    const std::size_t n = p.get_nx();
    std::vector<std::vector<double>> points;
    for (std::size_t i = 0; i < dvs.size(); i += n)
      points.emplace_back(dvs.begin() + static_cast<std::ptrdiff_t>(i),
                          dvs.begin() + static_cast<std::ptrdiff_t>(i + n));
    vector_double out;
    for (const std::vector<double>& f : (*evaluate)(points)) out.insert(out.end(), f.begin(), f.end());
    return out;
  }
};

}  // namespace

void nsga2_search(const OptimisationSettings& settings, std::size_t dimension, std::uint64_t seed,
                  const Evaluate& evaluate) {
  const pagmo::problem problem{StudyProblem{&evaluate, dimension, settings.objectives.size()}};
  const pagmo::bfe batch{StudyBatch{&evaluate}};
  const auto seed32 = static_cast<unsigned>(seed);
  pagmo::nsga2 algorithm(static_cast<unsigned>(settings.generations), 0.95, 10.0, 1.0 / static_cast<double>(dimension),
                         50.0, seed32);
  algorithm.set_bfe(batch);
  pagmo::population population(problem, batch, settings.population, seed32);
  algorithm.evolve(population);
}

}  // namespace labrador::studies
