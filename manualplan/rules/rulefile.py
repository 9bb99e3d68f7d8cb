"""Reading `.rules` files into rule specs: syntax, includes, stages, and every check that
does not need to run a pattern.

The grammar is the "Rule files" section of grammar.lark. A file is parsed in one go;
if that fails, it is cut into top-level chunks (an item starting in the first column plus
its indented body) parsed one by one, so one syntax error does not hide the errors after
it. Patterns, operations
and example trees stay raw text (`TextValue`) with their position in the file; the
engine hands them to the matcher, the surgeon and the PTB reader with that origin.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

from lark import Lark, Token
from lark import Tree as LarkTree
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken
from lark.lark import PostLex

from manualplan.errors import ManualplanError, SourceError
from manualplan.io import read_text

RULES_SUFFIX = ".rules"


# -- specs: what a rule file says, before anything is compiled --------------------------

@dataclass(frozen=True)
class Where:
    """A 1-based position in a rule file."""

    source: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.source}:{self.line}:{self.column}"


@dataclass(frozen=True)
class TextValue:
    """A pattern, operation list or tree as written, and where its first character is.

    Continuation lines keep their indentation, so a position inside `text` maps back to
    the file: line `where.line + k`, and on the first line, column `where.column + c`.
    """

    text: str
    where: Where


@dataclass(frozen=True)
class EmitField:
    """`name=node`, `name=node?`, `name="literal"` or the shorthand `node` / `node?`.

    `where` is the node name's position (the field name's, for a literal).
    """

    name: str
    node: str | None
    literal: str | None
    optional: bool
    where: Where


@dataclass(frozen=True)
class EmitSpec:
    type: str
    fields: tuple[EmitField, ...]
    where: Where


@dataclass(frozen=True)
class ExpectedRecord:
    """A record an example expects: its type and the words of the fields it lists."""

    type: str
    fields: tuple[tuple[str, str | None], ...]
    where: Where


@dataclass(frozen=True)
class ExampleSpec:
    tree: TextValue
    gives: TextValue | None          # the tree after surgery; text "nothing" = pruned away
    emits: tuple[ExpectedRecord, ...] | None   # None: the example says nothing about records
    where: Where

    @property
    def gives_nothing(self) -> bool:
        return self.gives is not None and self.gives.text.strip() == "nothing"


@dataclass(frozen=True)
class RuleSpec:
    name: str
    stage: str
    doc: str
    match: TextValue
    operations: tuple[TextValue, ...]   # one per operation, run in order at each match
    emits: tuple[EmitSpec, ...]
    claims: tuple[tuple[str, Where], ...]
    examples: tuple[ExampleSpec, ...]
    where: Where

    @functools.cached_property
    def id(self) -> str:
        """`file.rules:rule`, how traces and records name the rule (built once: it is read
        for every record and firing)."""
        return f"{Path(self.where.source).name}:{self.name}"

    @property
    def kind(self) -> str:
        return "surgery" if self.operations else "emit"


@dataclass(frozen=True)
class StageSpec:
    name: str
    kind: str                       # "surgery" or "emit"
    rules: tuple[RuleSpec, ...]
    where: Where                    # its first `stage` line


@dataclass(frozen=True)
class RuleFiles:
    """Every loaded file's text (for error excerpts), the stages in run order, the rules."""

    texts: dict[str, str]
    stages: tuple[StageSpec, ...]

    @property
    def rules(self) -> tuple[RuleSpec, ...]:
        return tuple(r for s in self.stages for r in s.rules)


class RuleFileErrors(SourceError):
    """Several problems at once; `errors` holds each, and the message lists them all."""

    def __init__(self, errors: list[SourceError]):
        first = errors[0]
        self.errors = list(errors)
        super().__init__(first.message, source=first.source, text=first.text, line=first.line,
                         column=first.column, expected=first.expected)
        self.args = ("\n".join(str(e) for e in self.errors),)

    def __str__(self) -> str:
        return self.args[0]


def raise_all(errors: list[SourceError]) -> None:
    if len(errors) == 1:
        raise errors[0]
    if errors:
        raise RuleFileErrors(errors)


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
    def __init__(self, token: Token, indent: int, level: int):
        self.token, self.indent, self.level = token, indent, level


@functools.cache
def _parser() -> Lark:
    grammar = (Path(__file__).with_name("grammar.lark")).read_text(encoding="utf-8")
    # cache=True keeps the LALR tables in the temp directory, keyed by the grammar's hash:
    # ~15 ms instead of ~100+ ms to start.
    return Lark(grammar, start="rulefile", parser="lalr", lexer="contextual",
                postlex=_Indenter(), propagate_positions=True, maybe_placeholders=True,
                cache=True)


_EXPECTED_NAMES = {
    "_RF_INCLUDE": "'include'", "_RF_STAGES": "'stages'", "_RF_STAGE": "'stage'",
    "_RF_RULE": "'rule'", "_RF_MATCH": "'match'", "_RF_DO": "'do'", "_RF_EMIT": "'emit'",
    "_RF_EMITS": "'emits'", "_RF_CLAIMS": "'claims'", "_RF_EXAMPLE": "'example:'",
    "_RF_TREE": "'tree'", "_RF_GIVES": "'gives'", "_RF_NOTHING": "'nothing'",
    "RF_NAME": "a name", "RF_STRING": 'a "quoted string"', "RF_TEXT": "text",
    "RF_OPT": "'?'", "RF_LPAR": "'('", "RF_RPAR": "')'", "COMMA": "','", "EQUAL": "'='",
    "COLON": "':'", "_RF_NL": "the end of the line", "_RF_INDENT": "an indented block",
    "_RF_DEDENT": "less indentation", "$END": "the end of the file",
}


def _describe_expected(expected: Iterable[str]) -> str:
    expected = set(expected)
    if len(expected) > 1:
        expected.discard("_RF_NL")  # always accepted by the lexer; only news when alone
    names = sorted({_EXPECTED_NAMES.get(e, e) for e in expected})
    if not names:
        return ""
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " or " + names[-1]


def _describe_token(token: Token, last_item: bool) -> tuple[str, int, int]:
    """What a person would call this token, and where it starts (line, column)."""
    kind = token.type
    if kind == "_RF_NL":
        return "end of line", token.line, token.column
    if kind == "_RF_INDENT":
        return "indentation", token.end_line, token.end_column
    if kind == "_RF_DEDENT":
        line = token.end_line or token.line or 1
        column = token.end_column or token.column or 1
        return "the end of an indented block", line, column
    if kind == "$END":
        what = "end of file" if last_item else "end of this item (the next line is not indented)"
        return what, token.line or 1, token.column or 1
    return repr(str(token)), token.line, token.column


def _syntax_error(e: Exception, text: str, source: str, last_item: bool) -> SourceError:
    if isinstance(e, _BadDedent):
        t = e.token
        return SourceError(
            f"this line is indented by {e.indent}, which matches no enclosing block",
            source=source, text=text, line=t.end_line, column=t.end_column,
            expected=f"indentation {e.level} (the block this line belongs to), or less")
    if isinstance(e, UnexpectedCharacters):
        char = text[e.pos_in_stream] if 0 <= e.pos_in_stream < len(text) else ""
        return SourceError(f"unexpected character {char!r}", source=source, text=text,
                           line=e.line, column=e.column,
                           expected=_describe_expected(e.allowed or ()) or None)
    if isinstance(e, UnexpectedToken) and _is_unterminated_string(e.token):
        return SourceError(
            'unterminated string: a "quoted string" ends on the line it starts on',
            source=source, text=text, line=e.token.line or 1, column=e.token.column or 1,
            expected='a closing " on this line; to go on, close it here and start another '
                     '"..." on the next line')
    if isinstance(e, UnexpectedToken):
        what, line, column = _describe_token(e.token, last_item)
        expected = _describe_expected(e.expected or ())
        return SourceError(f"unexpected {what}", source=source, text=text, line=line or 1,
                           column=column or 1, expected=expected or None)
    if isinstance(e, UnexpectedEOF):
        lines = text.splitlines() or [""]
        return SourceError("unexpected end of file", source=source, text=text,
                           line=len(lines), column=len(lines[-1]) + 1,
                           expected=_describe_expected(e.expected or ()) or None)
    return SourceError(f"cannot parse: {e}", source=source, text=text)


def _is_unterminated_string(token) -> bool:
    value = str(token).rstrip("\r\n")
    return value.startswith('"') and RF_STRING.match(value) is None


RF_STRING = re.compile(r'"(?:[^"\\\r\n]|\\.)*"')   # as the grammar's RF_STRING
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
class _Positioned:
    """A parsed item with the padded text its tokens' offsets point into."""

    tree: LarkTree
    text: str


def parse_rule_text(text: str, source: str = "<string>") -> tuple[list[_Positioned], list[SourceError]]:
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
                  source: str) -> tuple[list[_Positioned], list[SourceError]]:
    items: list[_Positioned] = []
    errors: list[SourceError] = []
    parser = _parser()
    for number, (first_line, chunk) in enumerate(chunks, 1):
        # Newlines in front keep Lark's line numbers those of the file.
        padded = "\n" * first_line + chunk + "\n"
        try:
            tree = parser.parse(padded)
        except (UnexpectedInput, _BadDedent) as e:
            errors.append(_syntax_error(e, text, source, number == len(chunks)))
            continue
        items.extend(_Positioned(item, padded) for item in tree.children)
    return items, errors


# -- from parse trees to specs ----------------------------------------------------------

def _unquote(token: Token) -> str:
    body = str(token)[1:-1]
    return re.sub(r"\\(.)", lambda m: {"n": "\n", "t": "\t"}.get(m.group(1), m.group(1)), body)


def _where(source: str, node: LarkTree | Token) -> Where:
    if isinstance(node, Token):
        return Where(source, node.line, node.column)
    return Where(source, node.meta.line, node.meta.column)


def _text_value(source: str, text: str, node: LarkTree, keyword_where: Where) -> TextValue:
    tokens = [t for t in node.children if isinstance(t, Token) and t.type == "RF_TEXT"]
    if not tokens:
        return TextValue("", keyword_where)
    raw = text[tokens[0].start_pos:tokens[-1].end_pos]
    # Comment lines between continuation lines become blank, keeping every position.
    lines = raw.split("\n")
    lines[1:] = [(" " * len(ln) if ln.lstrip().startswith("#") else ln) for ln in lines[1:]]
    return TextValue("\n".join(lines).rstrip(), _where(source, tokens[0]))


def _record(source: str, node: LarkTree) -> tuple[str, list[tuple[str, LarkTree]], Where]:
    name = node.children[0]
    args = [(a.data, a) for a in node.children[1:] if isinstance(a, LarkTree)]
    return str(name), args, _where(source, name)


def _emit_spec(source: str, node: LarkTree) -> EmitSpec:
    type_, args, where = _record(source, node)
    fields: list[EmitField] = []
    for kind, arg in args:
        kids = arg.children
        field_where = _where(source, kids[0])
        if kind == "rf_arg_node":
            fields.append(EmitField(str(kids[0]), str(kids[1]), None, kids[2] is not None,
                                    _where(source, kids[1])))
        elif kind == "rf_arg_literal":
            fields.append(EmitField(str(kids[0]), None, _unquote(kids[1]), False, field_where))
        else:
            fields.append(EmitField(str(kids[0]), str(kids[0]), None, kids[1] is not None,
                                    field_where))
    return EmitSpec(type_, tuple(fields), where)


def _expected_record(source: str, node: LarkTree,
                     errors: list[SourceError], text: str) -> ExpectedRecord:
    type_, args, where = _record(source, node)
    fields: list[tuple[str, str | None]] = []
    for kind, arg in args:
        kids = arg.children
        if kind == "rf_arg_literal":
            fields.append((str(kids[0]), _unquote(kids[1])))
        elif kind == "rf_arg_node" and str(kids[1]) == "none" and kids[2] is None:
            fields.append((str(kids[0]), None))
        else:
            errors.append(SourceError(
                f"in an example, field {str(kids[0])!r} needs the words it should hold",
                source=source, text=text, line=kids[0].line, column=kids[0].column,
                expected=f'{kids[0]}="some words", or {kids[0]}=none for an unbound node'))
    return ExpectedRecord(type_, tuple(fields), where)


def _rule_spec(source: str, item: _Positioned, stage: str | None, file_text: str,
               errors: list[SourceError]) -> RuleSpec | None:
    tree = item.tree
    name_token = tree.children[0]
    where = _where(source, name_token)

    def error(message: str, at: Where, expected: str | None = None) -> None:
        errors.append(SourceError(message, source=source, text=file_text, line=at.line,
                                  column=at.column, expected=expected))

    docs: list[str] = []
    matches: list[TextValue] = []
    dos: list[TextValue] = []
    saw_do = False
    saw_match = False
    emits: list[EmitSpec] = []
    claims: list[tuple[str, Where]] = []
    examples: list[ExampleSpec] = []
    for field_node in tree.children[1:]:
        kind, at = field_node.data, _where(source, field_node)
        if kind == "rf_doc":
            docs.append(_unquote(field_node.children[0]))
        elif kind in ("rf_match", "rf_do"):
            value = _text_value(source, item.text, field_node.children[0], at)
            if not value.text:
                error(f"'{kind[3:]}' needs a value", at,
                      "a Tregex pattern" if kind == "rf_match" else "Tsurgeon operations")
            saw_do = saw_do or kind == "rf_do"
            if kind == "rf_match":
                saw_match = True
                if value.text:
                    matches.append(value)
            elif value.text:
                dos.extend(split_operations(value, file_text, errors))
        elif kind == "rf_emit":
            emits.append(_emit_spec(source, field_node.children[0]))
        elif kind == "rf_claims":
            claims.extend((str(t), _where(source, t)) for t in field_node.children)
        elif kind == "rf_example":
            example = _example_spec(source, item.text, field_node, file_text, errors)
            if example is not None:
                examples.append(example)
    if stage is None:
        error(f"rule {name_token!s} comes before any stage", where,
              "a `stage NAME` line above the rule")
    for extra in matches[1:]:
        error("a rule has one 'match'; this is a second one", extra.where)
    if not saw_match:
        error(f"rule {name_token!s} has no 'match'", where, "a line `match PATTERN` in the rule")
    if saw_do and emits:
        error("a rule either edits the tree ('do') or emits records ('emit'), not both",
              emits[0].where)
    if not saw_do and not emits:
        error(f"rule {name_token!s} neither edits the tree nor emits records", where,
              "a line `do OPERATIONS` or `emit TYPE(field=node, ...)`")
    if claims and saw_do:
        error("'claims' is for emit rules; a surgery rule claims nothing", claims[0][1])
    for emit in emits:
        seen: set[str] = set()
        for f in emit.fields:
            if f.name in seen:
                error(f"field {f.name!r} appears twice in this emit", f.where)
            seen.add(f.name)
    is_surgery = saw_do
    for example in examples:
        if is_surgery and example.emits is not None:
            error("this rule edits the tree: its examples say `gives TREE`, not `emits`",
                  example.where)
        if not is_surgery and example.gives is not None and emits:
            error("this rule emits records: its examples say `emits TYPE(...)`, not `gives`",
                  example.where)
    if stage is None or not matches or (not dos and not emits) or (saw_do and not dos):
        return None
    return RuleSpec(str(name_token), stage, " ".join(docs), matches[0],
                    tuple(dos), tuple(emits), tuple(claims), tuple(examples), where)


def split_operations(value: TextValue, file_text: str,
                     errors: list[SourceError]) -> list[TextValue]:
    """One TextValue per operation: a line lined up with the first operation starts a new
    one; a line indented deeper continues the one above."""
    lines = value.text.split("\n")
    column = value.where.column
    starts: list[tuple[int, int]] = [(0, column)]          # (line index, column)
    for k, line in enumerate(lines[1:], 1):
        if not line.strip():
            continue
        indent = len(line) - len(line.lstrip()) + 1
        if indent == column:
            starts.append((k, indent))
        elif indent < column:
            w = value.where
            errors.append(SourceError(
                "this operation is indented less than the first operation of the 'do'",
                source=w.source, text=file_text, line=w.line + k, column=indent,
                expected=f"column {column} for a new operation, deeper to continue one"))
            return []
    ops = []
    for n, (k, col) in enumerate(starts):
        end = starts[n + 1][0] if n + 1 < len(starts) else len(lines)
        chunk = lines[k:end]
        chunk[0] = chunk[0][col - 1:] if k else chunk[0]
        ops.append(TextValue("\n".join(chunk).rstrip(),
                             Where(value.where.source, value.where.line + k, col)))
    return ops


def _example_spec(source: str, text: str, node: LarkTree, file_text: str,
                  errors: list[SourceError]) -> ExampleSpec | None:
    at = _where(source, node)
    trees: list[TextValue] = []
    gives: list[TextValue] = []
    emits: list[ExpectedRecord] | None = None
    for expect in node.children:
        kind, where = expect.data, _where(source, expect)
        if kind in ("rf_tree", "rf_gives"):
            value = _text_value(source, text, expect.children[0], where)
            if not value.text:
                errors.append(SourceError(f"'{kind[3:]}' needs a tree", source=source,
                                          text=file_text, line=where.line, column=where.column,
                                          expected="a tree in brackets: (ROOT (S ...))"
                                          + (" or `nothing`" if kind == "rf_gives" else "")))
                continue
            (trees if kind == "rf_tree" else gives).append(value)
        elif kind == "rf_emits":
            emits = (emits or []) + [_expected_record(source, expect.children[0], errors, file_text)]
        elif kind == "rf_emits_nothing":
            emits = emits or []

    def error(message: str, where: Where, expected: str | None = None) -> None:
        errors.append(SourceError(message, source=source, text=file_text, line=where.line,
                                  column=where.column, expected=expected))

    if len(trees) != 1:
        if trees:
            error("an example has one input 'tree'; this is a second one", trees[1].where)
        else:
            error("this example has no input 'tree'", at, "a line `tree (ROOT ...)`")
        return None
    for extra in gives[1:]:
        error("an example has one 'gives'; this is a second one", extra.where)
    if not gives and emits is None:
        error("this example expects nothing", at,
              "`gives TREE` (or `gives nothing`) for a surgery rule, "
              "`emits TYPE(...)` (or `emits nothing`) for an emit rule")
        return None
    return ExampleSpec(trees[0], gives[0] if gives else None,
                       tuple(emits) if emits is not None else None, at)


# -- files, includes, stages ------------------------------------------------------------

@dataclass
class _Loader:
    texts: dict[str, str]
    errors: list[SourceError]
    rules: list[RuleSpec]
    stage_first: dict[str, Where]
    declared_orders: list[tuple[tuple[str, ...], Where]]
    loaded: set[Path]

    def load_file(self, path: Path, including: list[Path], include_where: tuple[str, int, int] | None) -> None:
        resolved = path.resolve()
        if resolved in including:
            chain = " -> ".join(p.name for p in [*including[including.index(resolved):], resolved])
            src, line, col = include_where  # type: ignore[misc]
            self.errors.append(SourceError(f"include cycle: {chain}", source=src,
                                           text=self.texts.get(src, ""), line=line, column=col))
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
            src, line, col = include_where
            self.errors.append(SourceError(f"cannot include {str(path)!r}: {e}", source=src,
                                           text=self.texts.get(src, ""), line=line, column=col))
            return
        self.texts[source] = text
        items, syntax_errors = parse_rule_text(text, source)
        self.errors.extend(syntax_errors)
        if not items and not syntax_errors:
            self.errors.append(SourceError("this rule file is empty (no stages, no rules)",
                                           source=source, text=text))
        stage: str | None = None
        for item in items:
            tree = item.tree
            if tree.data == "rf_include":
                token = tree.children[0]
                target = path.parent / _unquote(token)
                self.load_file(target, [*including, resolved], (source, token.line, token.column))
            elif tree.data == "rf_stage":
                token = tree.children[0]
                stage = str(token)
                self.stage_first.setdefault(stage, _where(source, token))
            elif tree.data == "rf_stages":
                names = tuple(str(t) for t in tree.children)
                where = _where(source, tree.children[0])
                dupes = sorted({n for n in names if names.count(n) > 1})
                if dupes:
                    self.errors.append(SourceError(
                        f"stage {dupes[0]!r} is listed twice", source=source, text=text,
                        line=where.line, column=where.column))
                self.declared_orders.append((names, where))
            elif tree.data == "rf_rule":
                spec = _rule_spec(source, item, stage, text, self.errors)
                if spec is not None:
                    self.rules.append(spec)

    def error(self, message: str, where: Where, expected: str | None = None) -> None:
        self.errors.append(SourceError(message, source=where.source,
                                       text=self.texts.get(where.source, ""), line=where.line,
                                       column=where.column, expected=expected))

    def check_names(self) -> None:
        first: dict[str, RuleSpec] = {}
        for rule in self.rules:
            if rule.name in first:
                self.error(f"duplicate rule name {rule.name!r} "
                           f"(first defined at {first[rule.name].where})", rule.where,
                           "a rule name not used elsewhere in the rule set")
            else:
                first[rule.name] = rule

    def stage_order(self) -> list[str]:
        used = list(self.stage_first)           # order of first appearance
        if not self.declared_orders:
            return used
        order, where = self.declared_orders[0]
        for other, other_where in self.declared_orders[1:]:
            if other != order:
                self.error(f"this stage order disagrees with the one at {where}", other_where,
                           "stages " + ", ".join(order))
        for name in used:
            if name not in order:
                self.error(f"stage {name!r} is not in the declared stage order ({where})",
                           self.stage_first[name], "one of: " + ", ".join(order))
        return [n for n in order if n in self.stage_first] + [n for n in used if n not in order]

    def stages(self) -> tuple[StageSpec, ...]:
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
                self.error(f"stage {name!r} mixes surgery rules ({surgery.id}) and emit rules "
                           f"({emit.id}); a stage does one or the other", later.where,
                           "a separate stage for this rule")
            result.append(StageSpec(name, rules[0].kind, rules, self.stage_first[name]))
        seen_emit: StageSpec | None = None
        for stage in result:
            if stage.kind == "emit":
                seen_emit = seen_emit or stage
            elif seen_emit is not None:
                self.error(f"surgery stage {stage.name!r} runs after emit stage "
                           f"{seen_emit.name!r}; emit stages see the final tree, so all "
                           "surgery stages come first", stage.where,
                           f"stage {stage.name!r} before {seen_emit.name!r} in the stage order")
        return tuple(result)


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
    loader = _Loader({}, [], [], {}, [], set())
    for path in rule_file_paths(paths):
        loader.load_file(path, [], None)
    loader.check_names()
    stages = loader.stages()
    return RuleFiles(loader.texts, stages), loader.errors
