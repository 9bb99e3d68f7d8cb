"""The station's physics settings, with the PR2: gravity acts on the robot and is compensated
(the arm holds its posture, and without the compensation it sags), a floor catches what
falls, and a world drive pushes a joint. One station, shared."""

from __future__ import annotations

import numpy as np
import pytest

from manualplan.sim.scene import JointDrive, Station, StationConfig
from manualplan.sim.world import load_world
from tests.sim.support import world_file
from tests.support import DRAKE_MODELS

pytestmark = pytest.mark.pr2


@pytest.fixture(scope="module")
def station():
    world = load_world(world_file("test_pick_place"))
    return Station(world.directives_yaml(), StationConfig(
        drake_models=DRAKE_MODELS, robot_base=world.robot_base,
        robot_joints=world.robot_joints), dict(world.packages))


def test_gravity_acts_on_the_robot_and_is_compensated(station):
    plant = station.plant
    assert plant.gravity_field().gravity_vector()[2] == pytest.approx(-9.81)
    assert plant.is_gravity_enabled(station.robot)
    held = station.actuated_positions()
    station.settle(0.5)
    assert np.abs(station.actuated_positions() - held).max() < 2e-3
    # The compensation is what holds it: a robot's gravity torque is large.
    tau = plant.CalcGravityGeneralizedForces(station.plant_context)
    shoulder = plant.GetJointByName("r_shoulder_lift_joint", station.robot)
    assert abs(tau[shoulder.velocity_start()]) > 5.0


def test_a_dropped_cup_lands_on_the_floor(station):
    plant = station.plant
    cup = plant.GetBodyByName("cup")
    # Lift the cup off the counter's edge and let it go in the air beside it.
    q = plant.GetPositions(station.plant_context)
    start = cup.floating_positions_start()
    q[start:start + 4] = [1.0, 0.0, 0.0, 0.0]
    q[start + 4:start + 7] = [0.3, -0.9, 0.5]
    plant.SetPositions(station.plant_context, q)
    station.settle(1.5)
    z = station.body_pose(cup).translation()[2]
    assert -0.01 < z < 0.05          # on the floor (z = 0), lying or standing: not falling


def test_a_world_drive_pushes_its_joint(station):
    world = load_world(world_file("test_pick_place"))
    assert world.causes == ()
    cup = station.plant.GetBodyByName("cup")
    before = station.body_pose(cup).translation()[0]
    # A drive is a constant generalized force on one velocity: here the cup's x.
    station.set_drive("push", JointDrive(cup.floating_velocities_start_in_v() + 3, 2.0))
    station.settle(0.3)
    station.set_drive("push", None)
    assert station.drives == {}
    assert station.body_pose(cup).translation()[0] > before + 0.01


def test_a_set_down_spot_is_the_regions_centre_unless_something_stands_there():
    from manualplan.sim.primitives.base import LiveWorld, footprint
    world = load_world(world_file("microwave"))
    station = Station(world.directives_yaml(), StationConfig(
        drake_models=DRAKE_MODELS, robot_base=world.robot_base,
        robot_joints=world.robot_joints), dict(world.packages))
    live = LiveWorld(world, station)
    cup = live.body(world.element("cup").body)
    assert footprint(station, cup) == pytest.approx((0.032, 0.1))
    cavity = live.region(next(r for r in world.regions if r.name == "microwave_cavity"))
    assert np.allclose(live.free_spot(cavity, cup), cavity.center_W())
    # The counter's centre is under the microwave: the spot is in front of it, on the
    # counter, nearer the robot, with room for the fingers.
    counter = live.region(next(r for r in world.regions if r.name == "counter_top"))
    spot = live.free_spot(counter, cup)
    oven_front = station.body_pose(live.body(world.element("microwave oven").body)).translation()[0] - 0.18
    assert counter.contains(spot) and spot[0] < oven_front - 0.032 - 0.05
    assert np.linalg.norm(spot[:2]) < np.linalg.norm(counter.center_W()[:2])
