"""turn: grasp a knob square on, roll the wrist, let go. How far comes from the step's setting
(`Step.setting`, read from the text): to a position the knob's manifest `settings` name ("to
2 minutes", "to OFF"), to its stop ("fully"), or by an angle ("a quarter turn", "clockwise");
a quarter turn up the knob's range when the text gives none. A position must be reached
within `AT_SETTING`; an angle turned by most of it. A setting the knob cannot honour (no such
position, past its stop) skips the step, saying what the knob offers."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from manualplan.plan.model import ActionKind, Setting
from manualplan.sim.ik import PoseTarget
from manualplan.sim.lasting import JointNear, Lasting
from manualplan.sim.motion import Keyframe, MotionContext, run_keyframes
from manualplan.sim.primitives.base import (
    Effect,
    Primitive,
    StepSkipped,
    Task,
    attempt,
    rounded,
)
from manualplan.sim.scene import GRIPPER_CLOSED, GRIPPER_OPEN
from manualplan.sim.world import SettingError, Settings

STANDOFF = 0.08
ACHIEVED = 0.7           # share of the requested angle the knob must turn
QUARTER_TURN = np.pi / 2
HOLD_TOLERANCE = 0.15    # rad a turned knob may drift and still count as left where turned
AT_SETTING = 0.1         # rad from a position's angle that counts as set to it
STOP_MARGIN = 0.05       # rad short of a joint's stop that "fully" turns to
NOTHING_TO_DO = 0.02     # rad: a knob this close to its target is already there


@dataclass(frozen=True)
class TurnGoal:
    """How to turn one knob: by `delta` rad of its joint, to end at `target` (None: turning by
    an angle), as `says` in messages ("to 2 minutes")."""

    delta: float
    target: float | None
    says: str


def turn_goal(setting: Setting | None, settings: Settings, start: float,
              limits: tuple[float, float], clockwise: float) -> TurnGoal:
    """The goal a step's setting sets a knob whose joint is at `start` within `limits`;
    `clockwise` is +1 when a positive joint turn is clockwise as the robot faces the knob, -1
    otherwise. SettingError when the knob cannot honour it."""
    lower, upper = limits
    if setting is None:
        setting = Setting("a quarter turn (the text gives no amount)", "by", angle=QUARTER_TURN)
    way = 1.0 if setting.direction is None else (
        clockwise if setting.direction == "clockwise" else -clockwise)
    if setting.mode == "to":
        if setting.value is None and setting.label is None:
            raise SettingError(f"{setting.text!r} names no position to turn to; the knob "
                               f"offers {settings.describe()}")
        target = settings.angle_for(setting)
    elif setting.mode == "fully":
        target = upper - STOP_MARGIN if way > 0 else lower + STOP_MARGIN
    else:
        delta = way * (setting.angle if setting.angle is not None else QUARTER_TURN)
        if not lower - 1e-6 <= start + delta <= upper + 1e-6:
            raise SettingError(f"turning it {setting.text} from {start:.2f} rad would pass its "
                               f"stop (it turns {lower:.2f}–{upper:.2f} rad)")
        return TurnGoal(delta, None, setting.text)
    if not lower - 1e-6 <= target <= upper + 1e-6:
        raise SettingError(f"{setting.text!r} is at {target:.2f} rad, past the knob's stops "
                           f"({lower:.2f}–{upper:.2f} rad)")
    return TurnGoal(target - start, target, setting.text)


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


def clockwise_sign(ctx: MotionContext, joint, handle) -> float:
    """+1 when turning the knob's joint positive is clockwise as the robot faces it (about
    the approach, which points into the knob), -1 when counterclockwise."""
    frame, approach_F = handle
    X = ctx.station.frame_pose(frame)
    R = X.rotation().matrix()
    approach = R @ (np.asarray(approach_F, float) / np.linalg.norm(approach_F))
    return float(np.sign(np.dot(approach, R @ joint.revolute_axis())) or 1.0)


def turn(ctx: MotionContext, joint, handle, goal: TurnGoal) -> Effect:
    """Turn the knob on revolute `joint` as `goal` says; `handle` = (grasp frame, approach in
    that frame). The wrist roll axis is the tool's x axis (the approach), so rolling the
    wrist turns the grasped knob about its own axis."""
    return attempt(lambda: _turn(ctx, joint, handle, goal))


def _turn(ctx, joint, handle, goal: TurnGoal) -> Effect:
    station = ctx.station
    frame, approach_F = handle
    X = station.frame_pose(frame)
    at = knob_target(X, approach_F)
    read = lambda: station.joint_position(joint.name(), joint.model_instance())  # noqa: E731
    start = read()
    # The wrist rolls about the approach; the joint turns the same way when its axis points
    # along the approach, the other way when against it.
    angle = goal.delta * clockwise_sign(ctx, joint, handle)
    touching = (joint.child_body(), joint.parent_body())
    run_keyframes(ctx, [
        *knob_frames(at, touching),
        Keyframe("close on the knob", gripper=GRIPPER_CLOSED, duration=0.6),
        Keyframe("turn", gripper=GRIPPER_CLOSED, duration=max(0.6, abs(angle) / 1.0),
                 joint_offsets=(("r_wrist_roll_joint", angle),), touching=touching),
        Keyframe("let go", gripper=GRIPPER_OPEN, duration=0.5),
        Keyframe("back off", at(STANDOFF)),
    ])
    final = read()                # the knob stays where it was left (its joint is damped)
    turned = final - start
    measured = {"start": rounded(start), "final": rounded(final), "turned": rounded(turned),
                "requested": rounded(goal.delta), "setting": goal.says}
    if goal.target is not None:
        measured["target"] = rounded(goal.target)
        off = abs(final - goal.target)
        if off <= AT_SETTING:
            return Effect(True, measured, f"knob turned {goal.says}: at {final:.2f} rad "
                                          f"(target {goal.target:.2f})")
        return Effect(False, measured, f"knob ended at {final:.2f} rad, {off:.2f} rad from "
                                       f"{goal.says} ({goal.target:.2f})")
    if turned * np.sign(goal.delta) >= ACHIEVED * abs(goal.delta):
        return Effect(True, measured, f"knob turned {np.degrees(abs(turned)):.0f} deg "
                                      f"of {np.degrees(abs(goal.delta)):.0f} ({goal.says})")
    return Effect(False, measured, f"knob turned only {np.degrees(abs(turned)):.0f} deg "
                                   f"of {np.degrees(abs(goal.delta)):.0f} ({goal.says})")


@dataclass(frozen=True)
class TurnKnob(Primitive):
    """turn a knob (its `knob` affordance) as the step's setting says."""

    kinds = (ActionKind.TURN,)
    affordances = ("knob",)
    lacking = "it has no knob to turn"

    def run(self, task: Task) -> Effect:
        """Grip the knob's handle and turn its joint to (or by) the step's setting."""
        task.gripper.require_free(task.element)
        knob, live = task.element.knob, task.live
        joint = live.joint(knob.joint)
        handle = live.frame(knob.handle.frame), np.asarray(knob.handle.approach, float)
        start = live.joint_position(knob.joint)
        limits = (joint.position_lower_limits()[0], joint.position_upper_limits()[0])
        try:
            goal = turn_goal(task.step.setting, knob.settings, start, limits,
                             clockwise_sign(task.motion, joint, handle))
        except SettingError as e:
            raise StepSkipped(f"the {task.element.name} cannot be turned "
                              f"{task.step.setting.text if task.step.setting else ''}: {e}") from None
        if goal.target is not None and abs(goal.delta) < NOTHING_TO_DO:
            return Effect(True, {"start": rounded(start), "target": rounded(goal.target),
                                 "setting": goal.says},
                          f"already {goal.says} ({start:.2f} rad)", already=True)
        return turn(task.motion, joint, handle, goal)

    def lasting(self, task: Task, effect: Effect) -> tuple[Lasting, ...]:
        """The knob stays where it was turned to."""
        knob = task.element.knob
        return (JointNear(task.element.name, knob.joint, task.live.joint_position(knob.joint),
                          HOLD_TOLERANCE),)


PRIMITIVES = (TurnKnob(),)
