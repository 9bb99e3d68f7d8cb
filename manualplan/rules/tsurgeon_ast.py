"""Tsurgeon operations as data, and their parser.

The grammar is the "Tsurgeon operations" section of `grammar.lark` (LALR, contextual
lexer, start rule `tsurgeon_root`). This module turns its parse tree into frozen
dataclasses and checks what the grammar cannot: a relabel regex that does not compile,
an auxiliary tree without a foot where one is needed, a name given twice in one tree
literal. Names are checked against a pattern later, by `surgeon.compile_surgery`.

The meaning follows Stanford's Tsurgeon (`TsurgeonParser.jjt`, `RelabelNode`,
`AuxiliaryTree`); the few places that differ are marked "Unlike Stanford".
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Union

from lark import Lark, Token
from lark import Tree as LarkTree
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from manualplan.errors import SourceError

GRAMMAR_PATH = Path(__file__).with_name("grammar.lark")


class OperationSyntaxError(SourceError):
    """A malformed Tsurgeon operation."""


# -- where things are -------------------------------------------------------------------

@dataclass(frozen=True)
class Where:
    """A position in a source file, with enough text to show the line and a caret."""

    source: str
    line: int
    column: int
    # The source text padded so that `line`/`column` index it (see _Source.padded).
    text: str = field(default="", repr=False, compare=False)

    def error(self, message: str, expected: str | None = None,
              cls: type[SourceError] = SourceError) -> SourceError:
        return cls(message, source=self.source, text=self.text, line=self.line,
                   column=self.column, expected=expected)

    def __str__(self) -> str:
        return f"{self.source}:{self.line}:{self.column}"


# -- the operations ---------------------------------------------------------------------

@dataclass(frozen=True)
class NodeName:
    """A reference to a node named in the pattern (`=np`) or in an earlier tree literal."""

    name: str
    where: Where | None = field(default=None, compare=False)


@dataclass(frozen=True)
class LiteralNode:
    """One node of a tree literal: its label, children, the name it defines, if it is the foot."""

    label: str
    children: tuple["LiteralNode", ...] = ()
    name: str | None = None
    is_foot: bool = False


@dataclass(frozen=True)
class TreeLiteral:
    """A tree written in an operation, `(VP (VB@) (NP=obj it))`; `@` marks the foot."""

    root: LiteralNode
    text: str
    where: Where | None = field(default=None, compare=False)

    @property
    def has_foot(self) -> bool:
        return any(n.is_foot for n in _walk(self.root))

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(n.name for n in _walk(self.root) if n.name is not None)


@dataclass(frozen=True)
class Location:
    """Where `insert`/`move` put a node.

    `$+ n`: just left of n; `$- n`: just right of n; `>i n`: as n's i-th child (1-based;
    `>0` is taken as `>1`, as Stanford does); `>-i n`: i-th from the right (`>-1` = last).
    """

    relation: str          # "$+", "$-" or ">"
    index: int             # for ">": the number written after `>` / `>-`
    from_right: bool       # for ">": `>-i`
    target: NodeName
    text: str = ""


@dataclass(frozen=True)
class Prune:
    """Remove the nodes, then every ancestor left without children."""

    targets: tuple[NodeName, ...]
    where: Where | None = field(default=None, compare=False)


@dataclass(frozen=True)
class Delete:
    """Remove the nodes; a parent left without children stays (as a leaf)."""

    targets: tuple[NodeName, ...]
    where: Where | None = field(default=None, compare=False)


@dataclass(frozen=True)
class Excise:
    """Replace `top` (which dominates or is `bottom`) by `bottom`'s children."""

    top: NodeName
    bottom: NodeName
    where: Where | None = field(default=None, compare=False)


@dataclass(frozen=True)
class Relabel:
    """A fixed new label, or `/regex/replacement/` applied Java-replaceAll style.

    The replacement may use `$1` (groups of `regex`), `={node}` (a named node's label)
    and `%{var}` (a pattern variable); `pieces` is the replacement cut at those.
    """

    target: NodeName
    label: str | None = None
    regex: re.Pattern | None = None
    replacement: str = ""
    pieces: tuple[str | NodeName | "VariableRef", ...] = ()
    where: Where | None = field(default=None, compare=False)


@dataclass(frozen=True)
class VariableRef:
    """`%{name}` in a relabel replacement: the string a pattern variable group captured."""

    name: str
    where: Where | None = field(default=None, compare=False)


@dataclass(frozen=True)
class Insert:
    """Insert a copy of a named node, or a fresh copy of a tree literal, at a location."""

    subject: NodeName | TreeLiteral
    location: Location
    where: Where | None = field(default=None, compare=False)


@dataclass(frozen=True)
class Move:
    """Move a node to a location; `prune=True` (moveprune) prunes the emptied old parent."""

    subject: NodeName
    location: Location
    prune: bool = False
    where: Where | None = field(default=None, compare=False)


@dataclass(frozen=True)
class Replace:
    """Put a copy of a named node, or copies of tree literals, where `target` was."""

    target: NodeName
    node: NodeName | None = None
    trees: tuple[TreeLiteral, ...] = ()
    where: Where | None = field(default=None, compare=False)


@dataclass(frozen=True)
class CreateSubtree:
    """Gather the sisters `start`..`end` under the foot of `tree` (a bare label: one new node)."""

    tree: TreeLiteral
    start: NodeName
    end: NodeName | None = None
    where: Where | None = field(default=None, compare=False)


@dataclass(frozen=True)
class Adjoin:
    """TAG adjunction of `tree` at `target`.

    kind "adjoin": the tree replaces the target, the foot takes the target's children;
    "adjoinH": the target stays and takes the tree's root's children (the root is ignored);
    "adjoinF": the tree replaces the target, which becomes the foot.
    """

    kind: str
    tree: TreeLiteral
    target: NodeName
    where: Where | None = field(default=None, compare=False)


@dataclass(frozen=True)
class Coindex:
    """Append `-N` to each node's label, N one more than the largest index in the tree."""

    targets: tuple[NodeName, ...]
    where: Where | None = field(default=None, compare=False)


@dataclass(frozen=True)
class IfExists:
    """Run `body` only if the pattern bound `name` in this match (`negated`: only if not)."""

    name: NodeName
    negated: bool
    body: tuple["Operation", ...]
    where: Where | None = field(default=None, compare=False)


Operation = Union[Prune, Delete, Excise, Relabel, Insert, Move, Replace, CreateSubtree, Adjoin,
                  Coindex, IfExists]


def _written(node: LiteralNode) -> str:
    """A raw literal as it was written (for messages)."""
    if not node.children:
        return node.label
    return f"({node.label} {' '.join(_written(k) for k in node.children)})"


def _walk(node: LiteralNode):
    stack = [node]
    while stack:
        n = stack.pop()
        yield n
        stack.extend(reversed(n.children))


def referenced_names(op: Operation) -> list[NodeName]:
    """The node names an operation reads, in the order they are written."""
    if isinstance(op, (Prune, Delete, Coindex)):
        return list(op.targets)
    if isinstance(op, Excise):
        return [op.top, op.bottom]
    if isinstance(op, Relabel):
        return [op.target] + [p for p in op.pieces if isinstance(p, NodeName)]
    if isinstance(op, Insert):
        return ([op.subject] if isinstance(op.subject, NodeName) else []) + [op.location.target]
    if isinstance(op, Move):
        return [op.subject, op.location.target]
    if isinstance(op, Replace):
        return [op.target] + ([op.node] if op.node else [])
    if isinstance(op, CreateSubtree):
        return [op.start] + ([op.end] if op.end else [])
    if isinstance(op, Adjoin):
        return [op.target]
    if isinstance(op, IfExists):
        return [op.name]
    raise TypeError(f"not a Tsurgeon operation: {op!r}")


def defined_names(op: Operation) -> tuple[str, ...]:
    """Names an operation's tree literals give to the nodes it creates."""
    if isinstance(op, Insert) and isinstance(op.subject, TreeLiteral):
        return op.subject.names
    if isinstance(op, Replace):
        return tuple(n for t in op.trees for n in t.names)
    if isinstance(op, (CreateSubtree, Adjoin)):
        return op.tree.names
    return ()


# -- parsing ----------------------------------------------------------------------------

@lru_cache(maxsize=1)
def _parser() -> Lark:
    # cache=True keeps the LALR tables in the temp directory, keyed by the grammar's hash
    # (as rulefile.py does): a few ms to start instead of ~150 ms.
    return Lark(GRAMMAR_PATH.read_text(encoding="utf-8"), parser="lalr", lexer="contextual",
                start="tsurgeon_root", cache=True)


_OPERATION_WORDS = ("an operation (delete, prune, excise, relabel, insert, move, moveprune, "
                    "replace, createSubtree, adjoin, adjoinH, adjoinF, coindex, if exists, [...])")
_TERMINAL_NAMES = {
    "TS_NAME": "a node name",
    "TS_NOT": "'not'",
    "_TS_EXISTS": "'exists'",
    "TS_QUOTED": "a new label",
    "TS_SLASHED": "a new label",
    "TS_LOCATION": "a location ($+ NAME, $- NAME, >N NAME, >-N NAME)",
    "TS_TREE_OPEN": "a tree such as (NP (DT the))",
    "TS_TREE_LEAF": "a tree label",
    "RPAR": "')'", "LSQB": "'['", "RSQB": "']'", "$END": "the end of the operation",
}


def _describe_expected(names) -> str:
    names = set(names)
    if "RSQB" in names:
        # LALR merges the states after a complete operation inside and outside `[...]`.
        names.add("$END")
    shown = set()
    for n in names:
        if n.startswith("_TS_") and n != "_TS_EXISTS":
            shown.add(_OPERATION_WORDS)
        elif n in _TERMINAL_NAMES:
            shown.add(_TERMINAL_NAMES[n])
    return " or ".join(sorted(shown))


class _Source:
    """Where an operation's text sits in its file, to turn offsets into file positions."""

    def __init__(self, text: str, source: str, origin: tuple[int, int]):
        self.text, self.source = text, source
        self.line0, self.col0 = origin
        # Padded so that line/column of the file index it: SourceError shows the right line.
        self.padded = "\n" * (self.line0 - 1) + " " * (self.col0 - 1) + text

    def where(self, offset: int) -> Where:
        offset = max(0, min(offset, len(self.text)))
        line = self.text.count("\n", 0, offset)
        col = offset - (self.text.rfind("\n", 0, offset) + 1) + 1
        if line == 0:
            col += self.col0 - 1
        return Where(self.source, self.line0 + line, col, self.padded)

    def error(self, message: str, offset: int, expected: str | None = None) -> OperationSyntaxError:
        return self.where(offset).error(message, expected or None, cls=OperationSyntaxError)


_WHITESPACE = re.compile(r"\s")
# Tree literals in operations are a few nodes; the limit keeps the recursive helpers safe.
_MAX_LITERAL_DEPTH = 200


def parse_operations(text: str, source: str = "<operation>",
                     origin: tuple[int, int] = (1, 1)) -> tuple[Operation, ...]:
    """The operations in `text`: one operation, `[op] [op] ...`, or `if [not] exists NAME ...`.

    `origin` is the (line, column) of `text` in `source`, so errors point into the file.
    Raises OperationSyntaxError (a SourceError) for anything malformed.
    """
    src = _Source(text, source, origin)
    if not text.strip():
        raise src.error("empty Tsurgeon operation", 0, expected=_OPERATION_WORDS)
    # The shared grammar ignores only spaces and tabs (newlines end rule-file lines); inside
    # an operation every whitespace character is a plain space (same length: offsets stay).
    flat = _WHITESPACE.sub(" ", text)
    try:
        tree = _parser().parse(flat)
    except UnexpectedCharacters as e:
        raise src.error(f"unexpected character {flat[e.pos_in_stream]!r}", e.pos_in_stream,
                        _describe_expected(e.allowed or ())) from None
    except UnexpectedEOF as e:
        raise src.error("the operation ends too early", len(text),
                        _describe_expected(e.expected)) from None
    except UnexpectedToken as e:
        tok = e.token
        if tok.type == "$END":
            raise src.error("the operation ends too early", len(text),
                            _describe_expected(e.expected)) from None
        raise src.error(f"unexpected {tok.value!r}", tok.start_pos,
                        _describe_expected(e.expected)) from None
    except UnexpectedInput as e:  # pragma: no cover - other lark input errors
        raise src.error(str(e).splitlines()[0], getattr(e, "pos_in_stream", 0) or 0) from None
    return _Builder(src).root(tree)


class _Builder:
    def __init__(self, src: _Source):
        self.src = src

    def where(self, tok: Token) -> Where:
        return self.src.where(tok.start_pos)

    def root(self, t: LarkTree) -> tuple[Operation, ...]:
        if t.data == "tsurgeon_root":
            return (self.operation(t.children[0]),)
        if t.data == "ts_groups":
            return tuple(op for group in t.children for op in self.root(group.children[0]))
        if t.data == "ts_if_exists":
            *head, body = t.children
            negated = any(isinstance(c, Token) and c.type == "TS_NOT" for c in head)
            name_tok = head[-1]
            where = self.where(head[0]) if negated else self.where(name_tok)
            return (IfExists(NodeName(str(name_tok), self.where(name_tok)), negated,
                             self.root(body), where),)
        raise AssertionError(f"unexpected rule {t.data}")

    def name(self, t: LarkTree) -> NodeName:
        tok = t.children[0]
        return NodeName(str(tok), self.where(tok))

    def first_where(self, t: LarkTree) -> Where:
        # The keyword is filtered out of the parse tree: point at the first thing after it,
        # then step back to the keyword at the start of the operation.
        offset = min((tok.start_pos for tok in t.scan_values(lambda v: isinstance(v, Token))),
                     default=0)
        text = self.src.text
        start = offset
        while start > 0 and text[start - 1] in " \t\r\n":
            start -= 1
        while start > 0 and not text[start - 1].isspace() and text[start - 1] not in "[]":
            start -= 1
        return self.src.where(start)

    def operation(self, t: LarkTree) -> Operation:
        kind, kids, where = t.data, t.children, self.first_where(t)
        if kind == "ts_delete":
            return Delete(tuple(self.name(k) for k in kids), where)
        if kind == "ts_prune":
            return Prune(tuple(self.name(k) for k in kids), where)
        if kind == "ts_coindex":
            return Coindex(tuple(self.name(k) for k in kids), where)
        if kind == "ts_excise":
            return Excise(self.name(kids[0]), self.name(kids[1]), where)
        if kind == "ts_relabel":
            return self.relabel(self.name(kids[0]), kids[1].children[0], where)
        if kind == "ts_replace_node":
            return Replace(self.name(kids[0]), node=self.name(kids[1]), where=where)
        if kind == "ts_replace_trees":
            return Replace(self.name(kids[0]), trees=tuple(self.tree(k, need_foot=False)
                                                             for k in kids[1:]), where=where)
        if kind in ("ts_move", "ts_moveprune"):
            return Move(self.name(kids[0]), self.location(kids[1]), kind == "ts_moveprune", where)
        if kind == "ts_insert_node":
            return Insert(self.name(kids[0]), self.location(kids[1]), where)
        if kind == "ts_insert_tree":
            return Insert(self.tree(kids[0], need_foot=False), self.location(kids[1]), where)
        if kind == "ts_create_subtree":
            tree = self.tree_root(kids[0], need_foot=False)
            if not tree.has_foot:
                if tree.root.children:
                    raise tree.where.error(
                        "createSubtree: this tree has no foot node; mark the leaf that gets the "
                        "gathered nodes with '@', e.g. (NP (NP@) (PP))", cls=OperationSyntaxError)
                # A bare label, `createSubtree FOO a b`: the label itself is the foot.
                tree = TreeLiteral(LiteralNode(tree.root.label, (), tree.root.name, True),
                                   tree.text, tree.where)
            end = self.name(kids[2]) if len(kids) > 2 else None
            return CreateSubtree(tree, self.name(kids[1]), end, where)
        if kind in ("ts_adjoin", "ts_adjoin_h", "ts_adjoin_f"):
            op_name = {"ts_adjoin": "adjoin", "ts_adjoin_h": "adjoinH", "ts_adjoin_f": "adjoinF"}[kind]
            return Adjoin(op_name, self.tree_root(kids[0], need_foot=True, op=op_name),
                          self.name(kids[1]), where)
        raise AssertionError(f"unexpected rule {kind}")

    def location(self, t: LarkTree) -> Location:
        rel_tok, target = t.children
        rel = str(rel_tok)
        if rel in ("$+", "$-"):
            return Location(rel, 0, False, self.name(target), f"{rel} {target.children[0]}")
        from_right = rel.startswith(">-")
        return Location(">", int(rel[2:] if from_right else rel[1:]), from_right,
                        self.name(target), f"{rel} {target.children[0]}")

    # -- relabel ----------------------------------------------------------------------

    def relabel(self, target: NodeName, tok: Token, where: Where) -> Relabel:
        image = str(tok)
        if tok.type == "TS_QUOTED":
            # Unlike Stanford, which keeps the bars in the label, `|a b|` means the label `a b`.
            return Relabel(target, label=_unescape(image[1:-1]), where=where)
        if tok.type == "TS_NAME":
            if image.startswith(('"', "'")):
                # Rule files quote doc strings with "..."; Tsurgeon quotes labels with |...|.
                # Taken literally, `relabel np "NP-TMP"` would make the label `"NP-TMP"`.
                raise self.src.error(f"a new label in quotes, {image}: Tsurgeon quotes a label "
                                     "with bars", tok.start_pos,
                                     f"a bare label ({image.strip(chr(34) + chr(39))}) or "
                                     f"|{image.strip(chr(34) + chr(39))}|")
            return Relabel(target, label=image, where=where)
        subst = _SUBST.fullmatch(image)
        if subst is None:
            plain = _SLASHED_LABEL.fullmatch(image)
            if plain is None:
                raise self.src.error(f"cannot read the new label {image!r}", tok.start_pos,
                                     "/label/ or /regex/replacement/")
            return Relabel(target, label=_remove_escape_slashes(plain.group(1)), where=where)
        regex_text, replacement = subst.group(1), subst.group(2)
        try:
            regex = re.compile(regex_text)
        except re.error as e:
            raise self.src.error(f"bad regular expression /{regex_text}/: {e.msg}",
                                 tok.start_pos + 1 + (e.pos or 0)) from None
        pieces = self.replacement_pieces(replacement, tok.start_pos + len(image) - 1 - len(replacement))
        for piece in pieces:
            if isinstance(piece, str):
                _check_java_replacement(piece, regex.groups, self.src,
                                        tok.start_pos + len(image) - 1 - len(replacement))
        return Relabel(target, regex=regex, replacement=replacement, pieces=pieces, where=where)

    def replacement_pieces(self, replacement: str, offset: int) -> tuple:
        pieces: list = []
        last = 0
        for m in _GENERAL_REPLACEMENT.finditer(replacement):
            if m.start() > last:
                pieces.append(replacement[last:m.start()])
            w = self.src.where(offset + m.start())
            if m.group("node"):
                pieces.append(NodeName(m.group("node"), w))
            else:
                pieces.append(VariableRef(m.group("var"), w))
            last = m.end()
        if last < len(replacement):
            pieces.append(replacement[last:])
        return tuple(pieces)

    # -- tree literals ------------------------------------------------------------------

    def tree_root(self, t: LarkTree, need_foot: bool, op: str = "") -> TreeLiteral:
        child = t.children[0]
        if isinstance(child, Token):  # a bare label: a one-node tree
            return self.finish_tree(LiteralNode(str(child)), child, str(child), need_foot, op)
        return self.tree(child, need_foot, op)

    def tree(self, t: LarkTree, need_foot: bool, op: str = "") -> TreeLiteral:
        raw = self.raw_tree(t)
        return self.finish_tree(raw, t.children[0], _written(raw), need_foot, op)

    def raw_tree(self, t: LarkTree) -> LiteralNode:
        """The literal as written: labels still hold `=name`, `@` and escapes."""
        # Iterative, children first, so a deeply nested literal cannot overflow the stack.
        built: dict[int, LiteralNode] = {}
        order: list[LarkTree] = []
        stack = [(t, 1)]
        while stack:
            node, depth = stack.pop()
            if depth > _MAX_LITERAL_DEPTH:
                raise self.src.error(f"this tree literal is nested more than {_MAX_LITERAL_DEPTH} "
                                     "levels deep", t.children[0].start_pos)
            order.append(node)
            for child in node.children[1:]:
                inner = child.children[0]
                if isinstance(inner, LarkTree):
                    stack.append((inner, depth + 1))
        for node in reversed(order):
            kids = []
            for child in node.children[1:]:
                inner = child.children[0]
                kids.append(built[id(inner)] if isinstance(inner, LarkTree)
                            else LiteralNode(str(inner)))
            built[id(node)] = LiteralNode(str(node.children[0])[1:], tuple(kids))
        return built[id(t)]

    def finish_tree(self, raw: LiteralNode, tok: Token, text: str, need_foot: bool,
                    op: str) -> TreeLiteral:
        where = self.where(tok)
        feet = [0]
        names: set[str] = set()

        def finish(node: LiteralNode) -> LiteralNode:
            label, is_foot = node.label, False
            if not node.children and _FOOT.match(label):
                label, is_foot = label[:-1], True
                feet[0] += 1
            name = None
            m = _NAMED_LABEL.match(label)
            if m:
                label, name = m.group(1), m.group(2)
                if name in names:
                    raise where.error(f"the name {name!r} is given twice in this tree",
                                      cls=OperationSyntaxError)
                names.add(name)
            return LiteralNode(_unescape(label), tuple(finish(k) for k in node.children),
                               name, is_foot)

        try:
            root = finish(raw)
        except RecursionError:
            raise where.error("this tree literal is nested too deeply",
                              cls=OperationSyntaxError) from None
        if feet[0] > 1:
            raise where.error(f"this tree has {feet[0]} foot nodes (leaves ending in '@'); "
                              "an auxiliary tree has exactly one", cls=OperationSyntaxError)
        if need_foot and feet[0] == 0:
            raise where.error(f"{op}: the auxiliary tree {text} has no foot node; mark one leaf "
                              "with '@', e.g. (VP (VB@) (NP it))", cls=OperationSyntaxError)
        return TreeLiteral(root, text, where)


# Stanford's RelabelNode: `/regex/replacement/` (substPattern) or `/label/` (regexPattern),
# where the regex part may hold `\/` and end in escaped backslashes.
_REGEX_PART = r"((?:(?:[^/]*[^/\\])|\\/)*(?:\\\\)*)"
_SUBST = re.compile("/" + _REGEX_PART + "/(.*)/", re.DOTALL)
_SLASHED_LABEL = re.compile("/" + _REGEX_PART + "/", re.DOTALL)
_GENERAL_REPLACEMENT = re.compile(r"=\{(?P<node>[a-zA-Z0-9_]+)\}|%\{(?P<var>[a-zA-Z0-9_]+)\}")
# AuxiliaryTree: a leaf ending in an unescaped `@` is the foot; `label=name` names a node
# (an `=` after an odd number of backslashes is escaped, not a name).
_FOOT = re.compile(r"^(?:.*[^\\])?(?:\\\\)*@$", re.DOTALL)
_NAMED_LABEL = re.compile(r"^((?:[^\\]*)|(?:(?:.*[^\\])?)(?:\\\\)*)=([^=]+)$", re.DOTALL)
_ESCAPE = re.compile(r"\\(.)", re.DOTALL)


def _unescape(label: str) -> str:
    return _ESCAPE.sub(r"\1", label)


def _remove_escape_slashes(text: str) -> str:
    """Stanford's RelabelNode.removeEscapeSlashes: `\\x` -> `x`, a last `\\` stays."""
    out: list[str] = []
    last_is_backslash = False
    for i, ch in enumerate(text):
        if ch == "\\":
            if last_is_backslash or i == len(text) - 1:
                out.append(ch)
                last_is_backslash = False
            else:
                last_is_backslash = True
        else:
            out.append(ch)
            last_is_backslash = False
    return "".join(out)


def _check_java_replacement(piece: str, groups: int, src: _Source, offset: int) -> None:
    """Reject what Java's Matcher.replaceAll would reject: `$x`, `$9` with fewer groups."""
    i = 0
    while i < len(piece):
        ch = piece[i]
        if ch == "\\":
            if i + 1 >= len(piece):
                # A backslash before `={node}` / `%{var}` escapes its first character.
                return
            i += 2
            continue
        if ch == "$":
            if i + 1 < len(piece) and piece[i + 1] == "{":
                raise src.error("named groups ${name} are not supported in a relabel "
                                "replacement; use $1, $2, ...", offset)
            if i + 1 >= len(piece) or not piece[i + 1].isdigit():
                raise src.error("'$' in a relabel replacement must be followed by a group "
                                "number; write \\$ for a dollar sign", offset)
            if int(piece[i + 1]) > groups:
                raise src.error(f"the replacement uses group ${piece[i + 1]} but the regex has "
                                f"{groups} group(s)", offset)
        i += 1


def java_replace_all(regex: re.Pattern, subject: str, replacement: str) -> str:
    """Java's `Matcher.replaceAll(replacement)`: `$n` groups, `\\x` literal x."""
    return regex.sub(lambda m: _expand_java(replacement, m), subject)


def _expand_java(replacement: str, m: re.Match) -> str:
    out: list[str] = []
    i, n = 0, len(replacement)
    groups = m.re.groups
    while i < n:
        ch = replacement[i]
        if ch == "\\" and i + 1 < n:
            out.append(replacement[i + 1])
            i += 2
        elif ch == "$" and i + 1 < n and replacement[i + 1].isdigit():
            # Java reads the longest group number that exists: `$12` is group 12 if there is
            # one, else group 1 followed by "2".
            number = int(replacement[i + 1])
            i += 2
            while i < n and replacement[i].isdigit() and number * 10 + int(replacement[i]) <= groups:
                number = number * 10 + int(replacement[i])
                i += 1
            if number > groups:
                raise IndexError(f"no group {number}")
            out.append(m.group(number) or "")
        else:
            out.append(ch)
            i += 1
    return "".join(out)


def quote_java_replacement(text: str) -> str:
    """Java's `Matcher.quoteReplacement`: `\\` and `$` become literal."""
    return text.replace("\\", "\\\\").replace("$", "\\$")
