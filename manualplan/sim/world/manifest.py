"""The manifest's types: a loaded world, the elements a plan may name, their affordances
(what the robot can do with them) and named regions.

References to frames, bodies and joints are plant names; `Ref` keeps the model instance and
the name. Vectors such as a press direction or a grasp's approach are expressed in the frame
they come with. Every affordance lists the plant names it uses (`references()`), so the
reader and `missing_references` check them without knowing each type.
"""

from __future__ import annotations

import math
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


@dataclass(frozen=True)
class Knob:
    """A knob on a revolute `joint`; turned by grasping `handle` and rolling the wrist."""

    joint: Ref
    handle: Grasp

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
