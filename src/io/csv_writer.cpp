#include "io/csv_writer.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace labrador::io {
namespace {

// The longest shortest-round-trip double, "-2.2250738585072014e-308", and its comma.
constexpr std::size_t max_value_chars = 25;
// 265 writes for the 17 MB of a 4-car stop; below glibc's mmap threshold, so
// the buffer comes from the heap and is not page-faulted in afresh each time.
constexpr std::size_t buffer_bytes = std::size_t{64} << 10;

// A column's last value and its text: a fifth of the cells of a stop repeat
// the cell above (constant demand, loads, adhesion), and copying the text is
// cheaper than formatting it again.
struct LastValue {
  std::uint64_t bits = 0;
  std::size_t size = 0;  // 0: none yet
  char text[max_value_chars] = {};
};

// std::to_chars(x), with shortcuts for the values that fill most cells: zeros
// and ones (status flags, brakes and sanders off) and repeats. The text is
// exactly what to_chars writes.
char* write_value(char* p, char* end, double x, LastValue& last) {
  if (x == 0.0 && !std::signbit(x)) {
    *p = '0';
    return p + 1;
  }
  if (x == 1.0) {
    *p = '1';
    return p + 1;
  }
  const auto bits = std::bit_cast<std::uint64_t>(x);
  if (last.size > 0 && bits == last.bits) return std::copy_n(last.text, last.size, p);
  char* const q = std::to_chars(p, end, x).ptr;
  last.bits = bits;
  last.size = static_cast<std::size_t>(q - p);
  std::copy(p, q, last.text);
  return q;
}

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
  std::vector<LastValue> last(rec.columns().size() + 1);
  for (std::size_t r = 0; r < rec.rows(); ++r) {
    if (static_cast<std::size_t>(end - p) < row_chars) {
      out.write(begin, p - begin);
      p = begin;
    }
    const std::span<const double> row = rec.row(r);  // time first: never empty
    p = write_value(p, end, row[0], last[0]);
    for (std::size_t c = 1; c < row.size(); ++c) {
      *p++ = ',';
      p = write_value(p, end, row[c], last[c]);
    }
    *p++ = '\n';
  }
  out.write(begin, p - begin);
}

}  // namespace labrador::io
