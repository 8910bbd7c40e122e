#include "studies/runs_hdf5.hpp"

#include "io/hdf5_writer.hpp"
#include "studies/summary_measures.hpp"

namespace labrador::studies {
namespace {

// Rows per block: the table is read back from runs.csv a block at a time,
// so the file is written without the whole table in memory.
constexpr std::size_t block_rows = 1024;

}  // namespace

void write_runs_hdf5(const StudySpec& spec, const StudyResults& r, const std::string& resolved_toml,
                     const std::filesystem::path& path) {
  std::vector<io::Hdf5Column> columns = {{"run", "", false, {}, {}}};
  const bool compare = spec.kind == StudyKind::compare;
  if (compare) {
    for (const char* name : {"configuration", "model_variant"}) columns.push_back({name, "", true, {}, {}});
    columns.push_back({"draw", "", false, {}, {}});
  }
  for (const StudyVariable& v : spec.variables) columns.push_back({v.key, "", true, {}, {}});
  columns.push_back({"end", "", true, {}, {}});
  const std::vector<std::string> units = measure_units();
  for (std::size_t k = 0; k < r.measures.size(); ++k) columns.push_back({r.measures[k], units[k], false, {}, {}});
  io::Hdf5Table table(path, "runs", columns, r.size());
  const auto flush = [&] {
    table.write(columns);
    for (io::Hdf5Column& c : columns) {
      c.numbers.clear();
      c.texts.clear();
    }
  };
  std::size_t line_number = 0;  // 1: the header
  read_runs_lines(spec, r, [&](std::string_view line) {
    if (++line_number == 1) return;
    const std::size_t run = line_number - 2;  // every run is finished: a row each, in order
    std::size_t at = 0;
    columns[at++].numbers.push_back(static_cast<double>(run + 1));
    if (compare) {
      const CompareCell cell = compare_cell(spec, run);
      columns[at++].texts.push_back(spec.configurations[cell.configuration].name);
      columns[at++].texts.push_back(spec.model_variants[cell.model_variant].name);
      columns[at++].numbers.push_back(static_cast<double>(cell.draw + 1));
    }
    for (const io::Node& x : r.inputs_of(run)) columns[at++].texts.push_back(input_text(x));
    const StudyRow row =
        parse_row(line.substr(row_start(r, run).size()), r.measures.size(), "runs.csv", static_cast<int>(line_number));
    columns[at++].texts.emplace_back(end_reason_name(row.end));
    for (const double x : row.values) columns[at++].numbers.push_back(x);
    if (columns.front().numbers.size() == block_rows) flush();
  });
  flush();
  table.finish({{"study", resolved_toml}});
}

}  // namespace labrador::studies
