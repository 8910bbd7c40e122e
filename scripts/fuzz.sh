#!/usr/bin/env bash
# Fuzzes the scenario loader (fuzz/scenario_loader_fuzz.cpp) for a bounded time.
#
#   bash scripts/fuzz.sh [SECONDS]     (default 300)
#
# Builds build-fuzz/ with clang, libFuzzer, AddressSanitizer and
# UndefinedBehaviorSanitizer (LABRADOR_FUZZ=ON), seeds the corpus with every
# scenario of scenarios/ (each input is tried as TOML and as JSON), and runs
# the fuzzer for SECONDS on all cores but one.
# New inputs are kept in build-fuzz/corpus/ (a later run starts from them);
# a finding is written as build-fuzz/findings/crash-*, leak-*, timeout-* or
# oom-*, and the script exits non-zero. Reproduce one with
#   build-fuzz/fuzz/scenario_loader_fuzz build-fuzz/findings/crash-…
set -euo pipefail
seconds="${1:-300}"
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-fuzz"

cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLABRADOR_FUZZ=ON -DLABRADOR_TESTS=OFF -DLABRADOR_BENCH=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target scenario_loader_fuzz

mkdir -p "$build/corpus" "$build/seeds" "$build/findings"
find "$root/scenarios" -name '*.toml' -exec cp {} "$build/seeds/" \;

jobs=$(( $(nproc) > 1 ? $(nproc) - 1 : 1 ))
# -timeout: an input that takes 10 s is a hang; -rss_limit_mb: one that needs
# 2 GB is a resource bound gone missing; -max_len: scenarios are small.
"$build/fuzz/scenario_loader_fuzz" "$build/corpus" "$build/seeds" \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
  -fork="$jobs" -ignore_crashes=0 -artifact_prefix="$build/findings/" -print_final_stats=1
