"""Suite-wide set-up: shared data from ../shared, and a private parse cache per run."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared"

# CI sets these; a developer running plain `pytest` gets the same defaults.
os.environ.setdefault("NLTK_DATA", str(SHARED / "nltk_data"))
os.environ.setdefault("MANUALPLAN_DRAKE_MODELS", str(SHARED / "drake_models"))
os.environ.setdefault("OMP_NUM_THREADS", "1")


@pytest.fixture(scope="session", autouse=True)
def private_parse_cache(tmp_path_factory):
    """Never read or write the user's own parse cache from the tests."""
    previous = os.environ.get("MANUALPLAN_CACHE_DIR")
    os.environ["MANUALPLAN_CACHE_DIR"] = str(tmp_path_factory.mktemp("parse-cache"))
    yield
    if previous is None:
        os.environ.pop("MANUALPLAN_CACHE_DIR", None)
    else:
        os.environ["MANUALPLAN_CACHE_DIR"] = previous


@pytest.fixture(scope="session")
def shipped_rules():
    """The shipped rule set (`rules/`), loaded once."""
    from manualplan.data import rules_dir
    from manualplan.rules import load_rules
    return load_rules(rules_dir())


@pytest.fixture
def stdin(monkeypatch):
    """`stdin(b"...")` makes the bytes the process's standard input."""
    import io
    import sys

    def feed(data: bytes):
        monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(data), encoding="utf-8"))
    return feed


@pytest.fixture(scope="session")
def sample_trees():
    """120 trees of the instruction treebank's test split plus three odd shapes (an empty
    node, a unary chain, a lone label): real input for checking fast paths against plain ones."""
    from manualplan.trees.tree import Tree
    from tests.support import instruction_test_trees
    return instruction_test_trees(120) + [
        Tree.from_ptb(s) for s in ("(A (B x) (C))", "(X (Y (Z w)))", "(W)")]


STAGES = ("text", "trees", "parse", "rules", "plan", "sim", "cli", "api", "packaging", "hostile")


def pytest_collection_modifyitems(config, items):
    """Each test is marked with its stage folder, so `pytest -m rules` runs one stage."""
    for item in items:
        parts = item.path.relative_to(config.rootpath).parts
        if len(parts) > 2 and parts[0] == "tests" and parts[1] in STAGES:
            item.add_marker(parts[1])
