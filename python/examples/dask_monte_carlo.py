"""A Monte Carlo of stops on a Dask cluster, gathered into a DataFrame.

Run from the build tree:
    PYTHONPATH=build/python python3 python/examples/dask_monte_carlo.py [runs]

The Class 158 2-car of class158-leaf-patch meets a leaf patch whose
μ0 is lognormal about 0.04 and whose length is uniform in 20–400 m. Each stop
is a task: its inputs (two floats) go to a worker, the worker builds the
scenario, runs it and returns one row (a dict); only those cross processes.
(labrador.Scenario and Result.summary also pickle, for tasks that pass them.)
The draws come from one seeded generator in the client, so the table is
the same however many workers run it, and equals the serial run
(tests/python/test_dask.py).
"""

import json
import sys

import numpy as np

import labrador

BASE = "class158-leaf-patch"
_base = None
# What Summary.adhesion_utilisation needs recorded (simulation/utilisation.hpp), and no more.
UTILISATION_SIGNALS = ["position", "speed", "ws*.wheel_rail_force", "ws*.adhesion", "ws*.wheel_load"]


def draws(runs, seed=2026):
    """(μ0, patch length [m]) of each run."""
    rng = np.random.default_rng(seed)
    mu0 = np.clip(rng.lognormal(np.log(0.04), 0.5, runs), 0.01, 0.2)
    length = rng.uniform(20.0, 400.0, runs)
    return list(zip(mu0.tolist(), length.tolist()))


def scenario(mu0, length):
    """The base scenario (as a dict) with its leaf patch of μ0 over `length` metres."""
    global _base
    if _base is None:  # once per worker process
        _base = json.loads(labrador.load(BASE).resolved_json())
    s = json.loads(json.dumps(_base))
    patch_start = s["environment"]["adhesion"][1]["from"]
    s["environment"]["adhesion"][1].update(mu0=mu0, to=patch_start + length)
    s["environment"]["adhesion"][2]["from"] = patch_start + length
    return s


def stop(mu0, length):
    """One stop, as a row of the table."""
    summary = labrador.run(scenario(mu0, length), outputs=UTILISATION_SIGNALS).summary
    return {"mu0": mu0, "patch_length_m": length, "end": summary.end,
            "stopping_distance_m": summary.stopping_distance_m, "adhesion_utilisation": summary.adhesion_utilisation,
            "wsp_cycles": summary.wsp.cycles}


def on_dask(client, runs, seed=2026):
    """The Monte Carlo on a Dask client's workers, as a DataFrame in run order."""
    import pandas

    mu0, length = zip(*draws(runs, seed))
    futures = client.map(stop, mu0, length)
    return pandas.DataFrame(client.gather(futures))


def serial(runs, seed=2026):
    import pandas

    return pandas.DataFrame([stop(*d) for d in draws(runs, seed)])


if __name__ == "__main__":
    from dask.distributed import Client, LocalCluster

    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
    with LocalCluster(n_workers=2, threads_per_worker=1) as cluster, Client(cluster) as client:
        table = on_dask(client, runs)
    print(table.describe())
    print(f"P(stop > 650 m) = {(table.stopping_distance_m > 650).mean():.3f} over {runs} runs")
