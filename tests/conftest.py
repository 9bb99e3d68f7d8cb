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
