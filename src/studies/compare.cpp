#include "studies/compare.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "io/input_error.hpp"

namespace labrador::studies {
namespace {

// Kept measure k (StudyResults::kept_index) of every draw of one configuration under one variant.
std::vector<double> draws_of(const StudySpec& spec, const StudyResults& r, std::size_t k, std::size_t configuration,
                             std::size_t model_variant) {
  std::vector<double> out(spec.samples);
  const std::size_t cell = model_variant * spec.configurations.size() + configuration;
  for (std::size_t d = 0; d < spec.samples; ++d) out[d] = r.row(d * cells_per_draw(spec) + cell)[k];
  return out;
}

double mean_of(const std::vector<double>& x) { return measure_statistics(x).mean; }

std::vector<bool> overruns(const std::vector<double>& stopping, double limit) {
  std::vector<bool> out;
  for (const double s : stopping) out.push_back(s > limit);
  return out;
}

const std::string& configuration_name(const StudySpec& s, std::size_t c) { return s.configurations[c].name; }
const std::string& variant_name(const StudySpec& s, std::size_t v) { return s.model_variants[v].name; }

// "−12.3 m (−15.0 to −9.6)"
std::string interval_text(const MeanDifference& d) {
  return fmt::format("{:+.1f} m (95 % t interval {:+.1f} to {:+.1f})", d.mean, d.lower, d.upper);
}

// Shorter, longer, or not told apart by the interval.
std::string difference_word(const MeanDifference& d) {
  return d.upper < 0 ? "shorter" : d.lower > 0 ? "longer" : "no clear difference";
}

// The scenario of one configuration under one variant, resolved (draw 1's values).
std::string resolved_cell(const StudySpec& spec, const BaseScenario& base, const std::vector<io::Node>& draw,
                          std::size_t configuration, std::size_t model_variant) {
  try {
    const std::size_t run = model_variant * spec.configurations.size() + configuration;
    return io::resolved_scenario_toml(load_run(spec, base, draw, run).scenario, "");
  } catch (const io::InputError& e) {
    std::vector<io::InputProblem> problems = e.problems();
    for (io::InputProblem& p : problems) {
      p.problem = fmt::format("configuration '{}' under model variant '{}', {}",
                              configuration_name(spec, configuration), variant_name(spec, model_variant), p.problem);
    }
    throw io::InputError(std::move(problems));
  }
}

// A problem at the first key `n` sets (where it is written in the study file).
[[noreturn]] void refuse(const NamedSettings& n, const std::string& what, std::string expected) {
  io::InputProblem p;
  if (!n.set.empty()) {
    p.file = n.set.front().value.origin.file;
    p.line = n.set.front().value.origin.line;
    p.column = n.set.front().value.origin.column;
  }
  p.key = what + " '" + n.name + "'";
  p.problem = "resolves to the same scenario";
  p.expected = std::move(expected);
  throw io::InputError({p});
}

}  // namespace

void check_compare_study(const StudySpec& spec, const BaseScenario& base) {
  const std::vector<io::Node> draw = study_points(spec).front();
  std::vector<std::string> configurations;
  for (std::size_t c = 0; c < spec.configurations.size(); ++c) {
    configurations.push_back(resolved_cell(spec, base, draw, c, 0));
    for (std::size_t other = 0; other < c; ++other) {
      if (configurations[other] == configurations[c]) {
        refuse(spec.configurations[c], "configuration",
               "a configuration that differs: as configuration '" + configuration_name(spec, other) + "'");
      }
    }
  }
  std::vector<std::string> variants = {configurations[spec.baseline]};
  for (std::size_t v = 1; v < spec.model_variants.size(); ++v) {
    variants.push_back(resolved_cell(spec, base, draw, spec.baseline, v));
    for (std::size_t other = 0; other < v; ++other) {
      if (variants[other] == variants[v]) {
        refuse(spec.model_variants[v], "model_variant",
               "a model variant that differs: as model variant '" + variant_name(spec, other) + "'");
      }
    }
  }
  if (spec.model_variants.size() == 1 && !spec.model_variants.front().set.empty()) {
    StudySpec plain = spec;
    plain.model_variants = {{"", {}}};
    if (resolved_cell(plain, base, draw, spec.baseline, 0) == variants.front()) {
      refuse(spec.model_variants.front(), "model_variant",
             "a model variant that changes the model (this one sets what the base has already)");
    }
  }
  // The other configurations under the other variants: a key one of them cannot take.
  for (std::size_t v = 1; v < spec.model_variants.size(); ++v) {
    for (std::size_t c = 0; c < spec.configurations.size(); ++c) {
      if (c != spec.baseline) resolved_cell(spec, base, draw, c, v);
    }
  }
}

Comparison compare_configurations(const StudySpec& spec, const StudyResults& r) {
  Comparison out;
  const std::size_t stopping = r.kept_index("stopping_distance_m");
  const std::size_t configurations = spec.configurations.size();
  std::vector<std::vector<double>> scores(spec.model_variants.size(), std::vector<double>(configurations));
  for (std::size_t v = 0; v < spec.model_variants.size(); ++v) {
    const std::vector<double> baseline = draws_of(spec, r, stopping, spec.baseline, v);
    for (std::size_t c = 0; c < configurations; ++c) {
      ComparisonRow row;
      row.configuration = c;
      row.model_variant = v;
      row.stopping_distance = draws_of(spec, r, stopping, c, v);
      row.stopping = measure_statistics(row.stopping_distance);
      for (std::size_t d = 0; d < spec.samples; ++d) row.difference.push_back(row.stopping_distance[d] - baseline[d]);
      row.mean_difference = paired_mean_difference(baseline, row.stopping_distance);
      if (spec.overrun_limit) {
        const std::vector<bool> over = overruns(row.stopping_distance, *spec.overrun_limit);
        row.overrun =
            wilson_interval(static_cast<std::size_t>(std::count(over.begin(), over.end(), true)), over.size());
        row.overrun_change = paired_proportion_difference(overruns(baseline, *spec.overrun_limit), over);
      }
      for (const ComparedMeasure& m : compared_measures)
        row.means.push_back(mean_of(draws_of(spec, r, r.kept_index(m.measure), c, v)));
      scores[v][c] = row.stopping.mean;
      out.rows.push_back(std::move(row));
    }
  }
  out.ranking = rank_configurations(scores);
  return out;
}

std::string comparison_csv(const StudySpec& spec, const Comparison& c) {
  std::string out =
      "configuration,model_variant,baseline,draws,stopping_distance_mean_m,stopping_distance_median_m,"
      "stopping_distance_p5_m,stopping_distance_p95_m,difference_mean_m,difference_t95_lower_m,"
      "difference_t95_upper_m,difference_percent";
  if (spec.overrun_limit) {
    out +=
        ",overrun_probability,overrun_wilson95_lower,overrun_wilson95_upper,overrun_change,"
        "overrun_change_newcombe95_lower,overrun_change_newcombe95_upper,overrun_limit_m";
  }
  for (const ComparedMeasure& m : compared_measures) out += std::string(",") + m.column;
  out += "\n";
  for (const ComparisonRow& row : c.rows) {
    const double baseline_mean = c.row(spec.baseline, row.model_variant, spec.configurations.size()).stopping.mean;
    out += csv_field(configuration_name(spec, row.configuration)) + "," +
           csv_field(variant_name(spec, row.model_variant)) + "," + (row.configuration == spec.baseline ? "1" : "0") +
           "," + std::to_string(row.stopping.count);
    const MeanDifference& d = row.mean_difference;
    for (const double x : {row.stopping.mean, row.stopping.p50, row.stopping.p5, row.stopping.p95, d.mean, d.lower,
                           d.upper, 100 * d.mean / baseline_mean})
      out += "," + number_text(x);
    if (spec.overrun_limit) {
      const ProportionDifference& p = row.overrun_change;
      for (const double x : {row.overrun.estimate, row.overrun.lower, row.overrun.upper, p.difference, p.lower, p.upper,
                             *spec.overrun_limit})
        out += "," + number_text(x);
    }
    for (const double x : row.means) out += "," + number_text(x);
    out += "\n";
  }
  return out;
}

std::string verdict_text(const StudySpec& spec, const Comparison& c) {
  const std::size_t n = spec.configurations.size();
  const auto& rank = c.ranking;
  std::string out = "Ranking by mean stopping distance, shortest first, under each model variant:\n";
  for (std::size_t v = 0; v < rank.order.size(); ++v) {
    out += "  " + variant_name(spec, v) + ":";
    for (std::size_t i = 0; i < rank.order[v].size(); ++i) {
      const std::size_t k = rank.order[v][i];
      out += fmt::format(" {}. {} ({:.1f} m)", i + 1, configuration_name(spec, k), c.row(k, v, n).stopping.mean);
      if (i + 1 < rank.order[v].size()) out += ";";
    }
    out += "\n";
  }
  if (rank.robust()) {
    out += spec.model_variants.size() > 1 ? "Robust: the same order under every model variant.\n"
                                          : "One model variant: the ranking is not tested against the model.\n";
  } else {
    out += "Depends on the model: the order changes between model variants:\n";
    for (const RankFlip& f : rank.flips) {
      // Whether each order is clear: the paired difference's interval excludes 0.
      const auto clear = [&](std::size_t v) {
        const MeanDifference d =
            paired_mean_difference(c.row(f.a, v, n).stopping_distance, c.row(f.b, v, n).stopping_distance);
        return d.lower > 0 || d.upper < 0;
      };
      out += fmt::format("  {} before {} under '{}'{}, after it under '{}'{}\n", configuration_name(spec, f.a),
                         configuration_name(spec, f.b), variant_name(spec, f.a_first),
                         clear(f.a_first) ? " (clearly)" : " (within the interval)", variant_name(spec, f.b_first),
                         clear(f.b_first) ? " (clearly)" : " (within the interval)");
    }
  }
  std::string best;
  for (std::size_t v = 0; v < rank.order.size(); ++v) {
    if (rank.order[v].front() != rank.order.front().front()) best = "depends";
  }
  out += best.empty()
             ? "Shortest under every model variant: " + configuration_name(spec, rank.order.front().front()) + "\n"
             : "The shortest depends on the model variant.\n";
  // A configuration's own value of a key a variant sets too is what ran in that cell.
  std::string kept;
  for (std::size_t v = 0; v < spec.model_variants.size(); ++v) {
    for (std::size_t k = 0; k < n; ++k) {
      const std::vector<std::string> keys = keys_kept_by_configuration(spec, k, v);
      if (keys.empty()) continue;
      std::string list;
      for (const std::string& key : keys) list += (list.empty() ? "" : ", ") + key;
      kept += fmt::format("  {} under '{}': {}\n", configuration_name(spec, k), variant_name(spec, v), list);
    }
  }
  if (!kept.empty()) out += "Run with the configuration's own value, not the model variant's:\n" + kept;
  out += "\nAgainst the baseline '" + configuration_name(spec, spec.baseline) +
         "' (paired difference of the mean stopping distance over the same draws):\n";
  for (std::size_t v = 0; v < spec.model_variants.size(); ++v) {
    out += "  " + variant_name(spec, v) + ":\n";
    for (std::size_t k = 0; k < n; ++k) {
      if (k == spec.baseline) continue;
      const MeanDifference& d = c.row(k, v, n).mean_difference;
      out += "    " + configuration_name(spec, k) + ": " + interval_text(d) + ", " + difference_word(d) + "\n";
    }
  }
  if (spec.model_variants.size() > 1) {
    // How far the model's choice moves the stop, beside how far a configuration does.
    double low = INFINITY, high = -INFINITY, widest = 0.0;
    for (std::size_t v = 0; v < spec.model_variants.size(); ++v) {
      const double base_mean = c.row(spec.baseline, v, n).stopping.mean;
      low = std::min(low, base_mean);
      high = std::max(high, base_mean);
      for (std::size_t k = 0; k < n; ++k)
        widest = std::max(widest, std::abs(c.row(k, v, n).mean_difference.mean) / base_mean);
    }
    out += fmt::format(
        "\nThe model variants move the baseline's mean stop from {:.1f} to {:.1f} m ({:.1f} %); the configurations "
        "move it by at most {:.1f} % under any one variant.\n",
        low, high, 100 * (high - low) / low, 100 * widest);
  }
  return out;
}

}  // namespace labrador::studies
