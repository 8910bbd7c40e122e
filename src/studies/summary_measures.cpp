#include "studies/summary_measures.hpp"

#include <cmath>
#include <limits>

namespace labrador::studies {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

struct Flatten {
  std::string prefix;
  std::vector<std::string> names;
  std::vector<double> values;
  std::vector<std::string> units;

  void put(const OutputField& f, double x) {
    names.push_back(prefix + std::string(f.key));
    values.push_back(x);
    units.emplace_back(f.unit);
  }

  void number(const double& x, const OutputField& f) { put(f, x); }
  void count(const int& x, const OutputField& f) { put(f, x); }
  void flag(const bool& x, const OutputField& f) { put(f, x ? 1.0 : 0.0); }
  void optional_number(const std::optional<double>& x, const OutputField& f) { put(f, x.value_or(nan)); }
  void optional_flag(const std::optional<bool>& x, const OutputField& f) { put(f, x ? (*x ? 1.0 : 0.0) : nan); }
  void optional_text(const std::optional<std::string>&, const OutputField&) {}
  void text(const std::string&, const OutputField&) {}
  void index(const std::size_t&, const OutputField&) {}
  void index_list(const std::vector<std::size_t>&, const OutputField&) {}
  template <class E, class C>
  void choice(const E&, const OutputField&, C) {}

  template <class T>
  void table(const T& x, const OutputField& f) {
    Flatten sub{prefix + std::string(f.key) + ".", {}, {}, {}};
    visit(sub, x);
    names.insert(names.end(), sub.names.begin(), sub.names.end());
    values.insert(values.end(), sub.values.begin(), sub.values.end());
    units.insert(units.end(), sub.units.begin(), sub.units.end());
  }

  // Max and sum over the items of each numeric field; the field names come
  // from a default item, so an empty list has the same columns (max NaN, sum 0).
  template <class T>
  void table_list(const std::vector<T>& xs, const OutputField& f) {
    Flatten fields;
    visit(fields, T{});
    std::vector<double> max(fields.names.size(), nan);
    std::vector<double> sum(fields.names.size(), 0.0);
    for (const T& x : xs) {
      Flatten item;
      visit(item, x);
      for (std::size_t k = 0; k < item.values.size(); ++k) {
        if (std::isnan(item.values[k])) continue;
        max[k] = std::isnan(max[k]) ? item.values[k] : std::max(max[k], item.values[k]);
        sum[k] += item.values[k];
      }
    }
    const std::string list = prefix + std::string(f.key);
    for (std::size_t k = 0; k < fields.names.size(); ++k) {
      names.push_back(list + ".max." + fields.names[k]);
      values.push_back(max[k]);
      units.push_back(fields.units[k]);
      names.push_back(list + ".sum." + fields.names[k]);
      values.push_back(sum[k]);
      units.push_back(fields.units[k]);
    }
  }
};

}  // namespace

std::vector<std::string> measure_names() {
  Flatten f;
  visit(f, RunSummary{});
  return f.names;
}

std::vector<std::string> measure_units() {
  Flatten f;
  visit(f, RunSummary{});
  return f.units;
}

std::vector<double> measure_values(const RunSummary& s) {
  Flatten f;
  visit(f, s);
  return f.values;
}

}  // namespace labrador::studies
