#!/usr/bin/env python3
"""timeseries.h5 read from Python as README shows (h5py and pandas), against
timeseries.csv, summary.json and scenario.resolved.toml of the same run.

    read_hdf5.py LABRADOR_EXE

Runs the built-in default scenario twice (--format csv, --format hdf5) into a
temporary directory; exits 0 when every dataset equals its CSV column bit for
bit, the CSV header is "<dataset> [<unit attribute>]", every dataset has a
meaning, and the stored summary and scenario are the files written beside it.
"""
import json
import pathlib
import subprocess
import sys
import tempfile

import h5py
import numpy as np
import pandas as pd


def main(exe):
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp)
        for fmt in ("csv", "hdf5"):
            subprocess.run([exe, "run", "-q", "--format", fmt, "-o", str(out / fmt)], check=True)

        # As in README.
        with h5py.File(out / "hdf5" / "timeseries.h5", "r") as f:
            ts = pd.DataFrame({name: f["timeseries"][name][:] for name in f["timeseries"]})
            units = {name: f["timeseries"][name].attrs["unit"] for name in f["timeseries"]}
            meanings = {name: f["timeseries"][name].attrs["meaning"] for name in f["timeseries"]}
            summary = json.loads(f["summary"][()])
            scenario = f["scenario"].asstr()[()]

        csv = pd.read_csv(out / "csv" / "timeseries.csv", float_precision="round_trip")
        problems = []
        header = [f"{name} [{units[name]}]" for name in ts.columns]
        if header != list(csv.columns):
            problems.append("CSV header differs from the datasets and their units")
        elif not np.array_equal(ts.to_numpy().view(np.uint64), csv.to_numpy().view(np.uint64)):
            problems.append("a dataset differs from its CSV column")
        if ts.columns[0] != "time" or len(ts) < 2:
            problems.append(f"expected a time column first and rows, got {list(ts.columns[:3])}, {len(ts)} rows")
        if not all(isinstance(m, str) and m for m in meanings.values()):
            problems.append("a dataset without a meaning")
        if summary != json.loads((out / "hdf5" / "summary.json").read_text()):
            problems.append("/summary differs from summary.json")
        if scenario != (out / "hdf5" / "scenario.resolved.toml").read_text():
            problems.append("/scenario differs from scenario.resolved.toml")
        for p in problems:
            print("read_hdf5.py:", p, file=sys.stderr)
        if not problems:
            print(f"read_hdf5.py: {len(ts.columns)} datasets × {len(ts)} rows equal to timeseries.csv")
        return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
