// bench/output_bench.cpp — what writing the time series costs beside the
// simulation itself: labrador_bench_outputs.
//
//   labrador_bench_outputs [CASE] [--min-time SECONDS] [--only csv|hdf5]
//
// CASE as for labrador_bench_stop (default 4: scenarios/benchmark/stop-4car.toml,
// every signal at 50 Hz). The scenario is loaded once; then, each repeated as
// often as fits in the minimum time (default 2 s, at least 5 times) and timed
// by its median:
//   simulate   run() with the time series recorded in memory
//   csv        write_timeseries_csv into a file (timeseries.csv), flushed and closed
//   hdf5       write_timeseries_hdf5 likewise (timeseries.h5, with the summary
//              and resolved scenario as `labrador run` writes them)
// Prints one JSON line: columns, rows; simulate_s, csv_s, hdf5_s (wall) and
// the same as this thread's CPU time (…_cpu_s, steadier on a loaded machine);
// csv_mb, hdf5_mb; each writer's wall time as a fraction of the simulation's
// (csv_over_simulate, hdf5_over_simulate).
// The files go to a temporary directory, removed at the end. `--only` times
// one writer and not the simulation (run once; only that writer's fields are
// printed): for a profiler, e.g.
//   valgrind --tool=callgrind --toggle-collect='labrador::io::write_timeseries_hdf5*'
//            labrador_bench_outputs 4 --min-time 0 --only hdf5
#include <unistd.h>

#include <ctime>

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

#include "bench_support.hpp"
#include "io/csv_writer.hpp"
#include "io/hdf5_writer.hpp"
#include "io/results.hpp"
#include "simulation/run.hpp"
#include "simulation/summary.hpp"
#include "studies/batch.hpp"

namespace {

namespace fs = std::filesystem;
using namespace labrador;
using benchmarks::load_case;
using benchmarks::median;

struct Options {
  std::string scenario_case = "4";
  double min_time = 2.0;  // [s]
  std::string only;       // "", "csv" or "hdf5"
};

Options parse_options(int argc, char** argv) {
  Options o;
  bool have_case = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--min-time" && i + 1 < argc) {
      o.min_time = std::strtod(argv[++i], nullptr);
      if (!(o.min_time >= 0.0)) throw std::invalid_argument("--min-time: seconds ≥ 0");
    } else if (arg == "--only" && i + 1 < argc) {
      o.only = argv[++i];
      if (o.only != "csv" && o.only != "hdf5") throw std::invalid_argument("--only: csv or hdf5");
    } else if (!have_case && !arg.starts_with("--")) {
      o.scenario_case = arg;
      have_case = true;
    } else {
      throw std::invalid_argument("unexpected argument '" + std::string(arg) + "'");
    }
  }
  return o;
}

// Median wall and CPU time (this thread's, which excludes time spent waiting
// for a core on a loaded machine) of `f`, repeated until `min_time` has
// passed (at least 5 times).
struct Timing {
  double wall_s = 0.0;
  double cpu_s = 0.0;
};

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

Timing median_time(
    double min_time, const std::function<void()>& f, const std::function<void()>& untimed = [] {}) {
  std::vector<double> wall;
  std::vector<double> cpu;
  double total = 0.0;
  while (wall.size() < 5 || total < min_time) {
    untimed();
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_s();
    f();
    cpu.push_back(thread_cpu_s() - cpu_start);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    total += wall.back();
  }
  return {median(wall), median(cpu)};
}

// Median time to write the file `p` with `write`, and its size [MB]. The
// last repeat's file is removed untimed, as `labrador run` writes new files.
std::pair<Timing, double> time_file(double min_time, const fs::path& p, const std::function<void()>& write) {
  const Timing t = median_time(min_time, write, [&] { fs::remove(p); });
  return {t, static_cast<double>(fs::file_size(p)) / 1e6};
}

int bench(const Options& o) {
  const io::LoadedScenario loaded = load_case(o.scenario_case);
  const Model& m = loaded.model;
  RunResult r = run(m);
  const bool all = o.only.empty();
  const Timing simulate = all ? median_time(o.min_time, [&] { r = run(m); }) : Timing{};
  const Recorder& rec = *r.recording;

  const fs::path dir = fs::temp_directory_path() / ("labrador-bench-outputs-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  nlohmann::ordered_json j;
  j["case"] = o.scenario_case;
  j["columns"] = rec.columns().size();
  j["rows"] = rec.rows();
  if (all) {
    j["simulate_s"] = simulate.wall_s;
    j["simulate_cpu_s"] = simulate.cpu_s;
  }
  if (all || o.only == "csv") {
    const fs::path csv_file = dir / "timeseries.csv";
    const auto [csv, csv_mb] = time_file(o.min_time, csv_file, [&] {
      std::ofstream out(csv_file, std::ios::binary | std::ios::trunc);
      io::write_timeseries_csv(rec, out);
      out.close();
      if (!out) throw std::runtime_error("cannot write " + csv_file.string());
    });
    j["csv_s"] = csv.wall_s;
    j["csv_cpu_s"] = csv.cpu_s;
    j["csv_mb"] = csv_mb;
    if (all) j["csv_over_simulate"] = csv.wall_s / simulate.wall_s;
  }
  if (all || o.only == "hdf5") {
    const std::string summary = io::summary_document(loaded, summarise(loaded.model, r)).dump(2) + '\n';
    const std::string resolved = io::resolved_scenario_toml(loaded.scenario, loaded.source);
    const fs::path h5_file = dir / "timeseries.h5";
    const auto [hdf5, hdf5_mb] =
        time_file(o.min_time, h5_file, [&] { io::write_timeseries_hdf5(rec, summary, resolved, h5_file); });
    j["hdf5_s"] = hdf5.wall_s;
    j["hdf5_cpu_s"] = hdf5.cpu_s;
    j["hdf5_mb"] = hdf5_mb;
    if (all) j["hdf5_over_simulate"] = hdf5.wall_s / simulate.wall_s;
  }
  fs::remove_all(dir);
  std::cout << j.dump() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  labrador::studies::keep_freed_memory();
  try {
    return bench(parse_options(argc, argv));
  } catch (const std::invalid_argument& e) {
    std::cerr << "labrador_bench_outputs: " << e.what()
              << "\nusage: labrador_bench_outputs [CASE] [--min-time SECONDS] [--only csv|hdf5]\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "labrador_bench_outputs: " << e.what() << "\n";
    return 2;
  }
}
