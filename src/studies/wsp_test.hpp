// studies/wsp_test.hpp — the EN 15595 WSP test programme as a study (docs/wsp.md §4).
//
// Cases: dry and low-adhesion stops at 120 km/h and at the train's maximum
// speed (the base scenario's initial speed), in emergency and full service;
// low adhesion as a constant level, as a sudden change (high → low → high)
// and as patches. Each low-adhesion case is run `runs` times with the low
// level and the WSP's wheel-diameter errors drawn within their tolerances;
// its distance is the mean of the valid runs (those that stop), as the
// standard takes it. Extension over dry: (s_low − s_dry)/s_dry;
// Kwet = 100/(100 + % extension) (UNISIG SUBSET-040 §4.4.1.5).
// Programme and pass/fail criteria come from a file
// (scenarios/wsp-tests/en15595.toml) read through the field list.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/fields.hpp"
#include "io/document_edit.hpp"
#include "simulation/summary.hpp"

namespace labrador::studies {

struct WspTestProgramme {
  double low_speed = 120.0 / 3.6;     // the standard's 120 km/h [m/s]
  double low_mu0 = 0.06;              // μ0 of the low-adhesion rail (wet shape) [1]
  double high_mu0 = 0.2;              // μ0 before and after a sudden change [1]
  double mu0_tolerance = 0.15;        // relative spread of the drawn low level [1]
  double diameter_tolerance = 0.005;  // spread of each drawn wheel-diameter error [1]
  double change_start = 100.0;        // sudden change: low from here … [m]
  double change_end = 400.0;          // … to here [m]
  double patch_length = 50.0;         // patches: low for this long … [m]
  double patch_gap = 50.0;            // … then high for this long, repeated [m]
  int runs = 5;                       // runs per low-adhesion case
  std::uint64_t seed = 15595;
};

struct WspTestCriteria {
  double max_extension = 0.6;           // extension over dry of a low-adhesion case [1]
  double max_lock = 1.0;                // longest time any wheel is held at θ̇ = 0 [s]
  int max_safety_trips = 0;             // per run, over all channels
  double min_reservoir_pressure = 3e5;  // lowest supply-reservoir gauge pressure (valves as fitted) [Pa]
  double max_austenitising_time = 0.5;  // per wheelset [s]
};

struct WspTestSpec {
  WspTestProgramme programme;
  WspTestCriteria criteria;
};

template <class V>
void visit(V& v, WspTestProgramme& p) {
  constexpr std::string_view est = "value used; EN 15595's figure not public (docs/wsp.md §4)";
  v.quantity(p.low_speed, {"low_speed", Dimension::speed, "The lower test speed", "EN 15595 Table 4 tests 4, 5"},
             above(0.0, 150.0, "a test speed below 540 km/h"));
  v.quantity(p.low_mu0, {"low_mu0", Dimension::dimensionless, "μ0 of the low-adhesion rail (wet Polach shape)", est},
             above(0.0, 1.0, "an adhesion level"));
  v.quantity(p.high_mu0, {"high_mu0", Dimension::dimensionless, "μ0 before and after a sudden change", est},
             above(0.0, 1.0, "an adhesion level"));
  v.quantity(p.mu0_tolerance,
             {"mu0_tolerance", Dimension::dimensionless, "Relative spread of the drawn low level (uniform ±)", est},
             between(0.0, 0.9, "a spread that keeps μ0 positive"));
  v.quantity(p.diameter_tolerance,
             {"diameter_tolerance", Dimension::dimensionless, "Spread of each drawn wheel-diameter error (uniform ±)",
              "EN 15595 §5.1.6; value used"},
             between(0.0, 0.05, "a few % of the diameter at most"));
  v.quantity(p.change_start, {"change_start", Dimension::length, "Sudden change: low adhesion from here", est},
             between(0.0, 1e4, "within the stop"));
  v.quantity(p.change_end, {"change_end", Dimension::length, "… to here", est}, between(0.0, 1e4, "within the stop"));
  v.check(p.change_start < p.change_end, "change_end", "change_start < change_end");
  v.quantity(p.patch_length, {"patch_length", Dimension::length, "Patches: each low patch this long", est},
             above(0.0, 1e4, "a patch length"));
  v.quantity(p.patch_gap, {"patch_gap", Dimension::length, "… and the high rail between them", est},
             above(0.0, 1e4, "a gap length"));
  v.integer(p.runs,
            {"runs", Dimension::dimensionless, "Runs per low-adhesion case (their mean is taken)",
             "EN 15595: the mean of the valid runs"},
            1, 1000);
}

template <class V>
void visit(V& v, WspTestCriteria& c) {
  constexpr std::string_view est = "value used; EN 15595's limit not public (docs/wsp.md §4)";
  v.quantity(c.max_extension,
             {"max_extension", Dimension::dimensionless, "Largest extension of a low-adhesion stop over dry", est},
             above(0.0, 10.0, "an extension as a fraction"));
  v.quantity(c.max_lock, {"max_lock", Dimension::time, "Longest time a wheel may be held locked", est},
             between(0.0, 100.0, "seconds"));
  v.integer(c.max_safety_trips,
            {"max_safety_trips", Dimension::dimensionless, "Safety-timer trips allowed per run",
             "EN 15595 §5.1.4: a trip is a failure of the WSP's control"},
            0, 1000);
  v.quantity(c.min_reservoir_pressure,
             {"min_reservoir_pressure", Dimension::pressure,
              "Lowest supply-reservoir pressure allowed (EN 15595 §5.1.5 air supply; valves as fitted)", est},
             between(0.0, 1.2e6, "a gauge pressure"));
  v.quantity(c.max_austenitising_time,
             {"max_austenitising_time", Dimension::time, "Longest time a contact may spend above austenitising", est},
             between(0.0, 100.0, "seconds"));
}

template <class V>
void visit(V& v, WspTestSpec& s) {
  v.table(s.programme, {"programme", Dimension::dimensionless, "The test programme", "EN 15595 Table 4"});
  v.table(s.criteria, {"criteria", Dimension::dimensionless, "Pass/fail criteria", "EN 15595"});
}

// The programme and criteria named `name_or_path`: a file, or else a
// shipped one by name ("en15595", scenarios/wsp-tests/en15595.toml, compiled
// into the binary), so that the default needs no working directory. Throws
// io::InputError naming the file, key and value.
WspTestSpec read_wsp_test_spec(const std::string& name_or_path);

enum class WspTestAdhesion { dry, constant, sudden_change, patches };

struct WspTestCase {
  std::string name;  // "120kmh-emergency-patches"
  double speed = 0.0;
  std::string demand;  // "emergency" or "notch 3" (full service)
  WspTestAdhesion adhesion = WspTestAdhesion::dry;
  std::size_t dry_case = 0;  // index of its dry pair
};

// The cases for a train whose maximum speed is `max_speed`.
std::vector<WspTestCase> wsp_test_cases(const WspTestProgramme& p, double max_speed);

// What run `run` of a case draws within the tolerances, from the programme's
// seed and the case's name: the same for every controller.
struct WspTestDraw {
  double low_mu0 = 0.0;
  std::vector<double> diameter_errors;  // per wheelset of a vehicle (empty for a dry case)
};
WspTestDraw wsp_test_draw(const WspTestProgramme& p, const WspTestCase& c, int run, std::size_t wheelsets_per_vehicle);

// The scenario edits of run `run` of a case with `wheelsets_per_vehicle`
// (drawn values from the programme's seed: the same for every controller).
std::vector<io::Assignment> wsp_test_edits(const WspTestProgramme& p, const WspTestCase& c, int run,
                                           std::size_t wheelsets_per_vehicle);

// Extension of a stop over the dry one [1] and the ETCS wet-rail factor.
[[nodiscard]] inline double stop_extension(double low, double dry) noexcept { return (low - dry) / dry; }
[[nodiscard]] inline double kwet(double extension) noexcept { return 100.0 / (100.0 + 100.0 * extension); }

// What one run of a case gives.
struct WspTestRun {
  bool valid = false;  // stopped
  double stopping_distance = 0.0;
  double adhesion_utilisation = 0.0;
  double longest_lock = 0.0;
  double max_slip = 0.0;
  double longest_release = 0.0;  // NaN without valves
  int safety_trips = 0;
  double air_used = 0.0;                   // NaN without valves
  double lowest_reservoir_pressure = 0.0;  // NaN without valves
  std::vector<double> slide_time;          // per wheelset
  std::vector<double> slide_distance;
  std::vector<double> slide_energy;
  std::vector<double> austenitising_time;
};
WspTestRun wsp_test_run(const RunSummary& s);

// A case over its runs, judged.
struct WspTestCaseResult {
  WspTestCase test_case;
  std::vector<WspTestRun> runs;
  int valid_runs = 0;
  double stopping_distance = 0.0;  // mean of the valid runs [m]
  double extension = 0.0;          // over its dry pair [1] (0 for a dry case)
  double kwet = 1.0;
  bool passed = true;
  std::vector<std::string> failures;  // what failed, for the verdict
};

// Means and verdicts of every case; `runs[i]` are case i's runs.
std::vector<WspTestCaseResult> wsp_test_results(const WspTestCriteria& c, const std::vector<WspTestCase>& cases,
                                                std::vector<std::vector<WspTestRun>> runs);

}  // namespace labrador::studies
