"""turn: grasp a knob square on, roll the wrist by the requested angle, let go; the knob's
joint must have turned by most of that angle."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from manualplan.plan.model import ActionKind
from manualplan.sim.ik import PoseTarget
from manualplan.sim.lasting import JointNear, Lasting
from manualplan.sim.motion import Keyframe, MotionContext, run_keyframes
from manualplan.sim.primitives.base import Effect, Primitive, Task, attempt, rounded
from manualplan.sim.scene import GRIPPER_CLOSED, GRIPPER_OPEN

STANDOFF = 0.08
ACHIEVED = 0.7           # share of the requested angle the knob must turn
QUARTER_TURN = np.pi / 2
HOLD_TOLERANCE = 0.15    # rad a turned knob may drift and still count as left where turned


def knob_target(X, approach_F):
    """The tool pose on a knob's grasp frame at pose `X` (approach `approach_F` in it), as a
    function of how far `back` along the approach."""
    R = X.rotation().matrix()
    approach = R @ (np.asarray(approach_F, float) / np.linalg.norm(approach_F))

    def at(back: float = 0.0) -> PoseTarget:
        return PoseTarget(tuple(X.translation() - back * approach), approach=tuple(approach),
                          fingers_perpendicular_to=tuple(R[:, 2]))
    return at


def knob_frames(at, touching: tuple = ()) -> list[Keyframe]:
    """Before the knob (the base placed for the grasp), onto it (open); on the knob the
    fingers may touch `touching` (the knob and the panel it sits in)."""
    return [Keyframe("before the knob", at(STANDOFF), GRIPPER_OPEN, move_base=True,
                     base_for=at(), touching=touching),
            Keyframe("grasp the knob", at(), touching=touching)]


def turn(ctx: MotionContext, joint, handle, angle: float) -> Effect:
    """Turn the knob on revolute `joint` by `angle` rad; `handle` = (grasp frame, approach in
    that frame). The wrist roll axis is the tool's x axis, so rolling the wrist turns the
    grasped knob about its own axis."""
    return attempt(lambda: _turn(ctx, joint, handle, angle))


def _turn(ctx, joint, handle, angle) -> Effect:
    station = ctx.station
    frame, approach_F = handle
    X = station.frame_pose(frame)
    at = knob_target(X, approach_F)
    read = lambda: station.joint_position(joint.name(), joint.model_instance())  # noqa: E731
    start = read()
    touching = (joint.child_body(), joint.parent_body())
    run_keyframes(ctx, [
        *knob_frames(at, touching),
        Keyframe("close on the knob", gripper=GRIPPER_CLOSED, duration=0.6),
        Keyframe("turn", gripper=GRIPPER_CLOSED, duration=max(0.6, abs(angle) / 1.0),
                 joint_offsets=(("r_wrist_roll_joint", angle),), touching=touching),
        Keyframe("let go", gripper=GRIPPER_OPEN, duration=0.5),
        Keyframe("back off", at(STANDOFF)),
    ])
    turned = read() - start       # the knob stays where it was left (its joint is damped)
    measured = {"start": rounded(start), "turned": rounded(turned), "requested": rounded(angle)}
    # The knob turns the opposite way when its axis points against the tool's x axis.
    R = X.rotation().matrix()
    sign = np.sign(float(np.dot(at().approach, R @ joint.revolute_axis()))) or 1.0
    achieved = sign * turned
    if achieved * np.sign(angle) >= ACHIEVED * abs(angle):
        return Effect(True, measured, f"knob turned {np.degrees(abs(turned)):.0f} deg "
                                      f"of {np.degrees(abs(angle)):.0f}")
    return Effect(False, measured, f"knob turned only {np.degrees(abs(turned)):.0f} deg "
                                   f"of {np.degrees(abs(angle)):.0f}")


@dataclass(frozen=True)
class TurnKnob(Primitive):
    """turn a knob (its `knob` affordance) by `angle` rad, a quarter turn unless the
    primitive is made with another. `run` is the one place the angle is read: the plan
    carries none yet ("turn the knob to 3" loses its "to 3"); once a step has a field for
    it, `run` takes the step's angle and falls back to `angle`."""

    kinds = (ActionKind.TURN,)
    affordances = ("knob",)
    lacking = "it has no knob to turn"
    angle: float = QUARTER_TURN       # rad, positive along the knob's own axis

    def run(self, task: Task) -> Effect:
        """Grip the knob's handle and turn its joint by `angle`."""
        task.gripper.require_free(task.element)
        knob, live = task.element.knob, task.live
        handle = live.frame(knob.handle.frame), np.asarray(knob.handle.approach, float)
        return turn(task.motion, live.joint(knob.joint), handle, angle=self.angle)

    def lasting(self, task: Task, effect: Effect) -> tuple[Lasting, ...]:
        """The knob stays where it was turned to."""
        knob = task.element.knob
        return (JointNear(task.element.name, knob.joint, task.live.joint_position(knob.joint),
                          HOLD_TOLERANCE),)


PRIMITIVES = (TurnKnob(),)
