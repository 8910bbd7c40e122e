#include "studies/measures.hpp"

#include <stdexcept>
#include <string>

namespace labrador::studies {
namespace {

std::size_t column(const Recorder& rec, const std::string& name) {
  if (const auto c = rec.find_column(name)) return *c;
  throw std::invalid_argument("the run did not record " + name);
}

std::string ws(std::size_t j, const char* signal) { return "ws" + std::to_string(j + 1) + "." + signal; }

const Recorder& recording(const RunResult& r) {
  if (!r.recording) throw std::invalid_argument("the run was not recorded");
  return *r.recording;
}

}  // namespace

std::vector<double> sand_increments(const Model& m, const RunResult& r, std::size_t first_sanded, std::size_t count) {
  const Recorder& rec = recording(r);
  const std::size_t position = column(rec, "position");
  const std::size_t boost = column(rec, ws(first_sanded, "sand_boost"));
  // A moment when the sanded wheelset lays sand, and where it is then. The
  // input of a row was read at the position at the start of its step: the
  // previous row's position.
  std::size_t sanding_row = 0;
  for (std::size_t row = 2; row < rec.rows() && sanding_row == 0; ++row) {
    if (rec.value(row, boost) > 0.0 && rec.value(row - 1, boost) > 0.0) sanding_row = row;
  }
  if (sanding_row == 0) throw std::runtime_error("the sander never laid sand");
  const double base = m.adhesion.value(0).mu0;
  const double sanded_at = rec.value(sanding_row - 1, position) - m.wheelsets[first_sanded].offset;
  std::vector<double> increments;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t j = first_sanded + k;
    const std::size_t mu0 = column(rec, ws(j, "adhesion"));
    std::size_t row = 1;
    while (row < rec.rows() && rec.value(row - 1, position) - m.wheelsets[j].offset < sanded_at) ++row;
    if (row == rec.rows()) throw std::runtime_error("wheelset " + std::to_string(j + 1) + " never reached the sand");
    increments.push_back(rec.value(row, mu0) - base);
  }
  return increments;
}

}  // namespace labrador::studies
