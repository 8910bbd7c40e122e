"""The documented example (python/examples/deceleration_wsp.py): a WSP in
Python in place of labrador's, compared with the built-in one."""

from conftest import import_example


def test_python_wsp_controls_the_slide():
    example = import_example("deceleration_wsp")
    rows = {label: (distance, utilisation, releases) for label, distance, utilisation, releases in example.compare()}
    builtin, python, none = rows["labrador WSP"], rows["Python WSP"], rows["no WSP"]
    assert python[2] > 0  # it released brakes
    # WSP recovers adhesion a locked or sliding wheel loses (paper §3.6): both stop shorter than none.
    assert python[0] < none[0] and builtin[0] < none[0]
    assert python[1] > none[1]
    result, controller = example.run_with_python_wsp()
    assert result.summary.stopped
    # Only the Python controller released brakes: labrador's WSP was off.
    assert result.summary.wsp.cycles == 0 and controller.releases == python[2]
