"""to_pandas keeps the CSV's column names and the units."""

import numpy as np
import pytest

import labrador

pandas = pytest.importorskip("pandas")


def test_dataframe_has_csv_names_and_units():
    result = labrador.run(outputs=["speed", "ws*.creepage"])
    frame = result.to_pandas()
    assert list(frame.columns) == [s["name"] for s in result.signals]
    assert "ws1.creepage" in frame.columns
    assert frame.attrs["units"]["speed"] == "m/s"
    assert frame.attrs["units"]["ws1.creepage"] == "1"
    assert np.array_equal(frame["speed"].to_numpy(), result.timeseries["speed"])
