"""pick (approach, open, grasp, close, lift) and place (carry, lower, release, retreat);
insert is a place whose region is a receptacle, remove a pick checked against its container."""

from __future__ import annotations

import numpy as np

from manualplan.sim.ik import PoseTarget
from manualplan.sim.motion import (Keyframe, MotionContext, MotionError, run_keyframes,
                                   solve_keyframes)
from manualplan.sim.primitives import Effect, attempt, rounded
from manualplan.sim.scene import GRIPPER_CLOSED, GRIPPER_OPEN

UP = np.array([0.0, 0.0, 1.0])
PRE_GRASP = 0.12          # m back along the approach
LIFT = 0.10               # m
OFF_SUPPORT = 0.03        # m the object must rise to count as picked
SLIP = 0.02               # m the object may shift in the gripper while lifted
UPRIGHT_DEG = 15.0
SET_DOWN = -0.003              # m below the target height the tool goes before letting go
CORRECTION_TOLERANCE = 0.003   # m of horizontal miss left uncorrected before lowering


def horizontal_approach(station, point) -> np.ndarray:
    """Unit horizontal direction from the robot's base to `point`."""
    base = station.body_pose(station.plant.GetBodyByName("base_link", station.robot)).translation()
    d = np.asarray(point, float) - base
    d[2] = 0.0
    norm = np.linalg.norm(d)
    return d / norm if norm > 1e-6 else np.array([1.0, 0.0, 0.0])


def side_grasp(point, approach, back: float = 0.0, up: float = 0.0,
               fingers_normal=UP) -> PoseTarget:
    """Tool at `point` (moved `back` against the approach and `up`), tool x along `approach`,
    the fingers closing perpendicular to `fingers_normal` (None: any roll)."""
    p = np.asarray(point, float) - back * np.asarray(approach) + up * UP
    normal = None if fingers_normal is None else tuple(fingers_normal)
    return PoseTarget(tuple(p), approach=tuple(approach), fingers_perpendicular_to=normal)


def pick(ctx: MotionContext, body, grasp_offset=(0.0, 0.0, 0.0), approach=None,
         fingers_normal=UP, lift: float = LIFT, container=None) -> Effect:
    """Grasp `body` at `grasp_offset` (its frame) and lift it by `lift` m. `approach` (world)
    None: from the side, from where the robot stands. `container`: a region (with
    `contains(p_W)`) the body must leave."""
    return attempt(lambda: _pick(ctx, body, np.asarray(grasp_offset, float), approach,
                                 fingers_normal, lift, container))


def first_reachable(ctx: MotionContext, candidates, frames_for):
    """The first candidate whose keyframes all have IK solutions (solved, not moved); the
    last candidate's MotionError when none has."""
    for k, candidate in enumerate(candidates):
        try:
            solve_keyframes(ctx, frames_for(candidate))
            return candidate
        except MotionError:
            if k == len(candidates) - 1:
                raise
    raise ValueError("no candidates")


def approach_candidates(station, point) -> list[np.ndarray]:
    """Side approaches to try for a round object, best first: straight ahead of the robot
    (square to the counter it faces), from the base towards the object, then either side."""
    yaw = station.joint_position("theta", station.robot)
    towards = horizontal_approach(station, point)
    toward_yaw = float(np.arctan2(towards[1], towards[0]))
    yaws = [yaw, toward_yaw, yaw - 0.5, yaw + 0.5, yaw - 1.0, yaw + 1.0]
    return [np.array([np.cos(a), np.sin(a), 0.0]) for a in yaws]


def _pick(ctx, body, grasp_offset, approach, fingers_normal, lift, container) -> Effect:
    station = ctx.station
    start = station.body_pose(body)
    grasp = start.multiply(grasp_offset)
    if approach is None:
        candidates, fingers_normal = approach_candidates(station, grasp), UP
    else:
        candidates = [np.asarray(approach, float) / np.linalg.norm(approach)]

    def at(approach, **offsets):
        return side_grasp(grasp, approach, fingers_normal=fingers_normal, **offsets)

    def approach_frames(a):
        return [Keyframe("pre-grasp", at(a, back=PRE_GRASP), GRIPPER_OPEN, move_base=True,
                         base_for=at(a, up=lift), touching=(body,)),
                Keyframe("grasp", at(a), touching=(body,)),
                Keyframe("close", gripper=GRIPPER_CLOSED, duration=0.8)]

    approach = first_reachable(ctx, candidates, approach_frames)
    run_keyframes(ctx, approach_frames(approach))
    held_offset = station.tool_pose().inverse().multiply(station.body_pose(body).translation())
    run_keyframes(ctx, [Keyframe("lift", at(approach, up=lift), touching=(body,), careful=True)])
    station.settle(0.2)
    end = station.body_pose(body).translation()
    rise = end[2] - start.translation()[2]
    slip = np.linalg.norm(station.tool_pose().inverse().multiply(end) - held_offset)
    held = station.robot_touches(body)
    measured = {"rise_m": rounded(rise), "slip_in_gripper_m": rounded(slip), "in_contact": held,
                "gripper_rad": rounded(station.joint_position("r_gripper_l_finger_joint"))}
    if container is not None:
        measured["out_of_container"] = not container.contains(end)
    ok = rise > OFF_SUPPORT and slip < SLIP and held and measured.get("out_of_container", True)
    if ok:
        return Effect(True, measured, f"lifted {rise * 100:.1f} cm, moving with the gripper")
    why = ("not lifted off its support" if rise <= OFF_SUPPORT else
           "slipped in the gripper" if slip >= SLIP else
           "not held by the gripper" if not held else "still inside its container")
    return Effect(False, measured, f"pick failed: {why}")


def place(ctx: MotionContext, body, target, region, *, from_above: bool = False,
          near: tuple = (), upright_deg: float = UPRIGHT_DEG) -> Effect:
    """Put the held `body` so its origin lands at `target` (world); check it rests in
    `region` (anything with `contains(p_W)`), upright and released. The body comes in level
    along the gripper's approach (under a spout, onto a tray), or `from_above` (into a
    receptacle). `near`: bodies the gripper may come close to there (the receptacle)."""
    return attempt(lambda: _place(ctx, body, np.asarray(target, float), region, from_above,
                                  near, upright_deg))


def _place(ctx, body, target, region, from_above, near, upright_deg) -> Effect:
    station = ctx.station
    tool = station.tool_pose()
    axes = tool.rotation().matrix()
    approach, fingers_normal = axes[:, 0].copy(), axes[:, 2].copy()
    if abs(approach[2]) < 0.5:          # a side grasp: keep it level
        approach[2], fingers_normal = 0.0, UP
    approach /= np.linalg.norm(approach)
    tool_target = target + (tool.translation() - station.body_pose(body).translation())
    level = approach.copy()
    level[2] = 0.0
    level = (level / np.linalg.norm(level) if np.linalg.norm(level) > 0.2
             else horizontal_approach(station, tool_target))

    def at(back=0.0, up=0.0, shift=np.zeros(3)):
        # Back off level (not along a tilted approach), so the carried object comes in
        # from in front of the appliance rather than through its top.
        return side_grasp(tool_target + shift - back * level, approach,
                          fingers_normal=fingers_normal, up=up)

    clearance = 0.06 if from_above else 0.015
    touching = (body, *near)
    run_keyframes(ctx, [
        Keyframe("before the target", at(back=PRE_GRASP, up=clearance), move_base=True,
                 base_for=(at(up=clearance), at(up=SET_DOWN)), touching=touching, careful=True),
        Keyframe("over the target" if from_above else "slide in", at(up=clearance),
                 touching=touching, careful=True),
    ])
    # Measured correction: the arm's tracking error and the grasp's give shift the object by
    # a centimetre or two; move the tool by what the object still misses before lowering.
    shift = np.zeros(3)
    for _ in range(2):
        miss = target - station.body_pose(body).translation()
        miss[2] = 0.0
        if np.linalg.norm(miss) < CORRECTION_TOLERANCE:
            break
        try:
            run_keyframes(ctx, [Keyframe("correct", at(up=clearance, shift=shift + miss),
                                         touching=touching, careful=True)])
        except MotionError:
            break       # set down uncorrected: the region check below still measures it
        shift = shift + miss
    run_keyframes(ctx, [
        # Down onto the support (a little into it: the grasp gives) so the support's friction
        # holds the object while the fingers open, instead of a finger dragging it along.
        Keyframe("lower", at(up=SET_DOWN, shift=shift), touching=touching, careful=True),
        Keyframe("release", gripper=GRIPPER_OPEN, duration=1.0),
        Keyframe("retreat", at(back=PRE_GRASP, up=0.02, shift=shift), touching=touching),
    ])
    station.settle(0.3)
    pose = station.body_pose(body)
    p = pose.translation()
    tilt = np.degrees(np.arccos(np.clip(pose.rotation().matrix()[2, 2], -1.0, 1.0)))
    measured = {"position": [rounded(v) for v in p],
                "error_m": rounded(np.linalg.norm(p - target)),
                "tilt_deg": rounded(tilt, 2), "in_region": region.contains(p),
                "released": not station.robot_touches(body)}
    ok = measured["in_region"] and tilt < upright_deg and measured["released"]
    if ok:
        return Effect(True, measured, f"resting {measured['error_m'] * 100:.1f} cm from the target, upright")
    why = ("outside the target region" if not measured["in_region"] else
           f"tilted {tilt:.0f} deg" if tilt >= upright_deg else "still in the gripper")
    return Effect(False, measured, f"place failed: {why}")
