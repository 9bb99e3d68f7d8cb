"""The Tregex pattern parser: pattern text -> the AST of `ast.py`.

The grammar is `tregex.lark` plus the relation tokens that `relations.py` makes from its
table. This module turns Lark's parse tree into the AST and checks what the grammar cannot:
names declared twice or used before they are declared, names under negation, bad regular
expressions, impossible child indices. Every problem is a `PatternSyntaxError` pointing into
the pattern's own file when the caller says where the pattern starts.
"""

from __future__ import annotations

import re
from pathlib import Path

from lark import Token
from lark import Tree as LarkTree
from lark.exceptions import UnexpectedInput, UnexpectedToken

from manualplan.errors import SourceError
from manualplan.rules.syntax import GrammarParser, Snippet, describe_expected, syntax_error
from manualplan.rules.tregex import relations
from manualplan.rules.tregex.regexes import RegexError, compile_regex, error_offset
from manualplan.rules.tregex.ast import (And, ChainLabel, ChildSequence, Condition, Description,
                                         Label, NodePattern, Not, Optional, Or, PatternAST,
                                         RelatedTo, Relation, VariableGroup)


class PatternSyntaxError(SourceError):
    """A malformed Tregex pattern."""


PARSER = GrammarParser(Path(__file__).with_name("tregex.lark"), "pattern",
                       extra=relations.grammar_terminals)

_TERMINAL_WORDS = {
    **relations.expected_words(),
    "TX_ROOT_OR": "'|'", "TX_BANG": "'!'", "TX_AT": "'@'", "TX_IDENT": "a label or name",
    "TX_REGEX": "a /regex/", "TX_BLANK": "'__'", "TX_ROOT_NODE": "'_ROOT_'",
    "TX_NUMBER": "a number", "LPAR": "'('", "RPAR": "')'", "LSQB": "'['", "RSQB": "']'",
    "LBRACE": "'{'", "RBRACE": "'}'", "SEMICOLON": "';'", "AMPERSAND": "'&'", "QMARK": "'?'",
    "TILDE": "'~'", "EQUAL": "'='", "HASH": "'#'", "PERCENT": "'%'",
    "$END": "the end of the pattern",
}
_NODE_START = {"TX_IDENT", "TX_REGEX", "TX_BLANK", "TX_ROOT_NODE", "TX_AT", "TX_BANG", "TILDE",
               "EQUAL", "LPAR"}
_A_NODE = "a node description (NP, NP|NNS, /^VB/, __, @NP, !NP, =name, ~name or '(')"


def _expected(terminals) -> str:
    names = set(terminals)
    words = _TERMINAL_WORDS
    if {"TX_IDENT", "TX_REGEX"} <= names:
        # Where a node may start, name that once rather than each token it may start with.
        names -= _NODE_START
        names.add("NODE")
        words = {**words, "NODE": _A_NODE}
    return describe_expected(names, words)


_REGEX_TOKEN = re.compile(r"/(?:\\/|[^\n\r/])*/")


def _open_brackets(prefix: str, closer: str) -> int:
    """How many `(` (or `[`) are still open in `prefix`, not counting those in /regexes/."""
    plain = _REGEX_TOKEN.sub("", prefix)
    opener = "(" if closer == ")" else "["
    return plain.count(opener) - plain.count(closer)


def parse_pattern(text: str | Snippet, source: str = "<pattern>",
                  origin: tuple[int, int] = (1, 1)) -> PatternAST:
    """The AST of the Tregex pattern `text`; a PatternSyntaxError says where and why not.

    `text` starts at `origin` (line, column) of `source`, or is a Snippet that says where.
    """
    snippet = Snippet.of(text, source, origin)
    text = snippet.text
    if not text.strip():
        raise snippet.error("empty pattern", 0, "a node description such as NP or /^VB/",
                            PatternSyntaxError)
    # A pattern split over lines of a rule file reads as one line: newlines are spaces here
    # (same length, so offsets stay true).
    flat = text.replace("\r", " ").replace("\n", " ")
    try:
        tree = PARSER.parse(flat)
    except UnexpectedInput as e:
        if isinstance(e, UnexpectedToken) and e.token.value in (")", "]") \
                and _open_brackets(flat[:e.token.start_pos], e.token.value) <= 0:
            opener = "(" if e.token.value == ")" else "["
            raise snippet.error(f"unbalanced {e.token.value!r}: no {opener!r} is open here",
                                e.token.start_pos, _expected(e.expected),
                                PatternSyntaxError) from None
        raise syntax_error(e, snippet, flat, expected=_expected,
                           ends_early="the pattern ends too early",
                           cls=PatternSyntaxError) from None
    try:
        return _Builder(snippet).build(tree)
    except RecursionError:
        raise snippet.error("the pattern is nested too deeply", 0,
                            cls=PatternSyntaxError) from None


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
    """Lark's parse tree of a pattern -> its AST, checking names as Tregex's parser does."""

    def __init__(self, snippet: Snippet):
        self.snippet = snippet
        self.known: set[str] = set()
        self.under_negation = False

    def error(self, message: str, offset: int, expected: str | None = None) -> SourceError:
        return self.snippet.error(message, offset, expected, PatternSyntaxError)

    def build(self, tree: LarkTree) -> PatternAST:
        if tree.data != "pattern":
            raise TypeError(f"expected a lark 'pattern' tree, got {tree.data!r}")
        alts = []
        for child in tree.children:
            if isinstance(child, Token):
                continue  # the '|' between root alternatives
            alts.append(self.sub_node(child))
        return PatternAST(tuple(alts), self.snippet.text)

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
                        raise self.error("a variable group #n%var needs a /regex/ label",
                                             num.start_pos - 1)
                    if int(num) > compile_regex(label.regex).groups:
                        raise self.error(
                            f"{label.text} has no group {int(num)}", num.start_pos)
                elif c.data == "tx_name":
                    name_tok = c.children[0]
            name = self.declare(name_tok) if name_tok is not None else None
            return Description(label, negated, cat, name, False, None, tuple(groups))
        if d.data == "tx_link":
            linked, name_c = d.children
            if str(linked) not in self.known:
                raise self.error(f"~{linked} links to a name that is not declared before it",
                                     linked.start_pos)
            name = self.declare(name_c.children[0]) if name_c is not None else None
            return Description(None, negated, cat, name, False, str(linked))
        assert d.data == "tx_backref", d.data
        tok = d.children[0]
        if str(tok) not in self.known:
            raise self.error(f"={tok} refers to a name that is not declared before it",
                                 tok.start_pos, expected="a name declared earlier, as in NP=x")
        return Description(None, negated, cat, str(tok), True)

    def declare(self, tok: Token) -> str:
        name = str(tok)
        if self.under_negation:
            raise self.error(f"cannot name a node (={name}) under negation '!'", tok.start_pos)
        if name in self.known:
            raise self.error(f"the name {name} is declared twice", tok.start_pos)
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
                compile_regex(body)
            except RegexError as e:
                raise self.error(f"invalid regular expression {text}: {e.msg}",
                                     tok.start_pos + 1 + error_offset(body, e)) from None
            return Label("regex", text, regex=body)
        alts = _split_alternatives(text)
        if any(a == "" for a in alts):
            raise self.error(f"empty alternative in {text!r}", tok.start_pos,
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
            m = relations.NUMBERED_OPERATOR.fullmatch(op)
            base, index = m.group(1), int(m.group(2))
            if index == 0:
                raise self.error(f"{op}: child and leaf numbers start at 1 (or -1 from the end)",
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
        return ChildSequence(kids, op)

    def node(self, t: LarkTree) -> NodePattern:
        return self.sub_node(t)
