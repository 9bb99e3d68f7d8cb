"""`manualplan doctor`: what it reports found, that a missing required piece fails it with the
command that gets the piece, that `--need` makes a feature's pieces required, and that it
never goes to the network."""

from __future__ import annotations

import json
import socket

import pytest

import manualplan.data
from manualplan import __version__
from manualplan.cli.main import main
from manualplan.parse.pcfg import PcfgParser
from tests.support import DRAKE_MODELS, has_wsj


@pytest.fixture(autouse=True)
def offline(monkeypatch):
    """Any attempt to reach the network fails the test."""
    def refuse(*args, **kwargs):
        raise AssertionError(f"doctor tried to connect to {args}")
    monkeypatch.setattr(socket.socket, "connect", refuse)
    monkeypatch.setattr(socket, "create_connection", refuse)


def doctor(capsys, *argv) -> tuple[int, str]:
    code = main(["doctor", *argv])
    return code, capsys.readouterr().out


def test_versions_and_what_is_found(capsys):
    if not (DRAKE_MODELS / "pr2_description").is_dir() or not has_wsj():
        pytest.skip("needs ../shared's drake_models and WSJ sample to find everything")
    code, out = doctor(capsys, "--need", "simulate", "--need", "train")
    assert code == 0, out
    assert f"manualplan    {__version__} (" in out
    assert f"parser model  {PcfgParser.default_model_id()}" in out
    assert "drake         1." in out and "stanza" in out
    for piece in ("package lark:", "package rich:", "shipped rules: ", "verb lexicon: ",
                  "drake_models (the PR2):", "nltk WSJ sample (treebank):"):
        assert f"ok       {piece}" in out
    assert "all required pieces found" in out


def test_a_missing_required_piece_fails_with_the_command_that_gets_it(tmp_path, monkeypatch,
                                                                      capsys):
    monkeypatch.setattr(manualplan.data, "rules_dir", lambda: tmp_path)
    code, out = doctor(capsys)
    assert code == 1
    line = next(line for line in out.splitlines() if "shipped rules" in line)
    assert line.startswith("MISSING  shipped rules: ") and "no .rules files" in line
    fix = out.splitlines()[out.splitlines().index(line) + 1]
    assert "get it: " in fix and "pip install --force-reinstall --no-deps manualplan" in fix
    assert "MISSING  verb lexicon: " in out         # it lives in the rules' folder too
    assert "2 required pieces missing" in out


def test_need_makes_a_features_pieces_required(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("MANUALPLAN_DRAKE_MODELS", str(tmp_path))    # no PR2 in there
    code, out = doctor(capsys)
    assert code == 0 and "absent   drake_models (the PR2): " in out
    code, out = doctor(capsys, "--need", "simulate")
    assert code == 1 and "MISSING  drake_models (the PR2): " in out
    assert "PackageMap().GetPath('drake_models')" in out and "MANUALPLAN_DRAKE_MODELS=DIR" in out


def test_json_lists_every_finding(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("STANZA_RESOURCES_DIR", str(tmp_path))        # no stanza model there
    code, out = doctor(capsys, "--json", "--need", "stanza")
    report = json.loads(out)
    assert code == 1 and report["ok"] is False
    assert report["versions"]["manualplan"].startswith(__version__)
    model = next(f for f in report["findings"] if f["piece"] == "stanza English model")
    if report["versions"]["stanza"] == "not installed":
        pytest.skip("stanza is not installed: its model is not looked for")
    assert model["found"] is False and model["required"] is True
    assert f"model_dir='{tmp_path}'" in model["fix"] and "stanza.download('en'" in model["fix"]
