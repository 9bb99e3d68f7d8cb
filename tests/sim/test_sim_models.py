"""Physical sanity of the models, without the robot: keys spring back, hinges and knobs turn
within their limits and stay where they are left, free objects rest upright on their
support. Short simulations (SAP, hydroelastic with point-contact fallback, 10 ms steps, the
coarsest step the simulator uses; one case also at 1 ms with point contact)."""

from __future__ import annotations

import numpy as np
import pytest

from manualplan.sim.world import add_world_to_plant, joint_of, load_world
from tests.sim.support import world_file


class Bench:
    """A world in a plant, with a generalized force we can set per joint."""

    def __init__(self, world_name: str, time_step: float = 0.01, contact: str = "hydroelastic"):
        from pydrake.multibody.plant import (
            AddMultibodyPlantSceneGraph,
            ContactModel,
            DiscreteContactApproximation,
        )
        from pydrake.systems.analysis import Simulator
        from pydrake.systems.framework import DiagramBuilder

        self.world = load_world(world_file(world_name))
        builder = DiagramBuilder()
        self.plant, _ = AddMultibodyPlantSceneGraph(builder, time_step)
        self.plant.set_discrete_contact_approximation(DiscreteContactApproximation.kSap)
        self.plant.set_contact_model(ContactModel.kHydroelasticWithFallback
                                     if contact == "hydroelastic" else ContactModel.kPoint)
        add_world_to_plant(self.world, self.plant)
        self.plant.Finalize()
        self.diagram = builder.Build()
        self.simulator = Simulator(self.diagram)
        self.context = self.plant.GetMyMutableContextFromRoot(self.simulator.get_mutable_context())
        self.force_port = self.plant.get_applied_generalized_force_input_port()
        self.push(None, 0.0)

    def joint(self, ref):
        return joint_of(self.plant, ref)

    def position(self, ref) -> float:
        return float(self.joint(ref).GetOnePosition(self.context))

    def push(self, ref, effort: float) -> None:
        """Apply `effort` (N or N·m) along one joint, nothing elsewhere."""
        tau = np.zeros(self.plant.num_velocities())
        if ref is not None:
            tau[self.joint(ref).velocity_start()] = effort
        self.force_port.FixValue(self.context, tau)

    def run(self, seconds: float) -> None:
        self.simulator.AdvanceTo(self.simulator.get_context().get_time() + seconds)

    def pose(self, body_name: str):
        return self.plant.EvalBodyPoseInWorld(self.context, self.plant.GetBodyByName(body_name))


@pytest.mark.parametrize("world_name, contact, time_step", [
    ("test_press", "hydroelastic", 0.01),
    ("test_press", "point", 0.001),
    ("test_hinge", "hydroelastic", 0.01),
    ("coffee_maker", "hydroelastic", 0.01),
])
def test_keys_travel_past_their_threshold_and_spring_back(world_name, contact, time_step):
    bench = Bench(world_name, time_step, contact)
    buttons = [e for e in bench.world.elements if e.kind == "button"]
    assert buttons
    for element in buttons:
        press = element.press
        assert abs(bench.position(press.joint)) < press.release      # at rest: out
        bench.push(press.joint, 4.0)                                 # a firm fingertip push
        bench.run(0.15)
        pressed = bench.position(press.joint)
        assert press.threshold <= pressed <= press.travel + 1e-3, element.name
        bench.push(press.joint, 0.0)
        bench.run(0.15)
        assert abs(bench.position(press.joint)) < press.release, element.name


def test_a_light_touch_does_not_press_a_key():
    bench = Bench("test_press")
    key = bench.world.element("Push key").press
    bench.push(key.joint, 0.5)          # below the spring's preload: the key stays out
    bench.run(0.2)
    assert bench.position(key.joint) < key.release


@pytest.mark.parametrize("world_name, element_name, effort", [
    ("test_hinge", "door", 1.5),
    ("test_lift", "front facing", 3.0),        # damped hard: a passing arm cannot knock it
    ("test_lift", "Hot Water Tank cover", 1.0),
    ("thermos_pot", "lid", 0.5),
])
def test_hinges_open_to_their_limit_and_stay_where_left(world_name, element_name, effort):
    bench = Bench(world_name)
    element = bench.world.element(element_name)
    art = element.hinge or element.lift
    open_at = art.open_threshold if element.hinge else art.up_threshold
    closed_at = art.closed_threshold if element.hinge else art.down_threshold
    joint = bench.joint(art.joint)
    upper = joint.position_upper_limits()[0]
    bench.push(art.joint, effort)
    bench.run(1.0)
    opened = bench.position(art.joint)
    assert open_at <= opened <= upper + 1e-3
    bench.push(art.joint, 0.0)
    bench.run(0.5)
    assert bench.position(art.joint) == pytest.approx(opened, abs=0.02)   # no sagging
    bench.push(art.joint, -effort)
    bench.run(1.5)
    assert -1e-3 <= bench.position(art.joint) <= closed_at


def test_the_tank_cover_and_the_facing_start_closed():
    # Nothing is staged: the water marking button opens the cover (a cause the manifest
    # declares; Text 2's test sees it happen).
    bench = Bench("coffee_maker")
    cover = bench.world.element("Hot Water Tank cover").hinge
    facing = bench.world.element("front facing").lift
    bench.run(0.3)
    assert bench.position(cover.joint) <= cover.closed_threshold
    assert bench.position(facing.joint) <= facing.down_threshold


def test_the_timer_knob_turns_and_holds():
    bench = Bench("test_hinge")
    knob = bench.world.element("timer knob").knob
    bench.push(knob.joint, 0.05)
    bench.run(1.0)
    turned = bench.position(knob.joint)
    assert 0.5 < turned < bench.joint(knob.joint).position_upper_limits()[0]
    bench.push(knob.joint, 0.0)
    bench.run(0.5)
    assert bench.position(knob.joint) == pytest.approx(turned, abs=0.05)


@pytest.mark.parametrize("world_name, body_name", [
    ("test_pick_place", "cup"),
    ("coffee_maker", "coffee_cup"),
    ("coffee_maker", "kcup"),
])
def test_free_objects_rest_upright_where_placed(world_name, body_name):
    bench = Bench(world_name)
    start = bench.pose(body_name)
    bench.run(0.5)
    end = bench.pose(body_name)
    drift = end.translation() - start.translation()
    assert np.linalg.norm(drift[:2]) < 1e-3
    assert abs(drift[2]) < 2e-3                                  # resting, not sinking
    tilt = np.degrees(np.arccos(np.clip(end.rotation().matrix()[2, 2], -1, 1)))
    assert tilt < 1.0


@pytest.mark.parametrize("world_name", ["thermos_pot", "coffee_maker"])
def test_graspable_objects_fit_the_pr2_gripper(world_name):
    from pydrake.geometry import Cylinder

    bench = Bench(world_name)
    inspector = bench.diagram.GetSubsystemByName("scene_graph").model_inspector()
    graspable = [e for e in bench.world.elements if e.kind == "graspable"]
    assert graspable
    for element in graspable:
        body = bench.plant.GetBodyByName(element.body.name,
                                         bench.plant.GetModelInstanceByName(element.body.model))
        assert 0.01 <= body.default_mass() <= 0.3, element.name
        cylinders = [inspector.GetShape(g) for g in bench.plant.GetCollisionGeometriesForBody(body)
                     if isinstance(inspector.GetShape(g), Cylinder)]
        # Narrower than the gripper's ~95 mm opening, with room to close on it.
        assert cylinders and all(2 * c.radius() < 0.08 for c in cylinders), element.name
