"""What a step's effect should keep true afterwards, checked again on the plant's state.

A primitive measures its effect once, right after its motion; the executor keeps the
conditions that effect should leave holding (the door stays open, the cup stays in the
cavity, upright and let go) and checks them again after every later step and at the end of
the plan. A later step acting on the same element supersedes them ("close the door" after
"open the door"); one that breaks them without acting on the element undid the effect.

Each condition names the element it is about and reads the plant through the running
world (`LiveWorld`); `check` returns a `Verdict` with the numbers it read.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from manualplan.sim.world import Ref, Region

if TYPE_CHECKING:
    from manualplan.sim.primitives.base import LiveWorld

UPRIGHT_DEG = 15.0


@dataclass(frozen=True)
class Verdict:
    """One check of a lasting condition: whether it holds, and what was read."""

    holds: bool
    measured: dict[str, Any]
    text: str                  # what was found, for the report: "door at 0.87 rad"


def _rounded(value: float, digits: int = 4) -> float:
    return round(float(value), digits)


@dataclass(frozen=True)
class JointPast:
    """A hinge or lift part stays open / closed / up / down: its joint at or past
    `threshold` in the direction `raising` says."""

    element: str
    joint: Ref
    raising: bool
    threshold: float
    word: str                  # "open", "closed", "up", "down"

    def describe(self) -> str:
        """The condition in words."""
        sign = "≥" if self.raising else "≤"
        return f"the {self.element} stays {self.word} ({sign} {self.threshold:.2f})"

    def check(self, live: LiveWorld) -> Verdict:
        """Whether the joint is still past its threshold."""
        position = live.joint_position(self.joint)
        holds = position >= self.threshold if self.raising else position <= self.threshold
        return Verdict(holds, {"position": _rounded(position), "threshold": self.threshold},
                       f"the {self.element} is at {position:.2f} "
                       f"({'still' if holds else 'no longer'} {self.word})")


@dataclass(frozen=True)
class JointNear:
    """A knob stays where it was turned: its joint within `tolerance` of `value`."""

    element: str
    joint: Ref
    value: float
    tolerance: float

    def describe(self) -> str:
        """The condition in words."""
        return f"the {self.element} stays at {self.value:.2f} (± {self.tolerance:.2f})"

    def check(self, live: LiveWorld) -> Verdict:
        """Whether the joint is still near the value it was left at."""
        position = live.joint_position(self.joint)
        holds = abs(position - self.value) <= self.tolerance
        return Verdict(holds, {"position": _rounded(position), "expected": _rounded(self.value)},
                       f"the {self.element} is at {position:.2f}")


@dataclass(frozen=True)
class RestsIn:
    """An object set down stays in its region, upright, and out of the gripper."""

    element: str
    body: Ref
    region: Region
    upright_deg: float = UPRIGHT_DEG

    def describe(self) -> str:
        """The condition in words."""
        return f"the {self.element} stays in {self.region.name}, upright, let go"

    def check(self, live: LiveWorld) -> Verdict:
        """Whether the object is still inside the region, upright and released."""
        pose = live.station.body_pose(live.body(self.body))
        p = pose.translation()
        inside = live.region(self.region).contains(p)
        tilt = tilt_deg(pose)
        released = not live.station.robot_touches(live.body(self.body))
        holds = inside and tilt < self.upright_deg and released
        problems = [w for w, bad in ((f"out of {self.region.name}", not inside),
                                     (f"tilted {tilt:.0f} deg", tilt >= self.upright_deg),
                                     ("touched by the robot", not released)) if bad]
        return Verdict(holds, {"position": [_rounded(v) for v in p], "in_region": inside,
                               "tilt_deg": _rounded(tilt, 2), "released": released},
                       f"the {self.element} is " + (", ".join(problems) if problems
                                                    else f"in {self.region.name}"))


@dataclass(frozen=True)
class HeldBy:
    """An object picked up stays in the gripper: touched by it, no further than `slip` m
    from where it sat in the tool frame when picked."""

    element: str
    body: Ref
    offset: tuple[float, float, float]     # the object's origin in the tool frame when picked
    slip: float

    def describe(self) -> str:
        """The condition in words."""
        return f"the {self.element} stays in the gripper"

    def check(self, live: LiveWorld) -> Verdict:
        """Whether the object is still in the gripper where it was taken."""
        station = live.station
        body = live.body(self.body)
        p_T = station.tool_pose().inverse().multiply(station.body_pose(body).translation())
        moved = float(np.linalg.norm(p_T - np.asarray(self.offset)))
        touched = station.robot_touches(body)
        holds = touched and moved < self.slip
        return Verdict(holds, {"slip_m": _rounded(moved), "in_contact": touched},
                       f"the {self.element} is " + ("in the gripper" if holds else
                                                    f"out of the gripper ({moved * 100:.1f} cm "
                                                    "from where it was held)"))


Lasting = JointPast | JointNear | RestsIn | HeldBy


def tilt_deg(pose) -> float:
    """How far (degrees) a pose's z axis leans from the vertical."""
    return float(np.degrees(np.arccos(np.clip(pose.rotation().matrix()[2, 2], -1.0, 1.0))))


END = "end"     # what `Kept.broken_by` says when the end-of-plan check found it broken


@dataclass
class Kept:
    """A lasting condition of step `step_id` and its last check; `broken_by` is the step
    after which it no longer held (or END), `superseded_by` the later step that acted on
    its element."""

    step_id: str
    condition: Lasting
    verdict: Verdict
    broken_by: str | None = None
    superseded_by: str | None = None

    @property
    def active(self) -> bool:
        """Whether it is still checked (neither broken nor superseded)."""
        return self.broken_by is None and self.superseded_by is None


@dataclass
class Ledger:
    """The lasting conditions of a run's steps, kept and checked again as the run goes."""

    kept: list[Kept] = field(default_factory=list)

    def after_step(self, step_id: str, acted_on: tuple[str, ...],
                   conditions: tuple[Lasting, ...], live: LiveWorld) -> None:
        """After a step: the earlier conditions on the elements it acted on are superseded,
        its own are added, and every condition still active is checked on the world now;
        one that fails was broken by this step."""
        for k in self.kept:
            if k.active and k.condition.element in acted_on:
                k.superseded_by = step_id
        self.kept += [Kept(step_id, c, c.check(live)) for c in conditions]
        self._check(live, step_id)

    def at_end(self, live: LiveWorld) -> None:
        """The end-of-plan check of every condition still active."""
        self._check(live, END)

    def _check(self, live: LiveWorld, by: str) -> None:
        for k in self.kept:
            if k.active:
                k.verdict = k.condition.check(live)
                if not k.verdict.holds:
                    k.broken_by = by

    def active(self) -> list[Kept]:
        """The conditions still checked."""
        return [k for k in self.kept if k.active]

    def of_step(self, step_id: str) -> list[Kept]:
        """The conditions step `step_id` made, in order."""
        return [k for k in self.kept if k.step_id == step_id]


@dataclass(frozen=True)
class ElementState:
    """Where an element a step touched ended: its kind, a word for its state ("open",
    "in microwave_cavity", "held"), and the numbers read."""

    element: str
    kind: str
    state: str
    measured: dict[str, Any]


def element_state(live: LiveWorld, element) -> ElementState:
    """What the element's state is now, read off the plant."""
    station = live.station
    part = element.hinge or element.lift
    if part is not None:
        position = live.joint_position(part.joint)
        high, low = ("open", "closed") if element.hinge else ("up", "down")
        raised, lowered = part.threshold(True), part.threshold(False)
        word = high if position >= raised else low if position <= lowered else f"partly {high}"
        return ElementState(element.name, element.kind, word,
                            {"position": _rounded(position), f"{high}_threshold": raised,
                             f"{low}_threshold": lowered})
    if element.press is not None:
        travel = live.joint_position(element.press.joint)
        word = "pressed" if travel >= element.press.threshold else "released"
        return ElementState(element.name, element.kind, word, {"travel_m": _rounded(travel, 5)})
    if element.knob is not None:
        angle = live.joint_position(element.knob.joint)
        scale = element.knob.settings.scale
        if scale is None:
            return ElementState(element.name, element.kind, f"at {angle:.2f} rad",
                                {"position": _rounded(angle)})
        value = scale.value(angle)       # what its scale reads: "at 2 minute (0.30 rad)"
        unit = f" {scale.unit}" if scale.unit else ""
        return ElementState(element.name, element.kind, f"at {value:.3g}{unit} ({angle:.2f} rad)",
                            {"position": _rounded(angle), "setting": _rounded(value, 3)})
    pose = station.body_pose(live.body(element.body))
    p = pose.translation()
    regions = [r.name for r in live.world.regions if live.region(r).contains(p)]
    held = station.robot_touches(live.body(element.body))
    word = "held" if held else ("in " + ", ".join(regions) if regions else "in no region")
    return ElementState(element.name, element.kind, word,
                        {"position": [_rounded(v) for v in p], "regions": regions,
                         "tilt_deg": _rounded(tilt_deg(pose), 2), "held": held})
