"""Fixtures of the hostile-input cases (issue 11): small valid inputs to break."""

from __future__ import annotations

import json

import pytest

from tests.support import DATA


@pytest.fixture
def text1_plan() -> dict:
    """The hand-written plan of the method's Text 1, as JSON data to break."""
    return json.loads((DATA / "plans" / "text1.json").read_text(encoding="utf-8"))
