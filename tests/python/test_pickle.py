"""What crosses processes (multiprocessing, Dask) pickles and comes back the same."""

import pickle

import labrador


def test_scenario_pickles_to_the_same_run():
    for name in ["default", "library/class158-leaf-patch", "library/class158-low-adhesion-wsp-sanding"]:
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
