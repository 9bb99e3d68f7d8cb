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
class Step:
    id: str
    sentence: int | None
    action: str            # verb lemma, lowercase, particle appended: "turn on"
    kind: ActionKind
    verb: str = ""         # surface verb as written
    object: ObjectRef | None = None
    location: Location | None = None
    times: int = 1
    condition: str | None = None
    until: str | None = None
    implied: bool = False
    rule: str = ""
    span: tuple[int, int] | None = None

    def to_json(self) -> dict[str, Any]:
        data: dict[str, Any] = {
            "id": self.id, "sentence": self.sentence, "action": self.action,
            "kind": self.kind.value, "verb": self.verb,
            "object": self.object.to_json() if self.object else None,
            "location": self.location.to_json() if self.location else None,
            "times": self.times, "condition": self.condition, "implied": self.implied,
            "rule": self.rule,
        }
        if self.until is not None:
            data["until"] = self.until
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
            times=int(data.get("times", 1)), condition=data.get("condition"),
            until=data.get("until"), implied=bool(data.get("implied", False)),
            rule=data.get("rule", ""),
            span=tuple(data["span"]) if data.get("span") else None)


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
        try:
            return cls(
                source=data.get("source", ""), title=data.get("title"),
                parser=dict(data.get("parser") or {"name": "", "model": ""}),
                sentences=tuple(SentenceInfo.from_json(s) for s in data.get("sentences", [])),
                steps=tuple(Step.from_json(s) for s in data.get("steps", [])),
                constraints=tuple(Constraint.from_json(c) for c in data.get("constraints", [])),
                diagnostics=tuple(Diagnostic.from_json(d) for d in data.get("diagnostics", [])))
        except (KeyError, TypeError, ValueError) as e:
            raise ManualplanError(f"malformed plan: {type(e).__name__}: {e}") from None
