#!/usr/bin/env bash
# Performance benchmarks of labrador (README.md "Performance", docs/performance.md):
#
#   bash scripts/bench.sh
#
# Builds the benchmarks (Release, in $BUILD_DIR, default build-bench/) if needed,
# runs the whole-stop benchmark labrador_bench_stop for 1, 2, 4, 8 and 12 cars and
# the 4-car EMU (scenarios/benchmark/; each case in its own process so the peak
# memory is the case's own, pinned to one core with taskset where available),
# what writing the 4-car stop's time series costs (labrador_bench_outputs, and
# whole `labrador run` processes writing CSV and HDF5), start-up and whole
# processes of the default scenario (labrador_bench_process: CPU time of each
# process, against the floor of a static process that only exits), then the
# Google Benchmark micro-benchmarks, and prints Markdown tables and the issue's
# targets, each PASS or MISS with the measured value. Nothing is
# written to the source tree; timings are not part of the tests (noisy machines).
#
# The stop cases run in rounds (each round every case once) and each case's
# row is its median round: where a virtual machine's speed changes between
# minutes, every case then sees the same mix of fast and slow minutes, and the
# targets comparing cases (linear, flat) compare like with like.
#
# Environment: BUILD_DIR (build directory), BENCH_MIN_TIME (seconds of repeats
# per stop case and round, default 1), BENCH_ROUNDS (default 3),
# MICRO_MIN_TIME (per micro-benchmark, default 0.2).
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=${BUILD_DIR:-build-bench}
stop_min_time=${BENCH_MIN_TIME:-1}
rounds=${BENCH_ROUNDS:-3}
micro_min_time=${MICRO_MIN_TIME:-0.2}

# Build (Release) if needed: configure a fresh directory, else check its type.
if [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DLABRADOR_BENCH=ON -DLABRADOR_TESTS=OFF >&2
else
  build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build_dir/CMakeCache.txt")
  if [[ "$build_type" != Release ]]; then
    echo "bench.sh: $build_dir is a '$build_type' build; benchmarks need Release (set BUILD_DIR)" >&2
    exit 2
  fi
fi
cmake --build "$build_dir" -j"$(nproc)" --target labrador_bench_stop labrador_bench_micro labrador_bench_outputs \
  labrador_bench_process labrador_cli >&2

pin=()
if command -v taskset >/dev/null 2>&1; then pin=(taskset -c 0); fi

# One field of a flat JSON line: json_field LINE KEY.
json_field() { sed -n "s/.*\"$2\":\([^,}]*\).*/\1/p" <<<"$1" | tr -d '"'; }

cases=(1 2 4 8 12 emu4-4car)
declare -A rounds_of result
for ((r = 1; r <= rounds; r++)); do
  for c in "${cases[@]}"; do
    echo "bench.sh: whole stop, round $r of $rounds, case $c ..." >&2
    rounds_of[$c]+="$("${pin[@]}" "$build_dir/labrador_bench_stop" "$c" --min-time "$stop_min_time")"$'\n'
  done
done
# A case's median round by ns per wheelset-step (the lower middle of an even count).
for c in "${cases[@]}"; do
  result[$c]=$(while IFS= read -r line; do
    if [[ -n "$line" ]]; then printf '%s %s\n' "$(json_field "$line" ns_per_wheelset_step)" "$line"; fi
  done <<<"${rounds_of[$c]}" | sort -g | sed -n "$(((rounds + 1) / 2))p" | cut -d' ' -f2-)
done

echo "bench.sh: writing the time series ..." >&2
outputs=$("${pin[@]}" "$build_dir/labrador_bench_outputs" 4 --min-time "$stop_min_time")
# Whole processes: median of 5 `labrador run` of the 4-car stop, load to files
# written; wall and CPU (user + system) seconds.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
whole_run() {
  local runs=() TIMEFORMAT='%R %U %S'
  for _ in 1 2 3 4 5; do
    runs+=("$({ time "${pin[@]}" "$build_dir/labrador" run scenarios/benchmark/stop-4car.toml -q --force \
                 --format "$1" -o "$tmp/$1" >/dev/null; } 2>&1)")
  done
  printf '%s\n' "${runs[@]}" | awk '{ print $1, $2 + $3 }' | sort -g | sed -n 3p
}
whole_csv=$(whole_run csv)
whole_hdf5=$(whole_run hdf5)

echo "bench.sh: start-up and whole processes ..." >&2
process() { "${pin[@]}" "$build_dir/labrador_bench_process" "$@"; }
floor=$(process --runs 50 -- "$build_dir/labrador_bench_process" --exit)
startup=$(process --runs 50 -- "$build_dir/labrador" check scenarios/default.toml)
whole_speed=$(process --runs 20 -- "$build_dir/labrador" run --set 'simulation.outputs=["speed"]' -q --force \
  -o "$tmp/speed")

# The WSP test programme (docs/wsp.md §4) on all cores, unpinned: a whole
# `labrador wsp-test` of the 2-car Class 158 (exit 4, a failed case, is a result).
echo "bench.sh: the WSP test programme ..." >&2
wsp_test=$("$build_dir/labrador_bench_process" --runs 3 -- sh -c \
  "'$build_dir/labrador' wsp-test -q --force -o '$tmp/wsp-test' >/dev/null || [ \$? -eq 4 ]")

echo "bench.sh: micro-benchmarks ..." >&2
micro=$("${pin[@]}" "$build_dir/labrador_bench_micro" --benchmark_min_time="$micro_min_time" 2>&1)

cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
echo "## Whole stop: 100 mph, emergency, μ0 = 0.05, WSP and sanding, 50 Hz recording"
echo
echo "Machine: $(nproc) cores, ${cpu:-unknown CPU}; ${pin[*]:-unpinned}, one thread; $(date -u +%Y-%m-%d)."
echo
echo "| cars | wheelsets | simulated s | wall ms/stop | real-time factor | ns/wheelset-step | stops/min/core | peak MB |"
echo "|---|---|---|---|---|---|---|---|"
for c in "${cases[@]}"; do
  line=${result[$c]}
  label=$(json_field "$line" cars)
  [[ "$c" == emu4-4car ]] && label="$label (emu4, dynamic brake)"
  awk -v label="$label" -v ws="$(json_field "$line" wheelsets)" -v sim="$(json_field "$line" simulated_s)" \
      -v wall="$(json_field "$line" wall_s_per_stop)" -v rtf="$(json_field "$line" real_time_factor)" \
      -v ns="$(json_field "$line" ns_per_wheelset_step)" -v spm="$(json_field "$line" stops_per_minute_per_core)" \
      -v mb="$(json_field "$line" peak_rss_mb)" \
      'BEGIN { printf "| %s | %d | %.1f | %.1f | %.0f | %.0f | %.0f | %.1f |\n", label, ws, sim, wall * 1000, rtf, ns, spm, mb }'
done

rtf4=$(json_field "${result[4]}" real_time_factor)
wall4=$(json_field "${result[4]}" wall_s_per_stop)
wall12=$(json_field "${result[12]}" wall_s_per_stop)
mb4=$(json_field "${result[4]}" peak_rss_mb)
check() { awk -v ok="$2" -v what="$1" -v value="$3" 'BEGIN { printf "- %s: %s (%s)\n", what, ok ? "PASS" : "MISS", value }'; }
echo
echo "Targets (one core):"
echo
check "4-car real-time factor ≥ 2000 (aim 10,000)" "$(awk -v r="$rtf4" 'BEGIN { print (r >= 2000) }')" \
  "$(awk -v r="$rtf4" 'BEGIN { printf "%.0f×", r }')"
check "12-car cost ≤ 3.3 × 4-car (linear in wheelsets: 3.0)" "$(awk -v a="$wall12" -v b="$wall4" 'BEGIN { print (a <= 3.3 * b) }')" \
  "$(awk -v a="$wall12" -v b="$wall4" 'BEGIN { printf "%.2f×", a / b }')"
check "4-car peak memory < 50 MB" "$(awk -v m="$mb4" 'BEGIN { print (m < 50) }')" \
  "$(awk -v m="$mb4" 'BEGIN { printf "%.1f MB", m }')"
ns1=$(json_field "${result[1]}" ns_per_wheelset_step)
ns12=$(json_field "${result[12]}" ns_per_wheelset_step)
check "target: 4-car real-time factor ≥ 10,000" "$(awk -v r="$rtf4" 'BEGIN { print (r >= 10000) }')" \
  "$(awk -v r="$rtf4" 'BEGIN { printf "%.0f×", r }')"
ratio4=$(json_field "${result[4]}" wheelset_step_per_polach)
check "target: 4-car wheelset-step ≤ 1.4 × one Polach evaluation (same binary, same run)" \
  "$(awk -v r="$ratio4" 'BEGIN { print (r <= 1.4) }')" \
  "$(awk -v r="$ratio4" -v p="$(json_field "${result[4]}" ns_per_polach_evaluation)" \
    'BEGIN { printf "%.2f× of %.1f ns", r, p }')"
check "target: cost per wheelset-step flat from 1 to 12 cars within 10 %" \
  "$(awk -v a="$ns1" -v b="$ns12" 'BEGIN { r = a / b; print (r <= 1.1 && r >= 1 / 1.1) }')" \
  "$(awk -v a="$ns1" -v b="$ns12" 'BEGIN { printf "1 car %.0f ns, 12 cars %.0f ns", a, b }')"

echo
echo "## Writing the time series: 4-car stop, every signal at 50 Hz"
echo
echo "$(json_field "$outputs" columns) columns × $(json_field "$outputs" rows) rows; medians of repeats, wall and the thread's CPU time."
echo
echo "| | wall ms | CPU ms | CPU × simulation | MB |"
echo "|---|---|---|---|---|"
awk -v sim="$(json_field "$outputs" simulate_s)" -v csv="$(json_field "$outputs" csv_s)" \
    -v h5="$(json_field "$outputs" hdf5_s)" -v sim_cpu="$(json_field "$outputs" simulate_cpu_s)" \
    -v csv_cpu="$(json_field "$outputs" csv_cpu_s)" -v h5_cpu="$(json_field "$outputs" hdf5_cpu_s)" \
    -v csv_mb="$(json_field "$outputs" csv_mb)" -v h5_mb="$(json_field "$outputs" hdf5_mb)" \
    -v whole_csv="$whole_csv" -v whole_h5="$whole_hdf5" 'BEGIN {
  split(whole_csv, wc, " "); split(whole_h5, wh, " ")
  printf "| simulation (run(), recorded in memory) | %.1f | %.1f | 1 | |\n", sim * 1000, sim_cpu * 1000
  printf "| write timeseries.csv | %.1f | %.1f | %.2f | %.1f |\n", csv * 1000, csv_cpu * 1000, csv_cpu / sim_cpu, csv_mb
  printf "| write timeseries.h5 | %.1f | %.1f | %.2f | %.1f |\n", h5 * 1000, h5_cpu * 1000, h5_cpu / sim_cpu, h5_mb
  printf "| whole `labrador run`, CSV | %.0f | %.0f | | |\n", wc[1] * 1000, wc[2] * 1000
  printf "| whole `labrador run`, HDF5 | %.0f | %.0f | | |\n", wh[1] * 1000, wh[2] * 1000
}'
echo
h5_ratio=$(awk -v a="$(json_field "$outputs" hdf5_cpu_s)" -v b="$(json_field "$outputs" simulate_cpu_s)" 'BEGIN { print a / b }')
check "writing every signal as HDF5 ≤ 25 % of the simulation (CPU)" "$(awk -v r="$h5_ratio" 'BEGIN { print (r <= 0.25) }')" \
  "$(awk -v r="$h5_ratio" 'BEGIN { printf "%.0f %%", r * 100 }')"

echo
echo "## Start-up and whole process: the default scenario (2 cars, 90 mph, wet patch)"
echo
echo "labrador_bench_process: medians over the runs of each process's CPU time (user + system), wall time and minor page faults."
echo
echo "| process | runs | CPU ms | wall ms | page faults |"
echo "|---|---|---|---|---|"
process_row() {
  awk -v what="$1" -v n="$(json_field "$2" runs)" -v cpu="$(json_field "$2" cpu_ms)" -v wall="$(json_field "$2" wall_ms)" \
      -v faults="$(json_field "$2" page_faults)" 'BEGIN { printf "| %s | %d | %.2f | %.2f | %d |\n", what, n, cpu, wall, faults }'
}
process_row "a static process that only exits (the floor)" "$floor"
process_row "\`labrador check scenarios/default.toml\`: all before the first step but the output directory" "$startup"
process_row "\`labrador run\` of the default, only \`speed\` recorded" "$whole_speed"
echo
startup_ms=$(json_field "$startup" cpu_ms)
whole_ms=$(json_field "$whole_speed" cpu_ms)
check "target: start-up ≤ 3 ms (CPU)" "$(awk -v t="$startup_ms" 'BEGIN { print (t <= 3) }')" \
  "$(awk -v t="$startup_ms" -v f="$(json_field "$floor" cpu_ms)" 'BEGIN { printf "%.2f ms, %.2f ms above the floor", t, t - f }')"
check "target: whole process, default with only speed recorded, ≤ 10 ms (CPU)" "$(awk -v t="$whole_ms" 'BEGIN { print (t <= 10) }')" \
  "$(awk -v t="$whole_ms" 'BEGIN { printf "%.1f ms", t }')"

echo
echo "## The WSP test programme: \`labrador wsp-test\` of the 2-car Class 158, all $(nproc) cores"
echo
process_row "\`labrador wsp-test\` (16 cases, 64 runs)" "$wsp_test"
wsp_wall_s=$(awk -v t="$(json_field "$wsp_test" wall_ms)" 'BEGIN { print t / 1000 }')
check "target: whole programme for one controller on a 2-car train < 10 s (wall)" \
  "$(awk -v t="$wsp_wall_s" 'BEGIN { print (t < 10) }')" "$(awk -v t="$wsp_wall_s" 'BEGIN { printf "%.2f s", t }')"

echo
echo "## Micro-benchmarks"
echo
echo '```'
echo "$micro"
echo '```'
echo
echo "Raw results (labrador_bench_stop JSON):"
echo
echo '```'
for c in "${cases[@]}"; do echo "${result[$c]}"; done
echo "$outputs"
echo "$floor"
echo "$startup"
echo "$whole_speed"
echo "$wsp_test"
echo '```'
