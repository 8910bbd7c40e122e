#!/usr/bin/python3
"""Makes scenarios/studies/measured-run.csv, the "measured" stop of the shipped
calibration study (docs/studies.md): the Class 158 low-adhesion stop without
WSP run at mu0 = 0.07, its speed and distance taken every 0.5 s with seeded
Gaussian noise (0.05 m/s, 0.5 m), as a speed probe and odometer would give.

    /usr/bin/python3 scripts/make-measured-run.py build/labrador
"""
import csv
import pathlib
import random
import subprocess
import sys
import tempfile

labrador = sys.argv[1] if len(sys.argv) > 1 else "build/labrador"
out = pathlib.Path(__file__).resolve().parent.parent / "scenarios" / "studies" / "measured-run.csv"
rng = random.Random(2026)
with tempfile.TemporaryDirectory() as tmp:
    subprocess.run([labrador, "run", "class158-low-adhesion-no-wsp", "--set", "environment.adhesion[1].mu0=0.07",
                    "--set", "simulation.outputs=[\"speed\", \"position\"]", "-o", tmp + "/run", "--force", "-q"],
                   check=True)
    with open(tmp + "/run/timeseries.csv", newline="") as f:
        rows = list(csv.DictReader(f))
start = float(rows[0]["position [m]"])
with open(out, "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(["time_s", "speed_mps", "distance_m"])
    for row in rows:
        t = float(row["time [s]"])
        if abs(t * 2 - round(t * 2)) > 1e-6:
            continue
        speed = max(0.0, float(row["speed [m/s]"]) + rng.gauss(0, 0.05))
        distance = float(row["position [m]"]) - start + rng.gauss(0, 0.5)
        w.writerow([f"{t:.1f}", f"{speed:.3f}", f"{distance:.2f}"])
