#!/usr/bin/env python3
"""A study's runs.h5 read from Python (h5py and pandas), against runs.csv and
study.resolved.toml of the same study.

    read_runs_hdf5.py LABRADOR_EXE

Runs a small grid over the built-in leaf patch into a temporary directory;
exits 0 when runs.h5 has a dataset per column of runs.csv, in its order, each
numeric one equal to its CSV column bit for bit (NaN where the cell is empty),
the text ones equal as text, the measures carry their SI unit attribute and
/study is study.resolved.toml.
"""
import pathlib
import subprocess
import sys
import tempfile

import h5py
import numpy as np
import pandas as pd

STUDY = """
base = "class158-leaf-patch"
kind = "grid"
[set]
"environment.initial_speed" = "30 mph"
[[vary]]
key = "environment.adhesion[1].mu0"
values = [0.02, 0.08]
[[vary]]
key = "environment.brake_demand.demand"
values = ["notch 3", "emergency"]
"""


def main(exe):
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp)
        (out / "grid.toml").write_text(STUDY)
        subprocess.run([exe, "study", str(out / "grid.toml"), "-q", "-o", str(out / "grid")], check=True)
        with h5py.File(out / "grid" / "runs.h5", "r") as f:
            runs = f["runs"]
            table = pd.DataFrame({k: runs[k].asstr()[()] if runs[k].dtype.kind == "O" else runs[k][()] for k in runs})
            units = {k: runs[k].attrs.get("unit") for k in runs}
            study = f["study"].asstr()[()]

        csv = pd.read_csv(out / "grid" / "runs.csv", dtype=str, keep_default_na=False)
        problems = []
        if list(table.columns) != list(csv.columns):
            problems.append(f"columns differ: {list(table.columns)[:5]} … against {list(csv.columns)[:5]} …")
        else:
            for name in csv.columns:
                h5 = table[name]
                if h5.dtype == object:
                    same = list(h5) == list(csv[name])
                else:
                    expected = np.array([float(x) if x else np.nan for x in csv[name]])
                    same = np.array_equal(h5.to_numpy().view(np.uint64), expected.view(np.uint64))
                if not same:
                    problems.append(f"column {name} differs from runs.csv")
        if len(table) != 4:
            problems.append(f"expected 4 runs, got {len(table)}")
        if units.get("stopping_distance_m") != "m" or units.get("energy_J.friction_brake") != "J":
            problems.append(f"units: {units.get('stopping_distance_m')!r}, {units.get('energy_J.friction_brake')!r}")
        if study != (out / "grid" / "study.resolved.toml").read_text():
            problems.append("/study differs from study.resolved.toml")
        for p in problems:
            print("read_runs_hdf5.py:", p, file=sys.stderr)
        if not problems:
            print(f"read_runs_hdf5.py: {len(table.columns)} datasets × {len(table)} runs equal to runs.csv")
        return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
