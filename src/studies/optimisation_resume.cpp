#include "studies/optimisation_resume.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "io/input_error.hpp"

namespace labrador::studies {
namespace {

[[noreturn]] void bad_table(const std::filesystem::path& file, int line, std::string problem, std::string expected) {
  io::InputProblem p;
  p.file = file.string();
  p.line = line;
  p.column = line > 0 ? 1 : 0;
  p.problem = std::move(problem);
  p.expected = std::move(expected);
  throw io::InputError({p});
}

}  // namespace

std::size_t evaluation_budget(const StudySpec& spec) {
  if (spec.kind == StudyKind::calibration) {
    // The start, then per iteration a Jacobian (2 runs a key) and a step; a Jacobian and the fit at the end.
    const std::size_t jacobian = 2 * spec.variables.size();
    return 1 + spec.calibration.max_iterations * (jacobian + 1) + jacobian + 1;
  }
  const OptimisationSettings& o = spec.optimisation;
  return o.method == Method::nsga2 ? o.population * (o.generations + 1) : o.max_evaluations;
}

std::vector<std::vector<double>> read_number_table(const std::filesystem::path& file, const std::string& header) {
  std::ifstream in(file, std::ios::binary);
  if (!in) bad_table(file, 0, "cannot be read", "the output directory of an interrupted study (--resume)");
  std::string line;
  std::getline(in, line);
  if (line != header) bad_table(file, 1, "header '" + line + "'", "'" + header + "'");
  std::vector<std::vector<double>> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<double> row;
    std::istringstream cells(line + ",");  // a last empty cell is read too
    for (std::string cell; std::getline(cells, cell, ',');) {
      double x = std::nan("");
      const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
      if (!cell.empty() && (ec != std::errc{} || end != cell.data() + cell.size()))
        bad_table(file, number, "cell '" + cell + "'", "a number or an empty cell");
      row.push_back(x);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string incomplete_search_text(std::size_t evaluations, const std::string& resume) {
  return fmt::format(
      "{} evaluations finished, the best so far in best_so_far.toml; to go on with the search "
      "(the evaluations above are not run again):\n{}\n",
      evaluations, resume);
}

}  // namespace labrador::studies
