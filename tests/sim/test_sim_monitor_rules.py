"""Without physics: what each prohibition watches in a world (or why it cannot), which mode a
condition names, where a knob's settings put a turn, the manifest's settings and modes read
and checked, and the report's prohibitions in its table and schema."""

from __future__ import annotations

import math
import re

import jsonschema
import pytest

from manualplan.errors import SourceError
from manualplan.plan.model import (ActionKind, Condition, Constraint, Location, ObjectRef, Plan,
                                   Setting, Step)
from manualplan.sim.executor import check_plan
from manualplan.sim.monitors import (ConstraintReport, Verdict, Violation, mode_for, watch_for,
                                     _Contact, _Crossed, _Enters, _Leaves, _Pressed, _Turned,
                                     _Unwatchable)
from manualplan.sim.primitives.turn import QUARTER_TURN, turn_goal
from manualplan.sim.report import Report, StepReport, Status, report_schema
from manualplan.sim.world import SettingError, load_world, parse_world
from tests.sim.support import world_file


@pytest.fixture(scope="module")
def worlds():
    return {name: load_world(world_file(name))
            for name in ("thermos_pot", "microwave", "coffee_maker")}


def forbid(action, kind, head, mods=(), *, location=None, condition=None) -> Constraint:
    loc = Location(location[0], ObjectRef(location[1])) if location else None
    return Constraint(1, "forbid", action, ObjectRef(head, tuple(mods)), location=loc,
                      action_kind=ActionKind(kind),
                      condition=Condition.from_text(condition) if condition else None)


@pytest.mark.parametrize("world, constraint, watch", [
    ("thermos_pot", forbid("touch", "press", "key", ("Push",)), _Contact),
    ("thermos_pot", forbid("press", "press", "key", ("Push",)), _Pressed),
    ("thermos_pot", forbid("press", "press", "lid"), _Contact),       # not a button: touching it
    ("thermos_pot", forbid("open", "open", "lid"), _Crossed),
    ("microwave", forbid("turn", "turn", "knob", ("timer",)), _Turned),
    ("microwave", forbid("put", "place", "cup", location=("in", "microwave")), _Enters),
    ("coffee_maker", forbid("remove", "remove", "K-Cup"), _Leaves),
])
def test_what_a_prohibition_watches(worlds, world, constraint, watch):
    assert type(watch_for(constraint, worlds[world], None)) is watch


@pytest.mark.parametrize("world, constraint, reason", [
    ("thermos_pot", forbid("fill", "fill", "pot", ("thermos",)), "no liquids in the scene"),
    ("thermos_pot", forbid("immerse", "other", "pot", ("thermos",)),
     "'immerse' is nothing the simulator models"),
    ("thermos_pot", forbid("plug", "plug", "lead", ("extension",)), "no cable or outlet"),
    ("thermos_pot", forbid("touch", "press", "surfaces", ("hot",)),
     "this world has no 'hot surfaces'"),
    ("coffee_maker", forbid("remove", "remove", "sheet", ("protective",)), "not modelled"),
    ("microwave", forbid("put", "place", "cup"), "does not say where the cup must not go"),
    ("microwave", forbid("put", "place", "cup", location=("on", "roof")),
     "this world has no place 'on the roof'"),
    ("microwave", forbid("remove", "remove", "door"), "hinge here: it cannot be taken away"),
])
def test_what_cannot_be_watched_says_why(worlds, world, constraint, reason):
    found = watch_for(constraint, worlds[world], None)
    assert isinstance(found, _Unwatchable) and reason in found.reason


def test_a_condition_is_watched_through_the_mode_it_names(worlds):
    microwave = worlds["microwave"]
    for text in ("during cooking", "while the oven is in operation", "while it is running"):
        assert mode_for(forbid("open", "open", "door", condition=text), microwave).name == "cooking"
    unknown = mode_for(forbid("open", "open", "door", condition="while brewing"), microwave)
    assert unknown.reason == "this world does not model 'while brewing' (its modes: cooking)"
    none = mode_for(forbid("open", "open", "lid", condition="while boiling"), worlds["thermos_pot"])
    assert "(it has no modes)" in none.reason
    assert mode_for(forbid("open", "open", "door"), microwave) is None


# -- knob settings ------------------------------------------------------------------------------

def test_a_position_on_the_scale_is_an_angle_on_the_knob(worlds):
    settings = worlds["microwave"].element("timer knob").knob.settings
    two = Setting("to 2 minutes", "to", value=2.0, unit="minute")
    goal = turn_goal(two, settings, 0.1, (0.0, 4.7), clockwise=1.0)
    assert goal.target == pytest.approx(0.3) and goal.delta == pytest.approx(0.2)
    thirty_s = Setting("to 30 seconds", "to", value=30.0, unit="second")
    assert turn_goal(thirty_s, settings, 0.0, (0.0, 4.7), 1.0).target == pytest.approx(0.075)
    off = Setting("to OFF", "to", label="off")
    assert turn_goal(off, settings, 1.0, (0.0, 4.7), 1.0).delta == pytest.approx(-1.0)


def test_angles_directions_and_stops(worlds):
    settings = worlds["microwave"].element("timer knob").knob.settings
    assert turn_goal(None, settings, 0.0, (0.0, 4.7), 1.0).delta == pytest.approx(QUARTER_TURN)
    ccw = Setting("counterclockwise", "by", direction="counterclockwise")
    assert turn_goal(ccw, settings, 2.0, (0.0, 4.7), clockwise=-1.0).delta == pytest.approx(
        QUARTER_TURN)                               # counterclockwise is positive on this knob
    fully = turn_goal(Setting("fully", "fully"), settings, 1.0, (0.0, 4.7), 1.0)
    assert fully.target == pytest.approx(4.65)
    with pytest.raises(SettingError, match="would pass its stop"):
        turn_goal(Setting("half a turn", "by", angle=math.pi), settings, 4.0, (0.0, 4.7), 1.0)


@pytest.mark.parametrize("setting, message", [
    (Setting("to MAX", "to", label="max"), "no setting 'to MAX' on it; it offers 0–30 minutes, off"),
    (Setting("to 45 minutes", "to", value=45.0, unit="minute"), "it offers 0–30 minutes"),
    (Setting("to 180 °C", "to", value=180.0, unit="°C"), "no setting 'to 180 °C'"),
    (Setting("to the desired time", "to"), "names no position to turn to"),
])
def test_a_setting_the_knob_cannot_honour_is_named(worlds, setting, message):
    settings = worlds["microwave"].element("timer knob").knob.settings
    with pytest.raises(SettingError, match=message):
        turn_goal(setting, settings, 0.0, (0.0, 4.7), 1.0)


def test_the_plan_check_refuses_a_position_the_knob_lacks_before_anything_moves(worlds):
    step = Step(id="5.1", sentence=5, action="turn", kind=ActionKind.TURN,
                object=ObjectRef("knob", ("timer",)),
                setting=Setting("to MAX", "to", label="max"))
    plan = Plan(source="<test>", title=None, steps=(step,))
    with pytest.raises(SettingError, match=r"step 5\.1: the timer knob cannot be turned to MAX"):
        check_plan(worlds["microwave"], plan)
    check_plan(worlds["microwave"], plan, skip_unknown=True)     # then skipped when it comes


WORLD = """directives:
- add_model: {{name: microwave, file: package://manualplan/microwave.sdf}}
manualplan:
  {modes}elements:
  - name: knob
    kind: knob
    model: microwave
    body: timer_knob
    knob: {{joint: timer_knob_joint, handle: {{frame: knob_grasp}}, settings: {settings}}}
  - name: door
    kind: hinge
    model: microwave
    body: door
    hinge: {{joint: door_hinge, open_threshold: 1.0, closed_threshold: 0.05}}
"""


@pytest.mark.parametrize("settings, modes, message", [
    ("{scale: {from: [0, 0], to: [0, 1]}}", "", "a scale's two ends must have different values"),
    ("{scale: {from: [0], to: [30, 4.5]}}", "", "scale 'from' must be [value, angle in rad]"),
    ("{off: zero}", "", "setting 'off' must be a number"),
    ("{off: 0}", "modes: {cooking: {starts: door}}\n  ", "the door is hinge, it has no press"),
    ("{off: 0}", "modes: {cooking: {starts: knob}}\n  ", "the knob is knob, it has no press"),
    ("{off: 0}", "modes: {cooking: {starts: start}}\n  ", "no element named 'start'"),
    ("{off: 0}", "modes: {cooking: {stops: [door]}}\n  ", "mode 'cooking' lacks 'starts'"),
])
def test_bad_settings_and_modes_are_positioned_errors(settings, modes, message):
    with pytest.raises(SourceError, match=re.escape(message)) as e:
        parse_world(WORLD.format(settings=settings, modes=modes), world_file("microwave"))
    assert e.value.line > 1


# -- the report -----------------------------------------------------------------------------------

def test_a_violated_prohibition_fails_the_run_and_shows_in_table_and_schema():
    violated = ConstraintReport(
        1, "Do not touch the Push key.", "touch the Push key", Verdict.VIOLATED,
        "contact between the robot and the Push key", samples=40, violations=7,
        violation=Violation("2.1", 3.42, "contact force 2.10 N between the robot's "
                            "r_gripper_l_finger_tip_link and the Push key",
                            {"force_n": 2.1, "robot_body": "r_gripper_l_finger_tip_link"}))
    unwatchable = ConstraintReport(2, "Never fill above MAX.", "fill the pot",
                                   Verdict.NOT_MONITORABLE, "",
                                   reason="filling with water is not simulated")
    step = StepReport("2.1", "press", "press", "Push key", False, Status.DONE, "pressed",
                      sim_time=1200.5, wall_time=2.0, fast_forwarded=1199.0,
                      schedule="once a week")
    report = Report.of("<test>", "thermos_pot", (step,), constraints=(violated, unwatchable))
    assert not report.ok and report.real_time_factor == pytest.approx(0.75)
    table = report.to_table()
    assert "sentence 1: violated: Do not touch the Push key." in table
    assert "during step 2.1, at 3.42 s: contact force 2.10 N" in table
    assert "not monitorable: filling with water is not simulated" in table
    assert "step 2.1 press: once a week" in table and "1199 s of it fast-forwarded" in table
    data = report.to_json()
    jsonschema.validate(data, report_schema())
    assert data["constraints"][0]["violation"]["step"] == "2.1"
    assert data["constraints"][1] == {
        "sentence": 2, "text": "Never fill above MAX.", "forbids": "fill the pot",
        "verdict": "not monitorable", "watched": "", "samples": 0, "violations": 0,
        "reason": "filling with water is not simulated"}
