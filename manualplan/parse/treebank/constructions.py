"""Detectors for the constructions the treebank must cover, used by its tests and README counts.

Each detector is a pure predicate over one tree. `python -m manualplan.parse.treebank.constructions`
prints how many train and test trees show each construction.
"""

from __future__ import annotations

from collections.abc import Callable

from manualplan.trees import Tree

PURPOSE_HEADS = {"to"}
CONDITION_WORDS = {"if", "when", "once", "after", "before", "while", "unless", "as", "whenever"}
TIME_CLAUSE_WORDS = {"until", "when", "while", "before", "after", "once", "as", "unless", "till"}
REPETITION_WORDS = {"once", "twice", "times", "again", "repeatedly"}
DESTINATION_PREPOSITIONS = {"into", "onto", "on", "in", "beneath", "under", "underneath", "over",
                            "to", "inside", "behind", "below", "above", "through", "against",
                            "between", "across", "toward", "towards", "off", "from", "out"}
PASSIVE_AUX = {"be", "is", "are", "was", "were", "been", "being", "'s", "'re", "get", "gets"}


def _kids(tree: Tree, n: int) -> list[int]:
    return list(tree.children[n])


def _labels(tree: Tree, nodes: list[int]) -> list[str]:
    return [tree.labels[k] for k in nodes]


def _first_word(tree: Tree, n: int) -> str:
    return tree.labels[tree.leaf_nodes[tree.leaf_lo[n]]].lower()


def _phrases(tree: Tree, label: str) -> list[int]:
    return [n for n in tree.nodes_labelled(label) if not tree.is_leaf(n)]


def _root_clause(tree: Tree) -> int:
    kids = _kids(tree, 0)
    return kids[0] if tree.labels[0] == "ROOT" and len(kids) == 1 else 0


def imperative(tree: Tree) -> bool:
    """A clause of a verb phrase without a subject: (S (VP ...) ...)."""
    s = _root_clause(tree)
    labels = _labels(tree, _kids(tree, s))
    return tree.labels[s] == "S" and "VP" in labels and "NP" not in labels


def coordinated_verbs(tree: Tree) -> bool:
    """A VP whose head is two or more coordinated verbs sharing one object:
    (VP (VB a) (CC or) (VB b) NP), also with the first verb's particle (Switch off and unplug …)."""
    for vp in _phrases(tree, "VP"):
        labels = [lab for lab in _labels(tree, _kids(tree, vp)) if lab != "PRT"]
        for i in range(len(labels) - 2):
            if labels[i].startswith("VB") and labels[i + 1] == "CC" and labels[i + 2].startswith("VB"):
                return True
    return False


def coordinated_vps(tree: Tree) -> bool:
    """Two or more VPs joined by a conjunction: (VP (VP ...) (CC and) (VP ...))."""
    for vp in _phrases(tree, "VP"):
        labels = _labels(tree, _kids(tree, vp))
        if labels.count("VP") >= 2 and "CC" in labels:
            return True
    return False


def comma_coordinated_vps(tree: Tree) -> bool:
    """Three or more VPs in a comma list: (VP (VP ...) (, ,) (VP ...) (CC and) (VP ...))."""
    for vp in _phrases(tree, "VP"):
        labels = _labels(tree, _kids(tree, vp))
        if labels.count("VP") >= 3 and "," in labels:
            return True
    return False


def _is_infinitive_clause(tree: Tree, s: int) -> bool:
    kids = _kids(tree, s)
    if not kids or tree.labels[kids[0]] != "VP":
        return False
    vp_kids = _kids(tree, kids[0])
    return bool(vp_kids) and tree.labels[vp_kids[0]] == "TO"


def purpose_clause(tree: Tree) -> bool:
    """An infinitival S (to + VP) inside a VP, or 'in order to', or 'so that'."""
    for s in _phrases(tree, "S"):
        if _is_infinitive_clause(tree, s) and tree.labels[tree.parent[s]] in {"VP", "SBAR", "S", "PP"}:
            return True
    return False


def negative_imperative(tree: Tree) -> bool:
    """A prohibition: 'Do not …', 'Never …'."""
    words = [w.lower() for w in tree.words()]
    return (words[:2] in (["do", "not"], ["do", "n't"]) or words[:1] == ["never"]
            or any(a in {"do", "never"} and b in {"not", "n't"} for a, b in zip(words, words[1:])))


def condition_clause(tree: Tree) -> bool:
    """A fronted SBAR condition: (S (SBAR (IN If) (S ...)) (, ,) (VP ...))."""
    s = _root_clause(tree)
    for k in _kids(tree, s):
        if tree.labels[k] == "SBAR" and _first_word(tree, k) in CONDITION_WORDS:
            return True
        if tree.labels[k] in {"VP", "NP", "."}:
            break
    return False


def time_clause_in_vp(tree: Tree) -> bool:
    """until / when / while ... attached inside a VP."""
    for sbar in _phrases(tree, "SBAR"):
        if tree.labels[tree.parent[sbar]] == "VP" and _first_word(tree, sbar) in TIME_CLAUSE_WORDS:
            return True
    return False


def particle(tree: Tree) -> bool:
    """A verb particle: (PRT (RP on))."""
    return bool(_phrases(tree, "PRT"))


def quoted_name(tree: Tree) -> bool:
    """A quoted name, as of a key: the “Lock/Unlock” key."""
    return "``" in tree.words()


def _noun_run(tree: Tree, np: int) -> int:
    best = run = 0
    for k in _kids(tree, np):
        if tree.labels[k] in {"NN", "NNS", "NNP", "NNPS"}:
            run += 1
            best = max(best, run)
        else:
            run = 0
    return best


def compound_noun(tree: Tree) -> bool:
    """An NP with two nouns in a row: the water tank."""
    return any(_noun_run(tree, np) >= 2 for np in _phrases(tree, "NP"))


def three_noun_compound(tree: Tree) -> bool:
    """An NP with three nouns in a row: the water tank lid."""
    return any(_noun_run(tree, np) >= 3 for np in _phrases(tree, "NP"))


def coordinated_objects(tree: Tree) -> bool:
    """Two or more NPs joined by a conjunction: the lid and the filter."""
    for np in _phrases(tree, "NP"):
        labels = _labels(tree, _kids(tree, np))
        if labels.count("NP") >= 2 and "CC" in labels:
            return True
    return False


def pp_destination(tree: Tree) -> bool:
    """A VP's PP whose preposition says where to: into, onto, beneath…."""
    for pp in _phrases(tree, "PP"):
        if tree.labels[tree.parent[pp]] == "VP" and _first_word(tree, pp) in DESTINATION_PREPOSITIONS:
            return True
    return False


def repetition(tree: Tree) -> bool:
    """A word saying how often: once, twice, three times, again."""
    words = [w.lower() for w in tree.words()]
    return any(w in REPETITION_WORDS for w in words)


def adverb(tree: Tree) -> bool:
    """An ADVP in a clause or verb phrase: firmly, gently."""
    return any(tree.labels[tree.parent[a]] in {"VP", "S"} for a in _phrases(tree, "ADVP"))


def clause_with_subject(tree: Tree) -> bool:
    """A clause with its own subject: (S (NP ...) (VP ...))."""
    for s in _phrases(tree, "S"):
        labels = _labels(tree, _kids(tree, s))
        if "NP" in labels and "VP" in labels and labels.index("NP") < labels.index("VP"):
            return True
    return False


def passive(tree: Tree) -> bool:
    """A passive verb phrase: 'is heated', 'be removed'."""
    for vp in _phrases(tree, "VP"):
        kids = _kids(tree, vp)
        if not kids or tree.labels[kids[0]] not in {"VB", "VBZ", "VBP", "VBD", "VBN", "VBG"}:
            continue
        if _first_word(tree, kids[0]) not in PASSIVE_AUX:
            continue
        for k in kids[1:]:
            if tree.labels[k] == "VP" and tree.labels[_kids(tree, k)[0]] == "VBN":
                return True
    return False


def fragment(tree: Tree) -> bool:
    """A sentence that is not a clause: FRAG, or a bare NP, ADJP, PP or ADVP."""
    return tree.labels[_root_clause(tree)] in {"FRAG", "NP", "ADJP", "PP", "ADVP"}


def number(tree: Tree) -> bool:
    """A number (CD): 2 cups, 10 minutes."""
    return any(tree.labels[p] == "CD" for p in tree.preterminals())


def parenthetical(tree: Tree) -> bool:
    """Words in parentheses."""
    return "-LRB-" in tree.words()


NOUN_TAGS = {"NN", "NNS", "NNP", "NNPS"}


def ing_head_noun(tree: Tree) -> bool:
    """A noun phrase headed by an -ing noun: (NP (DT the) (JJ outer) (NN casing))."""
    for np in _phrases(tree, "NP"):
        kids = _kids(tree, np)
        last = kids[-1]
        if tree.labels[last] in NOUN_TAGS and _first_word(tree, last).endswith("ing") and len(kids) > 1:
            return True
    return False


def coordinated_adverbs(tree: Tree) -> bool:
    """(ADVP (RB completely) (CC and) (RB firmly))."""
    return any(_labels(tree, _kids(tree, a)) == ["RB", "CC", "RB"] for a in _phrases(tree, "ADVP"))


def purpose_with_coordinated_vps(tree: Tree) -> bool:
    """(S (VP (TO to) (VP (VP ...) (CC and) (VP ...)))): one purpose clause, two actions."""
    for vp in _phrases(tree, "VP"):
        kids = _kids(tree, vp)
        if len(kids) == 2 and tree.labels[kids[0]] == "TO" and tree.labels[kids[1]] == "VP":
            inner = _labels(tree, _kids(tree, kids[1]))
            if inner.count("VP") >= 2 and "CC" in inner:
                return True
    return False


def clause_coordinated_with_own_subject(tree: Tree) -> bool:
    """(S (S (VP ...)) (CC and) (S (NP ...) (VP (MD will) ...))): an action and its effect."""
    s = _root_clause(tree)
    kids = _kids(tree, s)
    labels = _labels(tree, kids)
    for i in range(len(labels) - 2):
        if labels[i:i + 3] == ["S", "CC", "S"]:
            first, second = kids[i], kids[i + 2]
            if _labels(tree, _kids(tree, first))[:1] == ["VP"] and "NP" in _labels(tree, _kids(tree, second)):
                return True
    return False


def up_to(tree: Tree) -> bool:
    """(PP (IN up) (PP (TO to) NP))."""
    for pp in _phrases(tree, "PP"):
        kids = _kids(tree, pp)
        if len(kids) == 2 and tree.labels[kids[0]] == "IN" and _first_word(tree, kids[0]) == "up" \
                and tree.labels[kids[1]] == "PP" and _first_word(tree, kids[1]) == "to":
            return True
    return False


def particle_before_object(tree: Tree) -> bool:
    """(VP (VB Plug) (PRT (RP in)) (NP ...))."""
    for vp in _phrases(tree, "VP"):
        labels = _labels(tree, _kids(tree, vp))
        if labels[:3] in (["VB", "PRT", "NP"], ["VBP", "PRT", "NP"]):
            return True
    return False


def _imperative_vps(tree: Tree) -> list[int]:
    """The VPs of the root clause headed by a base-form verb, conjuncts included."""
    out = []
    stack = [k for k in _kids(tree, _root_clause(tree)) if tree.labels[k] == "VP"]
    while stack:
        vp = stack.pop()
        kids = _kids(tree, vp)
        if tree.labels[kids[0]] == "VB":
            out.append(vp)
        stack.extend(k for k in kids if tree.labels[k] == "VP" and tree.labels[kids[0]] == "VP")
    return out


def telegraphic(tree: Tree) -> bool:
    """An imperative whose object has no article: (VP (VB Fill) (NP (NN pot)) …)."""
    for vp in _imperative_vps(tree):
        nps = [k for k in _kids(tree, vp) if tree.labels[k] == "NP"]
        if nps and _labels(tree, _kids(tree, nps[0]))[:1] in (["NN"], ["NNP"]) \
                and _labels(tree, _kids(tree, nps[0]))[-1] == "NN":
            return True
    return False


def list_line(tree: Tree) -> bool:
    """A list line: no final punctuation (Press the “Start” button)."""
    return tree.labels[tree.preterminals()[-1]] != "."


def fronted_adverbial(tree: Tree) -> bool:
    """A phrase and a comma before an imperative: The next day, drain …; Using a brush, sweep …."""
    kids = _kids(tree, _root_clause(tree))
    labels = _labels(tree, kids)
    return (len(labels) >= 3 and labels[0] in {"PP", "NP", "ADVP", "S", "SBAR"}
            and labels[1] == "," and "VP" in labels[2:]
            and tree.labels[_kids(tree, kids[labels.index("VP", 2)])[0]] == "VB")


def predicate_after_object(tree: Tree) -> bool:
    """A secondary predicate or particle after the object: wipe the tray clean, slide it back,
    push the lever down."""
    for vp in _phrases(tree, "VP"):
        labels = _labels(tree, _kids(tree, vp))
        for a, b, c in zip(labels, labels[1:], labels[2:]):
            if a.startswith("VB") and b == "NP" and c in {"ADJP", "PRT"}:
                return True
            if a.startswith("VB") and b == "NP" and c == "ADVP" and \
                    _first_word(tree, _kids(tree, vp)[labels.index(c, 2)]) in {"back", "down", "up", "upside"}:
                return True
    return False


def modal_instruction(tree: Tree) -> bool:
    """An instruction in the second person with a modal: You should descale …."""
    kids = _kids(tree, _root_clause(tree))
    labels = _labels(tree, kids)
    if labels[:2] != ["NP", "VP"] or tree.words(kids[0])[0].lower() not in {"you", "we"}:
        return False
    return tree.labels[_kids(tree, kids[1])[0]] in {"MD", "VBP"}


def modal_passive(tree: Tree) -> bool:
    """A passive with a modal: The filter may be rinsed under the tap."""
    for vp in _phrases(tree, "VP"):
        kids = _kids(tree, vp)
        if tree.labels[kids[0]] == "MD" and passive(tree):
            return True
    return False


def bare_let(tree: Tree) -> bool:
    """let / allow / leave with a clause but no object: Let cool for 20 minutes; Allow to dry."""
    for vp in _phrases(tree, "VP"):
        kids = _kids(tree, vp)
        if len(kids) >= 2 and tree.labels[kids[0]] == "VB" and \
                _first_word(tree, kids[0]) in {"let", "allow", "leave"} and tree.labels[kids[1]] == "S" \
                and _labels(tree, _kids(tree, kids[1]))[:1] == ["VP"]:
            return True
    return False


def check_instruction(tree: Tree) -> bool:
    """A check of the state of things: Make sure / Be sure / Ensure / Check that …."""
    for vp in _phrases(tree, "VP"):
        kids = _kids(tree, vp)
        verb = _first_word(tree, kids[0])
        rest = _labels(tree, kids[1:])
        if verb in {"make", "be"} and any(tree.labels[k] == "ADJP" and _first_word(tree, k) == "sure"
                                          for k in kids[1:]):
            return True
        if verb in {"ensure", "check", "verify", "confirm"} and rest[:1] == ["SBAR"]:
            return True
    return False


def gerund_heading(tree: Tree) -> bool:
    """A heading that is a gerund phrase: (ROOT (S (VP (VBG Descaling) (NP the kettle))))."""
    s = _root_clause(tree)
    kids = _kids(tree, s)
    return (tree.labels[s] == "S" and _labels(tree, kids) == ["VP"]
            and tree.labels[_kids(tree, kids[0])[0]] == "VBG")


CONSTRUCTIONS: dict[str, Callable[[Tree], bool]] = {
    "imperative": imperative,
    "coordinated verbs (shared object)": coordinated_verbs,
    "coordinated VPs": coordinated_vps,
    "comma-coordinated VPs (3+)": comma_coordinated_vps,
    "purpose clause (to + VP)": purpose_clause,
    "Do not / Don't / Never": negative_imperative,
    "fronted condition (If/When/Once ...,)": condition_clause,
    "until/when/while clause in VP": time_clause_in_vp,
    "particle (PRT)": particle,
    "quoted key name": quoted_name,
    "two-noun compound": compound_noun,
    "three-noun compound": three_noun_compound,
    "coordinated objects": coordinated_objects,
    "PP destination in VP": pp_destination,
    "repetition (once/twice/times)": repetition,
    "adverb (ADVP)": adverb,
    "clause with its own subject": clause_with_subject,
    "passive": passive,
    "fragment": fragment,
    "number (CD)": number,
    "parentheses": parenthetical,
    "-ing head noun (the outer casing)": ing_head_noun,
    "coordinated adverbs (completely and firmly)": coordinated_adverbs,
    "purpose clause with coordinated VPs": purpose_with_coordinated_vps,
    "VP and clause with its own subject (… and the lid will open)": clause_coordinated_with_own_subject,
    "up to (PP (IN up) (PP (TO to) NP))": up_to,
    "particle before the object (Plug in the toaster)": particle_before_object,
    "telegraphic: object without article (Fill pot with water)": telegraphic,
    "list line: no final punctuation": list_line,
    "fronted adverbial before the imperative (The next day, drain …)": fronted_adverbial,
    "predicate or particle after the object (wipe the tray clean)": predicate_after_object,
    "second-person modal (You should descale …)": modal_instruction,
    "modal passive (The filter may be rinsed …)": modal_passive,
    "let/allow/leave without object (Let cool for 20 minutes)": bare_let,
    "check (Make sure / Ensure / Check that …)": check_instruction,
    "gerund heading (Descaling the kettle)": gerund_heading,
}


def counts(trees: list[Tree]) -> dict[str, int]:
    """How many of `trees` show each construction, by its name in CONSTRUCTIONS."""
    return {name: sum(1 for t in trees if detect(t)) for name, detect in CONSTRUCTIONS.items()}


def main() -> int:
    """Print the counts for the train and test splits as a Markdown table; the exit code."""
    from manualplan.parse.treebank import load_test, load_train
    train, test = load_train(), load_test()
    train_counts, test_counts = counts(train), counts(test)
    print(f"| construction | train | test |\n|---|---|---|\n| all trees | {len(train)} | {len(test)} |")
    for name in CONSTRUCTIONS:
        print(f"| {name} | {train_counts[name]} | {test_counts[name]} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
