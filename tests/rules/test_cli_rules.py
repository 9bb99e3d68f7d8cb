"""`manualplan rules check|test|trace|reference`, through the real entry point."""

from __future__ import annotations

import json
import textwrap
from pathlib import Path

from manualplan.cli.main import main
from tests.support import DATA

RULE_DATA = DATA / "rules"

EXTRACT = """
    stage extract
    rule verb_object:
        "A verb and the noun phrase right after it."
        match   VP < (/^VB/=verb $+ NP=object) ?< (PP < IN=rel < NP=place)
        emit    action(verb, object, relation=rel?, location=place?)
        claims  verb
        example:
            tree  (ROOT (VP (VB Press) (NP (DT the) (NN key))))
            emits action(verb="Press", object="the key")
    rule verb_alone:
        match   VP < /^VB/=verb
        emit    action(verb)
        claims  verb
"""


def write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(textwrap.dedent(text).lstrip("\n"), encoding="utf-8")
    return path


def test_check_ok(tmp_path, capsys):
    path = write(tmp_path, "x.rules", EXTRACT)
    assert main(["rules", "check", str(path)]) == 0
    assert capsys.readouterr().out.strip() == "ok: 2 rules in 1 stage"


def test_check_reports_every_error_with_position_and_caret(tmp_path, capsys):
    path = write(tmp_path, "bad.rules", """
        stage extract
        rule one
            match NP=n
            emit a(n)
        rule two:
            match NP=n
            emit a(m)
        rule two:
            match VP=v
            emit a(v)
    """)
    assert main(["rules", "check", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"{path}:2:9: error: unexpected end of line" in err
    assert "expected ':'" in err
    assert f"{path}:7:12: error: unknown node name 'm'" in err
    assert f"{path}:8:6: error: duplicate rule name 'two'" in err
    assert "        emit a(m)\n               ^" in err
    assert err.rstrip().endswith("3 errors")
    assert "Traceback" not in err


def test_check_missing_file_is_a_clear_error(tmp_path, capsys):
    assert main(["rules", "check", str(tmp_path / "nope.rules")]) == 2
    err = capsys.readouterr().err
    assert "no such file" in err and "Traceback" not in err


def test_check_non_utf8_file(tmp_path, capsys):
    path = tmp_path / "latin1.rules"
    path.write_bytes("stage x\nrule r:\n    match NP=n  # caf\xe9\n".encode("latin-1"))
    assert main(["rules", "check", str(path)]) == 2
    assert "not valid UTF-8" in capsys.readouterr().err


def test_test_passes_and_fails_with_diff(tmp_path, capsys):
    good = write(tmp_path, "good.rules", EXTRACT)
    assert main(["rules", "test", str(good)]) == 0
    out = capsys.readouterr().out
    assert f"{good}:7:5: PASS good.rules:verb_object example 1" in out
    assert "1 passed, 0 failed; 1 rule without examples: good.rules:verb_alone" in out

    bad = write(tmp_path, "bad.rules", EXTRACT.replace('object="the key"', 'object="the lock"'))
    assert main(["rules", "test", str(bad)]) == 1
    out = capsys.readouterr().out
    assert "FAIL bad.rules:verb_object example 1" in out
    assert '    -action(verb="Press", object="the lock")' in out
    assert '    +action(verb="Press", object="the key")' in out
    assert "0 passed, 1 failed" in out


def test_test_on_broken_file_exits_2(tmp_path, capsys):
    path = write(tmp_path, "bad.rules", "stage x\nrule r:\n    match NP=n\n    emit a(q)\n")
    assert main(["rules", "test", str(path)]) == 2
    assert "unknown node name 'q'" in capsys.readouterr().err


def test_trace_shows_which_rule_fired_on_which_subtree(tmp_path, capsys):
    rules = write(tmp_path, "x.rules", EXTRACT)
    trees = tmp_path / "t.mrg"
    trees.write_text("(ROOT (VP (VB Put) (NP (DT the) (NN cup)) (PP (IN on) (NP (DT the) (NN tray)))))\n"
                     "(ROOT (VP (VB Wait)))\n", encoding="utf-8")
    assert main(["rules", "trace", str(rules), str(trees)]) == 0
    out = capsys.readouterr().out
    assert 'extract: x.rules:verb_object fired on VP "Put the cup on the tray" [0-5]' in out
    assert 'emit:   action(verb="Put", object="the cup", relation="on", location="the tray")' in out
    assert "x.rules:verb_alone skipped VP" in out and "claimed by x.rules:verb_object" in out
    assert "tree 2: (ROOT (VP (VB Wait)))" in out
    assert 'record: action(verb=VB "Wait" [0])  [x.rules:verb_alone]' in out


def test_trace_json(tmp_path, capsys):
    rules = write(tmp_path, "x.rules", EXTRACT)
    trees = tmp_path / "t.mrg"
    trees.write_text("(ROOT (VP (VB Press) (NP (DT the) (NN key))))", encoding="utf-8")
    assert main(["rules", "trace", "--json", str(rules), str(trees)]) == 0
    data = json.loads(capsys.readouterr().out)
    (record,) = data["records"]
    assert record["fields"]["object"]["words"] == ["the", "key"]
    assert record["fields"]["location"] is None
    assert data["fired"][0]["rule"] == "x.rules:verb_object"


def test_trace_bad_tree_file(tmp_path, capsys):
    rules = write(tmp_path, "x.rules", EXTRACT)
    trees = tmp_path / "t.mrg"
    trees.write_text("(ROOT (VP (VB Press)", encoding="utf-8")
    assert main(["rules", "trace", str(rules), str(trees)]) == 2
    err = capsys.readouterr().err
    assert f"{trees}:1:1: error: unbalanced '('" in err


def test_trace_streams_the_trees_before_a_bad_one(tmp_path, capsys):
    # Read as a stream: the good trees are traced before the bad one is reached.
    rules = write(tmp_path, "x.rules", EXTRACT)
    trees = tmp_path / "t.mrg"
    good = "(ROOT (S (VP (VB Press) (NP (DT the) (NN key)))))\n"
    trees.write_text(good * 3 + "(ROOT (S x) ())\n", encoding="utf-8")
    assert main(["rules", "trace", str(rules), str(trees)]) == 2
    out, err = capsys.readouterr()
    assert [line.split(":")[0] for line in out.splitlines() if line.startswith("tree ")] == [
        "tree 1", "tree 2", "tree 3"]
    assert f"{trees}:4:13: error: empty brackets '()'" in err


def test_fixture_pipeline_check_test_and_trace(capsys, tmp_path):
    assert main(["rules", "check", str(RULE_DATA / "pipeline")]) == 0
    assert capsys.readouterr().out.strip() == "ok: 5 rules in 3 stages"
    assert main(["rules", "test", str(RULE_DATA / "pipeline")]) == 0
    assert "8 passed, 0 failed" in capsys.readouterr().out
    trees = tmp_path / "t.mrg"
    trees.write_text("(ROOT (S (VP (VB Place) (NP (DT a) (NN cup))"
                     " (S (VP (TO to) (VP (VB fill))))) (. .)))", encoding="utf-8")
    assert main(["rules", "trace", str(RULE_DATA / "pipeline"), str(trees)]) == 0
    out = capsys.readouterr().out
    assert "normalize: 10-prune.rules:drop_punctuation fired on . \".\" [5]" in out
    assert 'prune: 10-prune.rules:purpose_clause fired on S "to fill" [3-4]' in out
    assert "result: (ROOT (S (VP (VB Place) (NP (DT a) (NN cup)))))" in out


def test_test_can_select_rules(tmp_path, capsys):
    path = write(tmp_path, "x.rules", EXTRACT)
    assert main(["rules", "test", "-k", "alone", str(path)]) == 0
    out = capsys.readouterr().out
    assert "verb_object" not in out and "0 passed, 0 failed; 1 rule without examples" in out
    assert main(["rules", "test", "-k", "nothing-like-this", str(path)]) == 2
    assert "no rule id contains 'nothing-like-this'" in capsys.readouterr().err


def test_reference_prints_checks_and_writes(tmp_path, capsys):
    from manualplan.rules.tregex.reference import BEGIN, END, reference

    assert main(["rules", "reference"]) == 0
    assert capsys.readouterr().out == reference() + "\n"
    assert main(["rules", "reference", "--check"]) == 0        # the shipped README is current
    readme = tmp_path / "README.md"
    readme.write_text(f"# Rules\n\n{BEGIN}\nold\n{END}\n", encoding="utf-8")
    assert main(["rules", "reference", "--check", "--readme", str(readme)]) == 1
    assert "stale; run manualplan rules reference --write" in capsys.readouterr().err
    assert main(["rules", "reference", "--write", "--readme", str(readme)]) == 0
    assert main(["rules", "reference", "--check", "--readme", str(readme)]) == 0
    assert readme.read_text(encoding="utf-8") == f"# Rules\n\n{reference()}\n"
