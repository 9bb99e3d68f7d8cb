"""What a simulated run achieved, step by step: a text table for people, JSON for tools.

The JSON form is the published contract `manualplan.sim-report/2`; like the plan's, it is
generated from the dataclasses below by `manualplan.plan.jsonform` (writer and schema), and
`manualplan/sim/report.schema.json` is republished with `python -m manualplan.sim.report`
(tests/sim/test_sim_report.py fails until it is current).
"""

from __future__ import annotations

import json
import statistics
import sys
from dataclasses import dataclass
from enum import Enum
from pathlib import Path
from typing import Any

from manualplan.plan.jsonform import defs_schema, encode, record_schema, written_when_set
from manualplan.sim.lasting import ElementState
from manualplan.sim.monitors import ConstraintReport, Verdict
from manualplan.sim.primitives import Effect

REPORT_SCHEMA = "manualplan.sim-report/2"
SCHEMA_PATH = Path(__file__).with_name("report.schema.json")
REGENERATE = "python -m manualplan.sim.report"


class Status(str, Enum):
    """What became of a step."""

    DONE = "done"
    ALREADY = "already"      # its effect held before it: nothing to do ("already open")
    UNDONE = "undone"        # done, but a later step (or its own retreat) undid its effect
    FAILED = "failed"
    SKIPPED = "skipped"
    NOT_RUN = "not run"      # after a failed step the run stops


@dataclass(frozen=True)
class LastingReport:
    """One condition a step's effect should keep (`condition`), as last checked: whether it
    held, what was read, and the step after which it no longer held (`broken_by`, "end" for
    the end-of-plan check) or the later step that acted on the element (`superseded_by`)."""

    condition: str
    holds: bool
    found: str
    measured: dict[str, Any]
    broken_by: str | None = written_when_set()
    superseded_by: str | None = written_when_set()


@dataclass(frozen=True)
class StepReport:
    """One step's outcome: which step, what happened and why, the measured effect, the
    simulated and wall-clock seconds it took, and what its effect was to keep holding."""

    id: str
    action: str
    kind: str
    object: str
    implied: bool
    status: Status
    reason: str                      # why skipped / failed, or what was done
    effect: Effect | None = None
    sim_time: float = 0.0            # s simulated for this step
    wall_time: float = 0.0           # s of wall clock
    lasting: tuple[LastingReport, ...] = ()
    undone_by: str | None = written_when_set()   # a step id, or "end"
    fast_forwarded: float | None = written_when_set()   # s of sim_time a wait skipped ahead
    schedule: str | None = written_when_set()    # "once a week": reported, run once here


@dataclass(frozen=True)
class IkSummary:
    """How many IK solves the run made and how long they took (ms)."""

    poses: int
    mean_ms: float | None
    p90_ms: float | None

    @classmethod
    def of(cls, times: tuple[float, ...]) -> IkSummary:
        """The summary of solve times in seconds."""
        if not times:
            return cls(0, None, None)
        ordered = sorted(times)
        return cls(len(times), round(1000 * statistics.mean(times), 2),
                   round(1000 * ordered[int(0.9 * (len(ordered) - 1))], 2))


@dataclass(frozen=True)
class Report:
    """A whole run: the plan and world, whether it achieved the plan (`ok`), every step's
    report, the simulator's settings, the IK solve times, and where every element a step
    touched ended, and what became of each prohibition (`constraints`). Made with
    `Report.of`, which works out the totals; the real-time factor leaves out the time a long
    wait fast-forwarded."""

    plan: str
    world: str
    ok: bool                         # no step failed, no effect undone, no prohibition broken
    counts: dict[str, int]
    settings: dict[str, Any]
    sim_time: float
    wall_time: float
    real_time_factor: float | None
    ik: IkSummary
    steps: tuple[StepReport, ...]
    final_state: tuple[ElementState, ...] = ()
    constraints: tuple[ConstraintReport, ...] = ()
    fast_forwarded: float | None = written_when_set()   # s of sim_time no physics ran
    interrupted: bool = False       # Ctrl-C stopped the run: the steps after are "not run"

    @classmethod
    def of(cls, plan: str, world: str, steps: tuple[StepReport, ...],
           settings: dict[str, Any] | None = None, ik_times: tuple[float, ...] = (),
           final_state: tuple[ElementState, ...] = (),
           constraints: tuple[ConstraintReport, ...] = (), interrupted: bool = False) -> Report:
        """The report of these steps and constraints, with its totals."""
        sim_time = sum(s.sim_time for s in steps)
        wall_time = sum(s.wall_time for s in steps)
        skipped = sum(s.fast_forwarded or 0.0 for s in steps)
        bad = (Status.FAILED, Status.UNDONE)
        ok = not any(s.status in bad for s in steps) and not any(
            c.verdict is Verdict.VIOLATED for c in constraints)
        return cls(plan, world, ok,
                   {status.value: sum(s.status is status for s in steps) for status in Status},
                   dict(settings or {}), round(sim_time, 3), round(wall_time, 3),
                   round((sim_time - skipped) / wall_time, 3) if wall_time else None,
                   IkSummary.of(ik_times), tuple(steps), tuple(final_state), tuple(constraints),
                   round(skipped, 3) if skipped else None, interrupted)

    @property
    def failed_step(self) -> StepReport | None:
        """The step that failed and ended the run, if one did."""
        return next((s for s in self.steps if s.status is Status.FAILED), None)

    def to_json(self) -> dict[str, Any]:
        """The report as JSON data (schema `manualplan.sim-report/2`)."""
        return {"schema": REPORT_SCHEMA, **encode(self)}

    def to_json_text(self) -> str:
        """The JSON report as indented text."""
        return json.dumps(self.to_json(), indent=2, ensure_ascii=False)

    def to_table(self) -> str:
        """The report as a text table for people: the steps, the failed step's numbers,
        what a later step undid, and where the touched elements ended."""
        rows = [("step", "action", "object", "status", "sim s", "wall s", "effect / reason")]
        for s in self.steps:
            action = s.action + (" (implied)" if s.implied else "")
            text = s.effect.message if s.effect and s.effect.message else s.reason
            status = s.status.value
            if s.status is Status.UNDONE:
                status = f"undone by {s.undone_by}" if s.undone_by != "end" else "undone at end"
            rows.append((s.id, action, s.object, status,
                         f"{s.sim_time:.2f}", f"{s.wall_time:.2f}", text))
        widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]) - 1)]
        lines = ["  ".join(cell.ljust(w) for cell, w in zip(row[:-1], widths)) + "  " + row[-1]
                 for row in rows]
        lines.insert(1, "  ".join("-" * w for w in widths) + "  " + "-" * 15)
        failed = self.failed_step
        if failed is not None and failed.effect is not None:
            lines.append(f"\nstep {failed.id} failed: {failed.effect.message}")
            for key, value in failed.effect.measured.items():
                lines.append(f"    {key}: {value}")
        for s in self.steps:
            for held in s.lasting:
                if held.broken_by is not None:
                    when = "at the end" if held.broken_by == "end" else f"by step {held.broken_by}"
                    lines.append(f"\nstep {s.id} undone {when}: {held.condition}, but {held.found}")
        if self.final_state:
            lines.append("\nfinal state:")
            lines += [f"    {e.element}: {e.state}" for e in self.final_state]
        scheduled = [s for s in self.steps if s.schedule]
        if scheduled:
            lines.append("\nschedules (each step run once here):")
            lines += [f"    step {s.id} {s.action}: {s.schedule}" for s in scheduled]
        if self.constraints:
            lines.append("\nprohibitions:")
            lines += [f"    {line}" for c in self.constraints for line in _constraint_lines(c)]
        if self.interrupted:
            lines.append("\ninterrupted (Ctrl-C): the steps after the last one done were not run")
        counts = ", ".join(f"{n} {k}" for k, n in self.counts.items() if n)
        broken = sum(c.verdict is Verdict.VIOLATED for c in self.constraints)
        if broken:
            counts += f"; {broken} prohibition{'s' if broken > 1 else ''} violated"
        rtf = f", real-time factor {self.real_time_factor:.2f}" if self.real_time_factor else ""
        skipped = f" ({self.fast_forwarded:.0f} s of it fast-forwarded)" if self.fast_forwarded \
            else ""
        lines.append(f"\n{self.world}: {counts}; simulated {self.sim_time:.1f} s{skipped} in "
                     f"{self.wall_time:.1f} s{rtf}")
        return "\n".join(lines)


def _constraint_lines(c: ConstraintReport) -> list[str]:
    """A prohibition's outcome for the table: its verdict and sentence, then what was found."""
    head = f"sentence {c.sentence}: {c.verdict.value}: {c.text}"
    if c.verdict is Verdict.NOT_MONITORABLE:
        return [head, f"    not monitorable: {c.reason}"]
    if c.violation is None:
        return [head, f"    watched {c.watched} in {c.samples} samples"]
    v = c.violation
    during = f"during step {v.step}" if v.step not in (None, "end") else "after the last step"
    return [head, f"    {during}, at {v.time:.2f} s: {v.what} ({c.violations} of {c.samples} "
                  "samples)"]


# The types the schema names in its $defs.
SCHEMA_DEFS = {"effect": Effect, "status": Status, "verdict": Verdict}


def report_schema() -> dict[str, Any]:
    """The JSON schema of `Report.to_json()`: what report.schema.json publishes."""
    body = record_schema(Report, SCHEMA_DEFS)
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": REPORT_SCHEMA,
        "title": "manualplan simulation report",
        "description": "The report `manualplan simulate --format json` writes.",
        **body,
        "required": ["schema", *body["required"]],
        "properties": {"schema": {"const": REPORT_SCHEMA}, **body["properties"]},
        "$defs": defs_schema(SCHEMA_DEFS),
    }


def main(argv: list[str] | None = None) -> int:
    """Rewrite report.schema.json, or with --check only say whether it is current."""
    from manualplan.plan.schema import publish, published_text

    return publish(argv, SCHEMA_PATH, published_text(report_schema()), REGENERATE,
                   "manualplan/sim/report.py")


if __name__ == "__main__":
    sys.exit(main())
