"""What a simulated run achieved, step by step: a text table for people, JSON for tools."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from enum import Enum
from typing import Any

from manualplan.sim.primitives import Effect

REPORT_SCHEMA = "manualplan.sim-report/1"


class Status(str, Enum):
    """What became of a step."""

    DONE = "done"
    FAILED = "failed"
    SKIPPED = "skipped"
    NOT_RUN = "not run"      # after a failed step the run stops


@dataclass(frozen=True)
class StepReport:
    """One step's outcome: which step, what happened and why, the measured effect, and the
    simulated and wall-clock seconds it took."""

    step_id: str
    action: str
    kind: str
    object: str
    status: Status
    reason: str = ""                 # why skipped / failed, or what was done
    effect: Effect | None = None
    sim_time: float = 0.0            # s simulated for this step
    wall_time: float = 0.0           # s of wall clock
    implied: bool = False

    def to_json(self) -> dict[str, Any]:
        """The step as the report's JSON carries it."""
        return {"id": self.step_id, "action": self.action, "kind": self.kind,
                "object": self.object, "implied": self.implied, "status": self.status.value,
                "reason": self.reason, "effect": self.effect.to_json() if self.effect else None,
                "sim_time": round(self.sim_time, 3), "wall_time": round(self.wall_time, 3)}


@dataclass(frozen=True)
class Report:
    """A whole run: the plan and world, every step's report, the simulator's settings and
    the IK solve times."""

    plan: str
    world: str
    steps: tuple[StepReport, ...]
    settings: dict[str, Any] = field(default_factory=dict)
    ik_times: tuple[float, ...] = ()
    interrupted: bool = False       # Ctrl-C stopped the run: the steps after are "not run"

    @property
    def ok(self) -> bool:
        """Whether no step failed (skipped steps do not count against a run)."""
        return not any(s.status is Status.FAILED for s in self.steps)

    @property
    def failed_step(self) -> StepReport | None:
        """The step that failed and ended the run, if one did."""
        return next((s for s in self.steps if s.status is Status.FAILED), None)

    @property
    def sim_time(self) -> float:
        """Simulated seconds over all steps."""
        return sum(s.sim_time for s in self.steps)

    @property
    def wall_time(self) -> float:
        """Wall-clock seconds over all steps."""
        return sum(s.wall_time for s in self.steps)

    def counts(self) -> dict[str, int]:
        """How many steps ended in each status."""
        return {status.value: sum(s.status is status for s in self.steps) for status in Status}

    def to_json(self) -> dict[str, Any]:
        """The report as JSON data (schema `manualplan.sim-report/1`)."""
        return {"schema": REPORT_SCHEMA, "plan": self.plan, "world": self.world,
                "ok": self.ok, "interrupted": self.interrupted, "counts": self.counts(), "settings": dict(self.settings),
                "sim_time": round(self.sim_time, 3), "wall_time": round(self.wall_time, 3),
                "real_time_factor": round(self.sim_time / self.wall_time, 3)
                if self.wall_time else None,
                "ik": {"poses": len(self.ik_times),
                       "mean_ms": round(1000 * sum(self.ik_times) / len(self.ik_times), 2)
                       if self.ik_times else None},
                "steps": [s.to_json() for s in self.steps]}

    def to_json_text(self) -> str:
        """The JSON report as indented text (schema `manualplan.sim-report/1`)."""
        return json.dumps(self.to_json(), indent=2, ensure_ascii=False)

    def to_table(self) -> str:
        """The report as a text table for people, with the failed step's numbers."""
        rows = [("step", "action", "object", "status", "sim s", "wall s", "effect / reason")]
        for s in self.steps:
            action = s.action + (" (implied)" if s.implied else "")
            text = s.effect.message if s.effect and s.effect.message else s.reason
            rows.append((s.step_id, action, s.object, s.status.value,
                         f"{s.sim_time:.2f}", f"{s.wall_time:.2f}", text))
        widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]) - 1)]
        lines = ["  ".join(cell.ljust(w) for cell, w in zip(row[:-1], widths)) + "  " + row[-1]
                 for row in rows]
        lines.insert(1, "  ".join("-" * w for w in widths) + "  " + "-" * 15)
        failed = self.failed_step
        if failed is not None and failed.effect is not None:
            lines.append(f"\nstep {failed.step_id} failed: {failed.effect.message}")
            for key, value in failed.effect.measured.items():
                lines.append(f"    {key}: {value}")
        if self.interrupted:
            lines.append("\ninterrupted (Ctrl-C): the steps after the last one done were not run")
        counts = ", ".join(f"{n} {k}" for k, n in self.counts().items() if n)
        rtf = f", real-time factor {self.sim_time / self.wall_time:.2f}" if self.wall_time else ""
        lines.append(f"\n{self.world}: {counts}; simulated {self.sim_time:.1f} s in "
                     f"{self.wall_time:.1f} s{rtf}")
        return "\n".join(lines)
