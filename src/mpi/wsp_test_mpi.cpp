#include "mpi/wsp_test_mpi.hpp"

#include <numeric>
#include <optional>
#include <span>

#include "mpi/run_queue.hpp"

namespace labrador::mpi {

std::vector<studies::WspTestOutcome> run_wsp_test(const studies::WspTestPlan& plan,
                                                  const studies::WspTestLoader& load) {
  for (std::size_t i = 0; i < plan.case_of.size(); ++i) load(studies::wsp_test_run_edits(plan, i));
  std::vector<studies::WspTestOutcome> outcomes(plan.case_of.size());
  std::vector<unsigned long long> todo(outcomes.size());
  std::iota(todo.begin(), todo.end(), 0ULL);
  hand_out_runs(
      todo, [&](std::size_t i, std::span<const double> run) { outcomes[i] = studies::unpack_outcome(run); },
      [] { return true; });
  return outcomes;
}

void serve_wsp_test(const studies::WspTestPlan& plan, const studies::WspTestLoader& load) {
  serve_runs([&](std::size_t i) -> std::optional<std::vector<double>> {
    return studies::pack_outcome(studies::run_wsp_test_one(plan, load, i));
  });
}

}  // namespace labrador::mpi
