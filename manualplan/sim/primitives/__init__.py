"""Motion primitives: each turns an affordance into keyframes, runs them with physics on the
station, and measures what happened. Every primitive returns an `Effect`; none raises for a
failed check (a `MotionError` from IK is turned into a failed Effect by `attempt`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

from manualplan.sim.motion import MotionError


@dataclass(frozen=True)
class Effect:
    """The measured outcome of a primitive: `ok` only when the check passed."""

    ok: bool
    measured: dict[str, Any] = field(default_factory=dict)
    message: str = ""

    def to_json(self) -> dict[str, Any]:
        return {"ok": self.ok, "measured": dict(self.measured), "message": self.message}


def attempt(run: Callable[[], Effect]) -> Effect:
    """Run a primitive; an unreachable keyframe becomes a failed Effect with its numbers."""
    try:
        return run()
    except MotionError as e:
        return Effect(False, {"keyframe": e.keyframe, **e.measured}, str(e))


def rounded(value: float, digits: int = 4) -> float:
    return round(float(value), digits)
