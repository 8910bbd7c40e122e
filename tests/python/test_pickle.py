"""What crosses processes (multiprocessing, Dask) pickles and comes back the same."""

import pickle

import labrador


def test_scenario_pickles_to_the_same_run():
    for name in ["default", "class158-leaf-patch", "class158-low-adhesion-wsp-sanding"]:
        scenario = labrador.load(name)
        copy = pickle.loads(pickle.dumps(scenario))
        assert copy.source == scenario.source
        assert copy.resolved_toml() == scenario.resolved_toml()
        original, again = labrador.run(scenario), labrador.run(copy)
        assert again.summary == original.summary
        assert (again.samples == original.samples).all()


def test_summary_pickles():
    summary = labrador.run().summary
    copy = pickle.loads(pickle.dumps(summary))
    assert copy == summary and copy.wheelsets[0].max_creepage == summary.wheelsets[0].max_creepage


def test_result_pickles_with_its_tables_and_summary():
    result = labrador.run("class158-low-adhesion-wsp-sanding")
    copy = pickle.loads(pickle.dumps(result))
    assert (copy.name, copy.source) == (result.name, result.source)
    assert copy.summary == result.summary and copy.summary_dict == result.summary_dict
    assert copy.events == result.events and len(copy.events) > 0
    assert copy.signals == result.signals
    assert copy.to_pandas().equals(result.to_pandas())
    assert repr(copy) == repr(result)
    assert copy.timeseries["speed"].base is copy, "an unpickled Result's arrays are views of it too"
