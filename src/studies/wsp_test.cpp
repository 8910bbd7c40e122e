#include "studies/wsp_test.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <random>

#include "io/document_reader.hpp"
#include "io/embedded_files.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "io/toml_document.hpp"
#include "studies/study_run.hpp"

namespace labrador::studies {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The rail as far as any stop of the programme reaches [m].
constexpr double programme_length = 4000.0;

std::string wet(double mu0, double from, double to) {
  std::string s = "{condition=\"wet\", mu0=" + number_text(mu0);
  if (from > 0.0) s += ", from=\"" + number_text(from) + " m\"";
  if (to > 0.0) s += ", to=\"" + number_text(to) + " m\"";
  return s + "}";
}

// The case's rail: dry, one level, high → low → high, or patches.
std::string adhesion_segments(const WspTestProgramme& p, WspTestAdhesion a, double low) {
  switch (a) {
    case WspTestAdhesion::dry:
      return "[{condition=\"dry\"}]";
    case WspTestAdhesion::constant:
      return "[" + wet(low, 0.0, 0.0) + "]";
    case WspTestAdhesion::sudden_change:
      return "[" + wet(p.high_mu0, 0.0, p.change_start) + ", " + wet(low, p.change_start, p.change_end) + ", " +
             wet(p.high_mu0, p.change_end, 0.0) + "]";
    case WspTestAdhesion::patches:
      break;
  }
  std::string s = "[";
  double x = 0.0;
  while (x < programme_length) {
    s += wet(low, x, x + p.patch_length) + ", ";
    x += p.patch_length;
    s += wet(p.high_mu0, x, x + p.patch_gap) + ", ";
    x += p.patch_gap;
  }
  return s + wet(p.high_mu0, x, 0.0) + "]";
}

// A stable 64-bit hash of a case's name (FNV-1a), so that a case draws the
// same values whatever the order of the cases.
std::uint64_t name_hash(const std::string& name) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : name) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

// Uniform in [−1, 1), the same on every standard library.
double symmetric(std::mt19937_64& g) { return 2.0 * static_cast<double>(g() >> 11) * 0x1.0p-53 - 1.0; }

io::Assignment edit(const std::string& key, const std::string& value) {
  return io::parse_assignment(key + "=" + value, "wsp-test " + key);
}

}  // namespace

WspTestSpec read_wsp_test_spec(const std::string& name_or_path) {
  const std::string shipped = "wsp-tests/" + name_or_path + ".toml";
  const std::optional<std::string_view> embedded =
      std::filesystem::exists(name_or_path) ? std::nullopt : io::find_embedded_file(shipped);
  if (!embedded && !std::filesystem::exists(name_or_path)) {
    std::string names;
    for (const io::EmbeddedFile& f : io::embedded_files()) {
      if (!f.path.starts_with("wsp-tests/")) continue;
      names += (names.empty() ? "" : ", ") + std::string(f.path.substr(10, f.path.size() - 15));
    }
    io::InputProblem p;
    p.file = name_or_path;
    p.problem = "no such file, nor a built-in test programme of that name";
    p.expected = "a test programme file, or a built-in one: " + names;
    throw io::InputError({p});
  }
  const std::string source = embedded ? "scenarios/" + shipped + " (built in)" : name_or_path;
  const std::string text = embedded ? std::string(*embedded) : io::read_scenario_file_text(name_or_path);
  const io::Node root = io::parse_toml_document(text, source);
  WspTestSpec spec;
  std::vector<io::InputProblem> problems;
  io::read_table(root, "", spec, problems);
  if (!problems.empty()) throw io::InputError(std::move(problems));
  return spec;
}

std::vector<WspTestCase> wsp_test_cases(const WspTestProgramme& p, double max_speed) {
  std::vector<WspTestCase> cases;
  const std::pair<double, std::string> speeds[] = {{p.low_speed, "120kmh"}, {max_speed, "vmax"}};
  const std::pair<std::string, std::string> demands[] = {{"emergency", "emergency"}, {"notch 3", "full-service"}};
  const std::pair<WspTestAdhesion, std::string> rails[] = {{WspTestAdhesion::dry, "dry"},
                                                           {WspTestAdhesion::constant, "low"},
                                                           {WspTestAdhesion::sudden_change, "sudden-change"},
                                                           {WspTestAdhesion::patches, "patches"}};
  for (const auto& [speed, speed_name] : speeds) {
    for (const auto& [demand, demand_name] : demands) {
      const std::size_t dry = cases.size();
      for (const auto& [rail, rail_name] : rails) {
        cases.push_back({speed_name + "-" + demand_name + "-" + rail_name, speed, demand, rail, dry});
      }
    }
  }
  return cases;
}

WspTestDraw wsp_test_draw(const WspTestProgramme& p, const WspTestCase& c, int run, std::size_t wheelsets_per_vehicle) {
  std::mt19937_64 g(p.seed ^ name_hash(c.name) ^ (static_cast<std::uint64_t>(run) * 0x9E3779B97F4A7C15ull));
  WspTestDraw d;
  d.low_mu0 = p.low_mu0 * (1.0 + p.mu0_tolerance * symmetric(g));
  if (c.adhesion != WspTestAdhesion::dry && p.diameter_tolerance > 0.0) {
    for (std::size_t k = 0; k < wheelsets_per_vehicle; ++k)
      d.diameter_errors.push_back(p.diameter_tolerance * symmetric(g));
  }
  return d;
}

std::vector<io::Assignment> wsp_test_edits(const WspTestProgramme& p, const WspTestCase& c, int run,
                                           std::size_t wheelsets_per_vehicle) {
  const WspTestDraw d = wsp_test_draw(p, c, run, wheelsets_per_vehicle);
  const double low = d.low_mu0;
  std::vector<io::Assignment> edits;
  edits.push_back(edit("environment.initial_speed", "\"" + number_text(c.speed) + " m/s\""));
  edits.push_back(edit("environment.brake_demand", "{demand=\"" + c.demand + "\"}"));
  edits.push_back(edit("environment.adhesion", adhesion_segments(p, c.adhesion, low)));
  // What adhesion utilisation needs, at a coarse interval.
  edits.push_back(edit("simulation.outputs",
                       "[\"speed\", \"position\", \"wheel_rail_force\", \"adhesion\", "
                       "\"wheel_load\"]"));
  edits.push_back(edit("simulation.output_interval", "\"0.1 s\""));
  if (!d.diameter_errors.empty()) {
    std::string errors = "[";
    for (std::size_t k = 0; k < d.diameter_errors.size(); ++k)
      errors += (k == 0 ? "" : ", ") + number_text(d.diameter_errors[k]);
    edits.push_back(edit("train.all_vehicles.wsp.diameter_errors", errors + "]"));
  }
  return edits;
}

WspTestRun wsp_test_run(const RunSummary& s) {
  WspTestRun r;
  r.valid = s.stopped;
  r.stopping_distance = s.stopping_distance;
  r.adhesion_utilisation = s.adhesion_utilisation.value_or(nan);
  r.longest_release = nan;
  for (const WheelsetSummary& w : s.wheelsets) {
    r.longest_lock = std::max(r.longest_lock, w.longest_lock);
    r.max_slip = std::max(r.max_slip, w.max_creepage);
    r.slide_time.push_back(w.slide_time);
    r.slide_distance.push_back(w.slide_distance);
    r.slide_energy.push_back(w.slide_energy);
    r.austenitising_time.push_back(w.austenitising_time);
  }
  for (const ChannelSummary& c : s.wsp.channels) {
    if (c.longest_release)
      r.longest_release = std::max(std::isnan(r.longest_release) ? 0.0 : r.longest_release, *c.longest_release);
    r.safety_trips += static_cast<int>(c.safety_trips.value_or(0.0));
  }
  r.air_used = s.wsp.air_used.value_or(nan);
  r.lowest_reservoir_pressure = s.wsp.lowest_reservoir_pressure.value_or(nan);
  return r;
}

std::vector<WspTestCaseResult> wsp_test_results(const WspTestCriteria& c, const std::vector<WspTestCase>& cases,
                                                std::vector<std::vector<WspTestRun>> runs) {
  std::vector<WspTestCaseResult> results(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    WspTestCaseResult& r = results[i];
    r.test_case = cases[i];
    r.runs = std::move(runs[i]);
    double sum = 0.0;
    for (const WspTestRun& run : r.runs) {
      if (!run.valid) continue;
      ++r.valid_runs;
      sum += run.stopping_distance;
    }
    r.stopping_distance = r.valid_runs > 0 ? sum / r.valid_runs : nan;
    const auto fail = [&r](std::string what) {
      r.passed = false;
      r.failures.push_back(std::move(what));
    };
    if (r.valid_runs == 0) fail("no run stopped");
    char text[160];
    for (std::size_t k = 0; k < r.runs.size(); ++k) {
      const WspTestRun& run = r.runs[k];
      if (run.longest_lock > c.max_lock) {
        std::snprintf(text, sizeof text, "run %zu: a wheel locked for %.2f s (limit %.2f s)", k + 1, run.longest_lock,
                      c.max_lock);
        fail(text);
      }
      if (run.safety_trips > c.max_safety_trips) {
        std::snprintf(text, sizeof text, "run %zu: %d safety-timer trips (limit %d)", k + 1, run.safety_trips,
                      c.max_safety_trips);
        fail(text);
      }
      if (run.lowest_reservoir_pressure < c.min_reservoir_pressure) {
        std::snprintf(text, sizeof text, "run %zu: reservoir down to %.2f bar (limit %.2f bar)", k + 1,
                      run.lowest_reservoir_pressure / 1e5, c.min_reservoir_pressure / 1e5);
        fail(text);
      }
      for (std::size_t j = 0; j < run.austenitising_time.size(); ++j) {
        if (run.austenitising_time[j] > c.max_austenitising_time) {
          std::snprintf(text, sizeof text, "run %zu: wheelset %zu above austenitising for %.2f s (limit %.2f s)", k + 1,
                        j + 1, run.austenitising_time[j], c.max_austenitising_time);
          fail(text);
          break;
        }
      }
    }
  }
  // Extension over the dry pair, Kwet, and the extension criterion.
  for (WspTestCaseResult& r : results) {
    if (r.test_case.adhesion == WspTestAdhesion::dry) continue;
    const double dry = results[r.test_case.dry_case].stopping_distance;
    r.extension = stop_extension(r.stopping_distance, dry);
    r.kwet = kwet(r.extension);
    if (!(r.extension <= c.max_extension)) {
      char text[160];
      std::snprintf(text, sizeof text, "extension over dry %.1f %% (limit %.1f %%)", 100.0 * r.extension,
                    100.0 * c.max_extension);
      r.passed = false;
      r.failures.emplace_back(text);
    }
  }
  return results;
}

}  // namespace labrador::studies
