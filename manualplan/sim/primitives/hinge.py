"""open / close (hinged doors, covers) and lift / lower (parts raised on a joint): move a
point of the moving part along the path its joint gives it — pushing it with the closed
fingertips, or holding its handle — until the joint passes its threshold.

Opening and raising take the part by its handle; closing and lowering push at its push
point, or take the handle when it has none. A push point only ever pushes the part back
down: the manifest has no point to push a part up by.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from manualplan.plan.model import ActionKind
from manualplan.sim.ik import PoseTarget
from manualplan.sim.lasting import JointPast, Lasting
from manualplan.sim.motion import (
    Keyframe,
    MotionContext,
    play_knots,
    run_keyframes,
    solve_keyframes,
)
from manualplan.sim.primitives.base import (
    Effect,
    Primitive,
    StepSkipped,
    Task,
    attempt,
    rounded,
)
from manualplan.sim.primitives.press import fingertip_target
from manualplan.sim.scene import GRIPPER_CLOSED, GRIPPER_OPEN
from manualplan.sim.world import Grasp, Hinge, Lift, PushPoint

MARGIN = 0.15            # rad (or m/10) driven past the threshold, so the part's lag is covered
WAYPOINT_STEP = 0.12     # rad between path waypoints
PUSH_DEPTH = 0.012       # m the fingertips lead the surface they push
STANDOFF = 0.06
BACK_OFF = 0.10          # m the gripper backs off along its approach when done
BACKING_OFF = "back off"
SPEED = 0.5              # rad/s along the path
PUSH_TILT = 1.2          # rad the gripper may point away from the push direction
LET_GO_PUSH = 0.015      # m further along the path while the fingers open
HELD_TILT = 0.4          # rad the gripper may turn on a held handle as the part swings
REPLAN = 0.02            # rad (or m) the part may move during the stance move before replanning


@dataclass(frozen=True)
class Contact:
    """Where the gripper works on the moving part: a handle it grasps (`vector`: the
    approach, in `frame`) or a point it pushes at (`vector`: the push direction)."""

    by: str          # "handle" or "push"
    frame: object    # the plant frame
    vector: np.ndarray


def contact_for(part: Hinge | Lift, raising: bool) -> Grasp | PushPoint | None:
    """What to move the part by: its handle to open or raise it; its push point, else its
    handle, to close or lower it; None when it has neither of those."""
    if raising:
        return part.handle
    return part.push or part.handle


def articulate(ctx: MotionContext, joint, *, raising: bool, threshold: float,
               contact: Contact) -> Effect:
    """Drive `joint` up (`raising`) past `threshold`, or down below it, by `contact`."""
    effect = attempt(lambda: _articulate(ctx, joint, raising, threshold, contact))
    if not effect.ok and "keyframe" in effect.measured:
        # Planned but refused before anything moved (a waypoint's IK jumped to another arm
        # branch and the segment to it swept into the counter): plan once more with waypoints
        # half as far apart, each seeded closer to the last, so the arm keeps to one branch.
        effect = attempt(lambda: _articulate(ctx, joint, raising, threshold, contact,
                                             WAYPOINT_STEP / 2))
    if effect.ok or "extreme" not in effect.measured:
        return effect
    # The motion ran but the part did not end past the threshold (the opening fingers
    # dragged it back, or the stance move knocked it): once more from where it is now.
    again = attempt(lambda: _articulate(ctx, joint, raising, threshold, contact))
    if "start" in again.measured:
        again.measured["start"] = effect.measured["start"]
    again.measured["attempts"] = 2
    return again


def joint_goal(joint, raising: bool, threshold: float) -> float:
    """Where to drive the joint: past the threshold by a margin, within its limits."""
    lower, upper = joint.position_lower_limits()[0], joint.position_upper_limits()[0]
    margin = MARGIN if joint.type_name() == "revolute" else MARGIN / 10
    goal = threshold + margin if raising else threshold - margin
    return float(np.clip(goal, lower + 1e-3, upper - 1e-3))


def frame_pose_at(ctx: MotionContext, frame, joint, value: float):
    """World pose of `frame` with `joint` at `value` and everything else as it is now."""
    plant, context = ctx.station.plant, ctx.ik.plant_context
    q = ctx.ik._unit_quaternions(ctx.station.positions())
    q[joint.position_start()] = value
    plant.SetPositions(context, q)
    return frame.CalcPoseInWorld(context)


def past(position: float, raising: bool, threshold: float) -> bool:
    """Whether a joint position is at or past the threshold in the direction asked."""
    return position >= threshold if raising else position <= threshold


def already_there(ctx: MotionContext, joint, raising: bool, threshold: float,
                  word: str) -> Effect | None:
    """An `already` Effect when the joint is already past the threshold (nothing to do; the
    message says it is already `word`, "open"), else None."""
    start = ctx.station.joint_position(joint.name(), joint.model_instance())
    if not past(start, raising, threshold):
        return None
    return Effect(True, {"start": rounded(start), "final": rounded(start),
                         "threshold": threshold},
                  f"already {word} ({start:.2f}; {word} from {threshold:.2f})", already=True)


def _articulate(ctx, joint, raising, threshold, contact: Contact,
                step: float = WAYPOINT_STEP) -> Effect:
    station = ctx.station
    read = lambda: station.joint_position(joint.name(), joint.model_instance())  # noqa: E731
    start = read()
    extreme = [start]

    def watch(s):
        a = read()
        extreme[0] = max(extreme[0], a) if raising else min(extreme[0], a)

    stance, frames = articulation_frames(ctx, joint, raising, threshold, contact, start, step)
    knots = solve_keyframes(ctx, [stance, *frames])   # all reachable before anything moves
    # The stance move (with the transit's via postures before it), the path, then backing
    # off, solved again from where the part ended (the checks see the part where it is).
    stanced = next(i for i, k in enumerate(knots) if k.converge) + 1
    play_knots(ctx, knots[:stanced], monitor=watch)
    if abs(read() - start) < REPLAN:
        play_knots(ctx, [k for k in knots[stanced:] if k.name != BACKING_OFF], monitor=watch)
    else:
        # The stance move brushed the part (an arm coming out from under a raised facing):
        # plan the contact and the path again from where the part is now.
        _, frames = articulation_frames(ctx, joint, raising, threshold, contact, read(), step)
        run_keyframes(ctx, frames[:-1], monitor=watch)
    station.settle(0.3, monitor=watch)
    run_keyframes(ctx, frames[-1:], monitor=watch, leaving=frames[-2].touching)
    final = read()
    measured = {"start": rounded(start), "final": rounded(final),
                "extreme": rounded(extreme[0]), "threshold": threshold,
                "by": contact.by}
    if past(final, raising, threshold):
        return Effect(True, measured, f"{joint.name()} moved {start:.2f} → {final:.2f} "
                                      f"(threshold {threshold:.2f})")
    return Effect(False, measured, f"{joint.name()} ended at {final:.2f}, not past "
                                   f"{threshold:.2f} (reached {extreme[0]:.2f} on the way)")


def articulation_frames(ctx, joint, raising, threshold, contact: Contact, start,
                        step: float = WAYPOINT_STEP):
    """(the stance keyframe before the handle or push point, the keyframes after it, ending
    with backing off) for moving `joint` from `start` past `threshold`, waypoints `step`
    apart."""
    goal = joint_goal(joint, raising, threshold)
    steps = max(2, int(np.ceil(abs(goal - start) / step)))
    values = np.linspace(start, goal, steps + 1)
    frame, vector, use_handle = contact.frame, contact.vector, contact.by == "handle"
    poses = [frame_pose_at(ctx, frame, joint, v) for v in values]
    segment = abs(values[1] - values[0]) / SPEED
    # The gripper works on the moving part, next to the appliance it hangs on; backing off
    # (the last keyframe) starts on the part alone and keeps clear of the appliance.
    touching = (joint.child_body(), joint.parent_body())
    moving = (joint.child_body(),)

    if use_handle:
        def at(X, back=0.0, tolerance=0.1):
            R = X.rotation().matrix()
            approach = R @ (vector / np.linalg.norm(vector))
            return PoseTarget(tuple(X.translation() - back * approach), approach=tuple(approach),
                              fingers_perpendicular_to=tuple(R[:, 2]),
                              approach_tolerance=tolerance)
        stance = Keyframe("before the handle", at(poses[0], STANDOFF), GRIPPER_OPEN,
                          move_base=True, base_for=tuple(at(X, tolerance=HELD_TILT) for X in poses),
                          touching=touching, whole_path=True)
        frames = [Keyframe("grasp the handle", at(poses[0]), GRIPPER_OPEN, touching=touching),
                  Keyframe("close on the handle", gripper=GRIPPER_CLOSED, duration=0.6)]
        frames += [Keyframe(f"move to {v:.2f}", at(X, tolerance=HELD_TILT), duration=segment,
                            touching=touching)
                   for v, X in zip(values[1:], poses[1:])]
        # Opening fingers nudge the handle back: keep pressing on along the path meanwhile.
        tangent = poses[-1].translation() - poses[-2].translation()
        tangent /= max(np.linalg.norm(tangent), 1e-9)
        # (Loosely: at the edge of the reach the push is what gives.)
        pressing = replace(at(poses[-1], tolerance=HELD_TILT),
                           position=tuple(poses[-1].translation() + LET_GO_PUSH * tangent),
                           position_tolerance=LET_GO_PUSH)
        # Backing off may tilt the wrist: only getting clear matters.
        away = np.asarray(pressing.position) - BACK_OFF * np.asarray(pressing.approach)
        back_off = replace(pressing, position=tuple(away), approach_tolerance=0.6,
                           fingers_perpendicular_to=None, position_tolerance=0.025)
        frames += [Keyframe("hold", duration=0.3),
                   Keyframe("let go", pressing, gripper=GRIPPER_OPEN, duration=0.8,
                            touching=touching),
                   Keyframe(BACKING_OFF, back_off, touching=moving)]
    else:
        def at(X, depth=PUSH_DEPTH):
            # The fingertips push along the path; the gripper may point up to PUSH_TILT off
            # it (a cover open towards the back is pushed from above, not from behind).
            direction = X.rotation().matrix() @ (vector / np.linalg.norm(vector))
            return fingertip_target(X.translation(), direction, depth, tilt=PUSH_TILT)
        stance = Keyframe("before the push point", at(poses[0], -STANDOFF), GRIPPER_CLOSED,
                          move_base=True, base_for=tuple(at(X) for X in poses),
                          touching=touching)
        frames = [Keyframe("touch", at(poses[0], 0.0), touching=touching)]
        frames += [Keyframe(f"push to {v:.2f}", at(X), duration=segment, touching=touching)
                   for v, X in zip(values[1:], poses[1:])]
        back_off = replace(at(poses[-1], -BACK_OFF), position_tolerance=0.025)
        frames += [Keyframe(BACKING_OFF, back_off, touching=moving)]
    return stance, frames


class MoveJoint(Primitive):
    """open / close a hinge, lift / lower a lift part (the `hinge` or `lift` affordance)."""

    kinds = (ActionKind.OPEN, ActionKind.CLOSE, ActionKind.LIFT, ActionKind.LOWER)
    affordances = ("hinge", "lift")
    lacking = "it has no hinge or lifting joint to {action}"

    def run(self, task: Task) -> Effect:
        """Move the part's joint past its threshold by its handle or push point."""
        element, live = task.element, task.live
        raising, part, word = self.goal(task)
        joint, threshold = live.joint(part.joint), part.threshold(raising)
        nothing_to_do = already_there(task.motion, joint, raising, threshold, word)
        if nothing_to_do is not None:
            return nothing_to_do
        task.gripper.require_free(element)
        way = contact_for(part, raising)
        if way is None:
            raise StepSkipped(f"the {element.name} has no handle in this world to "
                              f"{task.step.action} it by"
                              + ("" if raising else " and no push point"))
        if isinstance(way, Grasp):
            contact = Contact("handle", live.frame(way.frame), np.asarray(way.approach, float))
        else:
            contact = Contact("push", live.frame(way.frame), np.asarray(way.direction, float))
        return articulate(task.motion, joint, raising=raising, threshold=threshold,
                          contact=contact)

    @staticmethod
    def goal(task: Task) -> tuple[bool, Hinge | Lift, str]:
        """(whether the step raises the part, the part, the state it leaves: "open")."""
        raising = task.step.kind in (ActionKind.OPEN, ActionKind.LIFT)
        element = task.element
        words = ("open", "closed") if element.hinge else ("up", "down")
        return raising, element.hinge or element.lift, words[0] if raising else words[1]

    def lasting(self, task: Task, effect: Effect) -> tuple[Lasting, ...]:
        """The part stays open (closed, up, down)."""
        raising, part, word = self.goal(task)
        return (JointPast(task.element.name, part.joint, raising, part.threshold(raising), word),)


PRIMITIVES = (MoveJoint(),)
