"""A wheel slide protection written in Python, in place of labrador's own.

Run from the build tree:  PYTHONPATH=build/python python3 python/examples/deceleration_wsp.py

The controller is deceleration-based (docs/python.md, "Step by step"): every
10 ms it compares each wheel's surface deceleration with the train's and
  - releases the wheelset's friction brake when the wheel decelerates more
    than `release_excess` faster than the train (the start of a slide) or its
    slide exceeds `max_slide`;
  - re-applies once the wheel is no longer falling behind the train (it has
    spun back up) and its slide is under `reapply_slide`.
It knows the true train speed (the paper's "perfect knowledge", §3.6) and
acts per wheelset through Simulation.set_wsp_release (§2.7: the release
empties the brake cylinder through its pneumatic lag). labrador's WSP is
switched off in the same scenario, so only this controller releases brakes;
the WSP's slide monitoring still requests sand (§2.8).
"""

import json

import labrador

SCENARIO = "class158-low-adhesion-wsp"


class DecelerationWsp:
    def __init__(self, sim, period=0.01, release_excess=1.5, max_slide=0.12, reapply_slide=0.04):
        self.every = max(1, round(period / sim.time_step))
        self.period = self.every * sim.time_step
        self.release_excess = release_excess
        self.max_slide = max_slide
        self.reapply_slide = reapply_slide
        self.radius = sim.wheel_radius
        self.releasing = [False] * len(self.radius)
        self.last_wheel = [w * r for w, r in zip(sim.angular_speed, self.radius)]
        self.last_speed = sim.speed
        self.releases = 0

    def update(self, sim):
        """Called after each step; acts at the controller's sample period."""
        if sim.step_count % self.every:
            return
        v = sim.speed
        train_deceleration = (self.last_speed - v) / self.period
        for j, (omega, r) in enumerate(zip(sim.angular_speed, self.radius)):
            wheel = omega * r
            excess = (self.last_wheel[j] - wheel) / self.period - train_deceleration
            slide = (v - wheel) / v if v > 0.1 else 0.0
            if not self.releasing[j] and (excess > self.release_excess or slide > self.max_slide):
                self.releasing[j] = True
                self.releases += 1
            elif self.releasing[j] and excess <= 0.0 and slide < self.reapply_slide:
                self.releasing[j] = False
            self.last_wheel[j] = wheel
        self.last_speed = v
        sim.set_wsp_release(self.releasing)


def without_builtin_wsp(name):
    """The scenario as a dict (its resolved form) with every vehicle's WSP off."""
    scenario = json.loads(labrador.load(name).resolved_json())
    for vehicle in scenario["train"]["vehicles"]:
        vehicle["wsp"]["enabled"] = False
    return scenario


def run_with_python_wsp(name=SCENARIO):
    """(Result, controller) of the scenario stopped under DecelerationWsp."""
    sim = labrador.Simulation(without_builtin_wsp(name))
    controller = DecelerationWsp(sim)
    while sim.step():
        controller.update(sim)
    return sim.result(), controller


def compare(name=SCENARIO):
    """Rows of (label, stopping distance [m], adhesion utilisation, brake releases)."""
    builtin = labrador.run(name)
    python, controller = run_with_python_wsp(name)
    none = labrador.run(without_builtin_wsp(name))
    return [
        ("labrador WSP", builtin.summary.stopping_distance_m, builtin.summary.adhesion_utilisation,
         builtin.summary.wsp.cycles),
        ("Python WSP", python.summary.stopping_distance_m, python.summary.adhesion_utilisation, controller.releases),
        ("no WSP", none.summary.stopping_distance_m, none.summary.adhesion_utilisation, 0),
    ]


if __name__ == "__main__":
    print(f"{SCENARIO}:")
    for label, distance, utilisation, releases in compare():
        print(f"  {label:13} stops in {distance:7.1f} m, adhesion utilisation {utilisation:.3f}, {releases} releases")
