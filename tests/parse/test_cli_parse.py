"""`manualplan parse`: output forms, warnings, exit codes and bad input.

Most tests put a test double of the backend (`EchoParser`) behind get_parser;
the last ones run the real PCFG when its model is built.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

import manualplan.parse
from manualplan.cli.main import main
from manualplan.trees import read_trees
from tests.support import EXAMPLES

THERMOS = EXAMPLES / "thermos_pot.txt"
COFFEE = EXAMPLES / "coffee_maker.txt"


class EchoParser:
    name = "echo"
    model = "echo-v1"

    def __init__(self, **options):
        self.options = options
        self.calls = 0

    def tag(self, tokens):
        return ["NN"] * len(tokens)

    def parse(self, tokens):
        self.calls += 1
        if "boom" in tokens:
            raise RuntimeError("boom")
        from manualplan.parse import ParseOutcome
        from manualplan.trees import Tree
        return ParseOutcome(Tree(("ROOT", [("S", [("VB", [tokens[0]])]
                                           + [("NN", [w]) for w in tokens[1:]])])))


@pytest.fixture(autouse=True)
def isolated_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("MANUALPLAN_CACHE_DIR", str(tmp_path / "cache"))


@pytest.fixture
def echo(monkeypatch):
    made = []

    def fake_get_parser(name="pcfg", **options):
        made.append((name, options))
        parser = EchoParser(**options)
        made.append(parser)
        return parser

    monkeypatch.setattr(manualplan.parse, "get_parser", fake_get_parser)
    return made


def run(argv, capsys):
    code = main(["parse", *argv])
    out, err = capsys.readouterr()
    return code, out, err


def write(tmp_path, text, name="manual.txt"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return str(path)


def test_ptb_output_is_one_tree_per_sentence_and_reads_back(echo, capsys):
    code, out, err = run([str(THERMOS)], capsys)
    assert code == 0 and err == ""
    lines = out.splitlines()
    assert len(lines) == 2 and not any(line.startswith("#") for line in lines)
    trees = read_trees(out)
    assert trees[0].words() == ["Press", "the", "``", "Lock/Unlock", "''", "key", "once", "."]
    assert trees[1].label == "ROOT"


def test_pretty_output_has_title_and_sentence_comments(echo, capsys):
    code, out, _ = run([str(COFFEE), "--format", "pretty"], capsys)
    assert code == 0
    assert out.startswith("# title: How to operate\n# sentence 1 (step 1): Place the Brewer")
    assert out.count("# sentence ") == 10
    assert "# sentence 10 (step 10): Press the BREWNOW button." in out


def test_json_output_has_spans_that_point_into_the_file(echo, capsys):
    code, out, _ = run([str(THERMOS), "--format", "json"], capsys)
    assert code == 0
    text = THERMOS.read_text(encoding="utf-8")
    objects = [json.loads(line) for line in out.splitlines()]
    assert [o["index"] for o in objects] == [1, 2]
    first = objects[0]
    assert first["title"] == "Dispensing water" and first["step"] == 1 and first["marker"] == "1."
    assert text[first["span"][0]:first["span"][1]] == first["text"]
    for token in first["tokens"]:
        assert text[token["span"][0]:token["span"][1]] == token["original"]
    assert first["tokens"][2] == {"text": "``", "original": "“", "span": token_span(text, "“")}
    assert first["tree"].startswith("(ROOT ") and first["warnings"] == []
    assert first["parser"] == "echo" and first["model"] == "echo-v1"


def token_span(text, s):
    i = text.index(s)
    return [i, i + len(s)]


def test_pretokenized_input(echo, capsys, tmp_path):
    path = write(tmp_path, "Press the ( red ) key .\n\nPlace a cup\n")
    code, out, _ = run([path, "--pretokenized"], capsys)
    assert code == 0
    trees = read_trees(out)
    assert [t.words() for t in trees] == [["Press", "the", "-LRB-", "red", "-RRB-", "key", "."],
                                          ["Place", "a", "cup"]]


def test_parser_options_are_passed_on(echo, capsys):
    run([str(THERMOS), "--parser", "stanza", "--stanza-dir", "/models/stanza"], capsys)
    assert echo[0] == ("stanza", {"resources_dir": "/models/stanza"})


def test_second_run_uses_the_cache_and_no_cache_does_not(echo, capsys):
    run([str(THERMOS)], capsys)
    assert echo[1].calls == 2
    run([str(THERMOS)], capsys)
    assert echo[3].calls == 0
    run([str(THERMOS), "--no-cache"], capsys)
    assert echo[5].calls == 2


def test_fallback_sentence_warns_with_its_position_and_exits_1(echo, capsys, tmp_path):
    path = write(tmp_path, "Title line\n1. Press it.\n2. Then boom goes it.\n")
    code, out, err = run([path], capsys)
    assert code == 1
    assert len(out.splitlines()) == 2                      # every sentence still printed
    assert "(ROOT (FRAG (NN Then) (NN boom)" in out
    assert f"{path}:3:4: warning: sentence 2: the echo parser failed" in err


def test_long_sentence_warns(echo, capsys, tmp_path):
    path = write(tmp_path, "Press " + "the " * 500 + "key.")
    code, out, err = run([path], capsys)
    assert code == 1 and "503 tokens is over the echo parser's limit" in err
    assert len(read_trees(out)[0].words()) == 503


def test_untaggable_characters_warn(echo, capsys, tmp_path):
    # A control character (a private-use glyph is debris the text stage drops before parsing).
    path = write(tmp_path, "Press the \x07 key.")
    code, _, err = run([path], capsys)
    assert code == 1 and "U+0007" in err and "no tag set covers" in err


def test_odd_unicode_is_parsed_normally(echo, capsys, tmp_path):
    path = write(tmp_path, "Ｐｒｅｓｓ\u00a0the “ﬁlter” key—twice.")
    code, out, err = run([path], capsys)
    assert code == 0 and err == ""
    assert read_trees(out)[0].words() == ["Press", "the", "``", "filter", "''", "key", "--",
                                          "twice", "."]


@pytest.mark.parametrize("content, message", [
    (b"", "no sentences in {path}"),
    (b"  \n\n\t\n", "no sentences in {path}"),
    (b"Dispensing water\n", "reads as a title"),
    (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", "binary file"),
    (b"Press the caf\xe9 key.", "not valid UTF-8"),
])
def test_unusable_input_exits_2_with_a_message(echo, capsys, tmp_path, content, message):
    path = tmp_path / "manual.txt"
    path.write_bytes(content)
    code, out, err = run([str(path)], capsys)
    assert code == 2 and out == ""
    assert message.format(path=path) in err and "Traceback" not in err


def test_missing_file(echo, capsys, tmp_path):
    code, _, err = run([str(tmp_path / "nope.txt")], capsys)
    assert code == 2 and "no such file" in err


def test_console_script_reports_empty_file_without_traceback(tmp_path):
    path = tmp_path / "empty.txt"
    path.write_text("")
    result = subprocess.run([sys.executable, "-m", "manualplan.cli.main", "parse", str(path)],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 2
    assert result.stderr.strip() == f"manualplan parse: error: no sentences in {path}: the file is empty"


def test_real_pcfg_end_to_end(pcfg, capsys):
    code, out, err = run([str(THERMOS), "--no-cache"], capsys)
    assert code == 0, err
    trees = read_trees(out)
    assert len(trees) == 2 and all(t.label == "ROOT" for t in trees)
    assert ("Press", "VB") in trees[0].tagged_words()


def test_json_output_carries_a_sentences_label_and_where_it_is_written(echo, capsys, tmp_path):
    path = write(tmp_path, "Kettle\n\nCAUTION: Never open the lid while it boils.\n")
    code, out, _ = run([path, "--format", "json"], capsys)
    (line,) = [json.loads(line) for line in out.splitlines()]
    text = (tmp_path / "manual.txt").read_text(encoding="utf-8")
    assert line["label"] == "CAUTION" and text[slice(*line["label_span"])] == "CAUTION"
    assert line["text"] == "Never open the lid while it boils."
