"""How the parser reads a line: capitals and Title Case in ordinary case, a list line as if it
had a period; the tree's leaves are always the tokens as given."""

from __future__ import annotations

import pytest

from manualplan.parse.casing import case_style, ordinary_case
from manualplan.parse.pcfg.evaluate import imperative_verb
from manualplan.parse.pcfg.listlines import has_final_punctuation, punctuated, without_last_word
from manualplan.trees import Tree


@pytest.mark.parametrize("line, style, view", [
    ("NEVER RUN THE MOTOR WITHOUT THE JAR", "capitals", "Never run the motor without the jar"),
    ("DO N'T FILL THE KETTLE .", "capitals", "Do n't fill the kettle ."),
    ("FILLING AND BOILING", "capitals", "Filling and boiling"),
    ("Never Run the Motor Without the Jar in Place", "title",
     "Never run the motor without the jar in place"),
    ("Press the POWER Button", "title", "Press the POWER button"),     # a key name stays
    ("Place A Cup Under The Spout", "title", "Place a cup under the spout"),
    ("press the start button", "lower", "Press the start button"),
    ("Press the POWER button .", "ordinary", "Press the POWER button ."),
    ("Insert the K-Cup pod .", "ordinary", "Insert the K-Cup pod ."),
    ("-LRB- A -RRB- Fill the tank .", "ordinary", "-LRB- A -RRB- Fill the tank ."),
    ("OK", "ordinary", "OK"),
    ("1 Lift the Lid", "ordinary", "1 Lift the Lid"),
])
def test_ordinary_case_view(line, style, view):
    tokens = line.split()
    assert case_style(tokens) == style
    assert ordinary_case(tokens) == view.split()
    assert ordinary_case(ordinary_case(tokens)) == view.split()     # the view is a fixed point


@pytest.mark.parametrize("line, ends", [
    ("Press the button .", True), ("Is it on ?", True), ("You will need :", True),
    ("Press `` Start . ''", True), ("Press the button", False), ("Press `` Start ''", False),
    ("Fill to MAX -LRB- 1.5 L -RRB-", False),
])
def test_final_punctuation(line, ends):
    assert has_final_punctuation(line.split()) is ends


def test_a_training_tree_without_a_period_gets_one_under_its_top_phrase():
    line = Tree.from_ptb("(ROOT (S (VP (VB Press) (NP (NN START)))))").to_nested()
    assert Tree(punctuated(line)).to_ptb() == "(ROOT (S (VP (VB Press) (NP (NN START))) (. .)))"
    sentence = Tree.from_ptb("(ROOT (S (VP (VB Press) (NP (NN START))) (. .)))").to_nested()
    assert punctuated(sentence) == sentence
    assert without_last_word(punctuated(line)) == line


@pytest.mark.parametrize("line", [
    "NEVER RUN THE MOTOR WITHOUT THE JAR IN PLACE .",
    "Never Run the Motor Without the Jar in Place .",
    "PRESS THE START BUTTON TO BEGIN BREWING .",
])
def test_capitals_and_title_case_parse_as_the_ordinary_line(pcfg, line):
    tokens = line.split()
    outcome = pcfg.parse(tokens)
    ordinary = pcfg.parse(ordinary_case(tokens))
    assert outcome.tree.words() == tokens and not outcome.fallback
    assert phrases_and_tags(outcome.tree) == phrases_and_tags(ordinary.tree)
    assert imperative_verb(outcome.tree) is not None      # its verb is read as a VB


def phrases_and_tags(tree: Tree) -> list[str]:
    return [label for i, label in enumerate(tree.labels) if not tree.is_leaf(i)]


def test_a_list_line_parses_as_the_sentence_and_keeps_its_tokens(pcfg):
    tokens = "Remove lid and empty bowl".split()
    outcome = pcfg.parse(tokens)
    assert outcome.tree.words() == tokens and not outcome.fallback
    with_period = pcfg.parse(tokens + ["."]).tree
    assert outcome.tree.to_nested() == without_last_word(with_period.to_nested())
    assert outcome.tree.to_ptb().startswith(
        "(ROOT (S (VP (VP (VB Remove) (NP (NN lid))) (CC and) (VP (VB empty)")
