"""The peer in benchmarks/seed_method.py reproduces the method's own behaviour (Hung & Yoshimi)."""

from __future__ import annotations

import importlib.util
import re
import sys
from pathlib import Path

import pytest
from nltk import Tree

REPO = Path(__file__).resolve().parents[1]
SEED_PAPER = REPO.parent / "shared" / "seed" / "000_3789d756fbcdcea2.txt"

_spec = importlib.util.spec_from_file_location("seed_method", REPO / "benchmarks" / "seed_method.py")
seed = importlib.util.module_from_spec(_spec)
sys.modules.setdefault("seed_method", seed)   # dataclasses look their module up there
_spec.loader.exec_module(seed)

# The paper's Figure 3 (Stanford parser output for Text 1, sentence 2), bracket for bracket.
FIGURE_3 = """
(ROOT (S (VP
  (VP (VB Place) (NP (DT a) (NN cup))
      (S (VP (TO to) (VP (VB fill) (PP (IN with) (NP (JJ hot) (NN water))))
             (PP (ADVP (RB just)) (IN beneath) (NP (DT the) (NN spout))))))
  (CC and)
  (VP (VB press) (NP (DT the) (JJ Push) (NN key))))))
"""


def pairs(ptb: str, keep: int = seed.OBJECT_NOUNS) -> list[tuple[str, tuple[str, ...]]]:
    return [(p.action, p.nouns) for p in seed.extract_from_tree(Tree.fromstring(ptb), keep)]


def test_figure_3_gives_place_cup_and_press_key():
    assert pairs(FIGURE_3) == [("Place", ("cup",)), ("press", ("key",))]


def test_figure_3_pruning_removes_the_purpose_clause_only():
    pruned = seed.prune_dependent_clauses(Tree.fromstring(FIGURE_3))
    words = pruned.leaves()
    assert "fill" not in words and "water" not in words
    assert words == ["Place", "a", "cup", "and", "press", "the", "Push", "key"]


def test_without_pruning_fill_would_be_an_action():
    """The pruning is what removes the indirect action: the search alone finds `fill`."""
    found = seed.extract_action_objects(Tree.fromstring(FIGURE_3))
    assert [p.action for p in found] == ["Place", "fill", "press"]


def test_figure_3_matches_the_paper_text():
    if not SEED_PAPER.exists():
        pytest.skip(f"{SEED_PAPER} not present: the figure is checked against the literal above only")
    text = SEED_PAPER.read_text(encoding="utf-8")
    figure = text[text.index("(ROOT"):text.index("Figure 3.")]
    squash = lambda s: re.sub(r"\s+", "", s)  # noqa: E731
    assert squash(figure) == squash(FIGURE_3)


def test_two_noun_improvement_keeps_the_last_two_nouns():
    tree = "(ROOT (S (VP (VB Place) (NP (DT a) (NN coffee) (NN cup)) (PP (IN in) (NP (DT the) (NN area))))))"
    assert pairs(tree) == [("Place", ("coffee", "cup"))]
    assert pairs(tree, keep=1) == [("Place", ("cup",))]


def test_pp_object_when_there_is_no_np():
    # Text 2, sentence 1's third pair in the paper's Table 2: 'plug' 'outlet'.
    tree = "(ROOT (S (VP (VB plug) (PP (IN into) (NP (NN outlet))))))"
    assert pairs(tree) == [("plug", ("outlet",))]


def test_np_object_of_a_nested_np_is_its_last_noun():
    # Table 2, sentence 2: 'puncture' 'pack' (the last noun of "the foil lid of the ... pack").
    tree = ("(ROOT (S (VP (VB puncture) (NP (NP (DT the) (NN foil) (NN lid)) "
            "(PP (IN of) (NP (DT the) (NN portion) (NN pack)))))))")
    assert pairs(tree, keep=1) == [("puncture", ("pack",))]


def test_no_vp_gives_no_pairs_and_a_fully_pruned_tree_gives_none():
    assert pairs("(ROOT (NP (DT the) (NN kettle)))") == []
    assert seed.prune_dependent_clauses(Tree.fromstring("(VP (S (VP (VB go))))")) is None


def test_top_level_vp_is_the_shallowest():
    tree = ("(ROOT (S (SBAR (IN If) (S (NP (PRP it)) (VP (VBZ is) (ADJP (JJ hot))))) (, ,) "
            "(VP (VB unplug) (NP (DT the) (NN kettle)))))")
    assert pairs(tree) == [("unplug", ("kettle",))]


def test_to_plan_is_scored_by_manualplan_evaluator():
    from manualplan.plan.evaluate import score_plan

    plan = seed.to_plan([(2, seed.extract_from_tree(Tree.fromstring(FIGURE_3)))], "fig3")
    expected = {"steps": [{"sentence": 2, "action": "place", "object": "cup"},
                          {"sentence": 2, "action": "press", "object": "key"},
                          {"sentence": 2, "action": "pick", "object": "cup"}]}
    score = score_plan("fig3", plan, expected)
    assert (score.true_positives, score.predicted, score.expected) == (2, 2, 3)
    assert score.missing == ((2, "pick", "cup"),)
