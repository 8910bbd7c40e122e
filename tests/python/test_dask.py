"""The Dask Monte Carlo of docs/python.md (python/examples/dask_monte_carlo.py),
small: on a LocalCluster of 2 worker processes it gives the serial table.
Dask is installed by scripts/install-deps.sh (python3-dask, python3-distributed)."""

from dask.distributed import Client, LocalCluster

from conftest import import_example


def test_dask_monte_carlo_equals_serial():
    example = import_example("dask_monte_carlo")
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        table = example.on_dask(client, 8)
    serial = example.serial(8)
    assert len(table) == 8
    assert table.equals(serial)
    assert (table.end == "standstill").all()
