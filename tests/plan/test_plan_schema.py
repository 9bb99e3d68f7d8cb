"""The published schema is the one the model generates, and the model is its one source:
a field added to a dataclass reaches the writer, the reader and the schema."""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Annotated, Literal

import jsonschema
import pytest

from manualplan.errors import ManualplanError
from manualplan.plan import schema
from manualplan.plan.jsonform import Json, decode, encode, record_schema, written_when_set
from manualplan.plan.model import ActionKind, Plan, plan_schema
from tests.support import DATA


def test_committed_schema_is_the_generated_one():
    committed = schema.SCHEMA_PATH.read_text(encoding="utf-8")
    assert committed == schema.schema_text(), (
        f"{schema.SCHEMA_PATH} differs from what plan/model.py generates: "
        f"run `{schema.REGENERATE}` and commit the file")


def test_schema_kinds_are_the_action_kinds():
    committed = json.loads(schema.SCHEMA_PATH.read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(committed)
    assert committed["$id"] == "manualplan.plan/2"
    assert committed["$defs"]["kind"]["enum"] == [kind.value for kind in ActionKind]
    assert committed["properties"]["steps"]["items"]["properties"]["kind"] == {
        "$ref": "#/$defs/kind"}


def test_check_command_names_the_regenerate_command(tmp_path, monkeypatch, capsys):
    stale = tmp_path / "plan.schema.json"
    stale.write_text("{}\n", encoding="utf-8")
    monkeypatch.setattr(schema, "SCHEMA_PATH", stale)
    assert schema.main(["--check"]) == 1
    assert "run `python -m manualplan.plan.schema`" in capsys.readouterr().err
    assert schema.main([]) == 0
    assert schema.main(["--check"]) == 0
    assert json.loads(stale.read_text(encoding="utf-8")) == plan_schema()


@dataclass(frozen=True)
class Reading:
    """A record as later work will add them: an enum with a default, an optional amount."""

    action: str
    mood: Literal["imperative", "warning"] = "imperative"
    amount: Annotated[int, Json(minimum=0, noun="an amount")] | None = written_when_set()


def test_a_new_field_reaches_writer_reader_and_schema():
    assert encode(Reading("pour")) == {"action": "pour", "mood": "imperative"}
    assert encode(Reading("pour", "warning", 2)) == {"action": "pour", "mood": "warning",
                                                      "amount": 2}
    assert decode(Reading, {"action": "pour", "amount": 2}, "r") == Reading("pour", amount=2)
    assert record_schema(Reading, {}) == {
        "type": "object", "required": ["action", "mood"], "additionalProperties": False,
        "properties": {"action": {"type": "string"},
                       "mood": {"enum": ["imperative", "warning"]},
                       "amount": {"type": ["integer", "null"], "minimum": 0}}}
    with pytest.raises(ManualplanError, match=r"^malformed plan: r\.mood: unknown mood 'calm'"):
        decode(Reading, {"action": "pour", "mood": "calm"}, "r")
    with pytest.raises(ManualplanError, match=r"r\.amount: expected an amount of 0 or more"):
        decode(Reading, {"action": "pour", "amount": -1}, "r")


def _text1() -> dict:
    return json.loads((DATA / "plans" / "text1.json").read_text(encoding="utf-8"))


def _set(path: str, value):
    def change(plan):
        *parents, last = path.split("/")
        for key in parents:
            plan = plan[int(key) if key.isdigit() else key]
        plan[int(last) if last.isdigit() else last] = value
    return change


# Plans the schema refuses that the reader once read into nonsense (a span of words, an
# empty object as "no object"); now they name the bad value.
@pytest.mark.parametrize("change, message", [
    (_set("steps/0/span", ["a", "b"]), "steps[0].span[0]: expected an integer, got \"a\""),
    (_set("steps/0/span", [4]), "steps[0].span: expected a list of 2 items, got [4]"),
    (_set("steps/0/sentence", 0), "steps[0].sentence: expected a sentence number of 1 or more"),
    (_set("steps/0/object", {}), "steps[0].object: missing field 'head'"),
    (_set("sentences/0/span", [3, -1]), "sentences[0].span[1]: expected a character offset of 0"),
    (_set("title", 42), "title: expected a string or null, got 42"),
    # Once read as "7": the schema says a string, and issue 11 asked the reader to agree.
    (_set("steps/0/id", 7), "steps[0].id: expected a string, got 7"),
    (_set("parser", {"name": 1, "model": ""}), "parser.name: expected a string, got 1"),
    (_set("constraints", [{"sentence": 1, "kind": "allow", "action": "open"}]),
     "constraints[0].kind: unknown kind 'allow'; expected one of forbid"),
])
def test_reader_refuses_what_the_schema_refuses(change, message):
    plan = _text1()
    change(plan)
    assert not jsonschema.Draft202012Validator(plan_schema()).is_valid(plan)
    with pytest.raises(ManualplanError) as info:
        Plan.from_json(plan)
    assert str(info.value).startswith(f"malformed plan: {message}")


def test_hand_written_leniencies_stay():
    # A plan written by hand may leave out what has a default.
    plan = _text1()
    for key in ("kind", "verb", "implied", "rule", "times", "condition"):
        del plan["steps"][1][key]
    plan["steps"][2]["span"] = None
    read = Plan.from_json(plan)
    assert (read.steps[1].kind, read.steps[1].times, read.steps[1].condition) == (
        ActionKind.OTHER, 1, None)
    assert read.steps[2].span is None
