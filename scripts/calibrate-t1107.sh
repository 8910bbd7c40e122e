#!/usr/bin/env bash
# Re-derives the sand_layer parameters from the two RSSB T1107 calibration
# points (docs/model.md §Sand layer), then prints the predictions of the other
# three arrangements and their sensitivity to each parameter.
#
#   bash scripts/calibrate-t1107.sh [path/to/labrador]      (default: build/labrador)
#
# Calibration points (RE2018, RE2018b): no sanders — the train does not stop
# within 1,200 m; one fixed-rate sander at axle 3 — about 800 m.
# Fixed beforehand (estimates, docs/model.md): layer_max_boost Δμ_max = 0.10,
# layer_scale ρ_s = 2 g/m. Fitted: layer_retention r, by bisection, so that the
# axle-3 arrangement stops in 800 m. The no-sander point has no sand parameter
# to fit; it is checked, and it bounds the slip-energy cleaning law.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
labrador="${1:-$root/build/labrador}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

target=800        # m, one fixed sander at axle 3
target_error=50   # m, "about 800 m": the uncertainty given to the point
untreated_min=1200

# distance CASE CONDITIONING_LINES → stopping distance [m] of
# scenarios/library/t1107-CASE.toml with the conditioning table's law line
# replaced by CONDITIONING_LINES.
distance() {
  local file="$work/$1.toml"
  LINES="$2" awk '$0 == "law = \"sand_layer\"" { print ENVIRON["LINES"]; next } { print }' \
    "$root/scenarios/library/t1107-$1.toml" > "$file"
  "$labrador" run "$file" -o "$work/out" --force -q
  sed -n 's/.*"stopping_distance_m": \([0-9.eE+-]*\).*/\1/p' "$work/out/summary.json"
}

layer() {  # layer MAX_BOOST SCALE RETENTION → conditioning lines
  printf 'law = "sand_layer"\nlayer_max_boost = %s\nlayer_scale = "%s g/m"\nlayer_retention = %s' "$1" "$2" "$3"
}

# fit MAX_BOOST SCALE [TARGET] → r with the axle-3 stop at TARGET (bisection on
# [0.3, 1]: more sand left for the wheelsets behind shortens the stop).
fit() {
  local lo=0.3 hi=1.0 mid d i
  for ((i = 0; i < 14; ++i)); do
    mid=$(awk -v a="$lo" -v b="$hi" 'BEGIN { printf "%.6f", (a + b) / 2 }')
    d=$(distance fixed1 "$(layer "$1" "$2" "$mid")")
    if awk -v d="$d" -v t="${3:-$target}" 'BEGIN { exit !(d > t) }'; then lo=$mid; else hi=$mid; fi
  done
  awk -v a="$lo" -v b="$hi" 'BEGIN { printf "%.3f", (a + b) / 2 }'
}

boost=0.10
scale=2
echo "== Calibration point 1: no sanders (must not stop within $untreated_min m)"
none=$(distance none 'law = "sand_layer"')
printf 'none: %.1f m — %s\n' "$none" "$(awk -v d="$none" -v m="$untreated_min" 'BEGIN { print (d > m ? "consistent" : "INCONSISTENT") }')"

echo "== Calibration point 2: one fixed sander at axle 3 → $target m (Δμ_max = $boost, ρ_s = $scale g/m)"
r=$(fit "$boost" "$scale")
fixed1=$(distance fixed1 "$(layer "$boost" "$scale" "$r")")
printf 'layer_retention r = %s; fixed1 = %.1f m (residual %+.1f m)\n' "$r" "$fixed1" "$(awk -v d="$fixed1" -v t="$target" 'BEGIN { print d - t }')"
r_long=$(fit "$boost" "$scale" $((target + target_error)))
r_short=$(fit "$boost" "$scale" $((target - target_error)))
echo "r for $((target + target_error)) / $((target - target_error)) m: $r_long / $r_short"

cases="none fixed1 fixed2 variable1 variable2"
predict() {  # predict LABEL MAX_BOOST SCALE RETENTION → one table row
  local row="$1" c
  for c in $cases; do row="$row $(printf '%.0f' "$(distance "$c" "$(layer "$2" "$3" "$4")")")"; done
  echo "$row"
}

echo "== Predictions [m] (none fixed1 fixed2 variable1 variable2)"
predict "calibrated(Δμ_max=$boost,ρ_s=${scale}g/m,r=$r)" "$boost" "$scale" "$r"

echo "== Sensitivity: each estimate at the ends of its range, r re-fitted to $target m"
for b in 0.06 0.14; do
  rb=$(fit "$b" "$scale"); predict "Δμ_max=$b(r=$rb)" "$b" "$scale" "$rb"
done
for s in 1 4; do
  rs=$(fit "$boost" "$s"); predict "ρ_s=${s}g/m(r=$rs)" "$boost" "$s" "$rs"
done
echo "== Sensitivity: r for the calibration point's ±$target_error m"
predict "r=$r_long(${target}+${target_error}m)" "$boost" "$scale" "$r_long"
predict "r=$r_short(${target}-${target_error}m)" "$boost" "$scale" "$r_short"

echo "== Lawton's model (sand_only: +0.06 at the sanded wheelset, 50 % residual), same arrangements"
row="lawton"
for c in $cases; do row="$row $(printf '%.0f' "$(distance "$c" 'law = "sand_only"')")"; done
echo "$row"

echo "== Cleaning by slip energy (law = cleaning, cleaning_energy 5 kJ/m): the no-sander stop"
for cm in 0.01 0.02 0.03 0.05; do
  printf 'cleaning_max = %s: none %.0f m\n' "$cm" \
    "$(distance none "$(printf 'law = "cleaning"\ncleaning_max = %s\ncleaning_energy = 5000' "$cm")")"
done
