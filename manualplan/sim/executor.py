"""Walk a plan's steps on the simulated PR2: resolve each step's object (and location) in the
world manifest, hand the step to the primitive the registry chooses, and report the effect
it measured.

A step whose kind no primitive carries out, or whose object the robot cannot act on here (a
fixed appliance to "place", water to "fill"), is skipped with the reason, never reported
done; one whose effect already holds says so ("already open"). The first failed step (no IK
solution, or a check that did not pass) ends the run; the steps after it are not run.

Effects must last: what each step's effect should keep true (`Primitive.lasting`) is checked
again after every later step and at the end of the plan. A later step acting on the same
element supersedes it; anything else that breaks it undid the step ("undone by step 4.1"),
and the run is then not ok. The report ends with the state of every element a step acted on.

Prohibitions are monitors (`manualplan.sim.monitors`): every constraint of the plan is
watched at every sample of every motion, from the first step to the end-of-plan check; one
that was broken makes the run not ok, and the report says when, during which step, and what
was measured.

The executor owns the loop, the gripper's bookkeeping between steps, the return to the
ready posture after a step, the world's causal links (`Mechanisms`), and the report; a
primitive only carries out its step and returns its `Effect`. Motions call the station's
observers every sample period, where monitors of a whole run hook in.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace

from manualplan.plan.model import Plan, Step
from manualplan.sim.ik import IkSolver
from manualplan.sim.lasting import END, JointPast, Kept, Lasting, Ledger, element_state
from manualplan.sim.mechanisms import Mechanisms
from manualplan.sim.monitors import END as MONITORED_AFTER_LAST
from manualplan.sim.monitors import Monitors
from manualplan.sim.motion import MotionContext, MotionError, back_to_ready
from manualplan.sim.primitives import (
    Effect,
    Gripper,
    LiveWorld,
    Primitive,
    StepSkipped,
    Task,
)
from manualplan.sim.primitives.registry import registry
from manualplan.sim.report import LastingReport, Report, Status, StepReport
from manualplan.sim.scene import Station, StationConfig
from manualplan.sim.transit import CollisionChecks
from manualplan.sim.world import SettingError, UnknownLocationError, UnknownObjectError, World


def check_plan(world: World, plan: Plan, skip_unknown: bool = False) -> None:
    """Resolve every object and location the plan's runnable steps name, and every position
    a turn is set to, before anything moves: an unknown name is the plan's error
    (UnknownObjectError lists the candidates), and so is a position the knob does not have
    (SettingError says what it offers), unless `skip_unknown` (then such a step is skipped,
    with that message, when it comes)."""
    if skip_unknown:
        return
    for step in plan.steps:
        primitives = registry().for_kind(step.kind)
        if not primitives or not any(p.needs_element for p in primitives):
            continue
        if step.object is not None:
            element = world.resolve(step.object)
            if step.setting is not None and step.setting.mode == "to" and element.knob:
                try:
                    element.knob.settings.angle_for(step.setting)
                except SettingError as e:
                    raise SettingError(f"step {step.id}: the {element.name} cannot be turned "
                                       f"{step.setting.text}: {e}") from None
        if step.location is not None and any(p.takes_location for p in primitives):
            world.resolve_location(step.location)


END_SETTLE = 0.5    # s the world is left alone at the end before the last check


@dataclass(frozen=True)
class Outcome:
    """A step as carried out: its report (as `on_step` sees it), the elements it acted on
    (its own and any a causal link moved), and what its effect should keep holding."""

    report: StepReport
    acted_on: tuple[str, ...] = ()
    lasting: tuple[Lasting, ...] = ()


def with_lasting(report: StepReport, kept: list[Kept]) -> StepReport:
    """The step's report with its lasting conditions as last checked, and undone (with
    what was found, and by which step) if one of them broke."""
    lasting = tuple(LastingReport(k.condition.describe(), k.verdict.holds, k.verdict.text,
                                  k.verdict.measured, k.broken_by, k.superseded_by)
                    for k in kept)
    broken = next((k for k in kept if k.broken_by is not None), None)
    if broken is None:
        return replace(report, lasting=lasting)
    by = broken.broken_by
    when = ("at the end of the plan" if by == END else
            "by its own retreat" if by == report.id else f"by step {by}")
    return replace(report, status=Status.UNDONE, lasting=lasting, undone_by=by,
                   reason=f"undone {when}: {broken.verdict.text}")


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
        self.motion = MotionContext(self.station, IkSolver(self.station),
                                    CollisionChecks(self.station))
        self.mechanisms = Mechanisms(world, self.station)
        self.gripper = Gripper()
        self.station.settle(0.2)   # let free objects come to rest on their supports

    def run(self, plan: Plan, on_step: Callable[[StepReport], None] | None = None) -> Report:
        """Carry out the plan's steps in order (after checking its names, see `check_plan`);
        `on_step` sees each step's report as it is made. After every step the effects of
        the earlier ones are checked again, and once more at the end of the plan; the
        plan's prohibitions are watched all along (`manualplan.sim.monitors`). Ctrl-C ends
        the run with the report of the steps done so far, the rest "not run", and
        `interrupted` set."""
        check_plan(self.world, plan, self.skip_unknown)
        monitors = Monitors(plan, self.world, self.live)
        monitors.start()
        try:
            return self._run(plan, monitors, on_step)
        finally:
            monitors.stop()

    def _run(self, plan: Plan, monitors: Monitors, on_step) -> Report:
        outcomes: list[Outcome] = []
        ledger = Ledger()
        failed = interrupted = False
        for step in plan.steps:
            if failed or interrupted:
                why = "interrupted (Ctrl-C)" if interrupted else "an earlier step failed"
                outcome = Outcome(self._report(step, Status.NOT_RUN, why))
            else:
                monitors.step = step.id
                try:
                    outcome = self.carry_out(step)
                except KeyboardInterrupt:
                    interrupted = True
                    outcome = Outcome(self._report(step, Status.NOT_RUN, "interrupted (Ctrl-C)"))
                else:
                    failed = outcome.report.status is Status.FAILED
                    ledger.after_step(step.id, outcome.acted_on, outcome.lasting, self.live)
            outcomes.append(outcome)
            if on_step is not None:
                on_step(outcome.report)
        monitors.step = MONITORED_AFTER_LAST
        return self.finish(plan, outcomes, ledger, monitors, interrupted)

    def finish(self, plan: Plan, outcomes: list[Outcome], ledger: Ledger,
               monitors: Monitors | None = None, interrupted: bool = False) -> Report:
        """The report of the steps carried out so far: leave the world alone for a moment,
        check every effect that should still hold once more (the end-of-plan check), read
        the final state of every element a step acted on, and what became of each
        prohibition (`monitors`)."""
        if ledger.active():
            self.station.settle(END_SETTLE)
            ledger.at_end(self.live)
        steps = tuple(with_lasting(o.report, ledger.of_step(o.report.id)) for o in outcomes)
        touched = dict.fromkeys(name for o in outcomes for name in o.acted_on)
        final = tuple(element_state(self.live, self.world.element(name)) for name in touched)
        cfg = self.station.config
        return Report.of(plan.source, str(self.world.path), steps,
                         {"time_step": cfg.time_step, "contact_model": cfg.contact_model},
                         tuple(self.motion.ik_times), final,
                         monitors.reports() if monitors is not None else (), interrupted)

    def carry_out(self, step: Step) -> Outcome:
        """Carry out one step: done, already done, or failed with its measured effect, or
        skipped; with the elements it acted on and what its effect should keep holding."""
        sim_start, wall_start = self.station.time, time.perf_counter()
        skipped_start = self.station.fast_forwarded
        try:
            primitive, task = self.prepare(step)
            effect = primitive.run(task)
        except StepSkipped as e:
            return Outcome(self._report(step, Status.SKIPPED, str(e)))
        lasting = primitive.lasting(task, effect) if effect.ok else ()
        # A primitive that acts on no element (a wait) leaves the arm where it was.
        if effect.ok and not effect.already and self.gripper.holding is None \
                and primitive.needs_element:
            try:
                back_to_ready(self.motion)
            except MotionError as e:
                effect = replace(effect, ok=False, message=f"{effect.message}; then {e}",
                                 measured={**effect.measured, "way_back": e.measured})
        self.mechanisms.settle()
        effect, caused = self._caused(effect, sim_start)
        lasting = lasting + caused if effect.ok else ()
        status = (Status.FAILED if not effect.ok else
                  Status.ALREADY if effect.already else Status.DONE)
        acted_on = (*([task.element.name] if task.element else []), *(c.element for c in caused))
        report = self._report(step, status, effect.message, effect,
                              self.station.time - sim_start, time.perf_counter() - wall_start)
        skipped = self.station.fast_forwarded - skipped_start
        if skipped:
            report = replace(report, fast_forwarded=round(skipped, 3))
        return Outcome(report, acted_on, lasting)

    def _caused(self, effect: Effect, since: float) -> tuple[Effect, tuple[Lasting, ...]]:
        """The effect with what the world's causal links did during the step (a cover its
        button released), and the conditions those leave; failed if a part did not move."""
        fired = self.mechanisms.fired_since(since)
        if not fired:
            return effect, ()
        caused, conditions, said = {}, [], []
        ok = effect.ok
        for f in fired:
            target = self.world.element(f.cause.target)
            part = target.hinge or target.lift
            raising = f.cause.raising
            word = {"opens": "open", "closes": "closed", "raises": "up", "lowers": "down"}[
                f.cause.action]
            condition = JointPast(target.name, part.joint, raising, part.threshold(raising), word)
            verdict = condition.check(self.live)
            caused[target.name] = {"by_itself": f.cause.action, "start": round(f.start, 4),
                                   "final": verdict.measured["position"],
                                   "threshold": part.threshold(raising)}
            conditions.append(condition)
            ok &= verdict.holds
            said.append(f"the {target.name} {f.cause.action} by itself "
                        f"({f.start:.2f} → {verdict.measured['position']:.2f})" if verdict.holds
                        else f"but the {target.name} did not end {word} "
                             f"({verdict.measured['position']:.2f})")
        message = "; ".join([effect.message, *said])
        return replace(effect, ok=ok, measured={**effect.measured, "caused": caused},
                       message=message), tuple(conditions)

    def prepare(self, step: Step) -> tuple[Primitive, Task]:
        """The primitive for the step and the task it gets; StepSkipped (with the reason)
        when the robot cannot carry the step out here. Nothing moves."""
        primitives = registry().for_kind(step.kind)
        if not primitives:
            raise StepSkipped(f"{step.action!r}: {registry().not_simulated(step.kind)}")
        if not primitives[0].needs_element:
            return primitives[0], Task(step, None, self.live, self.motion, self.gripper)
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

    @staticmethod
    def _report(step: Step, status: Status, reason: str, effect: Effect | None = None,
                sim_time: float = 0.0, wall_time: float = 0.0) -> StepReport:
        obj = step.object.name if step.object else ""
        if step.location is not None:
            obj += f" {step.location.relation} {step.location.object.name}"
        return StepReport(step.id, step.action, step.kind.value, obj.strip(), step.implied,
                          status, reason, effect, round(sim_time, 3), round(wall_time, 3),
                          schedule=step.schedule.text if step.schedule else None)
