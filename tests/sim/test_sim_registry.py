"""The primitive registry: which primitive carries out which step, how a new module is found,
and what it refuses. No simulation: primitives are chosen on manifest elements alone."""

from __future__ import annotations

import importlib
import sys
import textwrap
from pathlib import Path

import pytest

from manualplan.errors import ManualplanError
from manualplan.plan.model import ActionKind, Step
from manualplan.sim.primitives import Effect, Gripper, Primitive, Task
from manualplan.sim.primitives.hinge import MoveJoint, contact_for
from manualplan.sim.primitives.pick_place import PickUp, PutDown, enters_from_above
from manualplan.sim.primitives.press import PressButton
from manualplan.sim.primitives.registry import (
    NOT_SIMULATED,
    collect,
    package_modules,
    registry,
)
from manualplan.sim.primitives.turn import TurnKnob
from manualplan.sim.world import load_world, parse_world
from tests.sim.support import world_file


def chosen(kind: str, element) -> type | None:
    primitive = registry().choose(ActionKind(kind), element)
    return type(primitive) if primitive else None


def test_each_kind_goes_to_its_primitive():
    w = load_world(world_file("coffee_maker"))
    button, cup = w.element("BREWNOW button"), w.element("coffee cup")
    cover = w.element("Hot Water Tank cover")
    knob = load_world(world_file("microwave")).element("timer knob")
    assert chosen("press", button) is chosen("push", button) is PressButton
    assert chosen("pick", cup) is chosen("remove", cup) is PickUp
    assert chosen("place", cup) is chosen("insert", cup) is PutDown
    assert {chosen(k, cover) for k in ("open", "close", "lower")} == {MoveJoint}
    assert chosen("turn", knob) is TurnKnob


def test_lift_is_decided_by_the_element():
    w = load_world(world_file("coffee_maker"))
    assert chosen("lift", w.element("front facing")) is MoveJoint     # a lift part: its joint
    assert chosen("lift", w.element("coffee cup")) is PickUp          # graspable: picked up
    assert chosen("lift", w.element("BREWNOW button")) is None        # nothing to lift it by
    assert chosen("press", w.element("coffee cup")) is None


def test_every_kind_is_carried_out_or_skipped_with_a_reason():
    r = registry()
    for kind in ActionKind:
        if not r.for_kind(kind):
            assert r.not_simulated(kind)
        else:
            assert kind not in NOT_SIMULATED
    assert "not simulated" in r.not_simulated(ActionKind.FILL)


class Pour(Primitive):
    kinds = (ActionKind.POUR,)
    affordances = ("grasps",)

    def run(self, task):
        return Effect(False)


class Squeeze(Primitive):
    kinds = (ActionKind.PRESS,)
    affordances = ("press",)

    def run(self, task):
        return Effect(False)


def module_with(*primitives):
    module = type(sys)("fake_primitives")
    module.PRIMITIVES = primitives
    return module


def test_a_kind_with_a_reason_to_skip_cannot_also_be_claimed():
    with pytest.raises(ManualplanError, match="remove its entry from NOT_SIMULATED"):
        collect([module_with(Pour())])


def test_two_primitives_cannot_share_a_kind_through_one_affordance():
    with pytest.raises(ManualplanError, match="both carry out 'press' through 'press'"):
        collect(package_modules(importlib.import_module("manualplan.sim.primitives"))
                + [module_with(Squeeze())])


def test_a_primitive_must_name_affordances_elements_have():
    class Sniff(Primitive):
        kinds = (ActionKind.TURN,)
        affordances = ("smell",)

        def run(self, task):
            return Effect(False)

    with pytest.raises(ManualplanError, match="no element affordance \\['smell'\\]"):
        collect([module_with(Sniff())])


def test_a_new_module_in_the_package_is_registered(tmp_path, monkeypatch):
    package = tmp_path / "more_primitives"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "wiggle.py").write_text(textwrap.dedent("""\
        from manualplan.plan.model import ActionKind
        from manualplan.sim.primitives import Effect, Primitive

        class Wiggle(Primitive):
            kinds = (ActionKind.OTHER,)
            affordances = ("knob",)

            def run(self, task):
                return Effect(True, {}, "wiggled")

        PRIMITIVES = (Wiggle(),)
        """))
    (package / "helpers.py").write_text("X = 1\n")          # a module without primitives
    monkeypatch.syspath_prepend(str(tmp_path))
    found = collect(package_modules(importlib.import_module("more_primitives")))
    (wiggle,) = found.primitives
    assert found.for_kind(ActionKind.OTHER) == (wiggle,)
    knob = load_world(world_file("microwave")).element("timer knob")
    assert found.choose(ActionKind.OTHER, knob) is wiggle


# ---------------------------------------------------------------- what a part is moved by


def cover_with(*, handle: bool, push: bool):
    text = world_file("test_lift").read_text(encoding="utf-8")
    if not handle:
        text = text.replace("      handle: {frame: tank_cover_handle_grasp, approach: [1, 0, 0]}\n",
                            "")
    if not push:
        text = text.replace("      push: {point: tank_cover_push_point, direction: [1, 0, 0]}\n",
                            "")
    return parse_world(text, Path("w.yaml")).element("Hot Water Tank cover").hinge


def test_only_a_receptacle_or_an_appliances_cavity_is_entered_from_above():
    w = load_world(world_file("coffee_maker"))
    housing, area = w.element("K-Cup Assembly Housing"), w.element("dispense area")
    oven = load_world(world_file("microwave")).element("microwave oven")
    assert enters_from_above("into", housing.kind) and enters_from_above("in", oven.kind)
    # In the dispense area, under the brewer's head, the cup comes in level.
    assert not enters_from_above("in", area.kind)
    assert not enters_from_above("on", housing.kind)
    assert not enters_from_above("on", w.element("drip tray").kind)


def test_a_part_is_opened_by_its_handle_and_closed_by_its_push_point():
    both = cover_with(handle=True, push=True)
    assert contact_for(both, raising=True) == both.handle
    assert contact_for(both, raising=False) == both.push


def test_a_push_point_never_opens_a_part():
    # A push point pushes a part back down; nothing in the manifest pushes one up.
    push_only = cover_with(handle=False, push=True)
    assert push_only.handle is None
    assert contact_for(push_only, raising=True) is None
    assert contact_for(push_only, raising=False) == push_only.push


def test_without_a_push_point_the_handle_closes_it_too():
    handle_only = cover_with(handle=True, push=False)
    assert contact_for(handle_only, raising=False) == handle_only.handle
    assert contact_for(cover_with(handle=False, push=False), raising=False) is None


def test_a_skipped_step_says_what_the_element_lacks():
    w = load_world(world_file("coffee_maker"))
    cup, button = w.element("coffee cup"), w.element("BREWNOW button")

    def why(kind: str, element) -> str:
        (first, *_) = registry().for_kind(ActionKind(kind))
        step = Step(id="1", sentence=1, action=kind, kind=ActionKind(kind))
        return first.unavailable(Task(step, element, live=None, motion=None, gripper=Gripper()))

    assert why("press", cup) == "the coffee cup is graspable in this world; it has nothing to press"
    assert why("lift", button).endswith("it has no hinge or lifting joint to lift")
    assert why("pick", button).endswith("the robot cannot pick it up")
    assert why("turn", button).endswith("it has no knob to turn")
