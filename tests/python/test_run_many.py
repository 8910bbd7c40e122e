"""Runs in parallel — run_many, or run() from Python threads, both without the
GIL — give exactly the serial results."""

from concurrent.futures import ThreadPoolExecutor

import numpy as np

import labrador


def test_two_threads_equal_serial():
    names = [n for n in labrador.library() if n.startswith("class158")]
    parallel = labrador.run_many(names, threads=2)
    serial = [labrador.run(n) for n in names]
    assert len(parallel) == len(names)
    for p, s in zip(parallel, serial):
        assert p.source == s.source
        assert p.summary == s.summary
        assert p.events == s.events
        assert np.array_equal(p.samples, s.samples)


def test_python_threads_equal_serial():
    names = ["default", "class158-leaf-patch", "t1107-none"]
    with ThreadPoolExecutor(max_workers=2) as pool:
        threaded = list(pool.map(labrador.run, names))
    for t, name in zip(threaded, names):
        s = labrador.run(name)
        assert t.summary == s.summary
        assert np.array_equal(t.samples, s.samples)
