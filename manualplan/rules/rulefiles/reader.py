"""Reading `.rules` files into the specs of `specs.py`: syntax, includes, stages, and every
check that does not need to run a pattern.

The grammar is `rulefile.lark`. A file is parsed in one go; if that fails, it is cut into
top-level chunks (an item starting in the first column plus its indented body) parsed one by
one, so one syntax error does not hide the errors after it. Patterns, operations and example
trees stay raw text (`Snippet`) with their position in the file; the engine hands them to the
matcher, the surgeon and the PTB reader with that origin.
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

from lark import Token
from lark import Tree as LarkTree
from lark.exceptions import UnexpectedEOF, UnexpectedInput, UnexpectedToken
from lark.lark import PostLex

from manualplan.errors import ManualplanError, SourceError, SourcePosition
from manualplan.io import read_text
from manualplan.rules.rulefiles.specs import (EmitField, EmitSpec, ExampleSpec, ExpectedRecord,
                                              RuleFiles, RuleSpec, StageSpec)
from manualplan.rules.syntax import GrammarParser, Snippet, describe_expected, syntax_error

RULES_SUFFIX = ".rules"
# Extra directories (os.pathsep-separated) that `include` may read from.
INCLUDE_PATH_VARIABLE = "MANUALPLAN_RULES_PATH"
# Syntax errors shown per file; past them one line says how many more.
MAX_ERRORS_PER_FILE = 10


# -- the parser -------------------------------------------------------------------------

class _Indenter(PostLex):
    """Turns line starts into _RF_INDENT/_RF_DEDENT, and joins continuation lines.

    After a keyword that takes raw text (`match`, `do`, `tree`, `gives`), a newline
    followed by deeper indentation than the keyword's line is dropped: the next line is
    more of the same value. Newlines inside `( )` of a record are dropped too.
    """

    always_accept = ("_RF_NL",)
    TEXT_KEYWORDS = frozenset({"_RF_MATCH", "_RF_DO", "_RF_TREE", "_RF_GIVES"})

    def process(self, stream: Iterator[Token]) -> Iterator[Token]:
        levels = [0]
        parens = 0
        text_level: int | None = None   # indentation of the line whose value continues
        last: Token | None = None
        for token in stream:
            last = token
            kind = token.type
            if kind == "RF_LPAR":
                parens += 1
            elif kind == "RF_RPAR":
                parens = max(0, parens - 1)
            elif kind in self.TEXT_KEYWORDS:
                text_level = levels[-1]
            if kind != "_RF_NL":
                yield token
                continue
            indent = len(token.rsplit("\n", 1)[1].expandtabs(8))
            if parens or (text_level is not None and indent > text_level):
                continue
            text_level = None
            yield token
            if indent > levels[-1]:
                levels.append(indent)
                yield Token.new_borrow_pos("_RF_INDENT", "", token)
                continue
            while indent < levels[-1]:
                levels.pop()
                yield Token.new_borrow_pos("_RF_DEDENT", "", token)
            if indent != levels[-1]:
                raise _BadDedent(token, indent, levels[-1])
        while len(levels) > 1:
            levels.pop()
            yield (Token.new_borrow_pos("_RF_DEDENT", "", last) if last is not None
                   else Token("_RF_DEDENT", ""))


class _BadDedent(Exception):
    """A line indented to a depth no enclosing block has."""

    def __init__(self, token: Token, indent: int, level: int):
        self.token, self.indent, self.level = token, indent, level


PARSER = GrammarParser(Path(__file__).with_name("rulefile.lark"), "rulefile",
                       postlex=_Indenter(), propagate_positions=True, maybe_placeholders=True)

_TERMINAL_WORDS = {
    "_RF_INCLUDE": "'include'", "_RF_STAGES": "'stages'", "_RF_STAGE": "'stage'",
    "_RF_RULE": "'rule'", "_RF_MATCH": "'match'", "_RF_DO": "'do'", "_RF_EMIT": "'emit'",
    "_RF_EMITS": "'emits'", "_RF_CLAIMS": "'claims'", "_RF_EXAMPLE": "'example:'",
    "_RF_TREE": "'tree'", "_RF_GIVES": "'gives'", "_RF_NOTHING": "'nothing'",
    "RF_NAME": "a name", "RF_STRING": 'a "quoted string"', "RF_TEXT": "text",
    "RF_OPT": "'?'", "RF_LPAR": "'('", "RF_RPAR": "')'", "COMMA": "','", "EQUAL": "'='",
    "COLON": "':'", "_RF_NL": "the end of the line", "_RF_INDENT": "an indented block",
    "_RF_DEDENT": "less indentation", "$END": "the end of the file",
}


def _expected(terminals: Iterable[str]) -> str:
    names = set(terminals)
    if len(names) > 1:
        names.discard("_RF_NL")  # always accepted by the lexer; only news when alone
    return describe_expected(names, _TERMINAL_WORDS)


def _token_words(token: Token) -> tuple[str, int]:
    """What a person would call this token, and the offset to point at."""
    kind = token.type
    if kind == "_RF_NL":
        return "end of line", token.start_pos
    if kind == "_RF_INDENT":
        return "indentation", token.end_pos
    if kind == "_RF_DEDENT":
        return "the end of an indented block", token.end_pos or token.start_pos or 0
    return repr(str(token)), token.start_pos


def _syntax_error(e: Exception, chunk: Snippet, last_item: bool) -> SourceError:
    """The error for a chunk that does not parse; `chunk` is padded to its place in the file
    (so Lark's positions are the file's)."""
    file = chunk.where
    if isinstance(e, _BadDedent):
        return chunk.error(f"this line is indented by {e.indent}, which matches no enclosing "
                           "block", e.token.end_pos,
                           f"indentation {e.level} (the block this line belongs to), or less")
    if isinstance(e, UnexpectedToken) and _is_unterminated_string(e.token):
        return chunk.error('unterminated string: a "quoted string" ends on the line it starts on',
                           e.token.start_pos, 'a closing " on this line; to go on, close it here '
                           'and start another "..." on the next line')
    if isinstance(e, UnexpectedToken) and e.token.type == "$END":
        what = "end of file" if last_item else "end of this item (the next line is not indented)"
        return SourcePosition(file.source, e.token.line or 1, e.token.column or 1,
                              file.text).error(f"unexpected {what}", _expected(e.expected or ()))
    if isinstance(e, UnexpectedEOF):
        lines = file.text.splitlines() or [""]
        return SourcePosition(file.source, len(lines), len(lines[-1]) + 1, file.text).error(
            "unexpected end of file", _expected(e.expected or ()))
    return syntax_error(e, chunk, chunk.text, expected=_expected,
                        ends_early="unexpected end of file", token=_token_words)


def _is_unterminated_string(token: Token) -> bool:
    value = str(token).rstrip("\r\n")
    return value.startswith('"') and _string_regex().match(value) is None


def _string_regex() -> re.Pattern:
    # The grammar's own RF_STRING, so the two cannot disagree on what a string is.
    return re.compile(PARSER.terminal_regex("RF_STRING"))


_TOP_LEVEL = re.compile(r"[^\s#]")


def _chunks(text: str) -> Iterator[tuple[int, str]]:
    """Top-level items: (0-based line number, text) for each item and its indented body."""
    # Split on "\n" only, as Lark counts lines (splitlines also breaks at \x0c, \u2028...).
    lines = text.split("\n")
    lines = [line + "\n" for line in lines[:-1]] + ([lines[-1]] if lines[-1] else [])
    start: int | None = None
    for number, line in enumerate(lines):
        if _TOP_LEVEL.match(line) or (start is None and line.strip()
                                      and not line.lstrip().startswith("#")):
            if start is not None:
                yield start, "".join(lines[start:number])
            start = number
    if start is not None:
        yield start, "".join(lines[start:])


@dataclass(frozen=True)
class _Item:
    """A parsed top-level item, and the padded chunk its tokens' offsets point into."""

    tree: LarkTree
    chunk: str


def parse_rule_text(text: str, source: str = "<string>") -> tuple[list[_Item], list[SourceError]]:
    """The parse tree of each top-level item of a rule file, and each item's syntax error."""
    chunks = list(_chunks(text))
    if len(chunks) > 1:
        # Most files are correct: one parse of everything; item by item only to find errors.
        first_line = chunks[0][0]
        whole = [(first_line, "".join(chunk for _, chunk in chunks))]
        items, errors = _parse_chunks(whole, text, source)
        if not errors:
            return items, errors
    return _parse_chunks(chunks, text, source)


def _parse_chunks(chunks: list[tuple[int, str]], text: str,
                  source: str) -> tuple[list[_Item], list[SourceError]]:
    items: list[_Item] = []
    errors: list[SourceError] = []
    for number, (first_line, chunk) in enumerate(chunks, 1):
        # Newlines in front keep Lark's line numbers and offsets' lines those of the file.
        padded = "\n" * first_line + chunk + "\n"
        try:
            tree = PARSER.parse(padded)
        except (UnexpectedInput, _BadDedent) as e:
            where = Snippet(padded, SourcePosition(source, 1, 1, text))
            errors.append(_syntax_error(e, where, number == len(chunks)))
            continue
        items.extend(_Item(item, padded) for item in tree.children)
    return items, errors


# -- from parse trees to specs ----------------------------------------------------------

def _unquote(token: Token) -> str:
    body = str(token)[1:-1]
    return re.sub(r"\\(.)", lambda m: {"n": "\n", "t": "\t"}.get(m.group(1), m.group(1)), body)


@dataclass
class _FileReader:
    """Turns the parsed items of one file into specs, collecting the problems it finds."""

    source: str
    text: str
    errors: list[SourceError] = field(default_factory=list)

    def where(self, node: LarkTree | Token) -> SourcePosition:
        """The position of a token or parsed item (it carries the file's text)."""
        if isinstance(node, Token):
            return SourcePosition(self.source, node.line, node.column, self.text)
        return SourcePosition(self.source, node.meta.line, node.meta.column, self.text)

    def problem(self, at: SourcePosition, message: str, expected: str | None = None) -> None:
        """Note a problem at `at` and go on reading."""
        self.errors.append(at.error(message, expected))

    def text_value(self, chunk: str, node: LarkTree, keyword: SourcePosition) -> Snippet:
        """The raw text of a `match`, `do`, `tree` or `gives` value, continuation lines and all."""
        tokens = [t for t in node.children if isinstance(t, Token) and t.type == "RF_TEXT"]
        if not tokens:
            return Snippet("", keyword)
        raw = chunk[tokens[0].start_pos:tokens[-1].end_pos]
        # Comment lines between continuation lines become blank, keeping every position.
        lines = raw.split("\n")
        lines[1:] = [(" " * len(ln) if ln.lstrip().startswith("#") else ln) for ln in lines[1:]]
        return Snippet("\n".join(lines).rstrip(), self.where(tokens[0]))

    def record(self, node: LarkTree) -> tuple[str, list[tuple[str, LarkTree]], SourcePosition]:
        """A `TYPE(args)`: its type, its arguments (rule name, tree) and where it is."""
        name = node.children[0]
        args = [(a.data, a) for a in node.children[1:] if isinstance(a, LarkTree)]
        return str(name), args, self.where(name)

    def emit_spec(self, node: LarkTree) -> EmitSpec:
        """An `emit TYPE(field=node, ...)`."""
        type_, args, where = self.record(node)
        fields: list[EmitField] = []
        for kind, arg in args:
            kids = arg.children
            field_where = self.where(kids[0])
            if kind == "rf_arg_node":
                fields.append(EmitField(str(kids[0]), str(kids[1]), None, kids[2] is not None,
                                        self.where(kids[1])))
            elif kind == "rf_arg_literal":
                fields.append(EmitField(str(kids[0]), None, _unquote(kids[1]), False,
                                        field_where))
            else:
                fields.append(EmitField(str(kids[0]), str(kids[0]), None, kids[1] is not None,
                                        field_where))
        return EmitSpec(type_, tuple(fields), where)

    def expected_record(self, node: LarkTree) -> ExpectedRecord:
        """An example's `emits TYPE(field="words", ...)`."""
        type_, args, where = self.record(node)
        fields: list[tuple[str, str | None]] = []
        for kind, arg in args:
            kids = arg.children
            if kind == "rf_arg_literal":
                fields.append((str(kids[0]), _unquote(kids[1])))
            elif kind == "rf_arg_node" and str(kids[1]) == "none" and kids[2] is None:
                fields.append((str(kids[0]), None))
            else:
                self.problem(self.where(kids[0]),
                             f"in an example, field {str(kids[0])!r} needs the words it should "
                             "hold", f'{kids[0]}="some words", or {kids[0]}=none for an '
                             "unbound node")
        return ExpectedRecord(type_, tuple(fields), where)

    def rule_spec(self, item: _Item, stage: str | None) -> RuleSpec | None:
        """A `rule NAME:` and its fields; None (with the problems noted) if it is unusable."""
        tree = item.tree
        name_token = tree.children[0]
        where = self.where(name_token)
        docs: list[str] = []
        matches: list[Snippet] = []
        dos: list[Snippet] = []
        saw_do = False
        saw_match = False
        emits: list[EmitSpec] = []
        claims: list[tuple[str, SourcePosition]] = []
        examples: list[ExampleSpec] = []
        for field_node in tree.children[1:]:
            kind, at = field_node.data, self.where(field_node)
            if kind == "rf_doc":
                docs.append(_unquote(field_node.children[0]))
            elif kind in ("rf_match", "rf_do"):
                value = self.text_value(item.chunk, field_node.children[0], at)
                if not value.text:
                    self.problem(at, f"'{kind[3:]}' needs a value",
                                 "a Tregex pattern" if kind == "rf_match" else
                                 "Tsurgeon operations")
                saw_do = saw_do or kind == "rf_do"
                if kind == "rf_match":
                    saw_match = True
                    if value.text:
                        matches.append(value)
                elif value.text:
                    dos.extend(self.split_operations(value))
            elif kind == "rf_emit":
                emits.append(self.emit_spec(field_node.children[0]))
            elif kind == "rf_claims":
                claims.extend((str(t), self.where(t)) for t in field_node.children)
            elif kind == "rf_example":
                example = self.example_spec(item.chunk, field_node)
                if example is not None:
                    examples.append(example)
        if stage is None:
            self.problem(where, f"rule {name_token!s} comes before any stage",
                         "a `stage NAME` line above the rule")
        for extra in matches[1:]:
            self.problem(extra.where, "a rule has one 'match'; this is a second one")
        if not saw_match:
            self.problem(where, f"rule {name_token!s} has no 'match'",
                         "a line `match PATTERN` in the rule")
        if saw_do and emits:
            self.problem(emits[0].where, "a rule either edits the tree ('do') or emits records "
                         "('emit'), not both")
        if not saw_do and not emits:
            self.problem(where, f"rule {name_token!s} neither edits the tree nor emits records",
                         "a line `do OPERATIONS` or `emit TYPE(field=node, ...)`")
        if claims and saw_do:
            self.problem(claims[0][1], "'claims' is for emit rules; a surgery rule claims nothing")
        for emit in emits:
            seen: set[str] = set()
            for f in emit.fields:
                if f.name in seen:
                    self.problem(f.where, f"field {f.name!r} appears twice in this emit")
                seen.add(f.name)
        for example in examples:
            if saw_do and example.emits is not None:
                self.problem(example.where, "this rule edits the tree: its examples say "
                             "`gives TREE`, not `emits`")
            if not saw_do and example.gives is not None and emits:
                self.problem(example.where, "this rule emits records: its examples say "
                             "`emits TYPE(...)`, not `gives`")
        if stage is None or not matches or (not dos and not emits) or (saw_do and not dos):
            return None
        return RuleSpec(str(name_token), stage, " ".join(docs), matches[0],
                        tuple(dos), tuple(emits), tuple(claims), tuple(examples), where)

    def split_operations(self, value: Snippet) -> list[Snippet]:
        """One snippet per operation: a line lined up with the first operation starts a new
        one; a line indented deeper continues the one above."""
        lines = value.text.split("\n")
        start = value.where
        column = start.column
        starts: list[tuple[int, int]] = [(0, column)]          # (line index, column)
        for k, line in enumerate(lines[1:], 1):
            if not line.strip():
                continue
            indent = len(line) - len(line.lstrip()) + 1
            if indent == column:
                starts.append((k, indent))
            elif indent < column:
                self.problem(SourcePosition(start.source, start.line + k, indent, self.text),
                             "this operation is indented less than the first operation of "
                             "the 'do'",
                             f"column {column} for a new operation, deeper to continue one")
                return []
        ops = []
        for n, (k, col) in enumerate(starts):
            end = starts[n + 1][0] if n + 1 < len(starts) else len(lines)
            chunk = lines[k:end]
            chunk[0] = chunk[0][col - 1:] if k else chunk[0]
            ops.append(Snippet("\n".join(chunk).rstrip(),
                               SourcePosition(start.source, start.line + k, col, self.text)))
        return ops

    def example_spec(self, chunk: str, node: LarkTree) -> ExampleSpec | None:
        """An `example:` and its lines; None (with the problems noted) if it is unusable."""
        at = self.where(node)
        trees: list[Snippet] = []
        gives: list[Snippet] = []
        emits: list[ExpectedRecord] | None = None
        for expect in node.children:
            kind, where = expect.data, self.where(expect)
            if kind in ("rf_tree", "rf_gives"):
                value = self.text_value(chunk, expect.children[0], where)
                if not value.text:
                    self.problem(where, f"'{kind[3:]}' needs a tree",
                                 "a tree in brackets: (ROOT (S ...))"
                                 + (" or `nothing`" if kind == "rf_gives" else ""))
                    continue
                (trees if kind == "rf_tree" else gives).append(value)
            elif kind == "rf_emits":
                emits = (emits or []) + [self.expected_record(expect.children[0])]
            elif kind == "rf_emits_nothing":
                emits = emits or []
        if len(trees) != 1:
            if trees:
                self.problem(trees[1].where, "an example has one input 'tree'; this is a "
                             "second one")
            else:
                self.problem(at, "this example has no input 'tree'", "a line `tree (ROOT ...)`")
            return None
        for extra in gives[1:]:
            self.problem(extra.where, "an example has one 'gives'; this is a second one")
        if not gives and emits is None:
            self.problem(at, "this example expects nothing",
                         "`gives TREE` (or `gives nothing`) for a surgery rule, "
                         "`emits TYPE(...)` (or `emits nothing`) for an emit rule")
            return None
        return ExampleSpec(trees[0], gives[0] if gives else None,
                           tuple(emits) if emits is not None else None, at)


# -- files, includes, stages ------------------------------------------------------------

@dataclass
class _Loader:
    """Reads files (following includes), then orders their rules into stages."""

    texts: dict[str, str] = field(default_factory=dict)
    errors: list[SourceError] = field(default_factory=list)
    rules: list[RuleSpec] = field(default_factory=list)
    stage_first: dict[str, SourcePosition] = field(default_factory=dict)
    declared_orders: list[tuple[tuple[str, ...], SourcePosition]] = field(default_factory=list)
    loaded: set[Path] = field(default_factory=set)
    roots: tuple[Path, ...] = ()        # where includes may lead (see `include_roots`)

    def load_file(self, path: Path, including: list[Path],
                  include_where: SourcePosition | None) -> None:
        """Read `path` (included from `include_where`, if it is) and the files it includes."""
        resolved = path.resolve()
        if include_where is not None:
            refusal = self.include_refusal(path, resolved)
            if refusal:
                self.errors.append(include_where.error(refusal))
                return
        if resolved in including:
            chain = " -> ".join(p.name for p in [*including[including.index(resolved):], resolved])
            self.errors.append(include_where.error(f"include cycle: {chain}"))
            return
        if resolved in self.loaded:
            return  # each file is loaded once, however many files include it
        self.loaded.add(resolved)
        source = str(path)
        try:
            text = read_text(path)
        except ManualplanError as e:
            if include_where is None:
                raise
            self.errors.append(include_where.error(f"cannot include {str(path)!r}: {e}"))
            return
        self.texts[source] = text
        items, syntax_errors = parse_rule_text(text, source)
        self.errors.extend(syntax_errors[:MAX_ERRORS_PER_FILE])
        if len(syntax_errors) > MAX_ERRORS_PER_FILE:
            # Likely not a rule file at all: don't echo every line of it.
            self.errors.append(SourcePosition(source, syntax_errors[MAX_ERRORS_PER_FILE].line,
                                              1).error(
                f"{len(syntax_errors) - MAX_ERRORS_PER_FILE} more syntax errors in this file, "
                "not shown; is it a rule file?"))
        if not items and not syntax_errors:
            self.errors.append(SourcePosition(source, 1, 1, text).error(
                "this rule file is empty (no stages, no rules)"))
        reader = _FileReader(source, text, self.errors)
        stage: str | None = None
        for item in items:
            tree = item.tree
            if tree.data == "rf_include":
                token = tree.children[0]
                self.load_file(path.parent / _unquote(token), [*including, resolved],
                               reader.where(token))
            elif tree.data == "rf_stage":
                token = tree.children[0]
                stage = str(token)
                self.stage_first.setdefault(stage, reader.where(token))
            elif tree.data == "rf_stages":
                names = tuple(str(t) for t in tree.children)
                where = reader.where(tree.children[0])
                dupes = sorted({n for n in names if names.count(n) > 1})
                if dupes:
                    reader.problem(where, f"stage {dupes[0]!r} is listed twice")
                self.declared_orders.append((names, where))
            elif tree.data == "rf_rule":
                spec = reader.rule_spec(item, stage)
                if spec is not None:
                    self.rules.append(spec)

    def include_refusal(self, path: Path, resolved: Path) -> str | None:
        """Why `include` may not read `path`, or None: a rule set from someone else must not
        read the user's other files (and echo them as syntax errors)."""
        if resolved.suffix != RULES_SUFFIX:
            return (f"cannot include {str(path)!r}: only {RULES_SUFFIX} files can be included")
        if resolved.exists() and not resolved.is_file():    # a FIFO would block the read
            return f"cannot include {str(path)!r}: not a regular file"
        if not any(resolved.is_relative_to(root) for root in self.roots):
            return (f"cannot include {str(path)!r}: it is outside the rule directory "
                    f"{', '.join(map(str, self.roots))}; to allow it, add its directory to "
                    f"{INCLUDE_PATH_VARIABLE}")
        return None

    def check_names(self) -> None:
        """A rule name is used once in the whole rule set."""
        first: dict[str, RuleSpec] = {}
        for rule in self.rules:
            if rule.name in first:
                self.errors.append(rule.where.error(
                    f"duplicate rule name {rule.name!r} (first defined at "
                    f"{first[rule.name].where})", "a rule name not used elsewhere in the rule set"))
            else:
                first[rule.name] = rule

    def stage_order(self) -> list[str]:
        """The stages in run order: the declared order, else the order they first appear."""
        used = list(self.stage_first)           # order of first appearance
        if not self.declared_orders:
            return used
        order, where = self.declared_orders[0]
        for other, other_where in self.declared_orders[1:]:
            if other != order:
                self.errors.append(other_where.error(
                    f"this stage order disagrees with the one at {where}",
                    "stages " + ", ".join(order)))
        for name in used:
            if name not in order:
                self.errors.append(self.stage_first[name].error(
                    f"stage {name!r} is not in the declared stage order ({where})",
                    "one of: " + ", ".join(order)))
        return [n for n in order if n in self.stage_first] + [n for n in used if n not in order]

    def stages(self) -> tuple[StageSpec, ...]:
        """The stages with their rules; a stage is all surgery or all emit, surgery first."""
        result: list[StageSpec] = []
        for name in self.stage_order():
            rules = tuple(r for r in self.rules if r.stage == name)
            if not rules:
                continue
            kinds = {r.kind for r in rules}
            if len(kinds) > 1:
                surgery = next(r for r in rules if r.kind == "surgery")
                emit = next(r for r in rules if r.kind == "emit")
                later = max(surgery, emit, key=lambda r: self.rules.index(r))
                self.errors.append(later.where.error(
                    f"stage {name!r} mixes surgery rules ({surgery.id}) and emit rules "
                    f"({emit.id}); a stage does one or the other", "a separate stage for this rule"))
            result.append(StageSpec(name, rules[0].kind, rules, self.stage_first[name]))
        seen_emit: StageSpec | None = None
        for stage in result:
            if stage.kind == "emit":
                seen_emit = seen_emit or stage
            elif seen_emit is not None:
                self.errors.append(stage.where.error(
                    f"surgery stage {stage.name!r} runs after emit stage {seen_emit.name!r}; "
                    "emit stages see the final tree, so all surgery stages come first",
                    f"stage {stage.name!r} before {seen_emit.name!r} in the stage order"))
        return tuple(result)


def include_roots(paths: Iterable[str | Path]) -> tuple[Path, ...]:
    """The directories includes may read from: each rule directory given (the directory of
    each rule file given), and those listed in $MANUALPLAN_RULES_PATH."""
    given = [Path(p) if Path(p).is_dir() else Path(p).parent for p in paths]
    extra = [Path(p) for p in os.environ.get(INCLUDE_PATH_VARIABLE, "").split(os.pathsep) if p]
    return tuple(dict.fromkeys(p.resolve() for p in [*given, *extra]))


def rule_file_paths(paths: str | Path | Iterable[str | Path]) -> list[Path]:
    """The files to load: a directory gives its *.rules files sorted by name."""
    if isinstance(paths, (str, Path)):
        paths = [paths]
    files: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            found = sorted(p.glob(f"*{RULES_SUFFIX}"))
            if not found:
                raise ManualplanError(f"{p}: no {RULES_SUFFIX} files in this directory")
            files.extend(found)
        else:
            files.append(p)
    if not files:
        raise ManualplanError("no rule files given")
    return files


def read_rule_files(paths: str | Path | Iterable[str | Path]) -> tuple[RuleFiles, list[SourceError]]:
    """Every rule file's specs, and every problem found without compiling patterns."""
    if isinstance(paths, (str, Path)):
        paths = [paths]
    paths = list(paths)
    loader = _Loader(roots=include_roots(paths))
    for path in rule_file_paths(paths):
        loader.load_file(path, [], None)
    loader.check_names()
    stages = loader.stages()
    return RuleFiles(loader.texts, stages), loader.errors
