"""Tregex patterns as data: the typed AST and the parser that builds it.

The grammar is the `pattern` section of `grammar.lark` (LALR, contextual lexer). This
module turns its parse tree into frozen dataclasses and checks what the grammar cannot:
names declared twice or used before they are declared, names under negation, bad regular
expressions, impossible child indices. Every problem is a `SourceError` pointing into the
pattern's own file when the caller says where the pattern starts (`origin`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Union

from lark import Lark, Token
from lark import Tree as LarkTree
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from manualplan.errors import SourceError

GRAMMAR_PATH = Path(__file__).with_name("grammar.lark")


class PatternSyntaxError(SourceError):
    """A malformed Tregex pattern."""


# -- the AST ----------------------------------------------------------------------------

@dataclass(frozen=True)
class Label:
    """What a node's label must be. kind: 'any' (`__`), 'root' (`_ROOT_`), 'exact'
    (one of `alternatives`, from `NP` or `NP|NNS`) or 'regex' (`/re/`, re.search)."""

    kind: str
    text: str
    alternatives: tuple[str, ...] = ()
    regex: str | None = None


@dataclass(frozen=True)
class VariableGroup:
    """`#n%var`: regex group n of the label is captured as variable `var`."""

    group: int
    variable: str


@dataclass(frozen=True)
class Description:
    """One node description. `label` is None for a bare back-reference (`=name`) or a
    link (`~name`); `basic_category` is `@` (compare the label without its function tags)."""

    label: Label | None
    negated: bool = False
    basic_category: bool = False
    name: str | None = None          # `=name` binds (or, alone, refers back to) a node
    backreference: bool = False      # the description is only `=name`
    link: str | None = None          # `~name`: same label as the node named `name`
    variables: tuple[VariableGroup, ...] = ()


@dataclass(frozen=True)
class Relation:
    """A relation operator: `op` as written (`<`, `$++`, `<+`, ...), `index` for `<2`,
    `>-1`, `<<<3`; `chain` for the label test of `<+(C)`, `>+(C)`, `.+(C)`, `,+(C)`."""

    op: str
    index: int | None = None
    chain: "ChainLabel | None" = None


@dataclass(frozen=True)
class ChainLabel:
    label: Label
    negated: bool = False
    basic_category: bool = False


@dataclass(frozen=True)
class NodePattern:
    description: Description
    condition: "Condition | None" = None


@dataclass(frozen=True)
class RelatedTo:
    relation: Relation
    target: NodePattern


@dataclass(frozen=True)
class ChildSequence:
    """`<... { A ; B ; C }`: the children are exactly A, B, C in order."""

    children: tuple[NodePattern, ...]


@dataclass(frozen=True)
class And:
    parts: tuple["Condition", ...]


@dataclass(frozen=True)
class Or:
    parts: tuple["Condition", ...]


@dataclass(frozen=True)
class Not:
    part: "Condition"


@dataclass(frozen=True)
class Optional:
    part: "Condition"


Condition = Union[RelatedTo, ChildSequence, And, Or, Not, Optional]


@dataclass(frozen=True)
class PatternAST:
    """A whole pattern: a disjunction of node patterns tried at every node (`A | B`)."""

    alternatives: tuple[NodePattern, ...]
    text: str = ""


# -- parsing ----------------------------------------------------------------------------

@lru_cache(maxsize=1)
def _parser() -> Lark:
    # cache=True: lark keeps the analysed LALR tables in the temp dir, keyed by the grammar
    # text, so a CLI run starts ~3x faster; it falls back silently if it cannot write.
    return Lark(GRAMMAR_PATH.read_text(encoding="utf-8"), parser="lalr", lexer="contextual",
                start="pattern", cache=True)


_TERMINAL_NAMES = {
    "TX_REL": "a relation (<, >, <<, >>, $, $+, ., .., <#, ==, ...)",
    "TX_REL_NUM": "a numbered relation (<2, >-1, <<<1, ...)",
    "TX_REL_CHAIN": "a chain relation (<+(C), >+(C), .+(C), ,+(C))",
    "TX_MULTI_REL": "'<...'",
    "TX_CHILD_OR": "'|'",
    "TX_ROOT_OR": "'|'",
    "TX_BANG": "'!'",
    "TX_AT": "'@'",
    "TX_IDENT": "a label or name",
    "TX_REGEX": "a /regex/",
    "TX_BLANK": "'__'",
    "TX_ROOT_NODE": "'_ROOT_'",
    "TX_NUMBER": "a number",
    "LPAR": "'('", "RPAR": "')'", "LSQB": "'['", "RSQB": "']'", "LBRACE": "'{'",
    "RBRACE": "'}'", "SEMICOLON": "';'", "AMPERSAND": "'&'", "QMARK": "'?'",
    "TILDE": "'~'", "EQUAL": "'='", "HASH": "'#'", "PERCENT": "'%'", "$END": "the end of the pattern",
    # Other sections name some shared literals first; lark then reuses their terminals.
    "RF_LPAR": "'('", "RF_RPAR": "')'", "RF_OPT": "'?'",
}


_NODE_START = {"TX_IDENT", "TX_REGEX", "TX_BLANK", "TX_ROOT_NODE", "TX_AT", "TX_BANG", "TILDE",
               "EQUAL", "LPAR", "RF_LPAR"}


def _describe_expected(names) -> str:
    names = set(names)
    if {"TX_IDENT", "TX_REGEX"} <= names:
        names -= _NODE_START
        names.add("a node description (NP, NP|NNS, /^VB/, __, @NP, !NP, =name, ~name or '(')")
    shown = sorted({_TERMINAL_NAMES.get(n, n) for n in names
                    if n in _TERMINAL_NAMES or not n.lstrip("_").startswith(("RF_", "TS_"))})
    if not shown:
        return ""
    if len(shown) > 8:
        shown = shown[:8] + ["..."]
    return " or ".join(shown) if len(shown) <= 2 else ", ".join(shown)


class _Source:
    """Where a pattern's text sits in its file, to turn offsets into file positions."""

    def __init__(self, text: str, source: str, origin: tuple[int, int]):
        self.text, self.source = text, source
        self.line0, self.col0 = origin
        # The excerpt text is padded so its line/column equal the file's.
        self.padded = "\n" * (self.line0 - 1) + " " * (self.col0 - 1) + text

    def error(self, message: str, offset: int, expected: str | None = None) -> PatternSyntaxError:
        offset = max(0, min(offset, len(self.text)))
        line = self.text.count("\n", 0, offset)
        col = offset - (self.text.rfind("\n", 0, offset) + 1) + 1
        if line == 0:
            col += self.col0 - 1
        return PatternSyntaxError(message, source=self.source, text=self.padded,
                                  line=self.line0 + line, column=col, expected=expected or None)


_REGEX_TOKEN = re.compile(r"/(?:\\/|[^\n\r/])*/")


def _open_brackets(prefix: str, closer: str) -> int:
    """How many `(` (or `[`) are still open in `prefix`, not counting those in /regexes/."""
    plain = _REGEX_TOKEN.sub("", prefix)
    opener = "(" if closer == ")" else "["
    return plain.count(opener) - plain.count(closer)


def parse_lark(text: str, src: _Source) -> LarkTree:
    if not text.strip():
        raise src.error("empty pattern", 0, expected="a node description such as NP or /^VB/")
    # Newlines would end the rule-file lines the shared grammar is built around; inside a
    # pattern they are plain spaces (same length, so offsets stay true).
    flat = text.replace("\r", " ").replace("\n", " ")
    try:
        return _parser().parse(flat)
    except UnexpectedCharacters as e:
        raise src.error(f"unexpected character {flat[e.pos_in_stream]!r}", e.pos_in_stream,
                        _describe_expected(e.allowed or ())) from None
    except UnexpectedEOF as e:
        raise src.error("the pattern ends too early", len(text), _describe_expected(e.expected)) from None
    except UnexpectedToken as e:
        tok = e.token
        if tok.type == "$END":
            raise src.error("the pattern ends too early", len(text),
                            _describe_expected(e.expected)) from None
        if tok.value in (")", "]") and _open_brackets(flat[:tok.start_pos], tok.value) <= 0:
            opener = "(" if tok.value == ")" else "["
            raise src.error(f"unbalanced {tok.value!r}: no {opener!r} is open here", tok.start_pos,
                            _describe_expected(e.expected)) from None
        raise src.error(f"unexpected {tok.value!r}", tok.start_pos,
                        _describe_expected(e.expected)) from None
    except UnexpectedInput as e:  # pragma: no cover - other lark input errors
        raise src.error(str(e).splitlines()[0], getattr(e, "pos_in_stream", 0) or 0) from None


def parse_pattern(text: str, source: str = "<pattern>", origin: tuple[int, int] = (1, 1)) -> PatternAST:
    """The AST of the Tregex pattern `text`; a PatternSyntaxError says where and why not."""
    src = _Source(text, source, origin)
    tree = parse_lark(text, src)
    try:
        return _Builder(src).build(tree)
    except RecursionError:
        raise src.error("the pattern is nested too deeply", 0) from None


def pattern_from_lark(tree: LarkTree, text: str = "", source: str = "<pattern>",
                      origin: tuple[int, int] = (1, 1)) -> PatternAST:
    """The AST of a lark subtree whose rule is `pattern` (for grammars embedding patterns).
    `text` is the text the tree's token offsets refer to (for error positions)."""
    return _Builder(_Source(text, source, origin)).build(tree)


# Java's POSIX classes, which Tregex patterns written for Stanford's tools use.
_JAVA_CLASSES = {
    "Lower": "a-z", "Upper": "A-Z", "Alpha": "a-zA-Z", "Digit": "0-9", "Alnum": "a-zA-Z0-9",
    "Punct": r"!-/:-@\[-`{-~", "Space": r" \t\n\x0b\f\r", "XDigit": "0-9a-fA-F",
    "L": r"^\W\d_", "IsAlphabetic": r"^\W\d_", "IsLetter": r"^\W\d_",
}
_JAVA_CLASS = re.compile(r"\\([pP])\{(\w+)\}")


def java_regex_to_python(body: str) -> str:
    """Translate the bits of Java regex syntax Python's `re` lacks (\\p{Upper} and kin)."""
    def replace(m: re.Match) -> str:
        chars = _JAVA_CLASSES.get(m.group(2))
        if chars is None:
            return m.group(0)  # left for re.compile to reject with its message
        negate = m.group(1) == "P"
        if chars.startswith("^"):  # already a negated set
            return f"[{chars[1:]}]" if negate else f"[{chars}]"
        return f"[^{chars}]" if negate else f"[{chars}]"
    return _JAVA_CLASS.sub(replace, body) if "\\p" in body or "\\P" in body else body


# -- lark tree -> AST -------------------------------------------------------------------

def _split_alternatives(ident: str) -> tuple[str, ...]:
    return tuple(ident.split("|"))


class _Builder:
    def __init__(self, src: _Source):
        self.src = src
        self.known: set[str] = set()
        self.under_negation = False

    def build(self, tree: LarkTree) -> PatternAST:
        if tree.data != "pattern":
            raise TypeError(f"expected a lark 'pattern' tree, got {tree.data!r}")
        alts = []
        for child in tree.children:
            if isinstance(child, Token):
                continue  # the '|' between root alternatives
            alts.append(self.sub_node(child))
        return PatternAST(tuple(alts), self.src.text)

    # Node patterns
    def sub_node(self, t: LarkTree) -> NodePattern:
        if t.data == "tx_paren_sub_node":
            inner = self.sub_node(t.children[0])
            if len(t.children) > 1 and t.children[1] is not None:
                extra = self.children(t.children[1])
                cond = extra if inner.condition is None else And((inner.condition, extra))
                return NodePattern(inner.description, cond)
            return inner
        assert t.data == "tx_plain_sub_node", t.data
        desc = self.mod_desc(t.children[0])
        cond = None
        if len(t.children) > 1 and t.children[1] is not None:
            cond = self.children(t.children[1])
        return NodePattern(desc, cond)

    def mod_desc(self, t: LarkTree) -> Description:
        bang, at, d = t.children
        negated, cat = bang is not None, at is not None
        if d.data == "tx_described":
            label_tree = d.children[0]
            label = self.label(label_tree)
            groups = []
            name_tok = None
            for c in d.children[1:]:
                if c is None:
                    continue
                if c.data == "tx_var_group":
                    num, var = c.children
                    groups.append(VariableGroup(int(num), str(var)))
                    if label.kind != "regex":
                        raise self.src.error("a variable group #n%var needs a /regex/ label",
                                             num.start_pos - 1)
                    if int(num) > re.compile(label.regex).groups:
                        raise self.src.error(
                            f"{label.text} has no group {int(num)}", num.start_pos)
                elif c.data == "tx_name":
                    name_tok = c.children[0]
            name = self.declare(name_tok) if name_tok is not None else None
            return Description(label, negated, cat, name, False, None, tuple(groups))
        if d.data == "tx_link":
            linked, name_c = d.children
            if str(linked) not in self.known:
                raise self.src.error(f"~{linked} links to a name that is not declared before it",
                                     linked.start_pos)
            name = self.declare(name_c.children[0]) if name_c is not None else None
            return Description(None, negated, cat, name, False, str(linked))
        assert d.data == "tx_backref", d.data
        tok = d.children[0]
        if str(tok) not in self.known:
            raise self.src.error(f"={tok} refers to a name that is not declared before it",
                                 tok.start_pos, expected="a name declared earlier, as in NP=x")
        return Description(None, negated, cat, str(tok), True)

    def declare(self, tok: Token) -> str:
        name = str(tok)
        if self.under_negation:
            raise self.src.error(f"cannot name a node (={name}) under negation '!'", tok.start_pos)
        if name in self.known:
            raise self.src.error(f"the name {name} is declared twice", tok.start_pos)
        self.known.add(name)
        return name

    def label(self, t: LarkTree) -> Label:
        tok = t.children[0]
        text = str(tok)
        if tok.type == "TX_BLANK":
            return Label("any", text)
        if tok.type == "TX_ROOT_NODE":
            return Label("root", text)
        if tok.type == "TX_REGEX":
            body = java_regex_to_python(text[1:-1])
            try:
                re.compile(body)
            except re.error as e:
                raise self.src.error(f"invalid regular expression {text}: {e.msg}",
                                     tok.start_pos + 1 + (e.pos or 0)) from None
            return Label("regex", text, regex=body)
        alts = _split_alternatives(text)
        if any(a == "" for a in alts):
            raise self.src.error(f"empty alternative in {text!r}", tok.start_pos,
                                 expected="a label on each side of '|'")
        return Label("exact", text, alternatives=alts)

    # Conditions
    def children(self, t: LarkTree) -> "Condition":
        # Names declared in one disjunct are not known in the next; all are known after.
        before = set(self.known)
        after = set(self.known)
        parts = []
        for c in t.children:
            if isinstance(c, Token):
                self.known = set(before)
                continue
            parts.append(self.conj(c))
            after |= self.known
        self.known = after
        return parts[0] if len(parts) == 1 else Or(tuple(parts))

    def conj(self, t: LarkTree) -> "Condition":
        parts = [self.mod_child(c) for c in t.children if not isinstance(c, Token)]
        return parts[0] if len(parts) == 1 else And(tuple(parts))

    def mod_child(self, t: LarkTree) -> "Condition":
        if t.data == "tx_not":
            was = self.under_negation
            self.under_negation = True
            try:
                return Not(self.mod_child(t.children[1]))
            finally:
                self.under_negation = was
        if t.data == "tx_optional":
            return Optional(self.mod_child(t.children[0]))
        if t.data == "tx_children":
            return self.children(t)
        return self.relation(t)

    def relation(self, t: LarkTree) -> "Condition":
        op_tok = t.children[0]
        op = str(op_tok)
        if t.data == "tx_rel":
            return RelatedTo(Relation(op), self.node(t.children[1]))
        if t.data == "tx_rel_num":
            m = re.fullmatch(r"(<<<|<|>)(-?[0-9]+)", op)
            base, index = m.group(1), int(m.group(2))
            if index == 0:
                raise self.src.error(f"{op}: child and leaf numbers start at 1 (or -1 from the end)",
                                     op_tok.start_pos, expected="a number other than 0")
            return RelatedTo(Relation(base, index), self.node(t.children[1]))
        if t.data == "tx_rel_chain":
            arg = t.children[1]
            if len(arg.children) == 3:  # `(!@C)` or `[!@C]`
                bang, at, label_tree = arg.children
            else:  # the bare `!? /regex/` form
                bang, regex_tok = arg.children
                at, label_tree = None, LarkTree("tx_label", [regex_tok])
            chain = ChainLabel(self.label(label_tree), bang is not None, at is not None)
            return RelatedTo(Relation(op, chain=chain), self.node(t.children[2]))
        assert t.data == "tx_rel_multi", t.data
        kids = tuple(self.node(c) for c in t.children[1:] if c is not None)
        return ChildSequence(kids)

    def node(self, t: LarkTree) -> NodePattern:
        return self.sub_node(t)


def iter_descriptions(node: NodePattern):
    """Every description in a node pattern, in pattern order."""
    yield node.description
    stack = [node.condition] if node.condition is not None else []
    while stack:
        c = stack.pop(0)
        if isinstance(c, RelatedTo):
            yield from iter_descriptions(c.target)
        elif isinstance(c, ChildSequence):
            for k in c.children:
                yield from iter_descriptions(k)
        elif isinstance(c, (And, Or)):
            stack[0:0] = list(c.parts)
        elif isinstance(c, (Not, Optional)):
            stack.insert(0, c.part)
