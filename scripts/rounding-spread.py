"""The noise floor of a stop: how far its stopping distance moves under
changes at rounding level (docs/model.md, "Rounding-level spread of a stop").

For every scenario file under scenarios/ (library, benchmark, the default;
not the studies' or presets'), the resolved scenario is run N times with
every vehicle's mass multiplied by (1 + k·10⁻¹²), k = 0 … N−1: a change of
the wheel loads, and so of every creep force, of the size a reordering of
the Polach kernel's arithmetic makes, far below any physical meaning. A stop without WSP activity moves by as little; under WSP
a release is a threshold on a sampled slide, so such a change can move a
release by one controller sample and the stop by centimetres. The table
gives, per scenario, the WSP releases of the unperturbed stop and the spread
(max − min, and standard deviation) of the stopping distance relative to it.

    PYTHONPATH=build/python /usr/bin/python3 scripts/rounding-spread.py [N]
"""
import pathlib
import re
import statistics
import sys

import labrador

N = int(sys.argv[1]) if len(sys.argv) > 1 else 32
root = pathlib.Path(__file__).resolve().parent.parent / "scenarios"
files = [root / "default.toml"] + sorted((root / "library").glob("*.toml")) + sorted((root / "benchmark").glob("*.toml"))
mass_line = re.compile(r"^(\s*mass = )(.*)$", re.M)

print("| scenario | WSP releases | stopping distance [m] | spread (max − min), relative | standard deviation, relative |")
print("|---|---|---|---|---|")
for f in files:
    base = labrador.load(str(f))
    text = base.resolved_toml()
    texts = [mass_line.sub(lambda m: f"{m.group(1)}{float(m.group(2)) * (1 + k * 1e-12)!r}", text) for k in range(N)]
    results = labrador.run_many(texts, outputs=["speed"])
    d = [r.summary.stopping_distance_m for r in results]
    releases = sum(c.releases for c in results[0].summary.wsp.channels)
    spread = (max(d) - min(d)) / d[0]
    sd = statistics.pstdev(d) / d[0]
    name = f.relative_to(root).with_suffix("")
    print(f"| {name} | {releases} | {d[0]:.2f} | {spread:.1e} | {sd:.1e} |")
