"""Worlds: the Drake scene a plan runs in, and the manifest that names its parts
(`worlds/README.md` describes the file format).

- `manifest`: the types: `World`, its `Element`s with their affordances, `Region`s, `Ref`s.
- `names`: matching a plan's objects and relation words to elements and places.
- `reader`: `load_world` reads and checks a world file (errors at file:line:column).
- `drake`: the world in a Drake plant: packages, directives, and manifest references.

What the rest of manualplan uses is imported here, so `from manualplan.sim.world import
load_world` does not depend on how the package is split.
"""

from manualplan.sim.world.drake import (
    add_packages,
    add_world_to_plant,
    body_of,
    frame_of,
    joint_of,
    missing_references,
    replace_packages,
)
from manualplan.sim.world.manifest import (
    AFFORDANCES,
    KINDS,
    Cause,
    Element,
    Grasp,
    Hinge,
    Knob,
    Lift,
    Mode,
    Press,
    PushPoint,
    Ref,
    Region,
    Scale,
    SettingError,
    Settings,
    UnknownLocationError,
    World,
)
from manualplan.sim.world.names import (
    RELATIONS,
    AmbiguousObjectError,
    UnknownObjectError,
    name_tokens,
    relation_key,
)
from manualplan.sim.world.reader import load_world, parse_world

__all__ = [
    "AFFORDANCES", "KINDS", "RELATIONS", "AmbiguousObjectError", "Cause", "Element", "Grasp", "Hinge",
    "Knob", "Lift", "Mode", "Press", "PushPoint", "Ref", "Region", "Scale", "SettingError",
    "Settings", "UnknownLocationError",
    "UnknownObjectError", "World", "add_packages", "add_world_to_plant", "body_of", "frame_of",
    "joint_of", "load_world", "missing_references", "name_tokens", "parse_world",
    "relation_key", "replace_packages",
]
