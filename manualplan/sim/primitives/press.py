"""press / push: poke a spring-return button with the closed fingertips along its press
direction, then back off; the button must travel past its threshold and come back."""

from __future__ import annotations

import numpy as np

from manualplan.plan.model import ActionKind
from manualplan.sim.ik import PoseTarget
from manualplan.sim.motion import Keyframe, MotionContext, run_keyframes
from manualplan.sim.primitives.base import Effect, Primitive, Task, attempt, rounded
from manualplan.sim.scene import GRIPPER_CLOSED

# The closed fingertips' front lies this far ahead of the tool frame's origin along its x
# axis (measured with signed-distance queries on the PR2's collision hulls: points on the
# tool's x axis leave the tip hulls at x = 0.020–0.022 m).
FINGERTIP_FRONT = 0.022
STANDOFF = 0.05          # m in front of the button before and after a press
OVERSHOOT = 0.008        # m pushed beyond the full travel (the button's end stop takes the rest)


def fingertip_target(point, direction, depth: float, tilt: float = 0.08,
                     fingers_level: bool = False) -> PoseTarget:
    """Put the closed fingertips' front `depth` m past `point` along `direction`, the
    gripper pointing along `direction` within `tilt` rad (`fingers_level`: the fingers side
    by side, not one above the other)."""
    p = np.asarray(point, float) + direction * depth
    return PoseTarget(tuple(p), approach=tuple(direction), approach_tolerance=tilt,
                      fingers_perpendicular_to=(0.0, 0.0, 1.0) if fingers_level else None,
                      tool_point=(FINGERTIP_FRONT, 0.0, 0.0))


def press_frames(joint, point, direction, depth: float, first: bool = True) -> list[Keyframe]:
    """The keyframes of one press at `point` (world) along `direction`, the fingertips
    `depth` m in: to the standoff (`first`: with the base placed for the press), in, hold,
    back out to the standoff."""
    # Fingers one above the other, the upper one's link rises behind the tip into what is
    # above the key (the microwave's timer knob, 2.5 cm over its start button): keep them level.
    standoff = fingertip_target(point, direction, -STANDOFF, fingers_level=True)
    pressed = fingertip_target(point, direction, depth, fingers_level=True)
    # Pressed in, the fingertips meet the button and the face around it.
    touching = (joint.child_body(), joint.parent_body())
    frames = [Keyframe("press", pressed, duration=0.5, touching=touching),
              Keyframe("hold", gripper=GRIPPER_CLOSED, duration=0.15),
              Keyframe("back off", standoff, duration=0.4)]
    if first:
        frames.insert(0, Keyframe("before the button", standoff, GRIPPER_CLOSED,
                                  move_base=True, base_for=pressed, touching=touching))
    return frames


def press(ctx: MotionContext, joint, point_frame, direction_in_frame, threshold: float,
          release: float, times: int = 1, travel: float | None = None) -> Effect:
    """Press the button on prismatic `joint` at `point_frame` `times` times."""
    return attempt(lambda: _press(ctx, joint, point_frame, np.asarray(direction_in_frame, float),
                                  threshold, release, times, travel))


def _press(ctx, joint, point_frame, direction_in_frame, threshold, release, times, travel) -> Effect:
    station = ctx.station
    X = station.frame_pose(point_frame)
    direction = X.rotation().multiply(direction_in_frame)
    direction /= np.linalg.norm(direction)
    point = X.translation()
    depth = (travel if travel is not None else threshold) + OVERSHOOT
    # Measured from the button's rest position, so a preloaded spring does not count as travel.
    rest = station.joint_position(joint.name(), joint.model_instance())
    peaks: list[float] = []
    finals: list[float] = []
    for k in range(times):
        peak = [rest]

        def watch(s, peak=peak):
            peak[0] = max(peak[0], s.joint_position(joint.name(), joint.model_instance()))

        frames = press_frames(joint, point, direction, depth, first=k == 0)
        run_keyframes(ctx, frames, monitor=watch)
        station.settle(0.1, monitor=watch)
        peaks.append(peak[0] - rest)
        finals.append(station.joint_position(joint.name(), joint.model_instance()) - rest)
    measured = {"presses": times, "peak_travel_m": [rounded(p, 5) for p in peaks],
                "final_travel_m": [rounded(f, 5) for f in finals], "threshold_m": threshold}
    short = [i + 1 for i, p in enumerate(peaks) if p < threshold]
    stuck = [i + 1 for i, f in enumerate(finals) if f > release]
    if not short and not stuck:
        return Effect(True, measured, f"pressed {times}x, travel {max(peaks) * 1000:.1f} mm "
                                      f"(threshold {threshold * 1000:.1f} mm), released")
    if short:
        return Effect(False, measured, f"press {short[0]} moved the button only "
                                       f"{peaks[short[0] - 1] * 1000:.1f} mm of {threshold * 1000:.1f}")
    return Effect(False, measured, f"the button stayed down after press {stuck[0]}")


class PressButton(Primitive):
    """press / push a button (its `press` affordance) as many times as the step says."""

    kinds = (ActionKind.PRESS, ActionKind.PUSH)
    affordances = ("press",)
    lacking = "it has nothing to press"

    def run(self, task: Task) -> Effect:
        """Push the button past its threshold and let it spring back, `times` times."""
        task.gripper.require_free(task.element)
        spec, live = task.element.press, task.live
        return press(task.motion, live.joint(spec.joint), live.frame(spec.point), spec.direction,
                     spec.threshold, spec.release, times=max(1, task.step.times),
                     travel=spec.travel)


PRIMITIVES = (PressButton(),)
