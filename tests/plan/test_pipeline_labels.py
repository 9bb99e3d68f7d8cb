"""The text stage's labels reach the compiler: a `WARNING:` line's sentence comes to
`compile_plan` with its label and where the label is written."""

from __future__ import annotations

from manualplan.plan import pipeline


def test_labels_are_handed_to_the_compilers_input(shipped_rules, fixed_parser, monkeypatch):
    text = "WARNING: Never touch the plate.\nWipe the lid.\n"
    parser = fixed_parser({
        ("Never", "touch", "the", "plate", "."):
            "(ROOT (S (ADVP (RB Never)) (VP (VB touch) (NP (DT the) (NN plate))) (. .)))",
        ("Wipe", "the", "lid", "."): "(ROOT (S (VP (VB Wipe) (NP (DT the) (NN lid))) (. .)))",
    })
    seen = []
    real = pipeline.compile_plan

    def spy(inputs, *args, **kwargs):
        seen.extend(inputs)
        return real(inputs, *args, **kwargs)

    monkeypatch.setattr(pipeline, "compile_plan", spy)
    plan = pipeline.compile_text(text, "m.txt", rules=shipped_rules, parser=parser).plan
    assert [(s.text, s.label) for s in seen] == [("Never touch the plate.", "WARNING"),
                                                 ("Wipe the lid.", None)]
    lo, hi = seen[0].label_span
    assert text[lo:hi] == "WARNING"
    assert [c.action for c in plan.constraints] == ["touch"]


def test_a_question_heading_gives_the_answers_pronoun_its_antecedent(shipped_rules, fixed_parser):
    text = "Wipe the base.\n\nCan I wash the jug in the dishwasher?\nYes, but rinse it first.\n"
    parser = fixed_parser({
        ("Wipe", "the", "base", "."): "(ROOT (S (VP (VB Wipe) (NP (DT the) (NN base))) (. .)))",
        ("Can", "I", "wash", "the", "jug", "in", "the", "dishwasher", "?"):
            "(ROOT (SQ (MD Can) (NP (PRP I)) (VP (VB wash) (NP (DT the) (NN jug)) (PP (IN in) "
            "(NP (DT the) (NN dishwasher)))) (. ?)))",
        ("Yes", ",", "but", "rinse", "it", "first", "."):
            "(ROOT (S (INTJ (UH Yes)) (, ,) (CC but) (VP (VB rinse) (NP (PRP it)) (ADVP (RB first))) (. .)))",
    })
    plan = pipeline.compile_text(text, "faq.txt", rules=shipped_rules, parser=parser).plan
    assert [(s.action, s.object.head) for s in plan.steps if not s.implied] == [
        ("wipe", "base"), ("rinse", "jug")]
    assert len(plan.sentences) == 2          # the question is a heading, not a sentence
