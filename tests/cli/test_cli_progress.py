"""Progress shows on stderr when that is a terminal, never in stdout, a pipe or a log, and
`--quiet` turns it off (the simulator's step-by-step display: tests/sim/test_sim_cli.py)."""

from __future__ import annotations

import shutil

import pytest

from manualplan.cli.main import main
from tests.support import DATA, run_on_terminal


@pytest.fixture(scope="module")
def two_manuals(tmp_path_factory):
    folder = tmp_path_factory.mktemp("manuals")
    for name in ("paper_text1", "kettle"):
        for suffix in (".txt", ".expected.yaml"):
            shutil.copy(DATA / "manuals" / f"{name}{suffix}", folder)
    return folder


def test_progress_is_drawn_on_a_terminal_and_nowhere_else(two_manuals):
    code, out, shown = run_on_terminal(["eval-compile", two_manuals])
    assert code == 0
    assert f"compiling {two_manuals.name}" in shown and "/2" in shown
    assert out.startswith("manual ") and "\x1b" not in out and "compiling" not in out
    assert "steps: precision" in out


def test_quiet_draws_nothing(two_manuals):
    code, out, shown = run_on_terminal(["eval-compile", two_manuals, "--quiet"])
    assert code == 0 and shown == "" and "steps: precision" in out


def test_no_progress_when_stderr_is_not_a_terminal(two_manuals, capsys):
    assert main(["eval-compile", str(two_manuals)]) == 0
    out, err = capsys.readouterr()
    assert err == "" and "steps: precision" in out
