"""Time series reach numpy without a copy, and keep their Result alive."""

import gc

import numpy as np

import labrador


def test_columns_are_read_only_views_of_the_result():
    result = labrador.run()
    speed = result.timeseries["speed"]
    assert speed.base is result
    assert not speed.flags.owndata and not speed.flags.writeable
    assert np.shares_memory(speed, result.samples)
    assert np.shares_memory(speed, result.timeseries["speed"])
    column = [s["name"] for s in result.signals].index("speed")
    assert np.array_equal(speed, result.samples[:, column])


def test_access_does_not_copy():
    result = labrador.run()
    address = result.samples.__array_interface__["data"][0]
    assert result.samples.__array_interface__["data"][0] == address
    time = result.timeseries["time"]
    assert time.__array_interface__["data"][0] == address
    assert time.strides == (result.samples.shape[1] * 8,)


def test_arrays_outlive_the_result_name():
    result = labrador.run()
    speed, samples = result.timeseries["speed"], result.samples
    expected = speed.copy(), samples.copy()
    del result  # the arrays are now the only references to the Result
    gc.collect()
    [labrador.run() for _ in range(2)]  # would reuse the buffer, had it been freed
    assert np.array_equal(speed, expected[0]) and np.array_equal(samples, expected[1])
    assert isinstance(speed.base, labrador.Result)


def test_signals_have_units_and_meanings():
    signals = labrador.run().signals
    assert signals[0] == {"name": "time", "unit": "s", "meaning": "Simulation time"}
    speed = next(s for s in signals if s["name"] == "speed")
    assert speed["unit"] == "m/s" and speed["meaning"]
