"""The Tsurgeon operation parser: operation text -> the values of `ast.py`.

The grammar is `tsurgeon.lark` (Stanford's `TsurgeonParser.jjt`, for an LALR parser with a
contextual lexer). This module turns Lark's parse tree into operations and checks what the
grammar cannot: a relabel regex that does not compile, an auxiliary tree without a foot where
one is needed, a name given twice in one tree literal. Names are checked against a pattern
later, by `surgeon.compile_surgery`.
"""

from __future__ import annotations

import re
from pathlib import Path

from lark import Token
from lark import Tree as LarkTree
from lark.exceptions import UnexpectedInput

from manualplan.errors import SourceError, SourcePosition
from manualplan.rules.syntax import GrammarParser, Snippet, describe_expected, syntax_error
from manualplan.rules.tsurgeon.ast import (Adjoin, Coindex, CreateSubtree, Delete, Excise,
                                           IfExists, Insert, LiteralNode, Location, Move,
                                           NodeName, Operation, Prune, Relabel, Replace,
                                           TreeLiteral, VariableRef, written)
from manualplan.rules.tregex.regexes import RegexError, compile_regex, error_offset
from manualplan.rules.tsurgeon.replacement import replacement_problem


class OperationSyntaxError(SourceError):
    """A malformed Tsurgeon operation."""


PARSER = GrammarParser(Path(__file__).with_name("tsurgeon.lark"), "tsurgeon_root")

_OPERATION_WORDS = ("an operation (delete, prune, excise, relabel, insert, move, moveprune, "
                    "replace, createSubtree, adjoin, adjoinH, adjoinF, coindex, if exists, [...])")
_TERMINAL_WORDS = {
    "OPERATION": _OPERATION_WORDS,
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


def _expected(terminals) -> str:
    names = set(terminals)
    if "RSQB" in names:
        # LALR merges the states after a complete operation inside and outside `[...]`.
        names.add("$END")
    # The keywords that start an operation are named once, as "an operation (...)".
    names = {"OPERATION" if n.startswith("_TS_") and n != "_TS_EXISTS" else n for n in names}
    return describe_expected(names, _TERMINAL_WORDS)


_WHITESPACE = re.compile(r"\s")
# Tree literals in operations are a few nodes; the limit keeps the recursive helpers safe.
_MAX_LITERAL_DEPTH = 200


def parse_operations(text: str | Snippet, source: str = "<operation>",
                     origin: tuple[int, int] = (1, 1)) -> tuple[Operation, ...]:
    """The operations in `text`: one operation, `[op] [op] ...`, or `if [not] exists NAME ...`.

    `text` starts at `origin` (line, column) of `source`, or is a Snippet that says where,
    so that errors point into the file. Raises OperationSyntaxError (a SourceError) for
    anything malformed.

    >>> parse_operations("relabel np NP-OBJ")
    (Relabel(target=NodeName(name='np'), label='NP-OBJ', regex=None, replacement='', pieces=()),)
    >>> [type(op).__name__ for op in parse_operations("[prune pp] [excise vp vp]")]
    ['Prune', 'Excise']
    >>> parse_operations("prune", source="verbs.rules", origin=(4, 9))
    Traceback (most recent call last):
      ...
    manualplan.rules.tsurgeon.parser.OperationSyntaxError: verbs.rules:4:14: error: the operation ends too early
        expected a node name
                prune
                     ^
    """
    snippet = Snippet.of(text, source, origin)
    text = snippet.text
    if not text.strip():
        raise snippet.error("empty Tsurgeon operation", 0, _OPERATION_WORDS, OperationSyntaxError)
    # Every whitespace character is a plain space (same length: offsets stay), so that an
    # operation split over lines of a rule file reads as one line.
    flat = _WHITESPACE.sub(" ", text)
    try:
        tree = PARSER.parse(flat)
    except UnexpectedInput as e:
        raise syntax_error(e, snippet, flat, expected=_expected,
                           ends_early="the operation ends too early",
                           cls=OperationSyntaxError) from None
    return _Builder(snippet).root(tree)


class _Builder:
    """Lark's parse tree of operations -> the operations, with their positions."""

    def __init__(self, snippet: Snippet):
        self.snippet = snippet

    def where(self, tok: Token) -> SourcePosition:
        return self.snippet.position(tok.start_pos)

    def error(self, message: str, offset: int, expected: str | None = None) -> SourceError:
        return self.snippet.error(message, offset, expected, OperationSyntaxError)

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

    def first_where(self, t: LarkTree) -> SourcePosition:
        # The keyword is filtered out of the parse tree: point at the first thing after it,
        # then step back to the keyword at the start of the operation.
        offset = min((tok.start_pos for tok in t.scan_values(lambda v: isinstance(v, Token))),
                     default=0)
        text = self.snippet.text
        start = offset
        while start > 0 and text[start - 1] in " \t\r\n":
            start -= 1
        while start > 0 and not text[start - 1].isspace() and text[start - 1] not in "[]":
            start -= 1
        return self.snippet.position(start)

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

    def relabel(self, target: NodeName, tok: Token, where: SourcePosition) -> Relabel:
        image = str(tok)
        if tok.type == "TS_QUOTED":
            # Unlike Stanford, which keeps the bars in the label, `|a b|` means the label `a b`.
            return Relabel(target, label=_unescape(image[1:-1]), where=where)
        if tok.type == "TS_NAME":
            if image.startswith(('"', "'")):
                # Rule files quote doc strings with "..."; Tsurgeon quotes labels with |...|.
                # Taken literally, `relabel np "NP-TMP"` would make the label `"NP-TMP"`.
                raise self.error(f"a new label in quotes, {image}: Tsurgeon quotes a label "
                                     "with bars", tok.start_pos,
                                     f"a bare label ({image.strip(chr(34) + chr(39))}) or "
                                     f"|{image.strip(chr(34) + chr(39))}|")
            return Relabel(target, label=image, where=where)
        subst = _SUBST.fullmatch(image)
        if subst is None:
            plain = _SLASHED_LABEL.fullmatch(image)
            if plain is None:
                raise self.error(f"cannot read the new label {image!r}", tok.start_pos,
                                     "/label/ or /regex/replacement/")
            return Relabel(target, label=_remove_escape_slashes(plain.group(1)), where=where)
        regex_text, replacement = subst.group(1), subst.group(2)
        try:
            regex = compile_regex(regex_text)
        except RegexError as e:
            raise self.error(f"bad regular expression /{regex_text}/: {e.msg}",
                                 tok.start_pos + 1 + error_offset(regex_text, e)) from None
        offset = tok.start_pos + len(image) - 1 - len(replacement)
        pieces = self.replacement_pieces(replacement, offset)
        for piece in pieces:
            problem = replacement_problem(piece, regex.groups) if isinstance(piece, str) else None
            if problem:
                raise self.error(problem, offset)
        return Relabel(target, regex=regex, replacement=replacement, pieces=pieces, where=where)

    def replacement_pieces(self, replacement: str, offset: int) -> tuple:
        pieces: list = []
        last = 0
        for m in _GENERAL_REPLACEMENT.finditer(replacement):
            if m.start() > last:
                pieces.append(replacement[last:m.start()])
            w = self.snippet.position(offset + m.start())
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
        return self.finish_tree(raw, t.children[0], written(raw), need_foot, op)

    def raw_tree(self, t: LarkTree) -> LiteralNode:
        """The literal as written: labels still hold `=name`, `@` and escapes."""
        # Iterative, children first, so a deeply nested literal cannot overflow the stack.
        built: dict[int, LiteralNode] = {}
        order: list[LarkTree] = []
        stack = [(t, 1)]
        while stack:
            node, depth = stack.pop()
            if depth > _MAX_LITERAL_DEPTH:
                raise self.error(f"this tree literal is nested more than {_MAX_LITERAL_DEPTH} "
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


