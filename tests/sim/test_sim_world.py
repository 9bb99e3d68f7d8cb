"""Worlds and manifests: loading, validation errors, name matching, and that every world
parses into a Drake plant whose names the manifest uses. Fast: no simulation."""

from __future__ import annotations

import importlib.util
import sys
import textwrap
from pathlib import Path

import pytest

from manualplan.errors import ManualplanError, SourceError
from manualplan.plan.model import Location, ObjectRef
from manualplan.sim.world import (
    AmbiguousObjectError,
    UnknownLocationError,
    UnknownObjectError,
    load_world,
    missing_references,
    name_tokens,
    parse_world,
)
from tests.sim.support import all_world_files, world_file
from tests.support import DRAKE_MODELS, REPO

WORLDS = all_world_files()


def world(name: str):
    return load_world(world_file(name))


def obj(name: str, text: str = "") -> ObjectRef:
    *mods, head = name.split()
    return ObjectRef(head=head.lower(), modifiers=tuple(mods), text=text or name)


# ---------------------------------------------------------------- the shipped worlds


def test_the_worlds_the_issue_asks_for_exist():
    names = {p.stem for p in WORLDS}
    assert {"thermos_pot", "coffee_maker", "microwave", "test_pick_place", "test_press",
            "test_hinge", "test_unreachable"} <= names


@pytest.mark.parametrize("path", WORLDS, ids=lambda p: p.stem)
def test_world_loads_into_a_plant_and_every_reference_exists(path):
    from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
    from pydrake.systems.framework import DiagramBuilder

    from manualplan.sim.world import add_world_to_plant

    w = load_world(path)
    assert "manualplan:" not in w.directives_yaml()
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlantSceneGraph(builder, 0.01)
    instances = add_world_to_plant(w, plant)
    plant.Finalize()
    assert [plant.GetModelInstanceName(i) for i in instances] == list(w.models)
    assert missing_references(w, plant) == []
    # Press directions are along their prismatic joint's axis, so a push moves the key.
    for element in w.elements:
        if element.press:
            joint = plant.GetJointByName(element.press.joint.name,
                                         plant.GetModelInstanceByName(element.press.joint.model))
            assert joint.type_name() == "prismatic"
            context = plant.CreateDefaultContext()
            point = plant.GetFrameByName(element.press.point.name,
                                         plant.GetModelInstanceByName(element.press.point.model))
            R_WP = point.CalcPoseInWorld(context).rotation().matrix()
            axis_W = joint.frame_on_parent().CalcPoseInWorld(context).rotation().matrix() \
                @ joint.translation_axis()
            assert R_WP @ element.press.direction == pytest.approx(axis_W, abs=1e-9)


def test_missing_references_names_what_the_plant_lacks():
    from pydrake.multibody.plant import MultibodyPlant

    w = world("test_press")
    plant = MultibodyPlant(0.01)          # empty: the directives were never parsed
    plant.Finalize()
    missing = missing_references(w, plant)
    assert "element 'Push key': no joint thermos_pot::push_key_joint" in missing


def models_script(name: str):
    """A script in models/ (not a package) imported by path."""
    spec = importlib.util.spec_from_file_location(name, REPO / "models" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module       # dataclasses look their module up while it executes
    try:
        spec.loader.exec_module(module)
    finally:
        del sys.modules[name]
    return module


def test_models_on_disk_are_what_the_generator_writes():
    build_models = models_script("build_models")
    for name, text in build_models.rendered().items():
        assert (REPO / "models" / name).read_text(encoding="utf-8") == text, (
            f"models/{name} is stale: run python models/build_models.py")


def shared_drake_models() -> Path | None:
    chosen = DRAKE_MODELS
    path = Path(chosen)
    return path if (path / "pr2_description" / "urdf" / "pr2_simplified.urdf").is_file() else None


# Where the acceptance texts set objects down (Text 1 step 2, Text 2 steps 4 and 9, the
# microwave's scenario step 2).
PLACES = {"thermos_pot": [("cup", "beneath_spout")],
          "coffee_maker": [("K-Cup", "kcup_housing"), ("coffee cup", "dispense_area")],
          "microwave": [("cup", "microwave_cavity")]}


# Two worlds: every motion of the coffee maker and the microwave is played with physics by
# the acceptance scenarios (tests/sim/test_sim_acceptance.py), and solving all their motions
# here would take minutes; `models/check_reach.py worlds/*.yaml` checks them all.
@pytest.mark.slow
@pytest.mark.parametrize("world_name", ["thermos_pot", "test_unreachable"])
def test_every_motion_of_the_manifest_is_within_the_pr2s_reach(world_name, monkeypatch):
    # Every pose along each motion, and every segment collision-checked (check_reach solves
    # the primitives' own keyframes), not just the start poses.
    drake_models = shared_drake_models()
    if drake_models is None:
        pytest.skip("no local drake_models with the PR2 (../shared/drake_models)")
    monkeypatch.setenv("MANUALPLAN_DRAKE_MODELS", str(drake_models))
    outcomes = models_script("check_reach").check(
        str(world_file(world_name)), required_only=True,
        required_places=PLACES.get(world_name, ()))
    required = [o for o in outcomes if o.probe.required]
    assert required
    assert {o.probe.place for o in required if o.probe.place} == set(PLACES.get(world_name, ()))
    if world_name == "test_unreachable":
        assert not any(o.ok for o in required)
    else:
        assert [(o.probe.label, o.message) for o in required if not o.ok] == []


def test_the_world_loader_examples_hold():
    import doctest

    from manualplan.sim.world import reader

    result = doctest.testmod(reader)
    assert result.attempted >= 5 and result.failed == 0


def test_every_affordance_has_one_reader():
    from manualplan.sim.world import AFFORDANCES, Element
    from manualplan.sim.world.reader import AFFORDANCE_READERS, ELEMENT_KEYS

    assert tuple(AFFORDANCE_READERS) == AFFORDANCES
    assert set(AFFORDANCES) <= set(Element.__dataclass_fields__)
    assert set(AFFORDANCES) <= set(ELEMENT_KEYS)


def test_robot_start_comes_from_the_manifest():
    w = world("thermos_pot")
    assert w.robot_base == (0.0, 0.0, 0.0)
    assert dict(w.robot_joints)["torso_lift_joint"] == pytest.approx(0.2)


# ---------------------------------------------------------------- name matching


@pytest.mark.parametrize("world_name, query, expected", [
    ("thermos_pot", "Lock/Unlock key", "Lock/Unlock key"),
    ("thermos_pot", "Push key", "Push key"),
    ("thermos_pot", "lock key", "Lock/Unlock key"),           # a part of the name is enough
    ("thermos_pot", "spout", "spout"),
    ("thermos_pot", "cup", "cup"),
    ("thermos_pot", "cups", "cup"),                           # plural head
    ("coffee_maker", "Hot Water tank", "Hot Water Tank"),
    ("coffee_maker", "Hot Water Tank cover", "Hot Water Tank cover"),
    ("coffee_maker", "cover", "Hot Water Tank cover"),
    ("coffee_maker", "tank", "Hot Water Tank"),
    ("coffee_maker", "front facing", "front facing"),
    ("coffee_maker", "facing", "front facing"),
    ("coffee_maker", "chosen K-Cup", "K-Cup"),                # a word that picks no thing
    ("coffee_maker", "K-Cup Assembly Housing", "K-Cup Assembly Housing"),
    ("coffee_maker", "housing", "K-Cup Assembly Housing"),
    ("coffee_maker", "BREWNOW button", "BREWNOW button"),
    ("coffee_maker", "water marking button", "water marking button"),
    ("coffee_maker", "coffee cup", "coffee cup"),
    ("coffee_maker", "cup", "coffee cup"),                    # "K-Cup" is one word, not a cup
    ("coffee_maker", "Brewer", "Brewer"),
    ("coffee_maker", "dispense area", "dispense area"),
    ("coffee_maker", "drip tray", "drip tray"),
    ("microwave", "door", "door"),
    ("microwave", "start button", "start button"),
    ("microwave", "knob", "timer knob"),
])
def test_resolve_matches_head_and_modifiers(world_name, query, expected):
    assert world(world_name).resolve(obj(query)).name == expected


def test_resolve_is_case_quote_and_unicode_insensitive():
    w = world("thermos_pot")
    assert w.resolve(ObjectRef("key", ("“Lock/Unlock”",))).name == "Lock/Unlock key"
    assert w.resolve(ObjectRef("KEY", ("\uff30\uff55\uff53\uff48",))).name == "Push key"  # fullwidth
    assert w.resolve(ObjectRef("lock/unlock key")).name == "Lock/Unlock key"   # all in the head
    assert name_tokens('the "K-Cup"  Assembly') == ("the", "kcup", "assembly")
    assert w.resolve(ObjectRef("key", ("Pu\u200bsh",))).name == "Push key"   # zero-width space


def test_a_modifier_the_element_lacks_is_not_ignored():
    # Only the Lock/Unlock key is in this world: "Push key" must not silently become it.
    text = world_file("test_press").read_text()
    w = parse_world(text.replace("  - name: Push key", "  - name: Other key")
                    .replace("[push button, dispense key, dispense button]", "[]"), Path("w.yaml"))
    with pytest.raises(UnknownObjectError) as err:
        w.resolve(obj("Push key"))
    assert err.value.candidates[0] in ("Lock/Unlock key", "Other key")


def test_head_noun_must_match():
    w = world("coffee_maker")
    with pytest.raises(UnknownObjectError):
        w.resolve(obj("Hot Water"))            # head "water": neither the tank nor its cover


def test_an_ambiguous_object_lists_the_candidates():
    with pytest.raises(AmbiguousObjectError) as err:
        world("coffee_maker").resolve(obj("button"))
    assert set(err.value.candidates) == {"BREWNOW button", "water marking button"}
    assert "BREWNOW button" in str(err.value) and "water marking button" in str(err.value)


def test_an_unknown_object_lists_the_closest_candidates_first():
    w = world("coffee_maker")
    with pytest.raises(UnknownObjectError) as err:
        w.resolve(obj("coffee jug"))
    assert isinstance(err.value, ManualplanError)
    assert err.value.query == "coffee jug"
    assert err.value.candidates[0] == "coffee cup"
    assert sorted(err.value.candidates) == sorted(e.name for e in w.elements)
    assert "coffee_maker.yaml" in str(err.value) and "'coffee jug'" in str(err.value)


def test_resolve_location_by_relation():
    t = world("thermos_pot")
    assert t.resolve_location(Location("beneath", obj("spout"))).name == "beneath_spout"
    assert t.resolve_location(Location("under", obj("spout"))).name == "beneath_spout"
    c = world("coffee_maker")
    assert c.resolve_location(Location("into", obj("K-Cup Assembly Housing"))).name == "kcup_housing"
    assert c.resolve_location(Location("in", obj("dispense area"))).name == "dispense_area"
    assert c.resolve_location(Location("on", obj("drip tray"))).name == "drip_tray_top"
    assert c.resolve_location(Location("on", obj("flat surface"))).name == "counter_top"


def test_resolve_location_without_such_a_place_says_what_is_offered():
    with pytest.raises(UnknownLocationError, match="beneath.*drip tray.*offers: on the drip tray"):
        world("coffee_maker").resolve_location(Location("beneath", obj("drip tray")))
    with pytest.raises(UnknownLocationError, match="sideways"):
        world("coffee_maker").resolve_location(Location("sideways", obj("drip tray")))


def test_region_contains():
    region = world("thermos_pot").region("beneath_spout")
    assert region.contains((0.0, 0.0, 0.0))
    assert region.contains((0.014, -0.014, 0.01))
    assert not region.contains((0.02, 0.0, 0.0))
    assert region.distance_outside((0.035, 0.0, 0.0)) == pytest.approx(0.02)


def test_manifest_affordances_are_typed():
    t = world("thermos_pot")
    key = t.element("Push key")
    assert key.kind == "button" and key.press.threshold == pytest.approx(0.004)
    assert key.press.release < key.press.threshold <= key.press.travel
    assert str(key.press.point) == "thermos_pot::push_key_press_point"
    cup = t.element("cup")
    assert cup.grasps[0].yaw_free and cup.grasps[0].approach == (1.0, 0.0, 0.0)
    c = world("coffee_maker")
    facing = c.element("front facing").lift
    assert facing.down_threshold < facing.up_threshold
    assert facing.handle is not None and facing.push is None   # lowered by its handle
    assert c.element("Hot Water Tank cover").hinge.open_threshold == pytest.approx(0.6)


# ---------------------------------------------------------------- validation errors


def manifest(body: str, directives: str | None = None) -> str:
    directives = directives or textwrap.dedent("""\
        directives:
        - add_model: {name: cup, file: package://manualplan/cup.sdf}
        """)
    return directives + "manualplan:\n" + textwrap.indent(textwrap.dedent(body), "  ")


GOOD = """\
elements:
- name: cup
  kind: graspable
  model: cup
  body: cup
  grasps:
  - {frame: side_grasp}
"""


def test_a_minimal_manifest_loads():
    w = parse_world(manifest(GOOD), Path("w.yaml"))
    assert w.resolve(obj("cup")).body.name == "cup"
    assert w.directives_yaml().startswith("directives:\n- add_model")


@pytest.mark.parametrize("body, message, line", [
    (GOOD.replace("  body: cup", "  body: cup\n  colour: red"), "unknown key 'colour'", 9),
    (GOOD.replace("graspable", "graspible"), "unknown element kind 'graspible'", 6),
    (GOOD.replace("  model: cup", "  model: mug"), "no model 'mug' in the directives", 7),
    (GOOD.replace("  grasps:\n  - {frame: side_grasp}\n", ""), "needs 'grasps'", 5),
    (GOOD.replace("{frame: side_grasp}", "{frame: side_grasp, approach: [1, 0]}"),
     "must have 3 numbers", 10),
    (GOOD.replace("{frame: side_grasp}", "{frame: side_grasp, approach: [0, 0, 0]}"),
     "must not be zero", 10),
    (GOOD.replace("{frame: side_grasp}", "{frame: mug::side_grasp}"), "no model 'mug'", 10),
    (GOOD + "  places: {on: nowhere}\n", "no region 'nowhere'", 11),
    (GOOD + "  places: {sideways: nowhere}\n", "unknown key 'sideways'", 11),
    (GOOD + "- name: mug\n  aliases: [cup]\n  kind: fixed\n  model: cup\n  body: cup\n",
     "already a name of 'cup'", 11),
    ("elements: []\n", "at least one element", 4),
])
def test_manifest_errors_point_at_the_line(body, message, line):
    with pytest.raises(SourceError) as err:
        parse_world(manifest(body), Path("w.yaml"))
    assert message in str(err.value)
    assert err.value.line == line, str(err.value)
    assert str(err.value).startswith(f"w.yaml:{line}:")


def test_a_misspelt_frame_joint_or_body_is_caught_at_load_with_suggestions():
    text = world_file("test_press").read_text()
    for good, bad, what in [("point: push_key_press_point", "point: push_key_press_pt", "frame"),
                            ("joint: push_key_joint", "joint: push_joint", "joint"),
                            ("body: push_key\n", "body: pushkey\n", "body")]:
        assert good in text
        with pytest.raises(SourceError) as err:
            parse_world(text.replace(good, bad), Path("w.yaml"))
        message = str(err.value)
        assert f"model 'thermos_pot' has no {what}" in message
        assert "push_key" in message.split("expected")[1]            # the close match
        assert err.value.line == text.replace(good, bad).split("\n").index(
            next(l for l in text.replace(good, bad).split("\n") if bad.strip() in l)) + 1


def test_region_frames_are_checked_too():
    text = world_file("test_pick_place").read_text()
    unused = text.replace("  elements:", "    spare:\n      frame: counter::tops\n"
                          "      size: [0.1, 0.1, 0.1]\n  elements:")
    with pytest.raises(SourceError, match="region 'spare': model 'counter' has no frame 'tops'"):
        parse_world(unused, Path("w.yaml"))


def test_press_threshold_must_be_a_positive_number():
    text = world_file("test_press").read_text()
    with pytest.raises(SourceError, match="threshold must be a number"):
        parse_world(text.replace("threshold: 0.004", "threshold: deep", 1), Path("w.yaml"))
    with pytest.raises(SourceError, match="positive"):
        parse_world(text.replace("threshold: 0.004", "threshold: -0.004", 1), Path("w.yaml"))
    with pytest.raises(SourceError, match="travel is shorter"):
        parse_world(text.replace("travel: 0.006", "travel: 0.002", 1), Path("w.yaml"))


def test_directive_errors():
    missing_file = "directives:\n- add_model: {name: cup, file: package://manualplan/nope.sdf}\n"
    with pytest.raises(SourceError, match="no such model file"):
        parse_world(manifest(GOOD, missing_file), Path("w.yaml"))
    not_a_list = "directives: {add_model: {name: cup}}\n"
    with pytest.raises(SourceError, match="directives must be a list"):
        parse_world(manifest(GOOD, not_a_list), Path("w.yaml"))
    with pytest.raises(SourceError, match="lacks 'manualplan'"):
        parse_world("directives: []\n", Path("w.yaml"))
    with pytest.raises(SourceError, match="unknown key 'extra'"):
        parse_world(manifest(GOOD) + "extra: 1\n", Path("w.yaml"))


def test_bad_files_are_clear_errors(tmp_path):
    empty = tmp_path / "empty.yaml"
    empty.write_text("")
    with pytest.raises(ManualplanError, match="empty world file"):
        load_world(empty)
    with pytest.raises(ManualplanError, match="no such file"):
        load_world(tmp_path / "absent.yaml")
    broken = tmp_path / "broken.yaml"
    broken.write_text("directives: [\n  {add_model: \n")
    with pytest.raises(SourceError, match="not valid YAML") as err:
        load_world(broken)
    assert str(err.value).startswith(f"{broken}:")
    binary = tmp_path / "binary.yaml"
    binary.write_bytes(b"\x00\x01\x02")
    with pytest.raises(ManualplanError, match="binary"):
        load_world(binary)


# ---------------------------------------------------------------- the acceptance plans' objects


TEXT1 = [("press", "Lock/Unlock key"), ("pick", "cup"), ("place", "cup"), ("press", "Push key")]
TEXT2_ACTABLE = ["front facing", "K-Cup", "K-Cup Assembly Housing", "water marking button",
                 "Hot Water Tank cover", "coffee cup", "dispense area", "BREWNOW button"]


def test_text1_objects_resolve_to_the_elements_their_primitives_need():
    w = world("thermos_pot")
    kinds = {"press": "button", "pick": "graspable", "place": "graspable"}
    for action, name in TEXT1:
        assert w.resolve(obj(name)).kind == kinds[action]
    assert w.resolve_location(Location("beneath", obj("spout"))).name == "beneath_spout"


def test_text2_objects_resolve_and_the_rest_are_reported_unknown():
    w = world("coffee_maker")
    for name in TEXT2_ACTABLE:
        w.resolve(obj(name))
    for name in ("outlet", "water"):
        with pytest.raises(UnknownObjectError):
            w.resolve(obj(name))
    # The text's protective sheet is named in the manifest but left out of the model.
    sheet = w.resolve(obj("protective sheet"))
    assert sheet.kind == "not_modelled" and sheet.note


# ---------------------------------------------------------------- causal links


def test_the_coffee_maker_declares_its_button_opening_the_tank_cover():
    (cause,) = world("coffee_maker").causes
    assert (cause.trigger, cause.action, cause.target) == (
        "water marking button", "opens", "Hot Water Tank cover")
    assert cause.raising


def cause_world(causes: str) -> str:
    text = world_file("test_hinge").read_text(encoding="utf-8")
    return text.replace("  elements:\n", "  causes:\n" + textwrap.indent(causes, "  ")
                        + "  elements:\n", 1)


@pytest.mark.parametrize("causes, message", [
    ("- {when: start button, opens: door}\n", None),
    ("- {when: start buton, opens: door}\n", "no element named 'start buton'"),
    ("- {when: door, opens: door}\n", "not a button that can be pressed"),
    ("- {when: start button, raises: door}\n", "the door has no lift for the start button"),
    ("- {when: start button}\n", "exactly one of opens, closes, raises, lowers"),
    ("- {when: start button, opens: door, closes: door}\n", "exactly one of"),
    ("- {when: start button, spins: door}\n", "unknown key 'spins'"),
])
def test_causes_name_a_button_and_a_part_it_moves(causes, message):
    text = cause_world(causes)
    if message is None:
        (cause,) = parse_world(text, Path("w.yaml")).causes
        assert (cause.trigger, cause.target) == ("start button", "door")
        return
    with pytest.raises(SourceError) as err:
        parse_world(text, Path("w.yaml"))
    assert message in str(err.value) and str(err.value).startswith("w.yaml:")
