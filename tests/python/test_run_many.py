"""run_many on two threads gives exactly the serial results."""

import numpy as np

import labrador


def test_two_threads_equal_serial():
    names = [n for n in labrador.library() if n.startswith("library/class158")]
    parallel = labrador.run_many(names, threads=2)
    serial = [labrador.run(n) for n in names]
    assert len(parallel) == len(names)
    for p, s in zip(parallel, serial):
        assert p.source == s.source
        assert p.summary == s.summary
        assert p.events == s.events
        assert np.array_equal(p.samples, s.samples)
