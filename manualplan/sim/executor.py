"""Walk a plan's steps on the simulated PR2: resolve each step's object and location in the
world manifest, run the primitive its action kind maps to, and record the measured effect.

A step whose kind has no primitive, or whose object the robot cannot act on here (a fixed
appliance to "place", water to "fill"), is skipped with the reason, never reported done.
The first failed step (no IK solution, or a check that did not pass) ends the run; the
steps after it are reported as not run.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace
from typing import Callable

import numpy as np

from manualplan.errors import ManualplanError
from manualplan.plan.model import ActionKind, Plan, Step
from manualplan.sim.ik import IkSolver
from manualplan.sim.motion import MotionContext, back_to_ready
from manualplan.sim.primitives import Effect
from manualplan.sim.report import Report, Status, StepReport
from manualplan.sim.scene import Station, StationConfig
from manualplan.sim.world import (Element, Ref, Region, UnknownLocationError,
                                  UnknownObjectError, World)

# Kinds no primitive here carries out, with the reason reported.
NO_PRIMITIVE = {
    ActionKind.POUR: "pouring liquids is not simulated",
    ActionKind.FILL: "filling with water is not simulated (no liquids in the scene)",
    ActionKind.PLUG: "the PR2 here has no cable or outlet to plug into",
    ActionKind.UNPLUG: "the PR2 here has no cable or outlet to unplug",
    ActionKind.WAIT: "waiting has no robot motion",
    ActionKind.OTHER: "no primitive for this action",
}


class StepSkipped(Exception):
    """The step cannot be carried out by the robot in this world; the message says why."""


@dataclass(frozen=True)
class RegionInWorld:
    """A manifest region with its frame's current world pose, for checks in world points."""

    region: Region
    X_WF: object   # RigidTransform

    def contains(self, p_W) -> bool:
        return self.region.contains(self.X_WF.inverse().multiply(np.asarray(p_W, float)))

    def center_W(self) -> np.ndarray:
        return self.X_WF.multiply(np.asarray(self.region.center, float))


def check_plan(world: World, plan: Plan, skip_unknown: bool = False) -> None:
    """Resolve every object and location the plan's runnable steps name, before anything
    moves: an unknown name is the plan's error (UnknownObjectError lists the candidates),
    unless `skip_unknown` (then such a step is skipped, with that message, when it comes)."""
    if skip_unknown:
        return
    for step in plan.steps:
        if step.kind in NO_PRIMITIVE:
            continue
        if step.object is not None:
            world.resolve(step.object)
        if step.location is not None and step.kind in (ActionKind.PLACE, ActionKind.INSERT):
            world.resolve_location(step.location)


class Executor:
    """Runs plans in one world; the station is built once and keeps its state across steps."""

    def __init__(self, world: World, config: StationConfig | None = None, *,
                 skip_unknown: bool = False):
        config = config or StationConfig()
        self.skip_unknown = skip_unknown
        config = replace(config, robot_base=tuple(world.robot_base),
                         robot_joints=tuple(world.robot_joints))
        self.world = world
        self.station = Station(world.directives_yaml(), config, packages=dict(world.packages))
        self.ctx = MotionContext(self.station, IkSolver(self.station))
        self.held: Element | None = None
        self.station.settle(0.2)   # let free objects come to rest on their supports

    # --- plant lookups -----------------------------------------------------------------
    def body(self, ref: Ref):
        plant = self.station.plant
        return plant.GetBodyByName(ref.name, plant.GetModelInstanceByName(ref.model))

    def frame(self, ref: Ref):
        plant = self.station.plant
        return plant.GetFrameByName(ref.name, plant.GetModelInstanceByName(ref.model))

    def joint(self, ref: Ref):
        plant = self.station.plant
        return plant.GetJointByName(ref.name, plant.GetModelInstanceByName(ref.model))

    def region(self, region: Region) -> RegionInWorld:
        return RegionInWorld(region, self.station.frame_pose(self.frame(region.frame)))

    # --- the run -----------------------------------------------------------------------
    def run(self, plan: Plan, on_step: Callable[[StepReport], None] | None = None) -> Report:
        check_plan(self.world, plan, self.skip_unknown)
        reports: list[StepReport] = []
        failed = False
        for step in plan.steps:
            if failed:
                report = self._report(step, Status.NOT_RUN, "an earlier step failed")
            else:
                report = self.run_step(step)
                failed = report.status is Status.FAILED
            reports.append(report)
            if on_step is not None:
                on_step(report)
        cfg = self.station.config
        return Report(plan=plan.source, world=str(self.world.path), steps=tuple(reports),
                      settings={"time_step": cfg.time_step, "contact_model": cfg.contact_model},
                      ik_times=tuple(self.ctx.ik_times))

    def run_step(self, step: Step) -> StepReport:
        sim_start, wall_start = self.station.time, time.perf_counter()
        try:
            effect = self.dispatch(step)
        except StepSkipped as e:
            return self._report(step, Status.SKIPPED, str(e))
        except ManualplanError:
            raise
        status = Status.DONE if effect.ok else Status.FAILED
        if effect.ok and self.held is None:
            back_to_ready(self.ctx)
        return self._report(step, status, effect.message, effect,
                            self.station.time - sim_start, time.perf_counter() - wall_start)

    def _report(self, step: Step, status: Status, reason: str, effect: Effect | None = None,
                sim_time: float = 0.0, wall_time: float = 0.0) -> StepReport:
        obj = step.object.name if step.object else ""
        if step.location is not None:
            obj += f" {step.location.relation} {step.location.object.name}"
        return StepReport(step.id, step.action, step.kind.value, obj.strip(), status, reason,
                          effect, sim_time, wall_time, step.implied)

    # --- kinds -------------------------------------------------------------------------
    def dispatch(self, step: Step) -> Effect:
        if step.kind in NO_PRIMITIVE:
            raise StepSkipped(f"{step.action!r}: {NO_PRIMITIVE[step.kind]}")
        if step.object is None:
            raise StepSkipped(f"{step.action!r} names no object to act on")
        try:
            element = self.world.resolve(step.object)
        except UnknownObjectError as e:
            if not self.skip_unknown:
                raise
            raise StepSkipped(str(e)) from None
        if element.kind == "not_modelled":
            note = f": {element.note}" if element.note else ""
            raise StepSkipped(f"the {element.name} is not modelled in this world{note}")
        handler = {
            ActionKind.PICK: self.do_pick, ActionKind.REMOVE: self.do_remove,
            ActionKind.PLACE: self.do_place, ActionKind.INSERT: self.do_place,
            ActionKind.PRESS: self.do_press, ActionKind.PUSH: self.do_press,
            ActionKind.OPEN: self.do_articulate, ActionKind.CLOSE: self.do_articulate,
            ActionKind.LIFT: self.do_articulate, ActionKind.LOWER: self.do_articulate,
            ActionKind.TURN: self.do_turn,
        }[step.kind]
        return handler(step, element)

    def do_pick(self, step: Step, element: Element, container: RegionInWorld | None = None) -> Effect:
        from manualplan.sim.primitives.pick_place import pick

        if element.kind != "graspable" or not element.grasps:
            raise StepSkipped(f"the {element.name} is {element.kind} in this world; "
                              "the robot cannot pick it up")
        if self.held is not None:
            if self.held.name == element.name:
                raise StepSkipped(f"the {element.name} is already in the gripper")
            raise StepSkipped(f"the gripper already holds the {self.held.name}")
        grasp = element.grasps[0]
        body = self.body(element.body)
        approach, fingers_normal = self.grasp_direction(grasp)
        effect = pick(self.ctx, body, self.grasp_offset(body, grasp.frame), approach=approach,
                      fingers_normal=fingers_normal, container=container)
        if effect.ok:
            self.held = element
        return effect

    def grasp_offset(self, body, frame_ref: Ref) -> np.ndarray:
        X_WB = self.station.body_pose(body)
        return X_WB.inverse().multiply(self.station.frame_pose(self.frame(frame_ref)).translation())

    def grasp_direction(self, grasp) -> tuple[np.ndarray | None, np.ndarray | None]:
        """(approach, the normal the fingers close perpendicular to), in the world. The
        approach is None when the grasp is round and side-on: the primitive then comes from
        wherever the robot stands; the normal is None when any roll grasps as well."""
        R = self.station.frame_pose(self.frame(grasp.frame)).rotation().matrix()
        approach = R @ np.asarray(grasp.approach, float)
        approach /= np.linalg.norm(approach)
        if not grasp.yaw_free:
            return approach, R[:, 2]
        if abs(approach[2]) < 0.5:
            return None, None
        if abs(approach[2]) > 0.95:
            return approach, None
        # Tilted: close the fingers level, across the approach, so the object hangs
        # symmetrically between them while carried.
        fingers = np.cross([0.0, 0.0, 1.0], approach)
        return approach, np.cross(approach, fingers / np.linalg.norm(fingers))

    def do_remove(self, step: Step, element: Element) -> Effect:
        body = self.body(element.body)
        p = self.station.body_pose(body).translation()
        container = next((self.region(r) for r in self.world.regions
                          if self.region(r).contains(p)), None)
        return self.do_pick(step, element, container=container)

    def do_place(self, step: Step, element: Element) -> Effect:
        from manualplan.sim.primitives.pick_place import place

        if step.location is None:
            raise StepSkipped(f"{step.action!r} gives no place to put the {element.name}")
        try:
            region = self.region(self.world.resolve_location(step.location))
        except (UnknownObjectError, UnknownLocationError) as e:
            if not self.skip_unknown:
                raise
            raise StepSkipped(str(e)) from None
        if self.held is None or self.held.name != element.name:
            if element.kind != "graspable":
                body_at = self.station.body_pose(self.body(element.body)).translation()
                where = "already there" if region.contains(body_at) else "not movable"
                raise StepSkipped(f"the {element.name} is {element.kind} in this world "
                                  f"({where}); the robot cannot carry it")
            picked = self.do_pick(step, element)
            if not picked.ok:
                return picked
        target = region.center_W()
        into = self.world_relation(step.location.relation) == "in"
        # The gripper works close to the whole appliance the region belongs to (a raised
        # facing above a K-Cup housing), not only the body the region is on.
        plant = self.station.plant
        host = self.frame(region.region.frame).body().model_instance()
        near = tuple(plant.get_body(b) for b in plant.GetBodyIndices(host))
        effect = place(self.ctx, self.body(element.body), target, region, from_above=into,
                       near=near)
        if effect.ok:
            self.held = None
        return effect

    @staticmethod
    def world_relation(relation: str) -> str:
        from manualplan.sim.world import RELATIONS
        return RELATIONS.get(" ".join(relation.lower().split()), relation)

    def do_press(self, step: Step, element: Element) -> Effect:
        from manualplan.sim.primitives.press import press

        if element.press is None:
            raise StepSkipped(f"the {element.name} is {element.kind} in this world; "
                              "it has nothing to press")
        self._need_free_gripper(element)
        spec = element.press
        return press(self.ctx, self.joint(spec.joint), self.frame(spec.point), spec.direction,
                     spec.threshold, spec.release, times=max(1, step.times), travel=spec.travel)

    def do_articulate(self, step: Step, element: Element) -> Effect:
        from manualplan.sim.primitives.hinge import articulate

        raising = step.kind in (ActionKind.OPEN, ActionKind.LIFT)
        spec = element.hinge or element.lift
        if spec is None:
            if step.kind is ActionKind.LIFT and element.kind == "graspable":
                return self.do_pick(step, element)
            raise StepSkipped(f"the {element.name} is {element.kind} in this world; it has "
                              f"no hinge or lifting joint to {step.action}")
        self._need_free_gripper(element)
        high = getattr(spec, "open_threshold", None) or getattr(spec, "up_threshold")
        low = (spec.closed_threshold if hasattr(spec, "closed_threshold")
               else spec.down_threshold)
        push = spec.push if not raising else getattr(spec, "lift_point", None)
        return articulate(self.ctx, self.joint(spec.joint), raising=raising,
                          threshold=high if raising else low,
                          handle=self._handle(spec.handle), push=self._push(push))

    def do_turn(self, step: Step, element: Element) -> Effect:
        from manualplan.sim.primitives.turn import turn

        if element.knob is None:
            raise StepSkipped(f"the {element.name} is {element.kind} in this world; "
                              "it has no knob to turn")
        self._need_free_gripper(element)
        return turn(self.ctx, self.joint(element.knob.joint), self._handle(element.knob.handle),
                    angle=np.pi / 2)

    def _handle(self, grasp):
        if grasp is None:
            return None
        frame = self.frame(grasp.frame)
        return frame, np.asarray(grasp.approach, float)

    def _push(self, push):
        if push is None:
            return None
        return self.frame(push.frame), np.asarray(push.direction, float)

    def _need_free_gripper(self, element: Element) -> None:
        if self.held is not None:
            raise StepSkipped(f"the gripper holds the {self.held.name}; it cannot also "
                              f"operate the {element.name}")
