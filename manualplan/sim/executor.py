"""Walk a plan's steps on the simulated PR2: resolve each step's object (and location) in the
world manifest, hand the step to the primitive the registry chooses, and report the effect
it measured.

A step whose kind no primitive carries out, or whose object the robot cannot act on here (a
fixed appliance to "place", water to "fill"), is skipped with the reason, never reported
done. The first failed step (no IK solution, or a check that did not pass) ends the run; the
steps after it are reported as not run.

The executor owns the loop, the gripper's bookkeeping between steps, the return to the
ready posture after a step, and the report; a primitive only carries out its step and
returns its `Effect`.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import replace

from manualplan.plan.model import Plan, Step
from manualplan.sim.ik import IkSolver
from manualplan.sim.motion import MotionContext, back_to_ready
from manualplan.sim.primitives import (
    Effect,
    Gripper,
    LiveWorld,
    Primitive,
    StepSkipped,
    Task,
)
from manualplan.sim.primitives.registry import registry
from manualplan.sim.report import Report, Status, StepReport
from manualplan.sim.scene import Station, StationConfig
from manualplan.sim.world import UnknownLocationError, UnknownObjectError, World


def check_plan(world: World, plan: Plan, skip_unknown: bool = False) -> None:
    """Resolve every object and location the plan's runnable steps name, before anything
    moves: an unknown name is the plan's error (UnknownObjectError lists the candidates),
    unless `skip_unknown` (then such a step is skipped, with that message, when it comes)."""
    if skip_unknown:
        return
    for step in plan.steps:
        primitives = registry().for_kind(step.kind)
        if not primitives:
            continue
        if step.object is not None:
            world.resolve(step.object)
        if step.location is not None and any(p.takes_location for p in primitives):
            world.resolve_location(step.location)


class Executor:
    """Runs plans in one world; the station is built once and keeps its state across steps."""

    def __init__(self, world: World, config: StationConfig | None = None, *,
                 skip_unknown: bool = False):
        config = replace(config or StationConfig(), robot_base=tuple(world.robot_base),
                         robot_joints=tuple(world.robot_joints))
        self.world = world
        self.skip_unknown = skip_unknown
        self.station = Station(world.directives_yaml(), config, packages=dict(world.packages))
        self.live = LiveWorld(world, self.station)
        self.motion = MotionContext(self.station, IkSolver(self.station))
        self.gripper = Gripper()
        self.station.settle(0.2)   # let free objects come to rest on their supports

    def run(self, plan: Plan, on_step: Callable[[StepReport], None] | None = None) -> Report:
        """Carry out the plan's steps in order (after checking its names, see `check_plan`);
        `on_step` sees each step's report as it is made. Ctrl-C ends the run with the report
        of the steps done so far, the rest "not run", and `interrupted` set."""
        check_plan(self.world, plan, self.skip_unknown)
        reports: list[StepReport] = []
        failed = interrupted = False
        for step in plan.steps:
            if failed or interrupted:
                why = "interrupted (Ctrl-C)" if interrupted else "an earlier step failed"
                report = self._report(step, Status.NOT_RUN, why)
            else:
                try:
                    report = self.run_step(step)
                except KeyboardInterrupt:
                    interrupted = True
                    report = self._report(step, Status.NOT_RUN, "interrupted (Ctrl-C)")
                failed = report.status is Status.FAILED
            reports.append(report)
            if on_step is not None:
                on_step(report)
        cfg = self.station.config
        return Report(plan=plan.source, world=str(self.world.path), steps=tuple(reports),
                      settings={"time_step": cfg.time_step, "contact_model": cfg.contact_model},
                      ik_times=tuple(self.motion.ik_times), interrupted=interrupted)

    def run_step(self, step: Step) -> StepReport:
        """Carry out one step: done or failed with its measured effect, or skipped."""
        sim_start, wall_start = self.station.time, time.perf_counter()
        try:
            primitive, task = self.prepare(step)
            effect = primitive.run(task)
        except StepSkipped as e:
            return self._report(step, Status.SKIPPED, str(e))
        if effect.ok and self.gripper.holding is None:
            back_to_ready(self.motion)
        status = Status.DONE if effect.ok else Status.FAILED
        return self._report(step, status, effect.message, effect,
                            self.station.time - sim_start, time.perf_counter() - wall_start)

    def prepare(self, step: Step) -> tuple[Primitive, Task]:
        """The primitive for the step and the task it gets; StepSkipped (with the reason)
        when the robot cannot carry the step out here. Nothing moves."""
        primitives = registry().for_kind(step.kind)
        if not primitives:
            raise StepSkipped(f"{step.action!r}: {registry().not_simulated(step.kind)}")
        if step.object is None:
            raise StepSkipped(f"{step.action!r} names no object to act on")
        try:
            element = self.world.resolve(step.object)
        except UnknownObjectError as e:
            raise self._unknown(e) from None
        if element.kind == "not_modelled":
            note = f": {element.note}" if element.note else ""
            raise StepSkipped(f"the {element.name} is not modelled in this world{note}")
        target = None
        if any(p.takes_location for p in primitives):
            if step.location is None:
                raise StepSkipped(f"{step.action!r} gives no place to put the {element.name}")
            try:
                target = self.live.region(self.world.resolve_location(step.location))
            except (UnknownObjectError, UnknownLocationError) as e:
                raise self._unknown(e) from None
        task = Task(step, element, self.live, self.motion, self.gripper, target)
        primitive = registry().choose(step.kind, element)
        if primitive is None:
            raise StepSkipped(primitives[0].unavailable(task))
        return primitive, task

    def _unknown(self, error: Exception) -> Exception:
        """What a name the world lacks raises: the plan's error, or with `skip_unknown` the
        step's skip."""
        return StepSkipped(str(error)) if self.skip_unknown else error

    def _report(self, step: Step, status: Status, reason: str, effect: Effect | None = None,
                sim_time: float = 0.0, wall_time: float = 0.0) -> StepReport:
        obj = step.object.name if step.object else ""
        if step.location is not None:
            obj += f" {step.location.relation} {step.location.object.name}"
        return StepReport(step.id, step.action, step.kind.value, obj.strip(), status, reason,
                          effect, sim_time, wall_time, step.implied)
