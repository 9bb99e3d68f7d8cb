"""The Python API (`import manualplan`): what a manual argument is, typed results, errors that
are ManualplanErrors with positions, the Pipeline for many manuals, simulate, and an import
that costs nothing."""

from __future__ import annotations

import doctest
import json
import subprocess
import sys
from pathlib import Path

import nltk
import pytest

import manualplan
import manualplan.api
from manualplan.cli.main import main
from tests.support import DATA, DRAKE_MODELS, REPO, TEST_WORLDS

TEXT1 = DATA / "manuals/paper_text1.txt"


@pytest.fixture(scope="module")
def text1_plan():
    return manualplan.compile(TEXT1)


def test_import_manualplan_loads_nothing_else():
    done = subprocess.run([sys.executable, "-c", "import sys, manualplan; print(sorted(m for m in "
                           "sys.modules if m.startswith('manualplan')))"],
                          capture_output=True, text=True, cwd=REPO, check=True)
    assert done.stdout.strip() == "['manualplan']"


def test_the_module_examples_hold():
    result = doctest.testmod(manualplan.api)
    assert result.attempted >= 3 and result.failed == 0


def test_a_path_is_a_file_and_gives_the_plan_compile_prints(text1_plan, capsys):
    assert isinstance(text1_plan, manualplan.Plan)
    assert main(["compile", str(TEXT1), "--format", "json"]) == 0
    assert text1_plan.to_json() == json.loads(capsys.readouterr().out)


def test_a_str_is_text_and_bytes_are_a_files_contents(text1_plan):
    text = TEXT1.read_text(encoding="utf-8")
    from_text = manualplan.compile(text)
    assert from_text.source == "<string>" and from_text.steps == text1_plan.steps
    assert manualplan.compile(text, source="manual.txt").source == "manual.txt"
    from_bytes = manualplan.compile(TEXT1.read_bytes())
    assert from_bytes.source == "<bytes>" and from_bytes.steps == text1_plan.steps


def test_a_str_that_names_a_file_is_not_read_and_the_error_says_how(tmp_path, monkeypatch):
    monkeypatch.chdir(TEXT1.parent)
    with pytest.raises(manualplan.NoSentencesError) as error:
        manualplan.compile(TEXT1.name)
    assert f"to read the file '{TEXT1.name}', pass Path('{TEXT1.name}')" in str(error.value)
    assert isinstance(error.value, manualplan.ManualplanError)


@pytest.mark.parametrize("manual, error, message", [
    (b"Press the \xe9 key.", manualplan.ManualplanError, "<bytes>:1:11: error: not valid UTF-8 (byte 0xe9)"),
    (b"Press\x00 it.", manualplan.ManualplanError, "<bytes>: looks like a binary file"),
    ("", manualplan.NoSentencesError, "no sentences in <string>: the text is empty"),
    (Path("no/such/manual.txt"), manualplan.ManualplanError, "no/such/manual.txt: no such file"),
    (42, TypeError, "a manual is text (str), a file (pathlib.Path) or bytes, not int"),
])
def test_unusable_manuals(manual, error, message):
    with pytest.raises(error) as raised:
        manualplan.compile(manual)
    assert message in str(raised.value)


def test_errors_in_rules_and_lexicons_carry_their_position(tmp_path):
    (tmp_path / "bad.rules").write_text("stage extract\n\nrule broken:\n    match VP < (VB=verb\n"
                                        "    emit action(verb)\n", encoding="utf-8")
    with pytest.raises(manualplan.SourceError) as error:
        manualplan.compile("Press the key.", rules=tmp_path)
    assert error.value.source.endswith("bad.rules") and error.value.line == 4
    lexicon = tmp_path / "verbs.tsv"
    lexicon.write_text("press\t-\tsquish\n", encoding="utf-8")
    with pytest.raises(manualplan.SourceError) as error:
        manualplan.compile("Press the key.", lexicon=lexicon)
    assert (error.value.line, error.value.column) == (1, 9)


def test_a_pipeline_loads_once_and_takes_loaded_parts(tmp_path):
    from manualplan.plan.lexicon import parse_lexicon

    lexicon = parse_lexicon("press\t-\tpush\n")
    with manualplan.Pipeline(lexicon=lexicon, cache=False) as pipeline:
        first = pipeline.compile("Press the Push key.")
        second = pipeline.compile(Path(TEXT1))
        rules = pipeline.compiler.rules
    assert [s.kind.value for s in first.steps] == ["push"]
    assert [s.kind.value for s in second.steps] == ["push", "other", "push"]
    again = manualplan.Pipeline(rules=rules, lexicon=lexicon, cache=False)
    assert again.compiler.rules is rules and again.compile("Press the Push key.") == first
    with pytest.raises(manualplan.ManualplanError, match="stanza_dir is for parser='stanza'"):
        manualplan.Pipeline(stanza_dir=tmp_path)


def test_parse_gives_sentences_with_trees_nltk_reads():
    sentences = manualplan.parse(TEXT1.read_text(encoding="utf-8"))
    assert [s.sentence.index for s in sentences] == [1, 2]
    tree = sentences[0].tree
    assert isinstance(tree, manualplan.Tree)
    converted = tree.to_nltk()
    assert isinstance(converted, nltk.Tree) and converted.leaves() == tree.words()
    assert manualplan.Tree.from_nltk(converted) == tree
    assert manualplan.parse("Press the key .\n", pretokenized=True)[0].tree.words() == [
        "Press", "the", "key", "."]


def test_parse_is_the_parse_package_called():
    import manualplan.parse as package

    assert manualplan.parse is package and callable(package)
    assert package.get_parser is not None     # the stage's own names are all still there


def test_load_plan_reads_compiles_json_and_says_where_it_breaks(tmp_path, text1_plan):
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(text1_plan.to_json()), encoding="utf-8")
    assert manualplan.load_plan(path) == text1_plan
    path.write_text('{"schema": "manualplan.plan/1",\n "steps": [,]}', encoding="utf-8")
    with pytest.raises(manualplan.SourceError) as error:
        manualplan.load_plan(path)
    assert (error.value.line, error.value.column) == (2, 12)


def test_simulate_checks_before_it_builds_anything(text1_plan):
    from manualplan.sim.world import UnknownObjectError

    with pytest.raises(UnknownObjectError) as error:
        manualplan.simulate("Press the toaster button.", "thermos_pot")
    assert "Lock/Unlock key" in str(error.value)
    with pytest.raises(manualplan.ManualplanError, match="no shipped world of that name"):
        manualplan.simulate(text1_plan, "toaster_oven")
    with pytest.raises(manualplan.ManualplanError, match="rules: for compiling a manual"):
        manualplan.simulate(text1_plan, "thermos_pot", rules="rules")
    with pytest.raises(manualplan.ManualplanError, match="time step 1.0: give a step between"):
        manualplan.simulate(text1_plan, "thermos_pot", time_step=1.0)


@pytest.mark.slow
def test_simulate_runs_a_manual_and_reports_each_step():
    if not (DRAKE_MODELS / "pr2_description").is_dir():
        pytest.skip(f"no local drake_models at {DRAKE_MODELS} (the PR2 model)")
    seen = []
    report = manualplan.simulate("Press the Lock/Unlock key.", TEST_WORLDS / "test_press.yaml",
                                 drake_models=DRAKE_MODELS, on_step=seen.append)
    assert isinstance(report, manualplan.Report) and report.ok
    assert [(s.id, s.kind, s.status.value) for s in report.steps] == [("1.1", "press", "done")]
    assert seen == list(report.steps)
