"""`-` reads standard input, with the same checks as a file and named `<stdin>` in messages:
trees in every tree command, manuals in compile, parse and simulate."""

import json
import subprocess
import sys

import pytest

from manualplan.cli.main import main
from tests.support import DATA, REPO


@pytest.fixture
def script(tmp_path):
    path = tmp_path / "relabel.ts"
    path.write_text("B=b\n\nrelabel b X\n", encoding="utf-8")
    return str(path)


COMMANDS = {
    "match": lambda script: ["match", "B", "-"],
    "surgery": lambda script: ["surgery", script, "-"],
    "trace": lambda script: ["rules", "trace", "rules", "-"],
}


@pytest.mark.parametrize("command", COMMANDS)
def test_trees_from_stdin(command, stdin, script, capsys):
    stdin(b"(A (B 1)) (A (C 2))")
    assert main(COMMANDS[command](script)) == 0
    out = capsys.readouterr().out
    assert out.strip()


@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize("data, message", [(b"", "no trees"), (b"\xff(A)", "not valid UTF-8"),
                                           (b"(A (B 1)", "unbalanced '('")])
def test_bad_stdin_is_a_clear_error(command, stdin, script, capsys, data, message):
    stdin(data)
    assert main(COMMANDS[command](script)) == 2
    err = capsys.readouterr().err
    assert message in err and "<stdin>" in err and "Traceback" not in err


def test_empty_brackets_inside_a_tree_are_an_error(stdin, capsys):
    stdin(b"(A () (B 1))")
    assert main(["match", "B", "-"]) == 2
    assert "<stdin>:1:4: error: empty brackets '()'" in capsys.readouterr().err


MANUAL = "Dispensing water\n1. Press it firmly.\n2. Press the Lock/Unlock key.\n".encode()


def test_compile_reads_a_manual_from_stdin(stdin, capsys):
    stdin(MANUAL)
    assert main(["compile", "-", "--format", "json"]) == 1    # "it" has no antecedent
    plan = json.loads(capsys.readouterr().out)
    assert plan["source"] == "<stdin>" and plan["title"] == "Dispensing water"
    assert [s["object"]["head"] for s in plan["steps"]] == ["it", "key"]
    stdin(MANUAL)
    assert main(["compile", "-"]) == 1
    # The table's diagnostics point into standard input, as they point into a file.
    assert "<stdin>:2:4: error: sentence 1: 'it' refers" in capsys.readouterr().out


def test_parse_reads_a_manual_from_stdin(stdin, capsys):
    stdin(MANUAL)
    assert main(["parse", "-", "--format", "json"]) == 0
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [(o["source"], o["index"]) for o in lines] == [("<stdin>", 1), ("<stdin>", 2)]
    stdin(b"Press the ( red ) key .\n")
    assert main(["parse", "-", "--pretokenized"]) == 0
    assert "(-LRB- -LRB-)" in capsys.readouterr().out


def test_simulate_reads_a_plan_or_a_manual_from_stdin(stdin, capsys):
    plan = json.loads((DATA / "plans/text1.json").read_text(encoding="utf-8"))
    plan["steps"][0]["object"] = {"head": "toaster", "modifiers": [], "text": "the toaster"}
    stdin(json.dumps(plan).encode())
    assert main(["simulate", "-", "--world", "thermos_pot"]) == 2
    assert "toaster" in capsys.readouterr().err.lower()     # read as a plan, checked
    stdin(b"Press the toaster button.\n")
    assert main(["simulate", "-", "--world", "thermos_pot"]) == 2
    err = capsys.readouterr().err                            # compiled, then checked
    assert "toaster" in err and "Lock/Unlock key" in err     # the candidates are listed
    stdin(b'{"schema": "manualplan.plan/1",\n "steps": [,]}')
    assert main(["simulate", "-", "--world", "thermos_pot"]) == 2
    assert "<stdin>:2:12: error: not valid JSON: Expecting value" in capsys.readouterr().err


@pytest.mark.parametrize("command", [["compile", "-"], ["parse", "-"],
                                     ["simulate", "-", "--world", "thermos_pot"]])
@pytest.mark.parametrize("data, message", [
    (b"", "no sentences in <stdin>: the input is empty"),
    (b"Press the key.\x00\x01", "<stdin>: looks like a binary file"),
    (b"Press the \xe9 key.", "<stdin>:1:11: error: not valid UTF-8 (byte 0xe9)"),
    (b"Dispensing water\n", "no sentences in <stdin>: its only line, 'Dispensing water', "
                            "reads as a title")])
def test_bad_manual_on_stdin_is_a_clear_error(command, data, message, stdin, capsys):
    stdin(data)
    assert main(command) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_compile_from_a_pipe():
    # The issue's own command, through a real pipe.
    done = subprocess.run([sys.executable, "-m", "manualplan", "compile", "-"],
                          input="Press the red button.\n", capture_output=True, text=True,
                          cwd=REPO, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[2].split() == ["1", "press", "red", "button"]


def test_a_terminal_on_stdin_is_told_how_to_end_it(stdin, monkeypatch, capsys):
    import sys
    stdin(b"Press the red button.\n")
    monkeypatch.setattr(sys.stdin, "isatty", lambda: True)
    assert main(["compile", "-"]) == 0
    out, err = capsys.readouterr()
    assert err == "reading standard input (end it with Ctrl-D)\n" and "button" in out
