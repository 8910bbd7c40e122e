"""A Python callable as the WSP controller of a Simulation (docs/python.md), through
the C plug-in ABI's inputs and outputs, and a C plug-in loaded from Python."""

import os
import pathlib

import pytest

import labrador

SCENARIO = "class158-low-adhesion-wsp"  # the paper's controller, reapply_delay = 0, true reference


class TwoState:
    """The paper's two-state controller (§3.6, wsp.hpp) written against WspSample."""

    def __init__(self, release_slide=0.08, release_time=0.02, reapply_slide=0.04, reapply_time=0.02):
        self.release_slide, self.release_time = release_slide, release_time
        self.reapply_slide, self.reapply_time = reapply_slide, reapply_time
        self.channels = {}
        self.samples = 0

    def __call__(self, s):
        self.samples += 1
        period = s.sample_period
        state = self.channels.setdefault(s.channel, {"releasing": False, "above": 0.0, "below": 0.0})
        v = s.reference_speed
        slide = max((v - w) / v if v > 0.0 else 0.0 for w in s.wheel_speed)

        def longer_than(held, limit):
            return held > limit + 1e-6 * period

        if not state["releasing"]:
            state["above"] = state["above"] + period if slide > self.release_slide else 0.0
            if longer_than(state["above"], self.release_time):
                state["releasing"], state["below"] = True, 0.0
        else:
            state["below"] = state["below"] + period if slide < self.reapply_slide else 0.0
            if longer_than(state["below"], self.reapply_time):
                state["releasing"], state["above"] = False, 0.0
        return "dump" if state["releasing"] else "apply"


def run_to_end(**kwargs):
    sim = labrador.Simulation(SCENARIO, **kwargs)
    sim.run_until()
    return sim.result().summary


def test_python_two_state_controller_gives_the_built_in_stop():
    controller = TwoState()
    python = run_to_end(wsp_controller=controller)
    builtin = labrador.run(SCENARIO).summary
    assert controller.samples > 1000 and len(controller.channels) == 8  # one per wheelset
    assert builtin.wsp.cycles > 0
    assert python.wsp.cycles == builtin.wsp.cycles
    assert python.stopping_distance_m == builtin.stopping_distance_m


def test_a_controller_that_never_releases_locks_the_wheels():
    never = run_to_end(wsp_controller=lambda s: "apply")
    releasing = run_to_end(wsp_controller=TwoState())
    assert never.wsp.cycles == 0
    assert min(w.longest_lock_s for w in never.wheelsets) > 1.0
    assert max(w.longest_lock_s for w in releasing.wheelsets) < 0.1
    assert never.stopping_distance_m > releasing.stopping_distance_m


def test_the_sample_has_the_abi_fields():
    seen = []

    def controller(s):
        seen.append(s)
        return 0  # an int is the ABI's LABRADOR_WSP_APPLY

    sim = labrador.Simulation(SCENARIO, wsp_controller=controller)
    sim.run_until(t=0.05)
    first = seen[0]
    assert first.time == 0.0 and first.sample_period == pytest.approx(0.01)
    assert len(first.wheel_speed) == len(first.wheel_acceleration) == len(first.friction_demand) == 1
    assert first.reference_speed == pytest.approx(sim.signal("reference_speed")[0], rel=0.01)
    assert first.brake_demand > 0.0
    assert sorted({s.channel for s in seen}) == list(range(8)) and {s.vehicle for s in seen} == {0, 1}


def test_an_exception_in_the_controller_ends_the_run_and_is_raised():
    class SensorFault(Exception):
        pass

    def controller(s):
        if s.time > 0.5:
            raise SensorFault("speed sensor lost")
        return "apply"

    sim = labrador.Simulation(SCENARIO, wsp_controller=controller)
    with pytest.raises(SensorFault, match="speed sensor lost"):
        sim.run_until()
    assert sim.finished and sim.end == "cancelled"
    assert 0.5 < sim.time < 0.6


def test_an_invalid_command_ends_the_run_naming_the_controller():
    sim = labrador.Simulation(SCENARIO, wsp_controller=lambda s: "open")
    with pytest.raises(RuntimeError, match=r"WSP plug-in 'Python controller'.*returned 'open'.*channel 1 at t = 0"):
        sim.step()
    sim = labrador.Simulation(SCENARIO, wsp_controller=lambda s: 5)
    with pytest.raises(RuntimeError, match="returned the valve command 5"):
        sim.run_until()


def test_the_c_example_plug_in_loads_from_python(tmp_path):
    build = pathlib.Path(os.environ["LABRADOR_EXE"]).resolve().parent
    example = build / "examples" / "wsp-plugin" / "example-wsp-plugin.toml"
    result = labrador.run(example)
    assert result.summary.stopped and result.summary.wsp.cycles > 0
    # As the paper's controller, the C plug-in gives the Python one's stop.
    text = example.read_text()
    text = text.replace('"slip_deceleration_wsp.so"', '"' + str(example.parent / "slip_deceleration_wsp.so") + '"')
    text = text.replace('"release_slide=0.08 release_deceleration=4 hold_slide=0.06"',
                        '"release_deceleration=0 hold_slide=0"')
    as_paper = tmp_path / "as-paper.toml"
    as_paper.write_text(text)
    c_stop = labrador.run(as_paper).summary
    python_stop = run_to_end(wsp_controller=TwoState())
    assert c_stop.stopping_distance_m == python_stop.stopping_distance_m
