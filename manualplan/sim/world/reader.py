"""Reading a world file (`worlds/*.yaml`): the Drake directives, kept as text, and the
manifest, checked and turned into `World`.

A world file has two top-level keys:

    directives:   Drake model directives, handed to Drake verbatim (`World.directives_yaml()`);
                  the shipped models come from `package://manualplan/<file>.sdf` (the Drake
                  package `manualplan` is `manualplan.data.models_dir()`). The PR2 is not in
                  the directives: the scene adds it.
    manualplan:   the manifest: where the robot starts, named regions, and the elements a
                  plan can name, each with its aliases, kind and affordances.

Manifest references are plant names scoped to the element's model (`name`) or written in
full (`model::name`). Every mistake is a `SourceError` at the YAML node it is in: unknown
keys, wrong kinds, missing affordances, bad numbers, regions that do not exist, names two
elements share, and bodies, joints or frames that the project's own model files lack. The
file is checked whole: each directive, region and element is read on its own, and all
their errors are reported together (`SourceErrors`), in file order.

A world may come from someone else, so the model files it names stay where models are:
`package://manualplan/…` inside the shipped models, `package://drake_models/…` without
`..`, and `file://` paths only inside the world file's directory or a directory listed in
$MANUALPLAN_MODEL_PATH.

Each affordance has one reader function, listed in `AFFORDANCE_READERS` under its
manifest key; the element reader and the allowed keys come from that table. The checks walk
PyYAML's node graph by hand rather than through a schema library so that every error keeps
the line and column of the node it is about.
"""

from __future__ import annotations

import difflib
import math
import os
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from xml.etree import ElementTree

import yaml

from manualplan.data import MODELS_PACKAGE, models_dir
from manualplan.errors import ManualplanError, SourceError, SourceErrors
from manualplan.io import read_text
from manualplan.structured import compose_yaml
from manualplan.sim.world.manifest import (
    CAUSED_ACTIONS,
    DEFAULT_PLACES,
    Cause,
    Mode,
    Scale,
    Settings,
    KINDS,
    Element,
    Grasp,
    Hinge,
    Knob,
    Lift,
    Press,
    PushPoint,
    Ref,
    Region,
    Vec3,
    World,
)
from manualplan.sim.world.names import RELATIONS, name_key, name_tokens


class _Source:
    """The file being read, for errors that point at a YAML node."""

    def __init__(self, path: Path, text: str):
        self.path = path
        self.text = text
        self.ref_nodes: dict[Ref, yaml.Node] = {}     # where each reference was written
        self.errors: list[SourceError] = []           # found so far; reported together

    def collect(self, read: Callable, *args):
        """`read(*args)`, or None with its error kept, so that the rest is checked too."""
        try:
            return read(*args)
        except SourceError as e:
            self.errors.append(e)
            return None

    def error(self, node: yaml.Node, message: str, expected: str | None = None) -> SourceError:
        mark = node.start_mark
        return SourceError(message, source=str(self.path), text=self.text,
                           line=mark.line + 1, column=mark.column + 1, expected=expected)

    def mapping(self, node: yaml.Node, what: str, required: Iterable[str] = (),
                optional: Iterable[str] = ()) -> dict[str, yaml.Node]:
        if not isinstance(node, yaml.MappingNode):
            raise self.error(node, f"{what} must be a mapping")
        required, optional = tuple(required), tuple(optional)
        out: dict[str, yaml.Node] = {}
        for key, value in node.value:
            name = key.value if isinstance(key, yaml.ScalarNode) else None
            if name not in required + optional:
                raise self.error(key, f"unknown key {name!r} in {what}",
                                 expected="one of " + ", ".join(required + optional))
            if name in out:
                raise self.error(key, f"duplicate key {name!r} in {what}")
            out[name] = value
        for name in required:
            if name not in out:
                raise self.error(node, f"{what} lacks {name!r}")
        return out

    def string(self, node: yaml.Node, what: str) -> str:
        if not isinstance(node, yaml.ScalarNode) or node.tag != "tag:yaml.org,2002:str" \
                or not node.value.strip():
            raise self.error(node, f"{what} must be a non-empty string")
        return node.value

    def number(self, node: yaml.Node, what: str) -> float:
        try:
            if isinstance(node, yaml.ScalarNode) and node.tag in (
                    "tag:yaml.org,2002:int", "tag:yaml.org,2002:float"):
                value = float(node.value)
                if math.isfinite(value):
                    return value
        except ValueError:
            pass
        raise self.error(node, f"{what} must be a number")

    def boolean(self, node: yaml.Node, what: str) -> bool:
        if isinstance(node, yaml.ScalarNode) and node.tag == "tag:yaml.org,2002:bool":
            return node.value.lower() in ("true", "yes", "on")
        raise self.error(node, f"{what} must be true or false")

    def sequence(self, node: yaml.Node, what: str) -> list[yaml.Node]:
        if not isinstance(node, yaml.SequenceNode):
            raise self.error(node, f"{what} must be a list")
        return list(node.value)

    def vec3(self, node: yaml.Node, what: str, unit: bool = False) -> Vec3:
        items = self.sequence(node, what)
        if len(items) != 3:
            raise self.error(node, f"{what} must have 3 numbers, not {len(items)}")
        x, y, z = (self.number(i, what) for i in items)
        if unit:
            norm = math.sqrt(x * x + y * y + z * z)
            if norm < 1e-9:
                raise self.error(node, f"{what} must not be zero")
            x, y, z = x / norm, y / norm, z / norm
        return (x, y, z)


def _ref(src: _Source, node: yaml.Node, model: str, what: str, models: tuple[str, ...]) -> Ref:
    text = src.string(node, what)
    if "::" in text:
        scope, _, name = text.rpartition("::")
        if scope not in models and scope != "world":
            raise src.error(node, f"{what} {text!r}: no model {scope!r} in the directives",
                            expected="one of " + ", ".join(models))
        ref = Ref(scope, name)
    else:
        ref = Ref(model, text)
    src.ref_nodes.setdefault(ref, node)
    return ref


def _grasp(src, node, model, models, what) -> Grasp:
    m = src.mapping(node, what, required=("frame",), optional=("approach", "yaw_free"))
    return Grasp(frame=_ref(src, m["frame"], model, f"{what} frame", models),
                 approach=src.vec3(m["approach"], f"{what} approach", unit=True)
                 if "approach" in m else (1.0, 0.0, 0.0),
                 yaw_free=src.boolean(m["yaw_free"], f"{what} yaw_free")
                 if "yaw_free" in m else False)


def _push(src, node, model, models, what) -> PushPoint:
    m = src.mapping(node, what, required=("point", "direction"))
    return PushPoint(frame=_ref(src, m["point"], model, f"{what} point", models),
                     direction=src.vec3(m["direction"], f"{what} direction", unit=True))


def _press(src, node, model, models) -> Press:
    m = src.mapping(node, "press", required=("joint", "point", "direction", "threshold"),
                    optional=("release", "travel"))
    threshold = src.number(m["threshold"], "press threshold")
    if threshold <= 0:
        raise src.error(m["threshold"], "press threshold must be a positive travel in metres")
    release = src.number(m["release"], "press release") if "release" in m else threshold / 4
    if not 0 <= release < threshold:
        raise src.error(m["release"], "press release must lie in [0, threshold)")
    travel = src.number(m["travel"], "press travel") if "travel" in m else None
    if travel is not None and travel < threshold:
        raise src.error(m["travel"], "press travel is shorter than its threshold")
    return Press(joint=_ref(src, m["joint"], model, "press joint", models),
                 point=_ref(src, m["point"], model, "press point", models),
                 direction=src.vec3(m["direction"], "press direction", unit=True),
                 threshold=threshold, release=release, travel=travel)


def _thresholds(src, m, high: str, low: str, what: str) -> tuple[float, float]:
    hi, lo = src.number(m[high], f"{what} {high}"), src.number(m[low], f"{what} {low}")
    if not lo < hi:
        raise src.error(m[high], f"{what}: {high} must be greater than {low}")
    return hi, lo


def _articulated(src, node, model, models, kind: str, cls, high: str, low: str):
    """A hinge or a lift part: a joint, its two thresholds, an optional handle and push point."""
    m = src.mapping(node, kind, required=("joint", high, low), optional=("handle", "push"))
    hi, lo = _thresholds(src, m, high, low, kind)
    return cls(joint=_ref(src, m["joint"], model, f"{kind} joint", models),
               handle=_grasp(src, m["handle"], model, models, f"{kind} handle")
               if "handle" in m else None,
               push=_push(src, m["push"], model, models, f"{kind} push") if "push" in m else None,
               **{high: hi, low: lo})


def _grasps(src, node, model, models) -> tuple[Grasp, ...]:
    return tuple(_grasp(src, g, model, models, "grasp") for g in src.sequence(node, "grasps"))


def _hinge(src, node, model, models) -> Hinge:
    return _articulated(src, node, model, models, "hinge", Hinge,
                        "open_threshold", "closed_threshold")


def _lift(src, node, model, models) -> Lift:
    return _articulated(src, node, model, models, "lift", Lift, "up_threshold", "down_threshold")


def _knob(src, node, model, models) -> Knob:
    m = src.mapping(node, "knob", required=("joint", "handle"), optional=("settings",))
    return Knob(joint=_ref(src, m["joint"], model, "knob joint", models),
                handle=_grasp(src, m["handle"], model, models, "knob handle"),
                settings=_settings(src, m["settings"]) if "settings" in m else Settings())


def _settings(src, node) -> Settings:
    """A knob's `settings`: named positions (`off: 0.0`, `3: 1.2`: joint angles in rad) and
    at most one `scale: {unit, from: [value, angle], to: [value, angle]}`."""
    keys = tuple(k.value for k, _ in node.value) if isinstance(node, yaml.MappingNode) else ()
    m = src.mapping(node, "knob settings", optional=keys)
    scale = None
    if "scale" in m:
        s = src.mapping(m["scale"], "a knob's scale", required=("from", "to"), optional=("unit",))
        ends = []
        for end in ("from", "to"):
            pair = src.sequence(s[end], f"scale {end!r}")
            if len(pair) != 2:
                raise src.error(s[end], f"scale {end!r} must be [value, angle in rad]")
            ends.append(tuple(src.number(x, f"scale {end!r}") for x in pair))
        if ends[0][0] == ends[1][0]:
            raise src.error(m["scale"], "a scale's two ends must have different values")
        scale = Scale(src.string(s["unit"], "scale unit") if "unit" in s else None, *ends)
    positions = tuple((k, src.number(v, f"setting {k!r}")) for k, v in m.items() if k != "scale")
    return Settings(positions, scale)


# Each affordance's manifest key and reader, (src, node, element model, model names) → value;
# the value goes into the Element field of the same name.
AFFORDANCE_READERS: dict[str, Callable] = {
    "grasps": _grasps, "press": _press, "hinge": _hinge, "lift": _lift, "knob": _knob}


def _region(src, name: str, node, models) -> Region:
    m = src.mapping(node, f"region {name!r}", required=("frame", "size"), optional=("center",))
    frame_text = src.string(m["frame"], "region frame")
    if "::" not in frame_text:
        raise src.error(m["frame"], "a region's frame must be scoped: 'model::frame'")
    size = src.vec3(m["size"], "region size")
    if min(size) <= 0:
        raise src.error(m["size"], "region size must be positive along every axis")
    return Region(name=name, frame=_ref(src, m["frame"], "", "region frame", models),
                  center=src.vec3(m["center"], "region center") if "center" in m else (0., 0., 0.),
                  size=size)


ELEMENT_KEYS = ("name", "aliases", "kind", "model", "body", *AFFORDANCE_READERS, "region",
                "places", "note")


def _element(src: _Source, node, models, regions: dict[str, Region]) -> Element:
    m = src.mapping(node, "element", required=("name", "kind", "model", "body"),
                    optional=ELEMENT_KEYS)
    name = src.string(m["name"], "element name")
    kind = src.string(m["kind"], "element kind")
    if kind not in KINDS:
        raise src.error(m["kind"], f"unknown element kind {kind!r}", expected="one of "
                        + ", ".join(KINDS))
    needed = KINDS[kind]
    if needed and needed not in m:
        raise src.error(node, f"element {name!r} of kind {kind} needs {needed!r}")
    model = src.string(m["model"], "element model")
    if model not in models:
        raise src.error(m["model"], f"element {name!r}: no model {model!r} in the directives",
                        expected="one of " + ", ".join(models))

    def region_named(n: yaml.Node) -> Region:
        region_name = src.string(n, "region name")
        if region_name not in regions:
            raise src.error(n, f"no region {region_name!r} in the manifest's regions",
                            expected="one of " + ", ".join(regions) if regions else None)
        return regions[region_name]

    region = region_named(m["region"]) if "region" in m else None
    places: dict[str, Region] = {rel: region for rel in DEFAULT_PLACES.get(kind, ())} \
        if region else {}
    if "places" in m:
        for key, value in src.mapping(m["places"], "places", optional=tuple(RELATIONS)).items():
            places[RELATIONS[key]] = region_named(value)
    aliases = tuple(src.string(a, "alias") for a in src.sequence(m["aliases"], "aliases")) \
        if "aliases" in m else ()
    for text, where in [(name, m["name"])] + list(zip(aliases, m["aliases"].value if aliases
                                                        else [])):
        if not name_tokens(text):
            raise src.error(where, f"name {text!r} has no words to match")
    return Element(
        name=name, kind=kind, model=model,
        body=_ref(src, m["body"], model, "element body", models), aliases=aliases,
        region=region, places=tuple(places.items()),
        note=src.string(m["note"], "element note") if "note" in m else "",
        **{key: read(src, m[key], model, models)
           for key, read in AFFORDANCE_READERS.items() if key in m})


@dataclass(frozen=True)
class _DirectiveModels:
    names: tuple[str, ...]                           # add_model names, in order
    known: dict[str, dict[str, frozenset[str]]]      # model → body|joint|frame → names, for
                                                     # the project's own SDFormat files


@cache
def sdf_names(path: Path) -> dict[str, frozenset[str]]:
    """Link, joint and frame names of an SDFormat file's model (links are frames too)."""
    try:
        model = ElementTree.parse(path).getroot().find("model")
    except ElementTree.ParseError as e:
        raise ManualplanError(f"{path}: not valid SDFormat XML: {e}") from None
    if model is None:
        raise ManualplanError(f"{path}: no <model> in this SDFormat file")
    names = {tag: frozenset(e.get("name", "") for e in model.findall(tag))
             for tag in ("link", "joint", "frame")}
    return {"body": names["link"], "joint": names["joint"],
            "frame": names["link"] | names["frame"] | {"__model__"}}


def _directive_models(src: _Source, node: yaml.Node) -> _DirectiveModels:
    """The add_model names (and, for the project's own model files, the names inside them),
    checking that the directives are a list of one-key mappings, that every model file is
    one a world may name (`model_file`), and that the project's own ones exist."""
    names: list[str] = []
    known: dict[str, dict[str, frozenset[str]]] = {}
    added_frames: list[tuple[str, str]] = []
    for item in src.sequence(node, "directives"):
        src.collect(_directive, src, item, names, known, added_frames)
    for scope, frame in added_frames:
        if scope in known:
            known[scope]["frame"] = known[scope]["frame"] | {frame}
    return _DirectiveModels(tuple(names), known)


def _directive(src: _Source, item: yaml.Node, names: list[str],
               known: dict[str, dict[str, frozenset[str]]],
               added_frames: list[tuple[str, str]]) -> None:
    if not isinstance(item, yaml.MappingNode) or len(item.value) != 1:
        raise src.error(item, "each directive must be a mapping with one key "
                        "(add_model, add_weld, add_frame, …)")
    key, body = item.value[0]
    fields = {k.value: v for k, v in body.value} if isinstance(body, yaml.MappingNode) else {}
    if key.value == "add_frame" and "name" in fields:
        scope, _, frame = src.string(fields["name"], "add_frame name").rpartition("::")
        added_frames.append((scope, frame))
    # add_model reads a file, and so does add_directives (more directives): check both.
    file = model_file(src, fields["file"]) if "file" in fields else None
    if key.value != "add_model":
        return
    if "name" not in fields or "file" not in fields:
        raise src.error(item, "add_model needs a name and a file")
    name = src.string(fields["name"], "add_model name")
    if name in names:
        raise src.error(fields["name"], f"model name {name!r} is used twice")
    names.append(name)
    if file is not None and file.suffix == ".sdf" and file.is_relative_to(models_dir()):
        known[name] = dict(sdf_names(file))


# The Drake packages a world's files may come from, besides the shipped models.
OTHER_PACKAGES = ("drake_models",)
MODEL_PATH_VARIABLE = "MANUALPLAN_MODEL_PATH"


def model_file(src: _Source, node: yaml.Node) -> Path | None:
    """The local file a directive's URL names, when we can tell (`package://manualplan/`,
    `file://`), else None; an error for a URL that leads out of where models are."""
    url = src.string(node, "directive file")
    scheme, sep, rest = url.partition("://")
    if not sep:
        raise src.error(node, f"{url!r} is not a URL", expected="package://manualplan/NAME.sdf")
    if scheme == "package":
        package, _, inside = rest.partition("/")
        parts = inside.split("/")
        if ".." in parts:
            raise src.error(node, f"{url}: '..' may not leave the package {package!r}")
        if package == MODELS_PACKAGE:
            file = models_dir() / inside
            if not file.is_file():
                raise src.error(node, f"no such model file: {url}")
            return file
        if package not in OTHER_PACKAGES:
            raise src.error(node, f"{url}: unknown package {package!r}",
                            expected="one of " + ", ".join((MODELS_PACKAGE, *OTHER_PACKAGES)))
        return None
    if scheme == "file":
        file = Path(rest).resolve()
        allowed = [src.path.resolve().parent] + [
            Path(p).resolve() for p in os.environ.get(MODEL_PATH_VARIABLE, "").split(os.pathsep)
            if p]
        if not any(file.is_relative_to(root) for root in allowed):
            raise src.error(node, f"{url}: a world may load files only from its own directory "
                            f"({allowed[0]}); add the file's directory to "
                            f"{MODEL_PATH_VARIABLE} to allow it")
        if not file.is_file():
            raise src.error(node, f"no such model file: {url}")
        return file
    raise src.error(node, f"{url}: unsupported URL scheme {scheme!r}",
                    expected=f"package://{MODELS_PACKAGE}/… or file://…")


def _check_references(src: _Source, elements: list[Element], regions: Iterable[Region],
                      known: dict[str, dict[str, frozenset[str]]]) -> None:
    """Every body, joint and frame the manifest names exists in its model's file (for the
    project's own models; others are checked when the world is loaded into a plant)."""
    uses = [(f"element {e.name!r}", what, ref) for e in elements for what, ref in e.references()]
    uses += [(f"region {r.name!r}", "frame", r.frame) for r in regions]
    for owner, what, ref in uses:
        names = known.get(ref.model, {}).get(what)
        if names is None or ref.name in names:
            continue
        close = difflib.get_close_matches(ref.name, sorted(names), n=4, cutoff=0.4)
        src.errors.append(src.error(src.ref_nodes[ref],
                        f"{owner}: model {ref.model!r} has no {what} {ref.name!r}",
                        expected=("one of " + ", ".join(close)) if close else None))


def _check_unique_names(src: _Source, elements: list[Element], nodes: list[yaml.Node]) -> None:
    seen: dict[tuple[str, ...], str] = {}
    for element, node in zip(elements, nodes):
        for n in element.names:
            owner = seen.setdefault(name_key(n), element.name)
            if owner != element.name:
                src.errors.append(src.error(
                    node, f"element {element.name!r}: name {n!r} is already a name of {owner!r}"))


def _causes(src: _Source, node: yaml.Node, elements: list[Element]) -> tuple[Cause, ...]:
    """The manifest's `causes`: each `{when: <button>, opens|closes|raises|lowers: <part>}`,
    naming elements by their canonical names."""
    by_name = {e.name: e for e in elements}

    def named(n: yaml.Node, what: str) -> Element:
        name = src.string(n, what)
        if name not in by_name:
            close = difflib.get_close_matches(name, list(by_name), n=3, cutoff=0.4)
            raise src.error(n, f"{what}: no element named {name!r}",
                            expected=("one of " + ", ".join(close)) if close else None)
        return by_name[name]

    causes = []
    for item in src.sequence(node, "causes"):
        m = src.mapping(item, "a cause", required=("when",), optional=tuple(CAUSED_ACTIONS))
        actions = [a for a in CAUSED_ACTIONS if a in m]
        if len(actions) != 1:
            raise src.error(item, "a cause needs exactly one of " + ", ".join(CAUSED_ACTIONS))
        action = actions[0]
        trigger = named(m["when"], "cause 'when'")
        if trigger.press is None:
            raise src.error(m["when"], f"cause 'when': the {trigger.name} is {trigger.kind}, "
                                       "not a button that can be pressed")
        target = named(m[action], f"cause {action!r}")
        needed = CAUSED_ACTIONS[action][0]
        if not target.has(needed):
            raise src.error(m[action], f"cause {action!r}: the {target.name} has no {needed} "
                                       f"for the {trigger.name} to move")
        causes.append(Cause(trigger.name, action, target.name))
    return tuple(causes)


def _modes(src: _Source, node: yaml.Node, elements: list[Element]) -> tuple[Mode, ...]:
    """The manifest's `modes`: each `name: {aliases, starts, stops, lasts}`, `starts` naming
    buttons, `stops` buttons or hinge / lift parts, `lasts` seconds or a knob with a scale."""
    by_name = {e.name: e for e in elements}

    def names(n: yaml.Node, what: str, needs: tuple[str, ...]) -> tuple[str, ...]:
        items = src.sequence(n, what) if isinstance(n, yaml.SequenceNode) else [n]
        out = []
        for item in items:
            name = src.string(item, what)
            element = by_name.get(name)
            if element is None:
                close = difflib.get_close_matches(name, list(by_name), n=3, cutoff=0.4)
                raise src.error(item, f"{what}: no element named {name!r}",
                                expected=("one of " + ", ".join(close)) if close else None)
            if not any(element.has(a) for a in needs):
                raise src.error(item, f"{what}: the {name} is {element.kind}, it has no "
                                      f"{' or '.join(needs)}")
            out.append(name)
        return tuple(out)

    keys = tuple(k.value for k, _ in node.value) if isinstance(node, yaml.MappingNode) else ()
    modes = []
    for name, value in src.mapping(node, "modes", optional=keys).items():
        m = src.mapping(value, f"mode {name!r}", required=("starts",),
                        optional=("aliases", "stops", "lasts"))
        aliases = tuple(src.string(a, "a mode's alias") for a in src.sequence(m["aliases"], "aliases")) \
            if "aliases" in m else ()
        lasts: float | str | None = None
        if "lasts" in m:
            lasting = m["lasts"]
            if isinstance(lasting, yaml.ScalarNode) and lasting.tag == "tag:yaml.org,2002:str":
                (knob,) = names(lasting, f"mode {name!r} lasts", ("knob",))
                if by_name[knob].knob.settings.scale is None:
                    raise src.error(lasting, f"mode {name!r} lasts as long as the {knob} says, "
                                             "but the knob has no scale of times")
                lasts = knob
            else:
                lasts = src.number(lasting, f"mode {name!r} lasts (seconds)")
        modes.append(Mode(name, aliases, names(m["starts"], f"mode {name!r} starts", ("press",)),
                          names(m["stops"], f"mode {name!r} stops", ("press", "hinge", "lift"))
                          if "stops" in m else (), lasts))
    return tuple(modes)


def parse_world(text: str, path: Path) -> World:
    """The world in `text` (the contents of the file at `path`, named in the errors).

    >>> parse_world("directives: []\\nmanualplan:\\n  elements:\\n"
    ...             "  - {name: cup, kind: mug, model: cup, body: cup}\\n", Path("w.yaml"))
    ... # doctest: +ELLIPSIS
    Traceback (most recent call last):
    manualplan.errors.SourceError: w.yaml:4:23: error: unknown element kind 'mug'
        expected one of button, graspable, hinge, ..., fixed, not_modelled
          - {name: cup, kind: mug, model: cup, body: cup}
                              ^
    """
    src = _Source(path, text)
    root = compose_yaml(text, str(path))
    if root is None:
        raise ManualplanError(f"{path}: empty world file")
    top = src.mapping(root, "a world file", required=("directives", "manualplan"))
    directives_key = next(k for k, _ in root.value if k.value == "directives")
    directives = top["directives"]
    directive_models = _directive_models(src, directives)
    models = directive_models.names
    directives_text = text[directives_key.start_mark.index:directives.end_mark.index].rstrip()

    manifest = src.mapping(top["manualplan"], "the manifest",
                           required=("elements",), optional=("robot", "regions", "causes", "modes"))
    robot_base, robot_joints = src.collect(_robot, src, manifest) or ((0.0, 0.0, 0.0), ())
    regions: dict[str, Region] = {}
    if "regions" in manifest:
        node = manifest["regions"]
        names = tuple(k.value for k, _ in node.value) if isinstance(node, yaml.MappingNode) else ()
        for name, value in (src.collect(src.mapping, node, "regions", (), names) or {}).items():
            region = src.collect(_region, src, name, value, models)
            if region is not None:
                regions[name] = region
    element_nodes = src.collect(src.sequence, manifest["elements"], "elements") or []
    if not element_nodes and not src.errors:
        raise src.error(manifest["elements"], "a world needs at least one element")
    read = [(src.collect(_element, src, n, models, regions), n) for n in element_nodes]
    elements = [element for element, _ in read if element is not None]
    _check_unique_names(src, elements, [n for element, n in read if element is not None])
    _check_references(src, elements, regions.values(), directive_models.known)
    causes = (src.collect(_causes, src, manifest["causes"], elements) or ()) \
        if "causes" in manifest else ()
    modes = (src.collect(_modes, src, manifest["modes"], elements) or ()) \
        if "modes" in manifest else ()
    if src.errors:
        errors = sorted(src.errors, key=lambda e: (e.line, e.column))
        raise errors[0] if len(errors) == 1 else SourceErrors(errors)
    return World(path=path, directives_text=directives_text, models=models,
                 elements=tuple(elements), regions=tuple(regions.values()),
                 robot_base=robot_base, robot_joints=robot_joints, causes=causes, modes=modes)


def _robot(src: _Source, manifest: dict[str, yaml.Node]):
    """The robot's base [x, y, theta] and start joints, from the manifest's `robot`."""
    robot_base: Vec3 = (0.0, 0.0, 0.0)
    robot_joints: tuple[tuple[str, float], ...] = ()
    if "robot" in manifest:
        robot = src.mapping(manifest["robot"], "robot", optional=("base", "joints"))
        if "base" in robot:
            robot_base = src.vec3(robot["base"], "robot base [x, y, theta]")
        if "joints" in robot:
            joints = src.mapping(robot["joints"], "robot joints",
                                 optional=tuple(k.value for k, _ in robot["joints"].value)
                                 if isinstance(robot["joints"], yaml.MappingNode) else ())
            robot_joints = tuple((k, src.number(v, f"robot joint {k}")) for k, v in joints.items())
    return robot_base, robot_joints


def load_world(path: str | Path) -> World:
    """Read and check a world file; errors name the file, line and column.

    >>> from manualplan.data import shipped_worlds
    >>> from manualplan.plan.model import Location, ObjectRef
    >>> world = load_world(shipped_worlds()["thermos_pot"])
    >>> [e.name for e in world.elements if e.kind == "button"]
    ['Lock/Unlock key', 'Push key']
    >>> key = world.resolve(ObjectRef("key", ("lock",)))
    >>> key.name, str(key.press.joint), key.press.threshold
    ('Lock/Unlock key', 'thermos_pot::lock_unlock_key_joint', 0.004)
    >>> world.resolve_location(Location("under", ObjectRef("spout"))).name
    'beneath_spout'

    A file that is not there, or not a world, is a clear error:

    >>> load_world("no_such_world.yaml")
    Traceback (most recent call last):
    manualplan.errors.ManualplanError: no_such_world.yaml: no such file
    """
    p = Path(path)
    return parse_world(read_text(p), p)


