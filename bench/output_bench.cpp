// bench/output_bench.cpp — what writing the time series costs beside the
// simulation itself: labrador_bench_outputs.
//
//   labrador_bench_outputs [CASE] [--min-time SECONDS]
//
// CASE as for labrador_bench_stop (default 4: scenarios/benchmark/stop-4car.toml,
// every signal at 50 Hz). The scenario is loaded once; then, each repeated as
// often as fits in the minimum time (default 2 s, at least 5 times) and timed
// by its median:
//   simulate   run() with the time series recorded in memory
//   csv        write_timeseries_csv into a file (timeseries.csv), flushed and closed
//   hdf5       write_timeseries_hdf5 likewise (timeseries.h5, with the summary
//              and resolved scenario as `labrador run` writes them)
// Prints one JSON line: columns, rows, simulate_s, csv_s, csv_mb, hdf5_s,
// hdf5_mb, and each writer's cost as a fraction of the simulation's
// (csv_over_simulate, hdf5_over_simulate).
// The files go to a temporary directory, removed at the end.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_case.hpp"
#include "io/csv_writer.hpp"
#include "io/hdf5_writer.hpp"
#include "io/results.hpp"
#include "simulation/run.hpp"
#include "studies/batch.hpp"

namespace {

namespace fs = std::filesystem;
using namespace labrador;
using benchmarks::load_case;

struct Options {
  std::string scenario_case = "4";
  double min_time = 2.0;  // [s]
};

Options parse_options(int argc, char** argv) {
  Options o;
  bool have_case = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--min-time" && i + 1 < argc) {
      o.min_time = std::strtod(argv[++i], nullptr);
      if (!(o.min_time >= 0.0)) throw std::invalid_argument("--min-time: seconds ≥ 0");
    } else if (!have_case && !arg.starts_with("--")) {
      o.scenario_case = arg;
      have_case = true;
    } else {
      throw std::invalid_argument("unexpected argument '" + std::string(arg) + "'");
    }
  }
  return o;
}

// Median wall time of `f`, repeated until `min_time` has passed (at least 5 times).
double median_time(double min_time, const std::function<void()>& f) {
  std::vector<double> wall;
  double total = 0.0;
  while (wall.size() < 5 || total < min_time) {
    const auto start = std::chrono::steady_clock::now();
    f();
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    total += wall.back();
  }
  std::sort(wall.begin(), wall.end());
  const std::size_t n = wall.size();
  return n % 2 == 1 ? wall[n / 2] : 0.5 * (wall[n / 2 - 1] + wall[n / 2]);
}

// Median time to write `name` into `dir` with `write`, and the file's size [MB].
std::pair<double, double> time_file(double min_time, const fs::path& dir, const std::string& name,
                                    const std::function<void(std::ostream&)>& write) {
  const fs::path p = dir / name;
  const double s = median_time(min_time, [&] {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    write(out);
    out.close();
    if (!out) throw std::runtime_error("cannot write " + p.string());
  });
  return {s, static_cast<double>(fs::file_size(p)) / 1e6};
}

int bench(const Options& o) {
  const io::LoadedScenario loaded = load_case(o.scenario_case);
  const Model& m = loaded.model;
  RunResult r = run(m);
  const double simulate_s = median_time(o.min_time, [&] { r = run(m); });
  const Recorder& rec = *r.recording;

  const fs::path dir = fs::temp_directory_path() / ("labrador-bench-outputs-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto [csv_s, csv_mb] = time_file(o.min_time, dir, "timeseries.csv", [&](std::ostream& out) {
    io::write_timeseries_csv(rec, out);
  });
  const std::string summary = io::run_summary(loaded, r).dump(2) + '\n';
  const std::string resolved = io::resolved_scenario_toml(loaded.scenario, loaded.source);
  const auto [hdf5_s, hdf5_mb] = time_file(o.min_time, dir, "timeseries.h5", [&](std::ostream& out) {
    io::write_timeseries_hdf5(rec, summary, resolved, out);
  });
  fs::remove_all(dir);

  nlohmann::ordered_json j;
  j["case"] = o.scenario_case;
  j["columns"] = rec.columns().size();
  j["rows"] = rec.rows();
  j["simulate_s"] = simulate_s;
  j["csv_s"] = csv_s;
  j["csv_mb"] = csv_mb;
  j["hdf5_s"] = hdf5_s;
  j["hdf5_mb"] = hdf5_mb;
  j["csv_over_simulate"] = csv_s / simulate_s;
  j["hdf5_over_simulate"] = hdf5_s / simulate_s;
  std::cout << j.dump() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  labrador::studies::keep_freed_memory();
  try {
    return bench(parse_options(argc, argv));
  } catch (const std::invalid_argument& e) {
    std::cerr << "labrador_bench_outputs: " << e.what() << "\nusage: labrador_bench_outputs [CASE] [--min-time SECONDS]\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "labrador_bench_outputs: " << e.what() << "\n";
    return 2;
  }
}
