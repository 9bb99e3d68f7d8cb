"""The manifest's types: a loaded world, the elements a plan may name, their affordances
(what the robot can do with them) and named regions.

References to frames, bodies and joints are plant names; `Ref` keeps the model instance and
the name. Vectors such as a press direction or a grasp's approach are expressed in the frame
they come with. Every affordance lists the plant names it uses (`references()`), so the
reader and `missing_references` check them without knowing each type.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

from manualplan.data import MODELS_PACKAGE, models_dir
from manualplan.errors import ManualplanError
from manualplan.plan.model import Location, ObjectRef
from manualplan.sim.world.names import UnknownObjectError, relation_key, resolve_name

Vec3 = tuple[float, float, float]

# Each element kind, with the affordance key an element of that kind must have (None: none).
KINDS: dict[str, str | None] = {
    "button": "press", "graspable": "grasps", "hinge": "hinge", "lift_part": "lift",
    "knob": "knob", "receptacle": "region", "region": "region", "support": "region",
    "fixed": None, "not_modelled": None}

# The element fields that are affordances, in manifest order.
AFFORDANCES = ("grasps", "press", "hinge", "lift", "knob")

# Where an element's own region answers without a `places` entry.
DEFAULT_PLACES = {"receptacle": ("in",), "support": ("on",), "region": ("in", "on", "at")}

# (what, ref) pairs: what is "body", "joint" or "frame".
References = list[tuple[str, "Ref"]]


@dataclass(frozen=True)
class Ref:
    """A plant element by model instance and name: `plant.GetFrameByName(ref.name,
    plant.GetModelInstanceByName(ref.model))` (or GetBodyByName / GetJointByName)."""

    model: str
    name: str

    def __str__(self) -> str:
        return f"{self.model}::{self.name}"


@dataclass(frozen=True)
class Grasp:
    """Put the gripper's tool frame on `frame`: its x axis is the approach direction
    (`approach`, in `frame`, normally [1, 0, 0]); the fingers close along its y axis.
    `yaw_free`: the object is round, any rotation about its vertical axis grasps as well."""

    frame: Ref
    approach: Vec3 = (1.0, 0.0, 0.0)
    yaw_free: bool = False

    def references(self) -> References:
        """The plant names this grasp uses."""
        return [("frame", self.frame)]


@dataclass(frozen=True)
class PushPoint:
    """A point to push at (a fingertip contact), and the direction to push, in its frame."""

    frame: Ref
    direction: Vec3

    def references(self) -> References:
        """The plant names this push point uses."""
        return [("frame", self.frame)]


@dataclass(frozen=True)
class Press:
    """A spring-return button: push at `point` along `direction` (in the point's frame);
    pressed when the prismatic `joint` travelled at least `threshold` metres, released when
    back below `release`."""

    joint: Ref
    point: Ref
    direction: Vec3
    threshold: float
    release: float
    travel: float | None = None   # the joint's full travel, if the manifest states it

    def references(self) -> References:
        """The plant names this button uses."""
        return [("joint", self.joint), ("frame", self.point)]


def _articulation_references(joint: Ref, handle: Grasp | None,
                             push: PushPoint | None) -> References:
    refs: References = [("joint", joint)]
    refs += handle.references() if handle else []
    refs += push.references() if push else []
    return refs


@dataclass(frozen=True)
class Hinge:
    """A door or cover on a revolute `joint` whose angle grows as it opens: open at or past
    `open_threshold`, closed at or below `closed_threshold` (radians). Opened by its
    `handle`; closed by pushing at `push`, or by the handle when it has no push point."""

    joint: Ref
    open_threshold: float
    closed_threshold: float
    handle: Grasp | None = None
    push: PushPoint | None = None

    def threshold(self, raising: bool) -> float:
        """The joint position opening (`raising`) must reach, or closing go below."""
        return self.open_threshold if raising else self.closed_threshold

    def references(self) -> References:
        """The plant names this hinge uses."""
        return _articulation_references(self.joint, self.handle, self.push)


@dataclass(frozen=True)
class Lift:
    """A part raised on its `joint` (revolute or prismatic): up at or past `up_threshold`,
    down at or below `down_threshold` (radians or metres). Raised by its `handle`; lowered
    by pushing at `push`, or by the handle when it has no push point."""

    joint: Ref
    up_threshold: float
    down_threshold: float
    handle: Grasp | None = None
    push: PushPoint | None = None      # push here, along its direction, to lower it

    def threshold(self, raising: bool) -> float:
        """The joint position raising must reach, or lowering go below."""
        return self.up_threshold if raising else self.down_threshold

    def references(self) -> References:
        """The plant names this lift part uses."""
        return _articulation_references(self.joint, self.handle, self.push)


class SettingError(ManualplanError):
    """A step's setting the world's knob cannot honour ("to 4" on a knob with no 4)."""


@dataclass(frozen=True)
class Scale:
    """A knob's settings as a range: from (`value`, `angle`) at one end to the other, linear
    between; `unit` is the values' unit (minute, °C; None: bare numbers)."""

    unit: str | None
    low: tuple[float, float]     # (value, joint angle in rad)
    high: tuple[float, float]

    def angle(self, value: float) -> float | None:
        """The joint angle of a value on the scale; None outside it."""
        (v0, a0), (v1, a1) = self.low, self.high
        if not min(v0, v1) - 1e-9 <= value <= max(v0, v1) + 1e-9:
            return None
        return a0 + (value - v0) * (a1 - a0) / (v1 - v0)

    def value(self, angle: float) -> float:
        """The value the scale shows at a joint angle (clamped to its ends)."""
        (v0, a0), (v1, a1) = self.low, self.high
        share = min(1.0, max(0.0, (angle - a0) / (a1 - a0)))
        return v0 + share * (v1 - v0)

    def describe(self) -> str:
        """"0–30 minutes": the range as people read it."""
        if self.unit is None:
            return f"{self.low[0]:g}–{self.high[0]:g}"
        plural = "s" if self.unit.isalpha() else ""        # minutes, but °C
        return f"{self.low[0]:g}–{self.high[0]:g} {self.unit}{plural}"


@dataclass(frozen=True)
class Settings:
    """What "turn the knob to N" means on one knob: named `positions` (label → joint angle,
    "off", "max", "3") and a `scale` of values between two ends."""

    positions: tuple[tuple[str, float], ...] = ()
    scale: Scale | None = None

    def angle_for(self, setting) -> float:
        """The joint angle of a plan's `to` setting (`manualplan.plan.model.Setting`): a
        named position, or a number on the scale (in its unit, or a time converted to it);
        SettingError, naming what the knob offers, when it has neither."""
        from manualplan.plan.amounts import label_key, seconds_in

        named = dict((label_key(k), a) for k, a in self.positions)
        if setting.label is not None and label_key(setting.label) in named:
            return named[label_key(setting.label)]
        if setting.value is not None:
            if setting.unit is None and label_key(f"{setting.value:g}") in named:
                return named[label_key(f"{setting.value:g}")]
            value = self._in_scale_unit(setting.value, setting.unit, seconds_in)
            angle = self.scale.angle(value) if self.scale and value is not None else None
            if angle is not None:
                return angle
        raise SettingError(f"no setting {setting.text!r} on it; it offers {self.describe()}")

    def _in_scale_unit(self, value, unit, seconds_in) -> float | None:
        if self.scale is None:
            return None
        if unit is None or unit == self.scale.unit or self.scale.unit is None:
            return value
        here, there = seconds_in(value, unit), seconds_in(1.0, self.scale.unit)
        return here / there if here is not None and there is not None else None

    def describe(self) -> str:
        """What the knob offers: "0–30 minutes, off"; "no settings" when nothing."""
        parts = ([self.scale.describe()] if self.scale else []) + [k for k, _ in self.positions]
        return ", ".join(parts) or "no settings"


@dataclass(frozen=True)
class Knob:
    """A knob on a revolute `joint`; turned by grasping `handle` and rolling the wrist. Its
    `settings` say which joint angle "to 3", "to MAX" or "to 2 minutes" is."""

    joint: Ref
    handle: Grasp
    settings: Settings = Settings()

    def references(self) -> References:
        """The plant names this knob uses."""
        return [("joint", self.joint), *self.handle.references()]


@dataclass(frozen=True)
class Region:
    """An axis-aligned box (`center`, `size`, in `frame`); an object is in it when its model
    origin (the bottom centre of every object in models/) lies inside the box."""

    name: str
    frame: Ref
    center: Vec3
    size: Vec3

    def contains(self, p_F: Iterable[float]) -> bool:
        """Whether a point given in the region's frame lies inside the box."""
        return all(abs(p - c) <= s / 2 for p, c, s in zip(p_F, self.center, self.size))

    def distance_outside(self, p_F: Iterable[float]) -> float:
        """How far (m) a point in the region's frame is from the box; 0 inside."""
        gaps = [max(0.0, abs(p - c) - s / 2) for p, c, s in zip(p_F, self.center, self.size)]
        return math.sqrt(sum(g * g for g in gaps))


@dataclass(frozen=True)
class Element:
    """A thing a plan may name: its canonical name and aliases, what kind of thing it is,
    where it lives in the plant, and what the robot can do with it."""

    name: str
    kind: str
    model: str
    body: Ref
    aliases: tuple[str, ...] = ()
    grasps: tuple[Grasp, ...] = ()
    press: Press | None = None
    hinge: Hinge | None = None
    lift: Lift | None = None
    knob: Knob | None = None
    region: Region | None = None
    places: tuple[tuple[str, Region], ...] = ()   # (relation, region), relation normalized
    note: str = ""   # why a not_modelled element has no model here (shown when skipped)

    @property
    def names(self) -> tuple[str, ...]:
        """The canonical name, then the aliases."""
        return (self.name, *self.aliases)

    def has(self, affordance: str) -> bool:
        """Whether the element has this affordance (one of AFFORDANCES, or "region")."""
        return bool(getattr(self, affordance))

    def place(self, relation: str) -> Region | None:
        """The region a relation word names on this element ("under" → its `beneath`)."""
        return dict(self.places).get(relation_key(relation))

    def references(self) -> References:
        """Every plant element this one names, as (what, ref) with what in body|joint|frame."""
        refs: References = [("body", self.body)]
        for grasp in self.grasps:
            refs += grasp.references()
        for affordance in (self.press, self.hinge, self.lift, self.knob):
            refs += affordance.references() if affordance else []
        regions = [r for _, r in self.places] + ([self.region] if self.region else [])
        refs += [("frame", r.frame) for r in regions]
        return refs


# A causal link's verb → (the affordance its target must have, whether it raises the part).
CAUSED_ACTIONS = {"opens": ("hinge", True), "closes": ("hinge", False),
                  "raises": ("lift", True), "lowers": ("lift", False)}


@dataclass(frozen=True)
class Cause:
    """A causal link of an appliance: pressing the `trigger` button past its threshold
    makes the `target` hinge or lift part move by itself (`action`: opens, closes, raises,
    lowers), as a sprung cover does when its button releases the latch. Simulated as a
    spring on the target's joint from the moment of the press, never staged in the world."""

    trigger: str          # element names
    action: str
    target: str

    @property
    def raising(self) -> bool:
        """Whether the target is driven open / up."""
        return CAUSED_ACTIONS[self.action][1]


@dataclass(frozen=True)
class Mode:
    """A state the appliance is in for a while ("cooking", "brewing"), which a prohibition's
    condition may name ("Do not open the door during cooking"). It starts when one of the
    `starts` buttons is pressed (unless one of the `stops` parts is open), and ends when one
    of `stops` is pressed (a button) or opened (a hinge or lift part), or after `lasts`:
    seconds, or the time the knob named there is set to."""

    name: str
    aliases: tuple[str, ...] = ()
    starts: tuple[str, ...] = ()       # element names
    stops: tuple[str, ...] = ()
    lasts: float | str | None = None   # s, or a knob's element name

    def named_in(self, text: str) -> bool:
        """Whether a condition's text names this mode ("while the oven is in operation")."""
        words = f" {' '.join(re.findall(r'[a-z0-9]+', text.lower()))} "
        return any(f" {' '.join(re.findall(r'[a-z0-9]+', n.lower()))} " in words
                   for n in (self.name, *self.aliases))


class UnknownLocationError(ManualplanError):
    """The element exists but has no region for the relation asked ("beneath the counter")."""


@dataclass(frozen=True)
class World:
    """A loaded world file: the Drake directives to build its scene from, and the manifest
    (where the robot starts, the regions, the elements a plan can name)."""

    path: Path
    directives_text: str
    models: tuple[str, ...]                  # add_model names, in file order
    elements: tuple[Element, ...]
    regions: tuple[Region, ...]
    robot_base: Vec3 = (0.0, 0.0, 0.0)       # PR2 base joints x, y, theta at the start
    robot_joints: tuple[tuple[str, float], ...] = ()   # other PR2 joints' start positions
    causes: tuple[Cause, ...] = ()
    modes: tuple[Mode, ...] = ()
    packages: dict[str, Path] = field(default_factory=lambda: {MODELS_PACKAGE: models_dir()})

    @property
    def name(self) -> str:
        """The world's name: its file's stem (`thermos_pot`)."""
        return self.path.stem

    def directives_yaml(self) -> str:
        """The Drake model directives (`directives:` …), without the manifest."""
        return self.directives_text

    @cached_property
    def _by_name(self) -> dict[str, Element]:
        return {e.name: e for e in self.elements}

    def element(self, name: str) -> Element:
        """The element with this canonical name (exactly as the manifest spells it)."""
        try:
            return self._by_name[name]
        except KeyError:
            raise UnknownObjectError(
                f"world {self.path}: no element named {name!r}; elements: "
                + ", ".join(repr(e.name) for e in self.elements), name,
                tuple(e.name for e in self.elements)) from None

    def region(self, name: str) -> Region:
        """The region with this name in the manifest's `regions`."""
        for region in self.regions:
            if region.name == name:
                return region
        raise ManualplanError(f"world {self.path}: no region {name!r}; regions: "
                              + ", ".join(r.name for r in self.regions))

    def resolve(self, obj: ObjectRef) -> Element:
        """The element a plan's object names; UnknownObjectError (with the candidates,
        closest first) when none or several match."""
        return resolve_name(self.elements, obj, where=f"world {self.path}")

    def resolve_location(self, loc: Location) -> Region:
        """The region a location names: "beneath the spout" → the spout's `beneath` place."""
        element = self.resolve(loc.object)
        region = element.place(loc.relation)
        if region is None:
            offered = ", ".join(f"{rel} the {element.name}" for rel, _ in element.places)
            raise UnknownLocationError(
                f"world {self.path}: nothing is {loc.relation!r} the {element.name!r} here"
                + (f"; it offers: {offered}" if offered else "; it offers no places"))
        return region
