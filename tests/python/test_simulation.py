"""labrador.Simulation: a run stepped from Python is run()'s run, its state is
readable between steps, and external inputs change what the train does."""

import gc
import json

import numpy as np
import pytest

import labrador

WSP = "class158-low-adhesion-wsp"


@pytest.mark.parametrize("name", ["default", WSP, "class158-leaf-patch", "t1107-none"])
def test_stepping_equals_run(name):
    sim = labrador.Simulation(name)
    while sim.step():
        pass
    stepped, whole = sim.result(), labrador.run(name)
    assert stepped.summary == whole.summary
    assert stepped.events == whole.events
    assert np.array_equal(stepped.samples, whole.samples)
    assert sim.finished and sim.end == whole.summary.end
    assert not sim.step()  # an ended run stays ended


def test_run_until_stops_at_time_and_position():
    sim = labrador.Simulation(WSP)
    assert sim.run_until(t=2.0)
    assert sim.time == pytest.approx(2.0, abs=sim.time_step / 2)
    assert sim.end == "cancelled"  # the run goes on
    x = sim.position + 100.0
    assert sim.run_until(x=x)
    assert x <= sim.position < x + sim.speed * sim.time_step * 1.01
    assert not sim.run_until()
    assert sim.end == "standstill" and sim.speed == 0.0
    assert sim.result().summary == labrador.run(WSP).summary


def test_views_follow_the_state_without_copies():
    sim = labrador.Simulation(WSP)
    omega = sim.angular_speed
    assert omega.base is sim and not omega.flags.writeable
    assert omega is sim.angular_speed  # made once
    sim.run_until(t=5.0)
    radius = np.array(sim.wheel_radius)
    # ω R is below the train speed while braking (creepage of a braked wheel, eq. 10).
    assert np.all(omega * radius <= sim.speed)
    assert np.array_equal(sim.creepage, sim.signal("creepage"))
    assert np.array_equal(sim.wheel_load, sim.signal("wheel_load"))
    assert sim.signal("speed") == sim.speed
    assert len(sim.wsp_releasing) == len(set(sim.wsp_channel))
    assert sim.wsp_releasing.dtype == bool


def test_result_outlives_the_simulation():
    sim = labrador.Simulation(WSP)
    sim.run_until()
    result = sim.result()
    speed = result.timeseries["speed"]
    expected = speed.copy()
    omega = sim.angular_speed
    final_omega = omega.copy()
    del sim
    gc.collect()
    labrador.run(WSP)  # would reuse the memory, had it been freed
    assert np.array_equal(speed, expected) and result.summary.stopped
    assert np.array_equal(omega, final_omega)  # a view keeps its Simulation alive


def test_brake_demand_override():
    coasting = labrador.Simulation("default")
    coasting.set_brake_demand(0.0)
    coasting.run_until(t=3.0)
    braking = labrador.Simulation("default")
    braking.run_until(t=3.0)
    assert coasting.brake_demand == 0.0 and braking.brake_demand > 0.5
    # Without brakes only drag and gradient slow the train: far less than the demand.
    assert coasting.speed > braking.speed + 1.0
    assert np.all(coasting.friction_brake_demand == 0.0)


def test_wsp_release_empties_the_cylinders():
    sim = labrador.Simulation("default")
    sim.run_until(t=3.0)
    applied = sim.friction_torque[0]
    assert np.all(sim.friction_torque > 0.0)
    sim.set_wsp_release([True] + [None] * (len(sim.wheel_radius) - 1))
    sim.run_until(t=6.0)
    assert sim.friction_torque[0] < 0.01 * sim.friction_torque[1]  # the lag empties it
    sim.set_wsp_release(None)
    sim.run_until(t=9.0)
    assert sim.friction_torque[0] > 0.5 * applied  # re-applied by its own channel


def test_friction_brake_demand_override():
    sim = labrador.Simulation("default")
    n = len(sim.wheel_radius)
    sim.set_friction_brake_demand([1000.0 * (j + 1) for j in range(n)])
    sim.run_until(t=5.0)
    assert np.array_equal(sim.friction_brake_demand, [1000.0 * (j + 1) for j in range(n)])
    # After the dead time and lag the cylinder torque is the demand at the wheel: F·R.
    assert np.allclose(sim.friction_torque, sim.friction_brake_demand * np.array(sim.wheel_radius), rtol=1e-3)
    with pytest.raises(ValueError, match="friction_brake_demand: 2 values given"):
        sim.set_friction_brake_demand([1.0, 2.0])


def test_sanding_request_override():
    # Sanders that lay sand on the WSP's request alone (sander.control = "wsp",
    # the paper's §3.7): GM/RT2461's control, the default, also sands in any
    # emergency stop, request or not.
    scenario = json.loads(labrador.load("class158-low-adhesion-wsp-sanding").resolved_json())
    for vehicle in scenario["train"]["vehicles"]:
        vehicle["sander"]["control"] = "wsp"
    sim = labrador.Simulation(scenario)
    assert len(sim.sander_wheelset) > 0
    sim.set_sanding_request(False)
    sim.run_until()
    assert sim.result().summary.sanding.sand_used_kg == 0.0
    assert labrador.run(scenario).summary.sanding.sand_used_kg > 0.0
