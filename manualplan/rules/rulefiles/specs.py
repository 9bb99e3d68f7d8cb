"""What a `.rules` file says, before anything in it is compiled: the typed, frozen specs
that `reader` builds and `engine` compiles.

Every spec keeps its position (`where`, a SourcePosition that carries its file's text), so
that a problem found at any later step is reported at its place, with the line and a caret.
Patterns, operations and example trees stay raw text (`Snippet`s) until the engine hands
them to the Tregex, Tsurgeon and tree readers.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

from manualplan.errors import SourceError, SourceErrors, SourcePosition
from manualplan.rules.syntax import Snippet


@dataclass(frozen=True)
class EmitField:
    """`name=node`, `name=node?`, `name="literal"` or the shorthand `node` / `node?`.

    `where` is the node name's position (the field name's, for a literal).
    """

    name: str
    node: str | None
    literal: str | None
    optional: bool
    where: SourcePosition


@dataclass(frozen=True)
class EmitSpec:
    """`emit TYPE(fields)`: one record of this type per match."""

    type: str
    fields: tuple[EmitField, ...]
    where: SourcePosition


@dataclass(frozen=True)
class ExpectedRecord:
    """A record an example expects: its type and the words of the fields it lists."""

    type: str
    fields: tuple[tuple[str, str | None], ...]
    where: SourcePosition


@dataclass(frozen=True)
class ExampleSpec:
    """An `example:`: the input tree and what the rule should make of it."""

    tree: Snippet
    gives: Snippet | None          # the tree after surgery; text "nothing" = pruned away
    emits: tuple[ExpectedRecord, ...] | None   # None: the example says nothing about records
    where: SourcePosition

    @property
    def gives_nothing(self) -> bool:
        """Whether the example expects surgery to prune the whole tree away."""
        return self.gives is not None and self.gives.text.strip() == "nothing"


@dataclass(frozen=True)
class RuleSpec:
    """One `rule NAME:` with its fields."""

    name: str
    stage: str
    doc: str
    match: Snippet
    operations: tuple[Snippet, ...]   # one per operation, run in order at each match
    emits: tuple[EmitSpec, ...]
    claims: tuple[tuple[str, SourcePosition], ...]
    examples: tuple[ExampleSpec, ...]
    where: SourcePosition

    @functools.cached_property
    def id(self) -> str:
        """`file.rules:rule`, how traces and records name the rule (built once: it is read
        for every record and firing)."""
        return f"{Path(self.where.source).name}:{self.name}"

    @property
    def kind(self) -> str:
        """"surgery" (the rule has `do`) or "emit"."""
        return "surgery" if self.operations else "emit"


@dataclass(frozen=True)
class StageSpec:
    """A stage and its rules, in the order they run."""

    name: str
    kind: str                       # "surgery" or "emit"
    rules: tuple[RuleSpec, ...]
    where: SourcePosition           # its first `stage` line


@dataclass(frozen=True)
class RuleFiles:
    """Every loaded file's text, the stages in run order, the rules."""

    texts: dict[str, str]
    stages: tuple[StageSpec, ...]

    @property
    def rules(self) -> tuple[RuleSpec, ...]:
        """Every rule, stage by stage."""
        return tuple(r for s in self.stages for r in s.rules)


class RuleFileErrors(SourceErrors):
    """Several problems in a rule set at once; `errors` holds each."""


def raise_all(errors: list[SourceError]) -> None:
    """Raise the one error, or all of them as a RuleFileErrors; nothing if there are none."""
    if len(errors) == 1:
        raise errors[0]
    if errors:
        raise RuleFileErrors(errors)
