#include "io/csv_writer.hpp"

#include <algorithm>
#include <charconv>
#include <span>
#include <string>
#include <vector>

namespace labrador::io {
namespace {

// The longest shortest-round-trip double, "-2.2250738585072014e-308", and its comma.
constexpr std::size_t max_value_chars = 25;
constexpr std::size_t buffer_bytes = std::size_t{1} << 20;

}  // namespace

void write_timeseries_csv(const Recorder& rec, std::ostream& out) {
  std::string header = "time [s]";
  for (const Column& c : rec.columns()) header.append(",").append(c.name).append(" [").append(c.signal->unit).append("]");
  header.push_back('\n');
  out.write(header.data(), static_cast<std::streamsize>(header.size()));

  const std::size_t row_chars = (rec.columns().size() + 1) * max_value_chars + 1;
  std::vector<char> buffer(std::max(buffer_bytes, row_chars));
  char* const begin = buffer.data();
  char* const end = begin + buffer.size();
  char* p = begin;
  for (std::size_t r = 0; r < rec.rows(); ++r) {
    if (static_cast<std::size_t>(end - p) < row_chars) {
      out.write(begin, p - begin);
      p = begin;
    }
    const std::span<const double> row = rec.row(r);  // time first: never empty
    p = std::to_chars(p, end, row[0]).ptr;
    for (std::size_t c = 1; c < row.size(); ++c) {
      *p++ = ',';
      p = std::to_chars(p, end, row[c]).ptr;
    }
    *p++ = '\n';
  }
  out.write(begin, p - begin);
}

}  // namespace labrador::io
