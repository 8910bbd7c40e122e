#!/usr/bin/env bash
# Compare-study throughput (README "Performance"): the shipped worked example,
# scenarios/studies/class158-autumn-sander-vs-wsp.toml — 6 configurations × 3
# model variants × 400 draws, 7,200 runs of the 2-car leaf-patch stop —
# run by `labrador study` on 2 threads, writing the whole output directory
# (runs.csv, runs.h5, comparison.csv, verdict.txt, report). Target: 4,800
# runs (6 × 2 × 400) under 60 s on a 2-core machine, so these 7,200 under 90 s.
#
#   bash scripts/compare-throughput.sh [LABRADOR] [THREADS]
#
# Prints wall time, CPU time (user + system, bash's times), runs per second,
# CPU ms per run, the peak resident memory (/usr/bin/time when installed) and
# the load average before the run, as a Markdown table row: on a shared
# machine the wall time depends on the load, the CPU time much less. Writes
# only under a temporary directory.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=$(realpath "${1:-build/labrador}")
threads=${2:-2}
study=scenarios/studies/class158-autumn-sander-vs-wsp.toml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
timer=()
[ -x /usr/bin/time ] && timer=(/usr/bin/time -f "%M" -o "$work/peak")
echo "| threads | runs | wall s | CPU s (user+sys) | runs/s | CPU ms/run | peak MB | load average before |"
echo "|---|---|---|---|---|---|---|---|"
load=$(cut -d' ' -f1-3 /proc/loadavg)
start=$(date +%s.%N)
( "${timer[@]}" "$exe" study "$study" -q -j "$threads" -o "$work/out"; times ) >"$work/times"
end=$(date +%s.%N)
cpu=$(tail -1 "$work/times" | awk '{
  split($1, u, /[ms]/); split($2, s, /[ms]/); print u[1] * 60 + u[2] + s[1] * 60 + s[2] }')
peak=$([ -f "$work/peak" ] && awk '{ printf "%.0f", $1 / 1024 }' "$work/peak" || echo "-")
rows=$(($(wc -l <"$work/out/runs.csv") - 1))
awk -v t="$threads" -v n="$rows" -v w="$(echo "$end - $start" | bc)" -v c="$cpu" -v p="$peak" -v l="$load" \
  'BEGIN { printf "| %d | %d | %.1f | %.1f | %.0f | %.1f | %s | %s |\n", t, n, w, c, n / w, 1000 * c / n, p, l }'
