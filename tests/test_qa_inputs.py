"""Regressions for bad and odd input found by trying the commands as a user would.

Each test names the input that once misbehaved and what it did then.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from manualplan.cli.main import main
from manualplan.errors import ManualplanError, SourceError, caret_excerpt, display_width
from manualplan.plan.model import SCHEMA_ID, Plan
from manualplan.rules.matcher import compile_pattern
from manualplan.rules.surgeon import compile_surgery, parse_operations, read_tsurgeon_script
from manualplan.text import segment

ROOT = Path(__file__).resolve().parents[1]
TEXT1_PLAN = ROOT / "tests" / "data" / "plans" / "text1.json"


def words(text: str) -> list[list[str]]:
    return [[t.text for t in s.tokens] for s in segment(text).sentences]


def run(argv, capsys) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


# -- text: emoji and joiners ------------------------------------------------------------------
# Emoji once became tokens; the parser tagged 👍 RB and 👨 👩 👧 NN/RB/CC, and "Place the cup
# 👨‍👩‍👧 beneath the spout." compiled to a step "beneath spout".

@pytest.mark.parametrize("text, expected", [
    ("Place the cup \U0001f468\u200d\U0001f469\u200d\U0001f467 beneath the spout.",
     ["Place", "the", "cup", "beneath", "the", "spout", "."]),      # ZWJ family sequence
    ("Press the key \U0001f44d\U0001f3fd now.", ["Press", "the", "key", "now", "."]),  # skin tone
    ("\u26a0\ufe0f Do not touch the plate.", ["Do", "not", "touch", "the", "plate", "."]),
    ("Open the lid \U0001f1fa\U0001f1f8.", ["Open", "the", "lid", "."]),              # a flag
    ("Press the key\ufe0e now.", ["Press", "the", "key", "now", "."]),   # variation selector
    ("Press the #\ufe0f\u20e3 key.", ["Press", "the", "#", "key", "."]),  # keycap
])
def test_emoji_are_not_tokens(text, expected):
    assert words(text) == [expected]


@pytest.mark.parametrize("text, expected", [
    ("Press the ke\u200dy.", ["Press", "the", "key", "."]),          # ZWJ inside a word
    ("Press the ke\u200cy.", ["Press", "the", "key", "."]),          # ZWNJ
    ("Press the ke\u2060y.", ["Press", "the", "key", "."]),          # word joiner
    ("Press the \u200dkey\u200d.", ["Press", "the", "key", "."]),   # joiners beside a word
    ("Press\u200bthe key.", ["Press", "the", "key", "."]),           # zero-width SPACE splits
])
def test_joiners_inside_a_word_join_it(text, expected):
    # "ke\u200dy" once came out as two nouns, "ke" and "y".
    assert words(text) == [expected]


def test_emoji_removal_keeps_offsets_and_step_markers():
    text = "\u2776 Press the key \U0001f44d.\n\u2714 Open the lid.\n"
    doc = segment(text)
    assert [(s.marker, s.step) for s in doc.sentences] == [("\u2776", 1), ("\u2714", None)]
    for s in doc.sentences:
        for t in s.tokens:
            assert text[t.span[0]:t.span[1]] == t.original


# -- compile: empty input, unwritable output ----------------------------------------------------

@pytest.mark.parametrize("content, message", [
    ("", "no sentences in {path}: the file is empty"),
    ("  \n\n\t\n", "no sentences in {path}: the file is empty"),
    ("Dispensing water\n", "reads as a title"),
    ("1.\n2.\n", "no sentences in {path}: it holds no words"),
])
def test_compile_of_a_manual_without_sentences_is_an_error(tmp_path, capsys, content, message):
    # It once printed an empty plan and exited 0, as if an empty file were a valid manual.
    path = tmp_path / "manual.txt"
    path.write_text(content, encoding="utf-8")
    code, out, err = run(["compile", path], capsys)
    assert code == 2 and out == ""
    assert message.format(path=path) in err and "Traceback" not in err


@pytest.mark.parametrize("where", ["missing/dir/plan.json", "."])
def test_compile_to_an_unwritable_output_is_a_clear_error(tmp_path, capsys, where):
    # It once died with a FileNotFoundError/IsADirectoryError traceback after compiling.
    manual = tmp_path / "manual.txt"
    manual.write_text("Press the key.\n", encoding="utf-8")
    code, out, err = run(["compile", manual, "-o", tmp_path / where], capsys)
    assert code == 2 and out == ""
    assert "cannot write" in err and "Traceback" not in err


def test_an_os_error_in_a_command_is_reported_without_a_traceback(capsys, monkeypatch):
    import manualplan.cli.eval_compile as eval_compile

    def broken(args):
        raise PermissionError(13, "Permission denied", "/root/plan.json")
    monkeypatch.setattr(eval_compile, "run", broken)
    code, _, err = run(["eval-compile"], capsys)
    assert code == 2
    assert err.strip() == "manualplan eval-compile: error: /root/plan.json: Permission denied"


def test_eval_compile_of_a_missing_directory_says_so(tmp_path, capsys):
    code, _, err = run(["eval-compile", tmp_path / "nope"], capsys)
    assert code == 2 and "no such directory" in err


def test_eval_compile_default_directory_does_not_depend_on_the_working_directory(
        tmp_path, monkeypatch):
    from manualplan.cli.eval_compile import DEFAULT_MANUALS
    monkeypatch.chdir(tmp_path)
    assert DEFAULT_MANUALS.is_absolute() and any(DEFAULT_MANUALS.glob("*.expected.yaml"))


# -- plans: malformed JSON names the place ------------------------------------------------------

def _text1() -> dict:
    return json.loads(TEXT1_PLAN.read_text(encoding="utf-8"))


def _without_step_id(plan):
    del plan["steps"][1]["id"]


def _object_is_a_number(plan):
    plan["steps"][0]["object"] = 42


def _head_is_a_number(plan):
    # Once a TypeError traceback from the simulator's name matching.
    plan["steps"][0]["object"]["head"] = 1


def _modifiers_are_a_string(plan):
    # Once read as the modifiers "L", "o", "c", "k".
    plan["steps"][0]["object"]["modifiers"] = "Lock"


def _times_is_negative(plan):
    # Once simulated as "pressed 1x".
    plan["steps"][0]["times"] = -3


def _place_is_null(plan):
    plan["steps"][2]["location"]["object"]["head"] = None


def _steps_not_a_list(plan):
    plan["steps"] = {"1": "press"}


def _step_not_an_object(plan):
    plan["steps"][2] = "press the key"


def _no_steps(plan):
    del plan["steps"]


@pytest.mark.parametrize("break_it, message", [
    (_without_step_id, "malformed plan: steps[1]: missing field 'id'"),
    (_object_is_a_number, "malformed plan: steps[0].object: expected an object or null, got 42"),
    (_head_is_a_number, "malformed plan: steps[0].object.head: expected a string, got 1"),
    (_modifiers_are_a_string, "malformed plan: steps[0].object.modifiers: expected a list"),
    (_times_is_negative, "malformed plan: steps[0].times: expected a count of 1 or more"),
    (_place_is_null, "malformed plan: steps[2].location.object.head: expected a string, got null"),
    (_steps_not_a_list, "malformed plan: steps: expected a list, got dict"),
    (_step_not_an_object, "malformed plan: steps[2]: expected an object, got str"),
    (_no_steps, "malformed plan: no 'steps' list"),
])
def test_malformed_plan_names_the_bad_item(break_it, message):
    # Once "malformed plan: KeyError: 'id'" (which step?), and a plan without "steps" was
    # simulated as an empty success.
    plan = _text1()
    break_it(plan)
    with pytest.raises(ManualplanError) as info:
        Plan.from_json(plan)
    assert str(info.value).startswith(message)


def test_a_well_formed_plan_still_loads():
    plan = Plan.from_json(_text1())
    assert plan.to_json()["schema"] == SCHEMA_ID and len(plan.steps) == 4


# -- Tsurgeon scripts: the usual slips ---------------------------------------------------------

@pytest.mark.parametrize("script, line, column, words", [
    ("S=p > VP\nprune p\n", 2, 1, "separated by a blank line"),        # no blank line
    ("S=p > VP\n   prune p\n\nprune p\n", 2, 4, "separated by a blank line"),
    ("\n\nprune p\n", 3, 1, "starts with an operation"),               # no pattern at all
    ("S=p > VP\n\nprune p\n\nrelabel p X\n", 5, 1, "starts with an operation"),
])
def test_script_slips_get_a_message_that_says_what_to_do(script, line, column, words):
    # These once said "unexpected 'prune', expected '!', '#', '&', ..." (a pattern error).
    with pytest.raises(SourceError) as info:
        read_tsurgeon_script(script, source="s.ts")
    e = info.value
    assert (e.line, e.column) == (line, column) and words in e.message


def test_a_label_named_like_an_operation_is_still_a_pattern():
    # `prune` alone on a line is a node label (no name follows it), so no "starts with an
    # operation" error: the script fails later, at the name its operation uses.
    with pytest.raises(SourceError, match="the pattern does not name"):
        read_tsurgeon_script("prune\n\nrelabel prune X\n", source="s.ts")


def test_unknown_node_message_says_the_place_once_and_what_was_expected():
    # Once "s.ts:3:7: error: s.ts:1: the operation uses ..." (the place twice, no `expected`).
    ops = parse_operations("prune q", source="s.ts", origin=(3, 1))
    with pytest.raises(SourceError) as info:
        compile_surgery(compile_pattern("S=p > VP=v"), ops, name="s.ts:1")
    text = str(info.value)
    assert text.splitlines()[0] == ("s.ts:3:7: error: the operation uses the node 'q', "
                                   "which the pattern does not name")
    assert "expected one of the pattern's names: p, v" in text


# -- carets under wide and combining characters ------------------------------------------------

@pytest.mark.parametrize("line, column, width", [
    ("(VB 説明)) )", 10, 11),          # two wide characters before the caret
    ("(VB cafe\u0301))", 11, 9),       # a combining accent takes no column
    ("NP < （ <", 9, 9),               # a full-width bracket
    ("plain ascii", 7, 6),
])
def test_caret_sits_under_the_character_on_a_terminal(line, column, width):
    excerpt = caret_excerpt(line, 1, column)
    assert excerpt.splitlines()[1] == "    " + " " * width + "^"
    assert display_width(line[:column - 1]) == width


# -- the parse cache: warnings a user can read ---------------------------------------------------

@pytest.mark.parametrize("cache_dir", ["a_file", "a_file/sub"])
def test_a_file_where_the_cache_directory_should_be_is_named(tmp_path, cache_dir):
    # Once "(File exists); ... (delete the file to rebuild it)", naming no file to delete.
    from manualplan.parse import ParseCache
    (tmp_path / "a_file").write_text("x")
    heard = []
    cache = ParseCache(tmp_path / cache_dir / "parses.sqlite3", warn=heard.append)
    assert cache.get("p", "m", ["a"]) is None and cache.disabled
    assert heard == [f"cannot use the parse cache directory {tmp_path / cache_dir} "
                     f"({tmp_path / 'a_file'} is a file, not a directory); parsing without it "
                     "(set MANUALPLAN_CACHE_DIR to a writable directory)"]


def test_cache_warnings_print_as_one_plain_line(tmp_path, capsys, monkeypatch):
    # Through Python's warnings they once printed ".../cache.py:133: ParseCacheWarning: ..."
    # followed by a line of our source code.
    (tmp_path / "cache").write_text("not a directory")
    monkeypatch.setenv("MANUALPLAN_CACHE_DIR", str(tmp_path / "cache"))
    manual = tmp_path / "manual.txt"
    manual.write_text("Press the key.\n", encoding="utf-8")
    code, out, err = run(["compile", manual], capsys)
    assert code == 0 and "press" in out
    assert err.splitlines() == [
        f"manualplan compile: warning: cannot use the parse cache directory {tmp_path / 'cache'} "
        f"({tmp_path / 'cache'} is a file, not a directory); parsing without it "
        "(set MANUALPLAN_CACHE_DIR to a writable directory)"]


@pytest.mark.parametrize("operation, column", [
    ('relabel p "FOO', 11),          # an unterminated rule-file style string
    ('relabel p "NP-TMP"', 11),      # a terminated one: Tsurgeon quotes with |...|
    ("relabel p 'X'", 11),
])
def test_relabel_to_a_label_in_quotes_is_an_error(operation, column):
    # `relabel p "FOO` once silently made the label `"FOO`.
    with pytest.raises(SourceError) as info:
        parse_operations(operation, source="r.rules", origin=(5, 1))
    e = info.value
    assert (e.line, e.column) == (5, column) and "quotes a label with bars" in e.message


def test_relabel_with_bars_and_bare_labels_still_works():
    ops = parse_operations('[relabel p |NP TMP|] [relabel q NP-TMP]')
    assert [op.label for op in ops] == ["NP TMP", "NP-TMP"]


# -- markup and symbols in a manual ----------------------------------------------------------------

@pytest.mark.parametrize("text, expected", [
    # HTML pasted from a web page once became tokens: "<", "p", ">" ... and a step "< —".
    ('<p class="x">Press the <b>Start</b> key.</p><br/>',
     [("Press", "Press"), ("the", "the"), ("Start", "Start"), ("key", "key"), (".", ".")]),
    # A key's name in angle brackets is one word, not "<", "START", ">".
    ("Press <START> then <Start/Pause>.",
     [("Press", "Press"), ("START", "<START>"), ("then", "then"),
      ("Start/Pause", "<Start/Pause>"), (".", ".")]),
    ("Press <A>.", [("Press", "Press"), ("A", "<A>"), (".", ".")]),   # not the HTML <a>
    # A lone <i> (never closed, no attributes) is an info key's name, not the HTML element.
    ("Press the <i> button.", [("Press", "Press"), ("the", "the"), ("i", "<i>"),
                               ("button", "button"), (".", ".")]),
    ("Wipe it.<br>Dry it.", [("Wipe", "Wipe"), ("it", "it"), (".", "."), ("Dry", "Dry"),
                             ("it", "it"), (".", ".")]),
    ("If a < b then c > d.", [("If", "If"), ("a", "a"), ("<", "<"), ("b", "b"), ("then", "then"),
                              ("c", "c"), (">", ">"), ("d", "d"), (".", ".")]),
])
def test_markup_and_key_names_in_angle_brackets(text, expected):
    doc = segment(text)
    assert [(t.text, t.original) for s in doc.sentences for t in s.tokens] == expected
    for s in doc.sentences:
        for t in s.tokens:
            assert text[t.span[0]:t.span[1]] == t.original


class FixedParser:
    """Gives the tree it was handed for each sentence: the compiler's input, fixed."""

    name = "fixed"
    model = "fixed-1"

    def __init__(self, trees: dict[tuple[str, ...], str]):
        self.trees = trees

    def parse(self, tokens):
        from manualplan.parse.backend import ParseOutcome
        from manualplan.trees.ptb import read_tree
        return ParseOutcome(read_tree(self.trees[tuple(tokens)]))


def test_symbols_the_parser_calls_verbs_or_nouns_make_no_step():
    # "Press < and > keys." was parsed with `>` as a VB and `<` as a noun: the plan had the
    # steps "press <" and "> keys".
    from manualplan.plan.pipeline import DEFAULT_RULES, compile_text
    from manualplan.rules import load_rules
    parser = FixedParser({
        ("Press", "<", "and", ">", "keys", "."):
            "(ROOT (S (VP (VP (VB Press) (NP (NNS <))) (CC and) (VP (VB >) (NP (NNS keys)))) (. .)))",
    })
    plan = compile_text("Press < and > keys.", "m.txt", rules=load_rules(DEFAULT_RULES),
                        parser=parser).plan
    assert [(s.action, s.object.name if s.object else None) for s in plan.steps] == [
        ("press", None)]
    assert any("'>' is not a verb" in d.message for d in plan.diagnostics)


def test_a_symbol_tagged_as_a_noun_is_no_part_of_an_object_name():
    # "Press < and > keys" parsed as (NP (NNS <) (CC and) (NNP >) (NNS keys)) gave "> keys".
    from manualplan.plan.objects import object_ref
    assert object_ref(["<", "and", ">", "keys"], ["NNS", "CC", "NNP", "NNS"]).name == "keys"
    assert object_ref(["the", "<"], ["DT", "NN"]) is None
    assert object_ref(["the", "``", "Push", "''", "key"],
                      ["DT", "``", "NNP", "''", "NN"]).name == "Push key"


def test_compile_table_diagnostics_say_file_line_column(tmp_path, capsys):
    # Once "warning: sentence 2 [16:37]: ..." (character offsets, which no editor reads).
    from manualplan.cli.compile import render_table
    from manualplan.plan.model import Diagnostic
    text = "Press the key.\nPlace the cup.\n"
    plan = Plan(source="m.txt", title=None, steps=(),
                diagnostics=(Diagnostic("warning", "no destination", 2, (21, 24)),
                             Diagnostic("warning", "no steps found in the document")))
    lines = render_table(plan, text).splitlines()
    assert "  m.txt:2:7: warning: sentence 2: no destination" in lines
    assert "  warning: document: no steps found in the document" in lines


def test_an_invisible_character_in_a_pattern_name_is_shown():
    # Once "uses the node 'p', which the pattern does not name ... names: p" (a zero-width
    # space after the pattern's p made it another name that printed the same).
    ops = parse_operations("prune p", source="r.rules", origin=(5, 9))
    with pytest.raises(SourceError) as info:
        compile_surgery(compile_pattern("S=p\u200b > VP"), ops, name="r.rules:r")
    assert "expected one of the pattern's names: 'p\\u200b'" in str(info.value)


@pytest.mark.parametrize("data, message", [
    (b"\xe7\x9a(ROOT (S x))", "<stdin>: not valid UTF-8 (byte 0xe7 at offset 0)"),
    (b"(ROOT\x00 (S x))", "<stdin>: looks like a binary file"),
])
def test_surgery_reads_stdin_with_the_checks_a_file_gets(tmp_path, capsys, monkeypatch, data,
                                                         message):
    # Binary stdin was once decoded with surrogate escapes: "word '\udce8#...' outside any tree".
    import io
    import sys
    script = tmp_path / "s.ts"
    script.write_text("S=p > VP\n\nprune p\n", encoding="utf-8")
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(data)))
    code, out, err = run(["surgery", script, "-"], capsys)
    assert code == 2 and out == "" and message in err


def test_surgery_reads_a_tree_from_stdin_with_a_bom(tmp_path, capsys, monkeypatch):
    import io
    import sys
    script = tmp_path / "s.ts"
    script.write_text("S=p > VP\n\nprune p\n", encoding="utf-8")
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(
        "\ufeff(ROOT (S (VP (VB go) (S (VP (VB x))))))".encode("utf-8"))))
    code, out, _ = run(["surgery", script, "-"], capsys)
    assert code == 0 and out == "(ROOT (S (VP (VB go))))\n"


@pytest.mark.parametrize("expected_yaml, message", [
    ("steps: [\n", "a.expected.yaml:2:1: error: not valid YAML"),
    ("- a\n", "expected a mapping with 'steps'"),
    ("steps:\n  - 42\n", "steps[0]: expected {sentence: N, action: VERB, object: HEAD}, got 42"),
    ("steps:\n  - {sentence: x, action: press}\n", "steps[0]: expected {sentence: N"),
    ("constraints: {a: 1}\n", "constraints: expected a list"),
])
def test_eval_compile_names_a_malformed_expected_file(tmp_path, capsys, expected_yaml, message):
    # Each once ended in a yaml.ParserError / AttributeError traceback.
    (tmp_path / "a.txt").write_text("Press the key.\n", encoding="utf-8")
    (tmp_path / "a.expected.yaml").write_text(expected_yaml, encoding="utf-8")
    code, out, err = run(["eval-compile", tmp_path], capsys)
    assert code == 2 and message in err and "Traceback" not in err
