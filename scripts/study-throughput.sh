#!/usr/bin/env bash
# Study throughput (README "Performance", docs/performance.md): a 10,000-run Monte Carlo
# of the default 2-car scenario (μ0 of its low-adhesion section lognormal
# about 0.06, notch 3 or emergency), run by `labrador study`, writing the
# whole output directory (runs.csv, runs.h5, statistics, report), on 1 and on
# 2 threads. Target: under 2 minutes on a 2-core machine.
#
#   bash scripts/study-throughput.sh [LABRADOR] [SAMPLES]
#
# LABRADOR defaults to build/labrador, SAMPLES to 10000. For each thread count
# it prints wall time, CPU time (user + system, from /usr/bin/time or bash's
# times), runs per second, CPU ms per run, and the load average before the
# run, as a Markdown table row: on a shared machine the wall time depends on
# the load, the CPU time much less. Writes only under a temporary directory.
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
  awk -v t="$threads" -v n="$rows" -v w="$(echo "$end - $start" | bc)" -v c="$cpu" -v l="$load" \
    'BEGIN { printf "| %d | %d | %.1f | %.1f | %.0f | %.1f | %s |\n", t, n, w, c, n / w, 1000 * c / n, l }'
done
cmp -s "$work/out-1/runs.csv" "$work/out-2/runs.csv" && echo "runs.csv identical on 1 and 2 threads"
