"""labrador.study: the studies layer from Python, as `labrador study` runs it."""

import json

import pandas

import labrador

GRID = """
name = "two patches"
base = "class158-leaf-patch"
kind = "grid"
[[vary]]
key = "environment.adhesion[1].mu0"
values = [0.03, 0.08]
"""


def test_grid_runs_equal_single_runs():
    result = labrador.study(GRID, threads=2)
    assert list(result.runs["run"]) == [1, 2]
    assert list(result.runs["environment.adhesion[1].mu0"]) == [0.03, 0.08]
    base = labrador.load("class158-leaf-patch")
    for row, mu0 in zip(result.runs.itertuples(), [0.03, 0.08]):
        scenario = json.loads(base.resolved_json())
        scenario["environment"]["adhesion"][1]["mu0"] = mu0
        # runs.csv writes the shortest decimal that reads back exactly.
        assert row.stopping_distance_m == labrador.run(scenario).summary.stopping_distance_m
    # Less adhesion on the patch, a longer stop.
    assert result.runs["stopping_distance_m"][0] > result.runs["stopping_distance_m"][1]


def test_monte_carlo_statistics_and_threads():
    one = labrador.study("studies/autumn-monte-carlo", threads=1, samples=6)
    two = labrador.study("studies/autumn-monte-carlo", threads=2, samples=6)
    assert len(one.runs) == 6
    pandas.testing.assert_frame_equal(one.runs, two.runs)
    stats = one.statistics.set_index("measure")
    assert stats.loc["stopping_distance_m", "count"] == 6
    assert abs(stats.loc["stopping_distance_m", "mean"] - one.runs["stopping_distance_m"].mean()) < 1e-6
    assert one.overrun is not None  # the file sets overrun_limit


def test_file_and_text_give_the_same_study(tmp_path):
    path = tmp_path / "grid.toml"
    path.write_text(GRID, encoding="utf-8")
    from_text = labrador.study(GRID, threads=1)
    for study in (path, str(path)):
        pandas.testing.assert_frame_equal(labrador.study(study, threads=1).runs, from_text.runs)


COMPARE = """
base = "validation/ideal-stop"
kind = "compare"
samples = 5
seed = 3
[[configuration]]
name = "90 mph"
[[configuration]]
name = "60 mph"
set = { "environment.initial_speed" = "60 mph" }
[[vary]]
key = "environment.brake_demand.demand"
distribution = "uniform"
low = 0.6
high = 0.9
unit = "m/s2"
"""


def test_compare_gives_paired_tables():
    result = labrador.compare(COMPARE, threads=2)
    assert list(result.runs.columns[:4]) == ["run", "configuration", "model_variant", "draw"]
    # Common random numbers: draw k has the same brake rate in both configurations.
    by_draw = result.runs.groupby("draw")["environment.brake_demand.demand"].nunique()
    assert (by_draw == 1).all() and len(by_draw) == 5
    table = result.comparison.set_index("configuration")
    slower = result.runs[result.runs.configuration == "60 mph"].stopping_distance_m.to_numpy()
    faster = result.runs[result.runs.configuration == "90 mph"].stopping_distance_m.to_numpy()
    assert abs(table.loc["60 mph", "difference_mean_m"] - (slower - faster).mean()) < 1e-9
    assert table.loc["60 mph", "difference_t95_upper_m"] < 0
    assert "Shortest under every model variant: 60 mph" in result.verdict
    pandas.testing.assert_frame_equal(result.runs, labrador.compare(COMPARE, threads=1).runs)


def test_compare_refuses_a_plain_study():
    try:
        labrador.compare(GRID)
    except ValueError as e:
        assert "compare" in str(e)
    else:
        raise AssertionError("a grid study is not a compare study")
