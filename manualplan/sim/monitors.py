"""Prohibitions as monitors: each of the plan's constraints ("Never touch the warming plate",
"Do not open the door during cooking") is watched for the whole run, and the report says of
each whether it held, was violated (during which step, when, what was measured) or cannot be
watched in this world (and why).

What a constraint forbids decides what is watched:

| forbidden                                  | watched                                          |
|--------------------------------------------|--------------------------------------------------|
| touch / contact / handle an element        | contact force between any robot body and it      |
| press / push a button                      | its travel past the press threshold              |
| press anything else                        | contact, as touching                             |
| open / close / lift / lower a part         | its joint crossing the threshold that way        |
| turn a knob                                | its joint moving more than `TURNED` from where it was |
| put / place / insert an object somewhere   | the object entering that place's region         |
| remove / pick up / lift an object          | the object leaving where it stood (`MOVED` m)    |

A constraint with a condition is watched only while the condition holds: a mode of the world
(`modes:` in the manifest: "cooking" from the start button until the timer runs out). Anything
else (pouring, immersing, a thing or condition the world does not model) is not monitorable,
with the reason.

The monitors are one station observer: they are evaluated every sample period of every motion
and wait (`scene.SAMPLE_PERIOD`, 20 ms, every fourth plant step), not only at step ends. A
touch shorter than a sample period can be missed; a press, a door or an object moving stays
for many.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from typing import Any, ClassVar

import numpy as np

from manualplan.plan.amounts import seconds_in
from manualplan.plan.model import ActionKind, Constraint, Plan
from manualplan.plan.jsonform import written_when_set
from manualplan.sim.primitives.base import LiveWorld, RegionInWorld, rounded
from manualplan.sim.primitives.registry import NOT_SIMULATED
from manualplan.sim.world import (
    Element,
    Mode,
    UnknownLocationError,
    UnknownObjectError,
    World,
)

CONTACT_FORCE = 0.05     # N: the least contact force that counts as touching
TURNED = 0.1             # rad a knob may move before it counts as turned
MOVED = 0.05             # m an object outside every region may move before it counts as removed
CONTACT_VERBS = frozenset({"touch", "contact", "handle"})
END = "end"              # the step id of what happens after the last step


class Verdict(str, Enum):
    """What became of a constraint."""

    HELD = "held"
    VIOLATED = "violated"
    NOT_MONITORABLE = "not monitorable"


@dataclass(frozen=True)
class Violation:
    """The first time a constraint was broken: during which step (`END`: after the last), at
    which simulated time, what was measured, in words and numbers."""

    step: str | None
    time: float
    what: str
    measured: dict[str, Any]


@dataclass(frozen=True)
class ConstraintReport:
    """One constraint's outcome: its sentence, what it forbids, the verdict, what was watched
    (or why nothing could be), the first violation, and how many of the samples in which it
    applied broke it."""

    sentence: int | None
    text: str
    forbids: str
    verdict: Verdict
    watched: str
    samples: int = 0
    violations: int = 0
    reason: str | None = written_when_set()
    violation: Violation | None = written_when_set()


# -- what a constraint watches ------------------------------------------------------------------

@dataclass
class _Watch:
    """One measured thing a constraint forbids; `check` returns what it found when the
    constraint is broken now (words, numbers), else None."""

    element: Element
    watched: str
    needs_contacts: ClassVar[bool] = False     # reads the robot's contacts (one query a sample)

    def start(self, live: LiveWorld) -> None:
        """Read what later samples are compared with (the run starts)."""

    def condition_began(self, live: LiveWorld) -> None:
        """The condition began to hold: compare with now from here on."""

    def check(self, live: LiveWorld, contacts: dict, applies: bool) -> tuple[str, dict] | None:
        raise NotImplementedError


@dataclass
class _Contact(_Watch):
    body: Any = None
    needs_contacts: ClassVar[bool] = True

    def check(self, live, contacts, applies):
        force, by = contacts.get(int(self.body.index()), (0.0, ""))
        if applies and force >= CONTACT_FORCE:
            return (f"contact force {force:.2f} N between the robot's {by} and the "
                    f"{self.element.name}", {"force_n": rounded(force, 3), "robot_body": by})
        return None


@dataclass
class _Pressed(_Watch):
    rest: float = 0.0

    def start(self, live):
        self.rest = live.joint_position(self.element.press.joint)

    def check(self, live, contacts, applies):
        travel = live.joint_position(self.element.press.joint) - self.rest
        threshold = self.element.press.threshold
        if applies and travel >= threshold:
            return (f"the {self.element.name} pressed {travel * 1000:.1f} mm (threshold "
                    f"{threshold * 1000:.1f} mm)", {"travel_m": rounded(travel, 5),
                                                   "threshold_m": threshold})
        return None


@dataclass
class _Crossed(_Watch):
    raising: bool = True
    was_past: bool = False

    def _part(self):
        return self.element.hinge or self.element.lift

    def _past(self, position: float) -> bool:
        threshold = self._part().threshold(self.raising)
        return position >= threshold if self.raising else position <= threshold

    def start(self, live):
        self.was_past = self._past(live.joint_position(self._part().joint))

    def check(self, live, contacts, applies):
        position = live.joint_position(self._part().joint)
        past = self._past(position)
        crossed, self.was_past = past and not self.was_past, past
        if applies and crossed:
            threshold = self._part().threshold(self.raising)
            return (f"the {self.element.name}'s joint at {position:.2f}, past "
                    f"{threshold:.2f}", {"position": rounded(position), "threshold": threshold})
        return None


@dataclass
class _Turned(_Watch):
    reference: float = 0.0

    def start(self, live):
        self.reference = live.joint_position(self.element.knob.joint)

    def condition_began(self, live):
        self.start(live)

    def check(self, live, contacts, applies):
        position = live.joint_position(self.element.knob.joint)
        if applies and abs(position - self.reference) > TURNED:
            return (f"the {self.element.name} turned from {self.reference:.2f} to "
                    f"{position:.2f} rad", {"from": rounded(self.reference),
                                            "position": rounded(position)})
        return None


@dataclass
class _Enters(_Watch):
    region: Any = None          # manifest Region
    was_inside: bool = False

    def _inside(self, live) -> tuple[bool, np.ndarray]:
        p = live.position(self.element)
        return live.region(self.region).contains(p), p

    def start(self, live):
        self.was_inside = self._inside(live)[0]

    def check(self, live, contacts, applies):
        inside, p = self._inside(live)
        entered, self.was_inside = inside and not self.was_inside, inside
        if applies and entered:
            return (f"the {self.element.name} entered {self.region.name} at "
                    f"({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f})",
                    {"position": [rounded(x) for x in p], "region": self.region.name})
        return None


@dataclass
class _Leaves(_Watch):
    regions: tuple = ()
    home: RegionInWorld | None = None
    origin: np.ndarray | None = None

    def start(self, live):
        p = live.position(self.element)
        self.origin = p
        self.home = next((r for r in (live.region(x) for x in self.regions) if r.contains(p)),
                         None)

    def condition_began(self, live):
        self.start(live)

    def check(self, live, contacts, applies):
        p = live.position(self.element)
        moved = float(np.linalg.norm(p - self.origin))
        gone = not self.home.contains(p) if self.home is not None else moved > MOVED
        if applies and gone:
            where = f"left {self.home.region.name}" if self.home else f"moved {moved:.3f} m"
            return (f"the {self.element.name} {where}", {"moved_m": rounded(moved),
                                                         "position": [rounded(x) for x in p]})
        return None


# -- choosing what to watch -------------------------------------------------------------------

@dataclass(frozen=True)
class _Unwatchable:
    reason: str


def watch_for(constraint: Constraint, world: World, live: LiveWorld | None):
    """What a constraint watches in this world, or `_Unwatchable` with the reason. `live`
    gives plant bodies (None: only decide, as a check without physics does)."""
    kind, action = constraint.action_kind, constraint.action
    if kind in NOT_SIMULATED:
        return _Unwatchable(NOT_SIMULATED[kind])
    if kind is ActionKind.WAIT:
        return _Unwatchable("waiting changes nothing the world can show")
    if constraint.object is None:
        return _Unwatchable("it names nothing to watch")
    try:
        element = world.resolve(constraint.object)
    except UnknownObjectError:
        return _Unwatchable(f"this world has no {constraint.object.name!r}")
    name = element.name
    if element.kind == "not_modelled":
        return _Unwatchable(f"the {name} is not modelled in this world"
                            + (f": {element.note}" if element.note else ""))
    body = live.body(element.body) if live is not None else None
    if action in CONTACT_VERBS or (kind in (ActionKind.PRESS, ActionKind.PUSH)
                                   and element.press is None):
        return _Contact(element, f"contact between the robot and the {name}", body)
    if kind in (ActionKind.PRESS, ActionKind.PUSH):
        return _Pressed(element, f"the {name}'s travel past its threshold")
    raising = kind in (ActionKind.OPEN, ActionKind.LIFT)
    if kind in (ActionKind.OPEN, ActionKind.CLOSE, ActionKind.LIFT, ActionKind.LOWER) \
            and (element.hinge or element.lift):
        way = {ActionKind.OPEN: "open", ActionKind.CLOSE: "closed", ActionKind.LIFT: "up",
               ActionKind.LOWER: "down"}[kind]
        return _Crossed(element, f"the {name} becoming {way}", raising=raising)
    if kind is ActionKind.TURN:
        if element.knob is None:
            return _Unwatchable(f"the {name} is {element.kind} here: it has no knob to turn")
        return _Turned(element, f"the {name}'s angle")
    if kind in (ActionKind.PICK, ActionKind.REMOVE, ActionKind.LIFT):
        if not element.grasps:
            return _Unwatchable(f"the {name} is {element.kind} here: it cannot be taken away")
        return _Leaves(element, f"the {name} leaving where it stands", regions=world.regions)
    if kind in (ActionKind.PLACE, ActionKind.INSERT):
        if not element.grasps:
            return _Unwatchable(f"the {name} is {element.kind} here: it cannot be moved")
        if constraint.location is None:
            return _Unwatchable(f"it does not say where the {name} must not go")
        try:
            region = world.resolve_location(constraint.location)
        except (UnknownObjectError, UnknownLocationError):
            where = f"{constraint.location.relation} the {constraint.location.object.name}"
            return _Unwatchable(f"this world has no place {where!r}")
        return _Enters(element, f"the {name} entering {region.name}", region=region)
    if kind in (ActionKind.OPEN, ActionKind.CLOSE, ActionKind.LOWER):
        return _Unwatchable(f"the {name} is {element.kind} here: it has no hinge or lifting "
                            f"joint to {action}")
    return _Unwatchable(f"{action!r} is nothing the simulator models (no primitive, no "
                        "measurable effect)")


def mode_for(constraint: Constraint, world: World) -> Mode | _Unwatchable | None:
    """The world's mode a constraint's condition names; None without a condition."""
    if constraint.condition is None:
        return None
    mode = next((m for m in world.modes if m.named_in(constraint.condition.text)), None)
    if mode is not None:
        return mode
    known = ", ".join(m.name for m in world.modes)
    return _Unwatchable(f"this world does not model {constraint.condition.text!r}"
                        + (f" (its modes: {known})" if known else " (it has no modes)"))


# -- modes ------------------------------------------------------------------------------------

@dataclass
class _ModeState:
    """One mode running on the station: whether it is on, since when, until when."""

    mode: Mode
    on: bool = False
    until: float = float("inf")
    pressed: dict = field(default_factory=dict)     # button → pressed at the last sample


class Modes:
    """The world's modes, switched on and off as their buttons, parts and timers say."""

    def __init__(self, world: World, live: LiveWorld):
        self.world, self.live = world, live
        self.states = {m.name: _ModeState(m) for m in world.modes}

    def on(self, mode: Mode) -> bool:
        """Whether the mode holds now."""
        return self.states[mode.name].on

    def _pressed(self, state: _ModeState, name: str) -> bool:
        """Whether button `name` went down since the last sample (a new press)."""
        press = self.world.element(name).press
        down = self.live.joint_position(press.joint) >= press.threshold
        new = down and not state.pressed.get(name, False)
        state.pressed[name] = down
        return new

    def _open(self, name: str) -> bool:
        part = self.world.element(name).hinge or self.world.element(name).lift
        return self.live.joint_position(part.joint) >= part.threshold(True)

    def _lasts(self, mode: Mode) -> float:
        if mode.lasts is None:
            return float("inf")
        if isinstance(mode.lasts, float):
            return mode.lasts
        knob = self.world.element(mode.lasts).knob
        scale = knob.settings.scale
        value = scale.value(self.live.joint_position(knob.joint))
        return seconds_in(value, scale.unit) or 0.0

    def update(self, now: float) -> list[str]:
        """Switch modes on and off for this sample; the names of those that began."""
        began = []
        for state in self.states.values():
            mode = state.mode
            stopped = [n for n in mode.stops if (self.world.element(n).press and
                                                 self._pressed(state, n))
                       or (not self.world.element(n).press and self._open(n))]
            started = [n for n in mode.starts if self._pressed(state, n)]
            if state.on and (stopped or now >= state.until):
                state.on = False
            elif not state.on and started and not any(
                    self._open(n) for n in mode.stops if not self.world.element(n).press):
                lasts = self._lasts(mode)
                if lasts > 0:
                    state.on, state.until = True, now + lasts
                    began.append(mode.name)
        return began


# -- the monitors of a run ----------------------------------------------------------------------

@dataclass
class _Monitor:
    constraint: Constraint
    text: str
    forbids: str
    watch: _Watch | None
    mode: Mode | None
    reason: str | None = None
    samples: int = 0
    violations: int = 0
    first: Violation | None = None

    def report(self) -> ConstraintReport:
        c = self.constraint
        if self.watch is None:
            return ConstraintReport(c.sentence, self.text, self.forbids, Verdict.NOT_MONITORABLE,
                                    "", reason=self.reason)
        verdict = Verdict.VIOLATED if self.first is not None else Verdict.HELD
        watched = self.watch.watched + (f", while {self.mode.name}" if self.mode else "")
        return ConstraintReport(c.sentence, self.text, self.forbids, verdict, watched,
                                self.samples, self.violations, violation=self.first)


def forbids_text(constraint: Constraint) -> str:
    """What a constraint forbids, in words: "open the door during cooking"."""
    parts = [constraint.action]
    if constraint.object is not None:
        parts.append(f"the {constraint.object.name}")
    if constraint.location is not None:
        parts.append(f"{constraint.location.relation} the {constraint.location.object.name}")
    if constraint.condition is not None:
        parts.append(constraint.condition.text)
    return " ".join(parts)


class Monitors:
    """The plan's constraints watched on one run: call `start` before the first step, set
    `step` to the step being carried out, and read `reports()` at the end."""

    def __init__(self, plan: Plan, world: World, live: LiveWorld):
        self.live = live
        self.step: str | None = None
        self.modes = Modes(world, live)
        sentences = {s.index: s.text for s in plan.sentences}
        self.monitors = []
        for c in plan.constraints:
            watch, mode = watch_for(c, world, live), mode_for(c, world)
            reason = next((x.reason for x in (watch, mode) if isinstance(x, _Unwatchable)), None)
            self.monitors.append(_Monitor(
                c, sentences.get(c.sentence, f"Do not {forbids_text(c)}."), forbids_text(c),
                None if reason else watch, None if reason else mode, reason))
        self.watching = [m for m in self.monitors if m.watch is not None]
        self.contact_bodies = [m.watch.body for m in self.watching if m.watch.needs_contacts]

    def start(self) -> None:
        """Read where everything is at the start, and observe the station from now on."""
        for m in self.watching:
            m.watch.start(self.live)
        if self.watching or self.modes.states:
            self.live.station.observers.append(self.observe)

    def stop(self) -> None:
        """Stop observing the station."""
        if self.observe in self.live.station.observers:
            self.live.station.observers.remove(self.observe)

    def observe(self, station) -> None:
        """One sample: check every watched constraint under the modes as they are, then
        update the modes (a door opened during cooking is a violation before it stops it)."""
        contacts = station.robot_contacts(self.contact_bodies) if self.contact_bodies else {}
        for m in self.watching:
            applies = m.mode is None or self.modes.on(m.mode)
            found = m.watch.check(self.live, contacts, applies)
            m.samples += applies
            if found is not None:
                m.violations += 1
                if m.first is None:
                    what, measured = found
                    m.first = Violation(self.step, round(station.time, 3), what, measured)
        for name in self.modes.update(station.time):
            for m in self.watching:
                if m.mode is not None and m.mode.name == name:
                    m.watch.condition_began(self.live)

    def reports(self) -> tuple[ConstraintReport, ...]:
        """Every constraint's outcome so far, in plan order."""
        return tuple(m.report() for m in self.monitors)
