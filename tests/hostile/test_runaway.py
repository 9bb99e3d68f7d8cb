"""Hostile input that made manualplan run away or damage files (issue 11, items 1, 2, 7–11,
14, 15, and Ctrl-C during `simulate`).

Each case ends within seconds in a clear message and its exit code (3 when a limit the user
can raise was reached), with no traceback and no file left damaged.
"""

from __future__ import annotations

import errno
import json
import os
import time
from types import SimpleNamespace

import pytest

from manualplan.limits import LimitError
from manualplan.trees import Tree
from tests.support import DATA, run_cli

THERMOS = "thermos_pot"
TEXT1_PLAN = DATA / "plans" / "text1.json"
LONG_LEAF = "a" * 40 + "b"


@pytest.fixture
def quick_regex_deadline(monkeypatch):
    monkeypatch.setenv("MANUALPLAN_REGEX_TIMEOUT", "0.2")


def _trees(tmp_path, *trees: str):
    path = tmp_path / "t.mrg"
    path.write_text("\n".join(trees) + "\n", encoding="utf-8")
    return path


# -- 1. regular expressions that backtrack exponentially ---------------------------------------

def test_a_backtracking_regex_in_match_ends_with_the_regex_named(tmp_path, capsys,
                                                                  quick_regex_deadline):
    trees = _trees(tmp_path, f"(ROOT (NN {LONG_LEAF}))")
    start = time.monotonic()
    code, out, err = run_cli(["match", "/(a|aa)+$/", trees], capsys)
    assert time.monotonic() - start < 10
    assert code == 3 and "the regular expression /(a|aa)+$/ ran too long on the label" in err
    assert "MANUALPLAN_REGEX_TIMEOUT" in err and "Traceback" not in err


def test_the_regex_of_the_issue_now_answers_at_once(tmp_path, capsys):
    trees = _trees(tmp_path, f"(ROOT (NN {LONG_LEAF}))", f"(ROOT (NN {'a' * 40}))")
    start = time.monotonic()
    code, out, err = run_cli(["match", "--count", "/(a+)+$/", trees], capsys)
    # `regex` answers this one without backtracking: only the second tree's leaf matches.
    assert (code, out) == (0, "1\n") and time.monotonic() - start < 10


def test_a_backtracking_regex_in_a_rule_file_ends_compile(tmp_path, capsys,
                                                          quick_regex_deadline):
    rules = tmp_path / "bad.rules"
    rules.write_text("stage prune\n\nrule runaway:\n    match /(a|aa)+$/=x\n    do prune x\n",
                     encoding="utf-8")
    manual = tmp_path / "m.txt"
    manual.write_text(f"Press the {LONG_LEAF} key.\n", encoding="utf-8")
    code, out, err = run_cli(["compile", manual, "--rules", rules, "--no-cache"], capsys)
    assert code == 3 and "/(a|aa)+$/ ran too long" in err and "Traceback" not in err


def test_a_backtracking_relabel_regex_ends(quick_regex_deadline):
    from manualplan.rules.tsurgeon import read_tsurgeon_script
    surgery, = read_tsurgeon_script("/b$/=n\n\nrelabel n /(a|aa)+$/x/\n", source="s.ts")
    with pytest.raises(LimitError, match="ran too long"):
        surgery.apply(Tree.from_ptb(f"(ROOT (NN {LONG_LEAF}))"))


# -- 2. patterns with exponentially many matches ----------------------------------------------

TWENTY = "NP" + " < __" * 20
NP3 = "(ROOT (NP (DT a) (JJ big) (NN cup)))"


def test_count_counts_without_enumerating(tmp_path, capsys):
    trees = _trees(tmp_path, NP3)
    code, out, err = run_cli(["match", "--count", TWENTY, trees], capsys)
    assert (code, out) == (0, f"{3 ** 20}\n")


def test_enumerating_stops_at_the_match_budget(tmp_path, capsys):
    trees = _trees(tmp_path, NP3)
    named = "NP" + "".join(f" < __=n{i}" for i in range(20))
    for argv in (["match", TWENTY, trees], ["match", "--count", named, trees]):
        start = time.monotonic()
        code, out, err = run_cli(argv, capsys)
        assert time.monotonic() - start < 20
        assert code == 3 and "matches one tree more often than allowed" in err
        assert "over the limit of 100,000 matches in one tree" in err
        assert "--max-matches" in err and "MANUALPLAN_MAX_MATCHES" in err


def test_the_match_budget_can_be_raised_or_lowered(tmp_path, capsys):
    trees = _trees(tmp_path, NP3)
    code, out, err = run_cli(["match", "--max-matches", "9", "NP < __ < __", trees], capsys)
    assert code == 0 and len(out.splitlines()) == 9
    code, out, err = run_cli(["match", "--max-matches", "9", "NP < __ < __ < __", trees], capsys)
    assert code == 3 and "over the limit of 9 matches" in err
    code, out, err = run_cli(["match", "--max-matches", "0", "NP", trees], capsys)
    assert code == 2 and "--max-matches 0: give 1 or more" in err


# -- 7. Tree.pretty on deep trees -------------------------------------------------------------

DEPTH = 5_000
DEEP = "(ROOT " + "(X " * DEPTH + "(NN cup)" + ")" * DEPTH + ")"


def test_surgery_pretty_prints_a_deep_tree(tmp_path, capsys):
    trees = _trees(tmp_path, DEEP)
    script = tmp_path / "s.ts"
    script.write_text("NN=n\n\nrelabel n NNS\n", encoding="utf-8")
    code, out, err = run_cli(["surgery", "--pretty", script, trees], capsys)
    assert code == 0, err
    assert Tree.from_ptb(out) == Tree.from_ptb(DEEP.replace("(NN cup)", "(NNS cup)"))
    # The indentation is capped; only the closing brackets of the last line run on.
    assert max(len(line.rstrip(")")) for line in out.splitlines()) < 250


def test_rules_test_on_a_deep_example_tree(tmp_path, capsys):
    rules = tmp_path / "deep.rules"
    rules.write_text("stage prune\n\nrule drop_cup:\n    match NN=n\n    do relabel n NNS\n"
                     f"    example:\n        tree  {DEEP}\n        gives {DEEP}\n",
                     encoding="utf-8")
    code, out, err = run_cli(["rules", "test", rules], capsys)
    assert code == 1 and "Traceback" not in err + out and "RecursionError" not in err + out
    assert "(NNS cup)" in out + err       # the diff shows the two trees


# -- 8. compile is linear in the plan's size ---------------------------------------------------

def _compiled(shipped_rules, count: int):
    from manualplan.plan.compiler import SentenceInput, compile_plan
    from manualplan.plan.lexicon import load_lexicon
    tree = Tree.from_ptb("(ROOT (S (VP (VB Press) (NP (DT the) (NN key))) (. .)))")
    result = shipped_rules.run(tree, trace=False)
    spans = ((0, 5), (6, 9), (10, 13), (13, 14))
    sentences = [SentenceInput(i, "Press the key.", (15 * i, 15 * i + 14), spans, tree,
                               result.pruned, result.records) for i in range(1, count + 1)]
    return compile_plan(sentences, load_lexicon(), source="m.txt", title=None, parser={})


def test_compile_numbers_steps_right_across_a_long_manual(shipped_rules):
    # Was quadratic: each step counted the earlier steps of its sentence by a full rescan
    # (benchmarks/bench_compile_scaling.py measures the time; this holds the numbering).
    plan = _compiled(shipped_rules, 3_000)
    assert [s.id for s in plan.steps[-2:]] == ["2999.1", "3000.1"]


def test_a_pronoun_looks_back_a_bounded_way():
    # Was quadratic: each pronoun sorted every referent of the manual so far.
    from manualplan.plan.compiler import LOOKBACK_SENTENCES, _Discourse, _Referent
    from manualplan.plan.model import ActionKind, ObjectRef
    discourse = _Discourse()
    for sentence in range(1, 10_001):
        discourse.mention(_Referent((sentence, 3), (ObjectRef("key"),), plural=False))
    examined = list(discourse._latest_first((10_001, 0)))
    assert len(examined) == LOOKBACK_SENTENCES
    assert discourse.resolve("it", (10_001, 0), ActionKind.PRESS) == (ObjectRef("key"),)
    assert discourse.resolve("them", (10_001, 0), ActionKind.PRESS) == (ObjectRef("key"),)
    far = _Discourse()
    far.mention(_Referent((1, 3), (ObjectRef("lid"),), plural=False))
    assert far.resolve("it", (2 + LOOKBACK_SENTENCES, 0), ActionKind.OPEN) == ()


# -- 9.–11. writing output ----------------------------------------------------------------------

def test_a_failed_write_leaves_the_old_file_whole(tmp_path, monkeypatch):
    from manualplan.errors import ManualplanError
    from manualplan.io import write_text
    out = tmp_path / "plan.json"
    out.write_text('{"old": true}\n', encoding="utf-8")

    def disk_full(fd):
        raise OSError(errno.ENOSPC, "No space left on device")
    monkeypatch.setattr(os, "fsync", disk_full)
    with pytest.raises(ManualplanError, match="No space left on device.*unchanged"):
        write_text(out, "x" * 100_000)
    assert out.read_text(encoding="utf-8") == '{"old": true}\n'
    assert [p.name for p in tmp_path.iterdir()] == ["plan.json"]    # no temporary left


def test_a_write_keeps_the_files_permissions_and_goes_through_a_symlink(tmp_path):
    from manualplan.io import write_text
    real = tmp_path / "real.txt"
    real.write_text("old", encoding="utf-8")
    real.chmod(0o640)
    link = tmp_path / "link.txt"
    link.symlink_to(real)
    write_text(link, "new")
    assert link.is_symlink() and real.read_text(encoding="utf-8") == "new"
    assert real.stat().st_mode & 0o777 == 0o640


def test_compile_refuses_to_write_over_its_manual(tmp_path, capsys):
    manual = tmp_path / "m.txt"
    manual.write_text("Press the key.\n", encoding="utf-8")
    code, out, err = run_cli(["compile", manual, "-o", manual], capsys)
    assert code == 2 and "is also an input" in err
    assert manual.read_text(encoding="utf-8") == "Press the key.\n"


@pytest.mark.parametrize("option", ["-o", "--record"])
def test_simulate_checks_its_outputs_before_it_runs(option, tmp_path, capsys, monkeypatch):
    import manualplan.sim.world as world_module

    def must_not_load(path):
        raise AssertionError("the world was loaded before the output path was checked")
    monkeypatch.setattr(world_module, "load_world", must_not_load)
    missing = tmp_path / "no" / "such" / "dir" / "report.out"
    code, out, err = run_cli(["simulate", TEXT1_PLAN, "--world", THERMOS, option, missing],
                             capsys)
    assert code == 2 and f"{option} {missing}: cannot write: no such directory" in err
    plan = tmp_path / "plan.json"
    plan.write_text(TEXT1_PLAN.read_text(encoding="utf-8"), encoding="utf-8")
    code, out, err = run_cli(["simulate", plan, "--world", THERMOS, option, plan], capsys)
    assert code == 2 and "is also an input" in err
    assert plan.read_text(encoding="utf-8") == TEXT1_PLAN.read_text(encoding="utf-8")


# -- Ctrl-C during simulate ---------------------------------------------------------------------

def _interrupted_after_one_step(executor_cls, plan):
    """Executor.run where step 2 is interrupted: no station needed to test the step loop."""
    from manualplan.sim.executor import Outcome
    from manualplan.sim.report import Status
    from manualplan.sim.scene import StationConfig
    from manualplan.sim.world import load_world
    from manualplan.data import shipped_worlds

    executor = object.__new__(executor_cls)
    executor.world = load_world(shipped_worlds()[THERMOS])
    executor.skip_unknown = True
    executor.station = SimpleNamespace(config=StationConfig())
    executor.motion = SimpleNamespace(ik_times=[])
    executor.live = SimpleNamespace(station=SimpleNamespace(observers=[]))
    calls = []

    def carry_out(step):
        calls.append(step.id)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return Outcome(executor._report(step, Status.DONE, "pressed"))
    executor.carry_out = carry_out
    return executor.run(plan), calls


def test_ctrl_c_keeps_the_steps_done(tmp_path):
    from manualplan.plan.reading import read_plan
    from manualplan.sim.executor import Executor
    plan = read_plan(TEXT1_PLAN)
    report, calls = _interrupted_after_one_step(Executor, plan)
    assert report.interrupted and len(calls) == 2
    statuses = [s.status.value for s in report.steps]
    assert statuses == ["done"] + ["not run"] * (len(plan.steps) - 1)
    assert report.steps[1].reason == "interrupted (Ctrl-C)"
    assert json.loads(report.to_json_text())["interrupted"] is True


def test_simulate_writes_the_partial_report_and_exits_130(tmp_path, capsys, monkeypatch):
    import manualplan.sim.executor as executor_module
    from manualplan.plan.reading import read_plan

    real = executor_module.Executor

    class Interrupted:
        def __init__(self, world, config, skip_unknown=False):
            pass

        def run(self, plan, on_step=None):
            return _interrupted_after_one_step(real, plan)[0]
    monkeypatch.setattr(executor_module, "Executor", Interrupted)
    out = tmp_path / "report.json"
    code, stdout, err = run_cli(["simulate", TEXT1_PLAN, "--world", THERMOS, "--format", "json",
                                 "-o", out], capsys)
    assert code == 130 and "interrupted" in err
    report = json.loads(out.read_text(encoding="utf-8"))
    assert report["interrupted"] and report["steps"][0]["status"] == "done"
    assert len(report["steps"]) == len(read_plan(TEXT1_PLAN).steps)


# -- 14. a tampered parse-cache row ---------------------------------------------------------------

def test_the_cache_never_returns_a_tree_of_other_words(tmp_path):
    import sqlite3

    from manualplan.parse.backend import ParseOutcome
    from manualplan.parse.cache import ParseCache, cache_key
    words = ["Press", "the", "red", "button", "."]
    tree = Tree.from_ptb("(ROOT (S (VP (VB Press) (NP (DT the) (JJ red) (NN button))) (. .)))")
    cache = ParseCache(tmp_path / "parses.sqlite3")
    cache.put("pcfg", "m", words, ParseOutcome(tree))
    assert cache.get("pcfg", "m", words).tree == tree
    cache.close()
    # The same number of leaves as the sentence: the old check (leaf count) let it through.
    nested = json.dumps(Tree.from_ptb(
        "(ROOT (S (VP (VB launch) (NN rocket) (NN now) (NN ok)) (. !)))").to_nested())
    with sqlite3.connect(tmp_path / "parses.sqlite3") as db:
        db.execute("UPDATE parses SET tree = ? WHERE key = ?",
                   (nested, cache_key("pcfg", "m", words)))
    assert ParseCache(tmp_path / "parses.sqlite3").get("pcfg", "m", words) is None


# -- 15. terminal escape sequences in a title ------------------------------------------------------

ESCAPES = "Dispensing \x1b[31mwater\x1b]0;pwned\x07 \u202eevil"


def test_a_title_cannot_drive_the_terminal_in_the_table():
    from manualplan.cli.compile import render_table
    from manualplan.errors import printable
    from manualplan.plan.model import Plan
    table = printable(render_table(Plan(source="m.txt", title=ESCAPES, steps=())))
    assert "\x1b" not in table and "\x07" not in table and "\u202e" not in table
    assert "Task: Dispensing \\x1b[31mwater\\x1b]0;pwned\\x07 \\u202eevil" in table


def test_compile_and_parse_print_no_escape_sequences(tmp_path, capsys):
    manual = tmp_path / "m.txt"
    manual.write_text(f"{ESCAPES}\n\nPress the red button.\n", encoding="utf-8")
    for argv in (["compile", manual], ["parse", "--format", "pretty", manual]):
        code, out, err = run_cli(argv, capsys)
        assert "\x1b" not in out and "\x07" not in out and "\\x1b[31m" in out, (argv, out)


def test_an_error_excerpt_and_a_file_name_cannot_drive_the_terminal(tmp_path, capsys):
    manual = tmp_path / "m.txt"
    manual.write_bytes("Press \x1b[2J the ".encode() + b"\xe9 key.\n")
    code, out, err = run_cli(["compile", manual], capsys)
    assert code == 2 and "\x1b" not in err
    excerpt, caret = err.splitlines()[1:3]
    assert excerpt == "    Press \\x1b[2J the \ufffd key."
    assert caret.index("^") == excerpt.index("\ufffd"), "the caret stays under the bad byte"
    code, out, err = run_cli(["compile", tmp_path / "no\x1b[2Jsuch.txt"], capsys)
    assert code == 2 and "\x1b" not in err and "no\\x1b[2Jsuch.txt: no such file" in err
