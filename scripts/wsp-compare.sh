#!/usr/bin/env bash
# The shipped WSP controllers side by side through `labrador wsp-test`
# (docs/wsp.md §4.1): Class 158 2-car from 90 mph and Class 387 4-car from
# 110 mph, valves and air as fitted, each controller through the same
# programme (the same drawn runs). Prints the Markdown table docs/wsp.md
# shows; with --figures, also copies each programme's plots of the constant
# low-adhesion emergency stop at 120 km/h (its speeds and valve states) to
# docs/figures/wsp-<train>-<controller>-{speed,valves}.svg.
#
#   bash scripts/wsp-compare.sh [LABRADOR] [--figures]     (default build/labrador)
set -euo pipefail
cd "$(dirname "$0")/.."
labrador=$(realpath "${1:-build/labrador}")
figures=${2:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "| train | controller | cases passed | Kwet 120 km/h | Kwet v_max | air used, v_max low [m³] | lowest reservoir [bar] | safety trips | longest lock [s] |"
echo "|---|---|---|---|---|---|---|---|---|"
for train in "class158-tare:90 mph:Class 158:class158" "class387:110 mph:Class 387:class387"; do
  IFS=: read -r preset speed label short <<<"$train"
  for controller in paper slip_deceleration peak_seeking; do
    cat >"$tmp/base.toml" <<TOML
name = "$label, WSP $controller, valves as fitted"
[train]
preset = "$preset"
all_vehicles.wsp = { enabled = true, controller = "$controller", valves = { enabled = true } }
[environment]
initial_speed = "$speed"
brake_demand = { demand = "emergency" }
TOML
    "$labrador" wsp-test "$tmp/base.toml" -q --force -o "$tmp/out" >/dev/null || [ $? -eq 4 ]
    python3 - "$tmp/out/wsp-test.csv" "$label" "$controller" <<'PY'
import csv, sys
rows = {r["case"]: r for r in csv.DictReader(open(sys.argv[1]))}
passed = sum(r["passed"] == "yes" for r in rows.values())
low = [r for k, r in rows.items() if not k.endswith("-dry")]
lowest = min(float(r["lowest_reservoir_bar"]) for r in low)
trips = max(float(r["safety_trips"]) for r in low)
lock = max(float(r["longest_lock_s"]) for r in low)
k120 = float(rows["120kmh-emergency-low"]["kwet"])
kmax = float(rows["vmax-emergency-low"]["kwet"])
air = float(rows["vmax-emergency-low"]["air_used_m3"])
print(f"| {sys.argv[2]} | {sys.argv[3]} | {passed}/{len(rows)} | {k120:.2f} | {kmax:.2f} | {air:.2f} | {lowest:.2f} | {trips:.0f} | {lock:.1f} |")
PY
    if [ "$figures" = "--figures" ]; then
      for f in speed valves; do
        cp "$tmp/out/figure-120kmh-emergency-low-$f.svg" "docs/figures/wsp-$short-${controller//_/-}-$f.svg"
      done
    fi
  done
done
