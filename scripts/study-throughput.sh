#!/usr/bin/env bash
# Study throughput (README "Performance", docs/performance.md): a 10,000-run Monte Carlo
# of the default 2-car scenario (μ0 of its low-adhesion section lognormal
# about 0.06, notch 3 or emergency), run by `labrador study`, writing the
# whole output directory (runs.csv, runs.h5, statistics, report), on 1 and on
# 2 threads. Target: under 2 minutes on a 2-core machine.
#
#   bash scripts/study-throughput.sh [LABRADOR] [SAMPLES]
#   bash scripts/study-throughput.sh [LABRADOR] [SAMPLES] callgrind
#
# The second form counts instructions instead (valgrind's callgrind, one
# thread; SAMPLES 40 is enough): per run, and the share of a run that the
# adhesion utilisation's peak search takes — target at most 10 %. Counts do
# not depend on the machine's load.
#
# LABRADOR defaults to build/labrador, SAMPLES to 10000. For each thread count
# it prints wall time, CPU time (user + system, from /usr/bin/time or bash's
# times), runs per second, CPU ms per run, and the load average before the
# run, as a Markdown table row: on a shared machine the wall time depends on
# the load, the CPU time much less. Then the targets, PASS or MISS: at most
# 4 CPU ms a run, 10,000 runs in at most 20 s on 2 threads (the 2-thread
# wall time scaled to 10,000 runs), and runs.csv identical on 1 and 2
# threads. Writes only under a temporary directory.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=$(realpath "${1:-build/labrador}")
samples=${2:-10000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/throughput.toml" <<STUDY
name = "Throughput: $samples runs of the default scenario"
base = "default"
kind = "monte_carlo"
samples = $samples
seed = 10
overrun_limit = "1200 m"
[[vary]]
key = "environment.adhesion[1].mu0"
distribution = "lognormal"
median = 0.06
sigma = 0.4
[[vary]]
key = "environment.brake_demand.demand"
distribution = "choice"
values = ["notch 3", "emergency"]
STUDY
if [[ ${3:-} == callgrind ]]; then
  valgrind --tool=callgrind --callgrind-out-file="$work/callgrind.out" \
    "$exe" study "$work/throughput.toml" -q -j 1 -o "$work/out" 2>/dev/null
  # Inclusive instructions of a function, summed over its entries ("???:name(").
  inclusive() {
    callgrind_annotate --inclusive=yes "$work/callgrind.out" 2>/dev/null |
      awk -v f="$1" 'index($0, f) { gsub(",", "", $1); n += $1 } END { print n + 0 }'
  }
  run=$(inclusive "labrador::studies::run_of_study(")
  peak=$(inclusive "labrador::adhesion_utilisation(")
  simulation=$(inclusive "labrador::run(labrador::Model const&")
  awk -v r="$run" -v p="$peak" -v s="$simulation" -v n="$samples" 'BEGIN {
    printf "instructions a run: %.1f M, of which the simulation %.1f M (%.1f %%) and the adhesion utilisation %.2f M (%.1f %%)\n",
      r / n / 1e6, s / n / 1e6, 100 * s / r, p / n / 1e6, 100 * p / r
    printf "- peak search ≤ 10 %% of a run: %s\n", (p <= 0.1 * r ? "PASS" : "MISS") }'
  exit 0
fi
echo "| threads | runs | wall s | CPU s (user+sys) | runs/s | CPU ms/run | load average before |"
echo "|---|---|---|---|---|---|---|"
for threads in 1 2; do
  load=$(cut -d' ' -f1-3 /proc/loadavg)
  start=$(date +%s.%N)
  # CPU time of the child alone: bash's `times` after the run.
  ( "$exe" study "$work/throughput.toml" -q -j "$threads" -o "$work/out-$threads"; times ) >"$work/times-$threads"
  end=$(date +%s.%N)
  cpu=$(tail -1 "$work/times-$threads" | awk '{
    split($1, u, /[ms]/); split($2, s, /[ms]/); print u[1] * 60 + u[2] + s[1] * 60 + s[2] }')
  rows=$(($(wc -l <"$work/out-$threads/runs.csv") - 1))
  wall=$(echo "$end - $start" | bc)
  awk -v t="$threads" -v n="$rows" -v w="$wall" -v c="$cpu" -v l="$load" \
    'BEGIN { printf "| %d | %d | %.1f | %.1f | %.0f | %.1f | %s |\n", t, n, w, c, n / w, 1000 * c / n, l }'
  echo "$rows $wall $cpu" >"$work/figures-$threads"
done
verdict() { if [[ $1 == 1 ]]; then echo PASS; else echo MISS; fi; }
read -r rows wall cpu <"$work/figures-2"
echo
echo "Targets (2 threads):"
echo "- CPU per run ≤ 4 ms: $(verdict "$(awk -v c="$cpu" -v n="$rows" 'BEGIN { print (1000 * c / n <= 4) }')")" \
  "($(awk -v c="$cpu" -v n="$rows" 'BEGIN { printf "%.2f", 1000 * c / n }') ms)"
echo "- 10,000 runs ≤ 20 s: $(verdict "$(awk -v w="$wall" -v n="$rows" 'BEGIN { print (w * 10000 / n <= 20) }')")" \
  "($(awk -v w="$wall" -v n="$rows" 'BEGIN { printf "%.1f", w * 10000 / n }') s)"
if cmp -s "$work/out-1/runs.csv" "$work/out-2/runs.csv"; then
  echo "- runs.csv identical on 1 and 2 threads: PASS"
else
  echo "- runs.csv identical on 1 and 2 threads: MISS"
fi
