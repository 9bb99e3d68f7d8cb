"""The typed task plan: what `manualplan compile` produces and `simulate` consumes.

Its JSON form (`Plan.to_json` / `Plan.from_json`) is the published contract
`manualplan.plan/1`; the schema lives in `manualplan/plan/plan.schema.json`.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from enum import Enum
from typing import Any

from manualplan.errors import ManualplanError

SCHEMA_ID = "manualplan.plan/1"


class ActionKind(str, Enum):
    """Robot primitives an action verb maps to; `other` keeps the verb as it is."""

    PICK = "pick"
    PLACE = "place"
    PRESS = "press"
    PUSH = "push"
    TURN = "turn"
    OPEN = "open"
    CLOSE = "close"
    LIFT = "lift"
    LOWER = "lower"
    INSERT = "insert"
    REMOVE = "remove"
    POUR = "pour"
    FILL = "fill"
    PLUG = "plug"
    UNPLUG = "unplug"
    WAIT = "wait"
    OTHER = "other"


@dataclass(frozen=True)
class ObjectRef:
    """A thing the text names: its head noun (lowercase), modifiers, and the surface phrase."""

    head: str
    modifiers: tuple[str, ...] = ()
    text: str = ""

    @property
    def name(self) -> str:
        """Modifiers and head as one name: 'Hot Water tank'."""
        return " ".join([*self.modifiers, self.head])

    def to_json(self) -> dict[str, Any]:
        return {"head": self.head, "modifiers": list(self.modifiers), "text": self.text}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> "ObjectRef":
        if not isinstance(data, dict):
            raise TypeError(f"an object reference must be an object with a 'head', "
                            f"not {type(data).__name__}")
        return cls(head=data["head"], modifiers=tuple(data.get("modifiers", ())),
                   text=data.get("text", ""))


@dataclass(frozen=True)
class Location:
    """Where an action puts or applies its object: `relation` (beneath, on, into…) an object."""

    relation: str
    object: ObjectRef

    def to_json(self) -> dict[str, Any]:
        return {"relation": self.relation, "object": self.object.to_json()}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> "Location":
        return cls(relation=data["relation"], object=ObjectRef.from_json(data["object"]))


@dataclass(frozen=True)
class Condition:
    """When a step applies ("If the tank is empty") or when it stops ("until it clicks").

    `kind` is the word that introduces the clause ("if", "when", "until", …); the JSON form
    is the clause's text, which starts with that word.
    """

    kind: str
    text: str

    @classmethod
    def from_text(cls, text: str) -> "Condition":
        first = text.split(None, 1)[0].lower() if text.strip() else ""
        return cls(kind=first, text=text)


@dataclass(frozen=True)
class Step:
    id: str
    sentence: int | None
    action: str            # verb lemma, lowercase, particle appended: "turn on"
    kind: ActionKind
    verb: str = ""         # surface verb as written
    object: ObjectRef | None = None
    location: Location | None = None
    times: int = 1
    condition: Condition | None = None
    until: Condition | None = None
    implied: bool = False
    rule: str = ""
    span: tuple[int, int] | None = None

    def to_json(self) -> dict[str, Any]:
        data: dict[str, Any] = {
            "id": self.id, "sentence": self.sentence, "action": self.action,
            "kind": self.kind.value, "verb": self.verb,
            "object": self.object.to_json() if self.object else None,
            "location": self.location.to_json() if self.location else None,
            "times": self.times, "condition": self.condition.text if self.condition else None,
            "implied": self.implied,
            "rule": self.rule,
        }
        if self.until is not None:
            data["until"] = self.until.text
        if self.span is not None:
            data["span"] = list(self.span)
        return data

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> "Step":
        try:
            kind = ActionKind(data.get("kind", "other"))
        except ValueError:
            raise ManualplanError(
                f"step {data.get('id')!r}: unknown action kind {data.get('kind')!r}; "
                f"known kinds: {', '.join(k.value for k in ActionKind)}") from None
        return cls(
            id=str(data["id"]), sentence=data.get("sentence"), action=data["action"], kind=kind,
            verb=data.get("verb", ""),
            object=ObjectRef.from_json(data["object"]) if data.get("object") else None,
            location=Location.from_json(data["location"]) if data.get("location") else None,
            times=int(data.get("times", 1)), condition=_condition(data.get("condition")),
            until=_condition(data.get("until")), implied=bool(data.get("implied", False)),
            rule=data.get("rule", ""),
            span=tuple(data["span"]) if data.get("span") else None)


def _condition(text: str | None) -> Condition | None:
    return Condition.from_text(text) if text else None


@dataclass(frozen=True)
class Constraint:
    """Something the text forbids ("Do not remove the lid"): never a step."""

    sentence: int | None
    kind: str              # "forbid"
    action: str
    object: ObjectRef | None = None
    rule: str = ""

    def to_json(self) -> dict[str, Any]:
        return {"sentence": self.sentence, "kind": self.kind, "action": self.action,
                "object": self.object.to_json() if self.object else None, "rule": self.rule}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> "Constraint":
        return cls(sentence=data.get("sentence"), kind=data.get("kind", "forbid"),
                   action=data["action"],
                   object=ObjectRef.from_json(data["object"]) if data.get("object") else None,
                   rule=data.get("rule", ""))


@dataclass(frozen=True)
class Diagnostic:
    severity: str          # "warning" | "error"
    message: str
    sentence: int | None = None
    span: tuple[int, int] | None = None

    def to_json(self) -> dict[str, Any]:
        return {"severity": self.severity, "sentence": self.sentence,
                "span": list(self.span) if self.span else None, "message": self.message}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> "Diagnostic":
        return cls(severity=data["severity"], message=data["message"],
                   sentence=data.get("sentence"),
                   span=tuple(data["span"]) if data.get("span") else None)


@dataclass(frozen=True)
class SentenceInfo:
    index: int
    text: str
    span: tuple[int, int]
    tree: str = ""
    pruned: str = ""

    def to_json(self) -> dict[str, Any]:
        return {"index": self.index, "text": self.text, "span": list(self.span),
                "tree": self.tree, "pruned": self.pruned}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> "SentenceInfo":
        return cls(index=data["index"], text=data["text"], span=tuple(data["span"]),
                   tree=data.get("tree", ""), pruned=data.get("pruned", ""))


@dataclass(frozen=True)
class Plan:
    source: str
    title: str | None
    steps: tuple[Step, ...]
    constraints: tuple[Constraint, ...] = ()
    diagnostics: tuple[Diagnostic, ...] = ()
    sentences: tuple[SentenceInfo, ...] = ()
    parser: dict[str, str] = field(default_factory=lambda: {"name": "", "model": ""})

    def to_json(self) -> dict[str, Any]:
        return {
            "schema": SCHEMA_ID, "source": self.source, "title": self.title,
            "parser": dict(self.parser),
            "sentences": [s.to_json() for s in self.sentences],
            "steps": [s.to_json() for s in self.steps],
            "constraints": [c.to_json() for c in self.constraints],
            "diagnostics": [d.to_json() for d in self.diagnostics],
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> "Plan":
        if not isinstance(data, dict) or data.get("schema") != SCHEMA_ID:
            got = data.get("schema") if isinstance(data, dict) else type(data).__name__
            raise ManualplanError(f"not a manualplan plan: expected schema {SCHEMA_ID!r}, got {got!r}")
        if "steps" not in data:     # a plan without steps would "succeed" doing nothing
            raise ManualplanError("malformed plan: no 'steps' list")
        try:
            parser = dict(data.get("parser") or {"name": "", "model": ""})
        except (TypeError, ValueError):
            raise ManualplanError("malformed plan: parser: expected an object") from None
        return cls(
            source=data.get("source", ""), title=data.get("title"), parser=parser,
            sentences=_items(data, "sentences", SentenceInfo.from_json),
            steps=_items(data, "steps", Step.from_json),
            constraints=_items(data, "constraints", Constraint.from_json),
            diagnostics=_items(data, "diagnostics", Diagnostic.from_json))


# The JSON types of each item's fields (as plan.schema.json says), checked before converting:
# a wrong type must be an error naming the field, not a crash deep inside the simulator.
_OBJECT = {"head": str, "modifiers": list, "text": str}
_FIELDS: dict[str, dict[str, Any]] = {
    "steps": {"id": (str, int), "sentence": (int, type(None)), "action": str, "kind": str,
              "verb": str, "object": (dict, type(None)), "location": (dict, type(None)),
              "times": int, "condition": (str, type(None)), "until": (str, type(None)),
              "implied": bool, "rule": str, "span": (list, type(None))},
    "constraints": {"sentence": (int, type(None)), "kind": str, "action": str,
                    "object": (dict, type(None)), "rule": str},
    "diagnostics": {"severity": str, "message": str, "sentence": (int, type(None)),
                    "span": (list, type(None))},
    "sentences": {"index": int, "text": str, "span": list, "tree": str, "pruned": str},
}
_JSON_NAMES = {str: "a string", int: "a number", bool: "true or false", list: "a list",
               dict: "an object", type(None): "null"}


def _check_fields(where: str, item: dict[str, Any], fields: dict[str, Any]) -> None:
    for name, types in fields.items():
        if name not in item:
            continue
        value = item[name]
        types = types if isinstance(types, tuple) else (types,)
        if not isinstance(value, types) or (isinstance(value, bool) and bool not in types):
            wanted = " or ".join(_JSON_NAMES[t] for t in types)
            raise ManualplanError(f"malformed plan: {where}.{name}: expected {wanted}, got "
                                  f"{json_dumps_short(value)}")
    for name in ("object", "location"):
        value = item.get(name)
        if isinstance(value, dict):
            if name == "location":
                _check_fields(f"{where}.location", value, {"relation": str, "object": dict})
                value = value.get("object")
                name = "location.object"
            if isinstance(value, dict):
                _check_fields(f"{where}.{name}", value, _OBJECT)
                if not all(isinstance(m, str) for m in value.get("modifiers", [])):
                    raise ManualplanError(f"malformed plan: {where}.{name}.modifiers: expected "
                                          "a list of strings")
    if isinstance(item.get("times"), int) and item["times"] < 1:
        raise ManualplanError(f"malformed plan: {where}.times: expected a count of 1 or more, "
                              f"got {item['times']}")


def json_dumps_short(value: Any) -> str:
    import json
    text = json.dumps(value, ensure_ascii=False)
    return text if len(text) <= 40 else text[:37] + "..."


def _items(data: dict[str, Any], key: str, convert) -> tuple:
    """data[key] converted item by item; a malformed item is named by its place: steps[2]."""
    items = data.get(key, [])
    if not isinstance(items, list):
        raise ManualplanError(f"malformed plan: {key}: expected a list, got "
                              f"{type(items).__name__}")
    converted = []
    for i, item in enumerate(items):
        where = f"{key}[{i}]"
        if not isinstance(item, dict):
            raise ManualplanError(f"malformed plan: {where}: expected an object, got "
                                  f"{type(item).__name__}")
        _check_fields(where, item, _FIELDS[key])
        try:
            converted.append(convert(item))
        except KeyError as e:
            raise ManualplanError(f"malformed plan: {where}: missing field {e}") from None
        except (TypeError, ValueError, AttributeError) as e:
            raise ManualplanError(f"malformed plan: {where}: {e}") from None
    return tuple(converted)
