"""Validates every tree of the instruction treebank (manualplan/parse/treebank/)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from manualplan.parse.treebank import (
    TEST_PATH,
    TRAIN_PATH,
    load_test,
    load_train,
    sentence_of,
    split_of,
)
from manualplan.parse.treebank.constructions import CONSTRUCTIONS
from manualplan.trees import Tree, read_trees
from tests.support import DATA

MANUALS_DIR = DATA / "manuals"

POS_TAGS = {
    "CC", "CD", "DT", "EX", "FW", "IN", "JJ", "JJR", "JJS", "LS", "MD", "NN", "NNS", "NNP", "NNPS",
    "PDT", "POS", "PRP", "PRP$", "RB", "RBR", "RBS", "RP", "SYM", "TO", "UH", "VB", "VBD", "VBG",
    "VBN", "VBP", "VBZ", "WDT", "WP", "WP$", "WRB", "#", "$", ".", ",", ":", "``", "''",
    "-LRB-", "-RRB-",
}
PHRASE_LABELS = {
    "ROOT", "S", "SBAR", "SBARQ", "SINV", "SQ", "ADJP", "ADVP", "CONJP", "FRAG", "INTJ", "LST",
    "NAC", "NP", "NX", "PP", "PRN", "PRT", "QP", "RRC", "UCP", "VP", "WHADJP", "WHADVP", "WHNP",
    "WHPP", "X",
}
# Tags whose words form a closed set in PTB tokenization.
CLOSED_TAG_WORDS = {
    "``": {"``", "`"}, "''": {"''", "'"}, ",": {","}, ".": {".", "!", "?"},
    "-LRB-": {"-LRB-"}, "-RRB-": {"-RRB-"}, "TO": {"to"}, "POS": {"'s", "'"},
    "CC": {"and", "or", "but", "nor", "&", "either", "neither", "both", "plus", "yet", "so"},
    ":": {":", ";", "--", "-", "..."},
}
# Preterminals that may stand directly under a VP; anything else belongs in a phrase.
VP_TAGS = {"VB", "VBD", "VBG", "VBN", "VBP", "VBZ", "MD", "TO", "RB", "CC", ",", ":", "``", "''",
           "-LRB-", "-RRB-", "."}
# Punctuation that never ends a sentence or list line (closing quotes and brackets may).
NOT_FINAL_TAGS = {",", ":", "``", "-LRB-"}
# Heads of a base noun phrase; a PP never sits beside them in the same NP.
NOMINAL_TAGS = {"NN", "NNS", "NNP", "NNPS", "CD", "PRP"}
# Base-form verbs that take a bare VP complement ("Do not remove", "Be sure", "Go get").
VB_TAKING_VP = {"do", "be", "have", "go", "come", "help", "get"}
# Base-form verbs that end in -ing (an imperative "Bring …" is VB, never a gerund).
VERBS_IN_ING = {"bring", "cling", "fling", "ring", "sing", "sling", "spring", "sting", "string",
                "swing", "wring"}
# Words whose tag is fixed in PTB, whatever their position.
FIXED_WORD_TAGS = {
    "not": {"RB"}, "n't": {"RB"}, "never": {"RB"}, "the": {"DT"}, "a": {"DT"}, "an": {"DT"},
    "``": {"``"}, "''": {"''"}, ",": {","}, "-lrb-": {"-LRB-"}, "-rrb-": {"-RRB-"},
}

# The paper's Text 1 and Text 2 (section "Experiments and Results"): acceptance tests the
# parser must earn, so they must never be training or test data here.
PAPER_SENTENCES = [
    "Press the “Lock/Unlock” key once.",
    "Place a cup to fill with hot water just beneath the spout and press the “Push” key.",
    "Place the Brewer on a flat surface, remove protective sheet and plug into outlet.",
    "Do not remove or puncture the foil lid of the K-Cup portion pack.",
    "Lift front facing of the brewer to insert K-Cup.",
    "Place chosen K-Cup into the K-Cup Assembly Housing.",
    "Lower the front facing completely and firmly to close the Lid and puncture the K-Cup portion pack.",
    "Depress the water marking button and the hot water tank will open automatically.",
    "Fill the Hot Water tank with filtered or bottled water up to the FILL LEVEL indicator.",
    "Close the Hot Water Tank cover.",
    "Place a coffee cup in the dispense area on the drip tray.",
    "Press the BREWNOW button.",
]


def normalized(sentence: str) -> str:
    """Letters and digits only, lower-cased: equal for the same sentence however tokenized."""
    return re.sub(r"[^0-9a-z]", "", sentence.lower().replace("-lrb-", "").replace("-rrb-", ""))


@pytest.fixture(scope="module")
def train() -> list[Tree]:
    return load_train()


@pytest.fixture(scope="module")
def test_split() -> list[Tree]:
    return load_test()


@pytest.fixture(scope="module")
def all_trees(train, test_split) -> list[tuple[str, Tree]]:
    return [("train", t) for t in train] + [("test", t) for t in test_split]


def tree_problems(tree: Tree) -> list[str]:
    """Everything wrong with one tree under the treebank's guidelines (empty: none)."""
    problems: list[str] = []
    labels, children = tree.labels, tree.children
    if labels[0] != "ROOT" or len(children[0]) != 1 or tree.is_leaf(children[0][0]):
        problems.append("must be (ROOT (X ...)) with exactly one phrase under ROOT")
    for n in range(len(tree)):
        if tree.is_leaf(n):
            continue
        label, kids = labels[n], children[n]
        if label in POS_TAGS:
            if len(kids) != 1 or not tree.is_leaf(kids[0]):
                problems.append(f"preterminal {label} must have exactly one word child")
        elif label in PHRASE_LABELS:
            if any(tree.is_leaf(k) for k in kids):
                problems.append(f"phrase {label} has a bare word child (missing POS tag)")
            if label == "NP" and any(
                    a == "CD" and b == "CC" for a, b in zip(
                        [labels[k] for k in kids], [labels[k] for k in kids[1:]])):
                problems.append("coordinated numbers must be a QP: (NP (QP (CD 2) (CC or) (CD 3)) (NNS times))")
            if label == "NP" and any(labels[k] == "PP" for k in kids) and any(
                    labels[k] in NOMINAL_TAGS for k in kids):
                problems.append("a PP modifies a whole noun phrase: "
                                "(NP (NP (DT a) (NN bowl)) (PP (IN of) (NP ...))), not a flat NP")
            if label == "S" and [labels[k] for k in kids].count("VP") > 1:
                problems.append("coordinated VPs go inside one VP: "
                                "(S (VP (VP ...) (, ,) (ADVP (RB then)) (VP ...)) (. .))")
            if label == "VP":
                stray = [labels[k] for k in kids if labels[k] in POS_TAGS and labels[k] not in VP_TAGS]
                if stray:
                    problems.append(f"VP has bare {stray} children: wrap them in a phrase")
                kid_labels = [labels[k] for k in kids]
                if kid_labels[0].startswith("VB") and any(
                        b == "VP" and (a in {"CC", ","} or (a == "ADVP" and before in {"CC", ","}))
                        for before, a, b in zip(kid_labels, kid_labels[1:], kid_labels[2:])):
                    problems.append("VP coordination must be (VP (VP ...) (CC and) (VP ...)), "
                                    "not a head verb beside a conjoined VP")
                if kid_labels[:2] == ["VB", "VP"] and tree.words(kids[0])[0].lower() not in VB_TAKING_VP:
                    problems.append(f"{tree.words(kids[0])[0]!r} tagged VB heads a VP complement: "
                                    "only auxiliaries do that (an adverb is (ADVP (RB ..)))")
                if any(lab == "PP" and before == "NP" and tree.words(k)[0].lower() == "of"
                       for k, before, lab in zip(kids[1:], kid_labels, kid_labels[1:])):
                    problems.append("an of-PP attaches to the noun phrase before it, not to the VP")
                if any(a == "CC" and b == "NP" and c == "VP"
                       for a, b, c in zip(kid_labels, kid_labels[1:], kid_labels[2:])):
                    problems.append("a conjoined clause with its own subject is an S: "
                                    "(S (S ...) (CC and) (S (NP ...) (VP ...)))")
                if any(a == "NP" and b == "CC" and c == "NP"
                       for a, b, c in zip(kid_labels, kid_labels[1:], kid_labels[2:])):
                    problems.append("coordinated objects are one NP: (NP (NP ...) (CC and) (NP ...))")
                verbs = [i for i, lab in enumerate(kid_labels) if lab.startswith("VB")]
                if len(verbs) > 1 and any(
                        lab in {"NP", "PP", "S", "SBAR", "ADJP"} for lab in kid_labels[verbs[0]:verbs[-1]]):
                    problems.append("verbs with their own dependents must be coordinated as VPs; "
                                    "(VP (VB a) (CC or) (VB b) NP) is only for a shared object")
        elif label == "-NONE-":
            problems.append("empty node -NONE-")
        else:
            problems.append(f"label {label!r} is not a PTB tag or phrase label (no function tags)")
    for word, tag in tree.tagged_words():
        allowed = CLOSED_TAG_WORDS.get(tag)
        if allowed is not None and word not in allowed and word.lower() not in allowed:
            problems.append(f"word {word!r} cannot be tagged {tag}")
        fixed = FIXED_WORD_TAGS.get(word.lower())
        if fixed is not None and tag not in fixed:
            problems.append(f"word {word!r} must be tagged {'/'.join(sorted(fixed))}, not {tag}")
        problems.extend(token_problems(word))
    pre = tree.preterminals()
    if not pre or labels[pre[-1]] in NOT_FINAL_TAGS:
        problems.append("a sentence ends with final punctuation (. .), a list line with its "
                        "last word, never with other punctuation")
    first = tree.words()[0]
    if not (first[0].isupper() or first[0].isdigit() or first in {"``", "-LRB-"}):
        problems.append(f"first word {first!r} is not capitalized")
    problems.extend(imperative_verb_problems(tree))
    return problems


def token_problems(word: str) -> list[str]:
    problems = []
    if any(c in word for c in "“”‘’\"()"):
        problems.append(f"token {word!r}: curly/straight double quotes and brackets must be ``, '', -LRB-, -RRB-")
    if word.lower() != "n't" and word.lower().endswith("n't"):
        problems.append(f"token {word!r}: clitic n't must be split (Do n't)")
    if word != "'" and "'" in word and not re.fullmatch(r"''|'s|'re|'ll|'ve|'d|'m|n't", word.lower()):
        problems.append(f"token {word!r}: clitics must be split PTB-style")
    if len(word) > 1 and word[-1] in ".,;:!?" and not re.fullmatch(r"(?:[A-Za-z]\.)+|\.\.\.|[A-Z][a-z]{0,3}\.", word):
        problems.append(f"token {word!r}: trailing punctuation must be its own token")
    return problems


def imperative_verb_problems(tree: Tree) -> list[str]:
    """In a subjectless main clause, each VP's first word is its verb and must be tagged VB."""
    root_clause = tree.children[0][0]
    clauses = [root_clause]
    # Clauses coordinated at the top: (S (S ...) (CC and) (S ...)).
    clauses += [k for k in tree.children[root_clause] if tree.labels[k] == "S"]
    problems = []
    for s in clauses:
        kid_labels = [tree.labels[k] for k in tree.children[s]]
        if tree.labels[s] != "S" or "NP" in kid_labels:
            continue
        for k in tree.children[s]:
            if tree.labels[k] != "VP":
                continue
            for vp in _conjunct_vps(tree, k):
                head = tree.children[vp][0]
                word = tree.words(head)[0].lower()
                if tree.labels[head] == "VBG" and word.endswith("ing") and word not in VERBS_IN_ING:
                    continue    # a gerund: (S (VP (VBG Cleaning) (NP the filter))), "Using a brush, …"
                if tree.labels[head].startswith("VB") and tree.labels[head] != "VB":
                    problems.append(f"imperative verb {tree.words(head)[0]!r} tagged "
                                    f"{tree.labels[head]}, must be VB")
                if tree.labels[head] in {"NN", "NNS", "NNP", "JJ"}:
                    problems.append(f"imperative VP starts with {tree.labels[head]} "
                                    f"{tree.words(head)[0]!r}, must be a VB")
    return problems


def _conjunct_vps(tree: Tree, vp: int) -> list[int]:
    kids = tree.children[vp]
    if tree.labels[kids[0]] in {"VP", "ADVP"} and any(tree.labels[k] == "VP" for k in kids) \
            and any(tree.labels[k] in {"CC", ","} for k in kids):
        return [v for k in kids if tree.labels[k] == "VP" for v in _conjunct_vps(tree, k)]
    return [vp]


# -- the files ----------------------------------------------------------------------------

@pytest.mark.parametrize("path", [TRAIN_PATH, TEST_PATH], ids=["train", "test"])
def test_file_is_one_pure_ptb_tree_per_line(path: Path):
    lines = path.read_text(encoding="utf-8").splitlines()
    assert lines, f"{path} is empty"
    for number, line in enumerate(lines, 1):
        assert line.startswith("(ROOT ") and line == line.strip(), f"{path}:{number}: not a bare tree line"
        assert len(read_trees(line, f"{path}:{number}")) == 1, f"{path}:{number}: not exactly one tree"


def test_treebank_size(train, test_split):
    assert len(train) + len(test_split) >= 500
    assert 0.12 <= len(test_split) / (len(train) + len(test_split)) <= 0.28


def test_every_tree_follows_the_guidelines(all_trees):
    failures = []
    for split, tree in all_trees:
        for problem in tree_problems(tree):
            failures.append(f"{split}: {problem}: {tree.to_ptb()}")
    assert not failures, "\n".join(failures[:40]) + f"\n({len(failures)} problems)"


def test_split_follows_the_sentence_hash(all_trees):
    wrong = [sentence_of(t) for split, t in all_trees if split_of(sentence_of(t)) != split]
    assert not wrong, f"trees in the wrong split: {wrong[:10]}"


def test_no_duplicate_sentences_within_or_across_splits(all_trees):
    seen: dict[str, str] = {}
    duplicates = []
    for split, tree in all_trees:
        key = normalized(sentence_of(tree))
        if key in seen:
            duplicates.append(f"{sentence_of(tree)} ({seen[key]} and {split})")
        seen[key] = split
    assert not duplicates, duplicates


def test_paper_acceptance_sentences_are_not_in_the_treebank(all_trees):
    paper = {normalized(s) for s in PAPER_SENTENCES}
    leaked = [sentence_of(t) for _, t in all_trees if normalized(sentence_of(t)) in paper]
    assert not leaked, leaked


def manual_sentences(directory: Path = MANUALS_DIR) -> set[str]:
    sentences = set()
    for path in sorted(directory.rglob("*.txt")) if directory.is_dir() else []:
        if not path.is_file():
            continue
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        for piece in re.split(r"(?<=[.!?])\s+|\n", text):
            piece = re.sub(r"^\s*(?:\d+[.)]|[-*•])\s*", "", piece)
            if len(normalized(piece)) > 8:
                sentences.add(normalized(piece))
    return sentences


def test_regression_manual_sentences_are_not_in_the_treebank(all_trees):
    manuals = manual_sentences()
    assert manuals, f"no regression manuals in {MANUALS_DIR}"
    leaked = [sentence_of(t) for _, t in all_trees if normalized(sentence_of(t)) in manuals]
    assert not leaked, leaked


def test_real_style_manual_sentences_are_not_in_the_treebank(all_trees):
    # The development set measures reading of unseen text: none of it may be trained on.
    manuals = manual_sentences(DATA / "realstyle")
    assert len(manuals) > 500, "the real-style set is missing"
    leaked = [sentence_of(t) for _, t in all_trees if normalized(sentence_of(t)) in manuals]
    assert not leaked, leaked


@pytest.mark.parametrize("name", list(CONSTRUCTIONS))
def test_test_split_covers_construction(name, test_split, train):
    detect = CONSTRUCTIONS[name]
    assert any(detect(t) for t in test_split), f"no test tree shows: {name}"
    assert any(detect(t) for t in train), f"no train tree shows: {name}"


# -- the validator itself must catch what it claims to catch ---------------------------------

@pytest.mark.parametrize("bad, expected", [
    ("(ROOT (S (VP (VB Place) (NP (DT a) (NN cup))) (. .)))", None),
    ("(S (VP (VB Place) (NP (DT a) (NN cup))) (. .))", "ROOT"),
    ("(ROOT (S (VP (VBP Place) (NP (DT a) (NN cup))) (. .)))", "must be VB"),
    ("(ROOT (S (VP (VBG Cleaning) (NP (DT the) (NN filter)))))", None),    # a gerund heading
    ("(ROOT (S (VP (VBG Bring) (NP (DT the) (NN water)) (PP (TO to) (NP (DT the) (NN boil)))) (. .)))",
     "must be VB"),
    ("(ROOT (S (VP (NN Place) (NP (DT a) (NN cup))) (. .)))", "must be a VB"),
    ("(ROOT (S (VP (VB Place) (NP-OBJ (DT a) (NN cup))) (. .)))", "function tags"),
    ("(ROOT (S (NP-SBJ (-NONE- *)) (VP (VB Place) (NP (DT a) (NN cup))) (. .)))", "-NONE-"),
    ("(ROOT (S (VP (VB Don't) (VP (VB touch) (NP (PRP it)))) (. .)))", "clitic"),
    ("(ROOT (S (VP (VB Press) (NP (DT the) (NN “Push” ) (NN key))) (. .)))", "quotes"),
    ("(ROOT (S (VP (VB Place) (NP (DT a) (NN cup) (NN x y))) (. .)))", "exactly one word"),
    ("(ROOT (S (VP (VB Place) (NP (DT a) (NN cup))) (. ,)))", "cannot be tagged"),
    ("(ROOT (S (VP (VB Place) (NP (DT a) (NN cup.)))))", "trailing punctuation"),
    ("(ROOT (S (VP (VB Place) (NP (DT a) (NN cup))) (, ,)))", "final punctuation"),
    ("(ROOT (S (VP (VB Place) (NP (DT a) (NN cup)))))", None),    # a list line
    ("(ROOT (S (VP (VB Switch) (PRT (RP off)) (CC and) (VB unplug) (NP (DT the) (NN kettle))) (. .)))",
     None),
    ("(ROOT (S (VP (VB Place) (NP a cup)) (. .)))", "bare word"),
    ("(ROOT (S (VP (VB Press) (NP (PRP it)) (CD two) (NNS times)) (. .)))", "wrap them"),
    ("(ROOT (S (VP (VB Open) (NP (PRP it)) (CC and) (VP (VB fill) (NP (PRP it)))) (. .)))", "coordination"),
    ("(ROOT (S (VP (VB Open) (NP (PRP it)) (, ,) (ADVP (RB then)) (VP (VB fill) (NP (PRP it)))) (. .)))",
     "coordination"),
    ("(ROOT (S (VP (VB Wipe) (NP (DT the) (NN seal)) (CC and) (VB dry) (NP (NNS walls))) (. .)))",
     "shared object"),
    ("(ROOT (S (VP (VB Let) (S (VP (VB cool)))) (, ,) (ADVP (RB then)) (VP (VB stir)) (. .)))",
     "inside one VP"),
    ("(ROOT (S (VP (VB Slowly) (VP (VB pour) (NP (DT the) (NN water)))) (. .)))", "only auxiliaries"),
    ("(ROOT (S (VP (VB Press) (NP (PRP it)) (NP (CD two) (CC or) (CD three) (NNS times))) (. .)))", "QP"),
    ("(ROOT (S (VP (VB Stop) (NP (DT the) (NN flow)) (PP (IN of) (NP (NN steam)))) (. .)))", "of-PP"),
    ("(ROOT (S (VP (VB Wash) (NP (DT the) (NN cup)) (CC and) (NP (DT the) (NN lid))) (. .)))", "one NP"),
    ("(ROOT (S (NP (PRP It)) (VP (VBZ stops) (CC and) (NP (DT a) (NN light)) (VP (VBZ flashes))) (. .)))",
     "own subject"),
    ("(ROOT (S (VP (VB Dispose) (PP (IN of) (NP (PRP it))) (ADVP (RB properly))) (. .)))", None),
    ("(ROOT (S (VP (VB Add) (NP (DT a) (NN drop) (PP (IN of) (NP (NN oil))))) (. .)))", "flat NP"),
    ("(ROOT (S (VP (VB Add) (NP (NP (DT a) (NN drop)) (PP (IN of) (NP (NN oil))))) (. .)))", None),
    ("(ROOT (S (VP (VB Never) (VP (VB touch) (NP (PRP it)))) (. .)))", "must be tagged RB"),
])
def test_validator_catches(bad, expected):
    problems = tree_problems(read_trees(bad)[0])
    if expected is None:
        assert problems == []
    else:
        assert any(expected in p for p in problems), problems


@pytest.mark.parametrize("name, shows, lacks", [
    ("telegraphic", "(ROOT (S (VP (VB Fill) (NP (NN pot)) (PP (IN with) (NP (NN water)))) (. .)))",
     "(ROOT (S (VP (VB Fill) (NP (DT the) (NN pot))) (. .)))"),
    ("list line", "(ROOT (S (VP (VB Press) (NP (DT the) (NN button)))))",
     "(ROOT (S (VP (VB Press) (NP (DT the) (NN button))) (. .)))"),
    ("fronted adverbial",
     "(ROOT (S (NP (DT The) (JJ next) (NN day)) (, ,) (VP (VB drain) (NP (DT the) (NN tank))) (. .)))",
     "(ROOT (S (NP (DT The) (NN tank)) (, ,) (VP (VBZ drains)) (. .)))"),
    ("predicate or particle after the object",
     "(ROOT (S (VP (VB Wipe) (NP (DT the) (NN tray)) (ADJP (JJ clean))) (. .)))",
     "(ROOT (S (VP (VB Wipe) (NP (DT the) (NN tray)) (ADVP (RB gently))) (. .)))"),
    ("second-person modal",
     "(ROOT (S (NP (PRP You)) (VP (MD should) (VP (VB descale) (NP (PRP it)))) (. .)))",
     "(ROOT (S (NP (PRP It)) (VP (MD should) (VP (VB work))) (. .)))"),
    ("modal passive",
     "(ROOT (S (NP (DT The) (NN filter)) (VP (MD may) (VP (VB be) (VP (VBN rinsed)))) (. .)))",
     "(ROOT (S (NP (DT The) (NN filter)) (VP (VBZ is) (VP (VBN rinsed))) (. .)))"),
    ("let/allow/leave without object",
     "(ROOT (S (VP (VB Let) (S (VP (VB cool) (PP (IN for) (NP (CD 20) (NNS minutes)))))) (. .)))",
     "(ROOT (S (VP (VB Let) (S (NP (PRP it)) (VP (VB cool)))) (. .)))"),
    ("check",
     "(ROOT (S (VP (VB Make) (ADJP (JJ sure) (SBAR (S (NP (DT the) (NN lid)) (VP (VBZ is) (ADJP (JJ shut))))))) (. .)))",
     "(ROOT (S (VP (VB Make) (NP (DT a) (NN well))) (. .)))"),
    ("gerund heading", "(ROOT (S (VP (VBG Descaling) (NP (DT the) (NN kettle)))))",
     "(ROOT (S (VP (VB Descale) (NP (DT the) (NN kettle)))))"),
    ("coordinated verbs",
     "(ROOT (S (VP (VB Switch) (PRT (RP off)) (CC and) (VB unplug) (NP (DT the) (NN kettle))) (. .)))",
     "(ROOT (S (VP (VP (VB Switch) (PRT (RP off))) (CC and) (VP (VB unplug) (NP (PRP it)))) (. .)))"),
])
def test_construction_detectors(name, shows, lacks):
    detect = next(f for n, f in CONSTRUCTIONS.items() if n.startswith(name))
    assert detect(read_trees(shows)[0]) and not detect(read_trees(lacks)[0])
