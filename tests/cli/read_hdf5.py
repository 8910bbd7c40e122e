#!/usr/bin/env python3
"""timeseries.h5 read from Python as docs/cli.md shows (h5py and pandas), against
timeseries.csv, summary.json and scenario.resolved.toml of the same run.

    read_hdf5.py LABRADOR_EXE

Runs the built-in default scenario twice (--format csv, --format hdf5) into a
temporary directory; exits 0 when the datasets, a 2-D one split into the
columns its `columns` attribute names, equal the CSV's columns bit for bit in
the CSV's order, the CSV header is "<column> [<unit attribute>]", every
dataset has a meaning, and the stored summary and scenario are the files
written beside it.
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

        # As in docs/cli.md.
        with h5py.File(out / "hdf5" / "timeseries.h5", "r") as f:
            ts, summary = pd.concat([pd.DataFrame(d[:], columns=d.attrs.get("columns", [k])) for k, d in f["timeseries"].items()], axis=1), json.loads(f["summary"][()])
            units = {c: d.attrs["unit"] for k, d in f["timeseries"].items() for c in d.attrs.get("columns", [k])}
            meanings = {k: d.attrs["meaning"] for k, d in f["timeseries"].items()}
            shapes_ok = all(d.ndim == 1 if "columns" not in d.attrs else d.shape[1:] == (len(d.attrs["columns"]),)
                            for d in f["timeseries"].values())
            scenario = f["scenario"].asstr()[()]
            datasets = len(f["timeseries"])

        csv = pd.read_csv(out / "csv" / "timeseries.csv", float_precision="round_trip")
        problems = []
        header = [f"{name} [{units[name]}]" for name in ts.columns]
        if header != list(csv.columns):
            problems.append("CSV header differs from the datasets and their units")
        elif not np.array_equal(ts.to_numpy().view(np.uint64), csv.to_numpy().view(np.uint64)):
            problems.append("a dataset differs from its CSV column")
        if not shapes_ok:
            problems.append("a 1-D dataset with a columns attribute, or a 2-D one whose columns it does not name")
        if "ws1.creepage" not in ts.columns:
            problems.append("expected ws.creepage split into the columns it names (ws1.creepage, …)")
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
            print(f"read_hdf5.py: {datasets} datasets, {len(ts.columns)} columns × {len(ts)} rows equal to timeseries.csv")
        return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
