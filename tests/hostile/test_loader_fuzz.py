"""Fuzzing the plan loader and the world loader: any text gives a plan (a world) or clear,
positioned errors, never a crash, as the pattern, tree and rule-file fuzz suites do for theirs.

Inputs are valid files broken in one place (a value replaced, a key dropped or added), JSON
and YAML values of any shape and nesting, and token soup.
"""

from __future__ import annotations

import copy
import json
from pathlib import Path

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from manualplan.errors import ManualplanError, SourceError, SourceErrors
from manualplan.data import shipped_worlds
from manualplan.plan.model import Plan
from manualplan.plan.reading import plan_from_text
from manualplan.sim.world.reader import parse_world
from tests.support import DATA

SETTINGS = settings(max_examples=150, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])
# A world file is ~200 lines of pure-Python YAML each way: fewer examples, same kinds.
WORLD_SETTINGS = settings(SETTINGS, max_examples=50)
PLAN = json.loads((DATA / "plans" / "text1.json").read_text(encoding="utf-8"))
WORLD_PATH = shipped_worlds()["thermos_pot"]
WORLD = yaml.safe_load(WORLD_PATH.read_text(encoding="utf-8"))

scalars = st.one_of(st.none(), st.booleans(), st.integers(-2**70, 2**70),
                    st.floats(allow_nan=False), st.text(max_size=12))
json_values = st.recursive(
    scalars, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                     st.dictionaries(st.text(max_size=8), inner, max_size=4)),
    max_leaves=20)


def _paths(value, prefix=()):
    """Every path into `value` (keys and indexes), the root first."""
    yield prefix
    if isinstance(value, dict):
        for key, item in value.items():
            yield from _paths(item, (*prefix, key))
    elif isinstance(value, list):
        for i, item in enumerate(value):
            yield from _paths(item, (*prefix, i))


def _broken(data, choice: int, action: str, new):
    """`data` with one place changed: its value replaced, its key dropped, or a key added."""
    data = copy.deepcopy(data)
    paths = list(_paths(data))[1:]
    *parents, last = paths[choice % len(paths)]
    holder = data
    for key in parents:
        holder = holder[key]
    if action == "replace":
        holder[last] = new
    elif action == "drop":
        del holder[last]
    elif isinstance(holder, dict):
        holder["zz_added"] = new
    else:
        holder.append(new)
    return data


def _check_positions(error: ManualplanError, text: str) -> None:
    errors = error.errors if isinstance(error, SourceErrors) else [error]
    lines = max(1, len(text.split("\n")))
    for e in errors:
        if isinstance(e, SourceError):
            assert 1 <= e.line <= lines and e.column >= 1, str(e)
            assert str(e).startswith(f"{e.source}:{e.line}:{e.column}: error: ")


def _load_plan(text: str) -> None:
    try:
        plan = plan_from_text(text, "fuzz.json")
    except ManualplanError as e:
        _check_positions(e, text)
        return
    assert isinstance(plan, Plan)
    assert Plan.from_json(plan.to_json()) == plan      # what was read writes back the same


@SETTINGS
@given(st.integers(0, 10_000), st.sampled_from(["replace", "drop", "add"]), json_values)
def test_a_plan_broken_in_one_place(choice, action, new):
    _load_plan(json.dumps(_broken(PLAN, choice, action, new), indent=2))


@SETTINGS
@given(json_values)
def test_any_json_value_as_a_plan(value):
    _load_plan(json.dumps(value))
    _load_plan(json.dumps({"schema": "manualplan.plan/1", "steps": value}))


PLAN_TOKENS = ['{', '}', '[', ']', ',', ':', '"schema"', '"manualplan.plan/1"', '"steps"',
               '"id"', '"action"', '"press"', '1', '-1', '1e999', 'null', 'true', '"\\u0000"',
               '"\\ud800"', ' ', '\n', '\t', '"', '\\', 'NaN', '\x00', 'é']


@SETTINGS
@given(st.lists(st.sampled_from(PLAN_TOKENS), max_size=80).map("".join))
def test_plan_token_soup(text):
    _load_plan(text)


def _load_world(text: str) -> None:
    try:
        parse_world(text, Path("fuzz.yaml"))
    except ManualplanError as e:
        _check_positions(e, text)


@WORLD_SETTINGS
@given(st.integers(0, 10_000), st.sampled_from(["replace", "drop", "add"]), json_values)
def test_a_world_broken_in_one_place(choice, action, new):
    _load_world(yaml.safe_dump(_broken(WORLD, choice, action, new), sort_keys=False))


WORLD_TOKENS = ["directives:", "manualplan:", "elements:", "regions:", "- ", "  ", "\n",
                "add_model:", "{name: cup, file: package://manualplan/cup.sdf}", "name: ",
                "kind: button", "model: cup", "body: cup", "[", "]", "{", "}", ",", ":",
                "&a ", "*a", "!!python/object:os.system", "'", '"', "#", "?", "|", ">",
                "file:///etc/passwd", "package://manualplan/../x.sdf", "1e999", "é", "\t"]


@SETTINGS
@given(st.lists(st.sampled_from(WORLD_TOKENS), max_size=60).map("".join))
def test_world_token_soup(text):
    _load_world(text)
