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
