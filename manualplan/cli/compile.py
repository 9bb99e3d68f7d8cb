"""`manualplan compile MANUAL`: a manual's text to a typed, checked task plan."""

from __future__ import annotations

import argparse
import json
import sys


def add_arguments(p: argparse.ArgumentParser) -> None:
    """Describe `manualplan compile` on its parser: what it does, its arguments, its `run`."""
    from manualplan.cli.shared import MANUAL_HELP, add_compile_options, add_quiet

    p.description = "Segment, parse, run the rules and compile a manual into a plan."
    p.epilog = ("stdout (or -o OUT) carries the plan alone, in every format; --explain writes "
                "its explanation to stderr. Exit status: 0 a plan, 1 a plan with error "
                "diagnostics, 2 unusable input.")
    p.add_argument("file", help=MANUAL_HELP)
    add_compile_options(p)
    p.add_argument("--format", choices=["table", "json", "yaml"], default="table")
    p.add_argument("-o", "--output", metavar="OUT", help="write the plan here instead of stdout")
    p.add_argument("--explain", action="store_true",
                   help="per sentence, on stderr: the tree, the pruned tree, and which rule "
                        "made which step")
    add_quiet(p)
    from manualplan.cli import compile_corpus
    compile_corpus.add_arguments(p)     # several manuals or a directory: a corpus
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run `manualplan compile` with the parsed `args`; the exit code."""
    from manualplan.cli import compile_corpus
    corpus_exit = compile_corpus.run_if_corpus(args)
    if corpus_exit is not None:
        return corpus_exit
    from manualplan.api import NoSentencesError
    from manualplan.cli.progress import Progress
    from manualplan.cli.shared import load_compiler
    from manualplan.errors import printable
    from manualplan.io import check_output_path, read_input, write_text

    if args.output:     # before the work: a bad -o found after parsing loses it all
        check_output_path(args.output, "-o", inputs=[args.file, args.rules])
    text, source = read_input(args.file)
    with Progress.for_command(args.quiet) as progress, progress.task(f"compiling {source}"):
        outcome = load_compiler(args).compile(text, source, trace=args.explain)
    plan = outcome.plan
    if not plan.sentences:      # an empty plan from an empty file would look like success
        raise NoSentencesError(source, plan.title, text)
    if args.format == "json":
        rendered = json.dumps(plan.to_json(), indent=2, ensure_ascii=False) + "\n"
    elif args.format == "yaml":
        import yaml
        rendered = yaml.safe_dump(plan.to_json(), sort_keys=False, allow_unicode=True, width=100)
    else:
        rendered = printable(render_table(plan, text))
    if args.explain:
        sys.stderr.write(printable(render_explanation(outcome)) + "\n")
    if args.output:
        write_text(args.output, rendered)
    else:
        sys.stdout.write(rendered)
    return 1 if any(d.severity == "error" for d in plan.diagnostics) else 0


def _object_text(obj) -> str:
    return obj.name if obj else "—"


def render_table(plan, source_text: str | None = None) -> str:
    """A table like the method's Table 1, then prohibitions and diagnostics.

    With the manual's text, a diagnostic says where it is as `FILE:line:col:`, as compiler
    messages do (editors jump to it); without, as a character span `[start:end]`.
    """
    rows = [("No.", "Action", "Object", "Location", "Notes")]
    for step in plan.steps:
        notes = []
        if step.implied:
            notes.append("implied")
        if step.times != 1:
            notes.append(f"×{step.times}")
        if step.setting:
            notes.append(step.setting.text)
        if step.duration:
            d = step.duration
            notes.append(f"{d.text} ({d.seconds:g}" + (f"–{d.upto:g}" if d.upto else "") + " s)")
        if step.schedule:
            notes.append(f"{step.schedule.text} (schedule)")
        if step.condition:
            notes.append(step.condition.text)
        if step.until:
            notes.append(step.until.text)
        if step.mood.value != "imperative":
            notes.append(step.mood.value)
        if step.label:
            notes.append(step.label)
        location = f"{step.location.relation} {step.location.object.name}" if step.location else ""
        rows.append((str(step.sentence or ""), step.action, _object_text(step.object), location,
                     "; ".join(notes)))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    lines = []
    if plan.title:
        lines.append(f"Task: {plan.title}")
    for n, row in enumerate(rows):
        lines.append("  ".join(cell.ljust(w) for cell, w in zip(row, widths)).rstrip())
        if n == 0:
            lines.append("  ".join("-" * w for w in widths))
    if plan.constraints:
        lines.append("")
        lines.append("Prohibitions:")
        for c in plan.constraints:
            where = f" {c.location.relation} {c.location.object.name}" if c.location else ""
            when = f" {c.condition.text}" if c.condition else ""
            label = f"  [{c.label}]" if c.label else ""
            lines.append(f"  {c.sentence}: do not {c.action} {_object_text(c.object)}{where}"
                         f"{when}{label}")
    if plan.checks:
        lines.append("")
        lines.append("Checks:")
        for k in plan.checks:
            lines.append(f"  {k.sentence}: make sure {_object_text(k.object)}: {k.state}")
    if plan.diagnostics:
        lines.append("")
        lines.append("Diagnostics:")
        for d in plan.diagnostics:
            lines.append(f"  {_diagnostic_line(d, plan.source, source_text)}")
    return "\n".join(lines) + "\n"


def _diagnostic_line(d, source: str, source_text: str | None) -> str:
    what = f"sentence {d.sentence}" if d.sentence else "document"
    if d.span and source_text is not None:
        from manualplan.errors import position_of
        return f"{position_of(source_text, d.span[0], source)}: {d.severity}: {what}: {d.message}"
    span = f" [{d.span[0]}:{d.span[1]}]" if d.span else ""
    return f"{d.severity}: {what}{span}: {d.message}"


def render_explanation(outcome) -> str:
    """The `--explain` text: per sentence its tree, the pruned tree, the rules that fired
    and the steps they made."""
    steps_by_sentence: dict[int, list] = {}
    for step in outcome.plan.steps:
        steps_by_sentence.setdefault(step.sentence, []).append(step)
    infos = {info.index: info for info in outcome.plan.sentences}
    out = []
    for trace in outcome.traces:
        out.append(f"== sentence {trace.index}: {trace.text}")
        out.append("tree:")
        out.append(_indent(trace.tree.pretty()))
        out.append("pruned:")
        out.append(_indent(trace.pruned.pretty() if trace.pruned is not None else "(pruned away)"))
        if trace.fired:
            out.append("rules fired:")
            for f in trace.fired:
                out.append(f"  {_describe_firing(f)}")
        for step in steps_by_sentence.get(trace.index, []):
            out.append(f"step {step.id}: {step.action} {_object_text(step.object)}  <- {step.rule}")
        why = infos[trace.index].why_no_step if trace.index in infos else None
        if why is not None:
            out.append(f"no step: {NO_STEP_REASONS[why]}")
        out.append("")
    return "\n".join(out)


# What `--explain` says of a sentence that gave no step (SentenceInfo.why_no_step).
NO_STEP_REASONS = {
    "prohibition": "it forbids (see Prohibitions)",
    "check": "it asks to verify a state (see Checks)",
    "description": "a description: its subject is not the reader",
    "caution": "a caution: it says what may happen, not what to do",
    "purpose": "its verbs are in purpose clauses",
    "condition": "its verbs are in if/when/until clauses only",
    "question": "a question",
    "heading": "no verb: a title, heading or label",
    "unknown": "no rule made a step of its verbs",
}


def _describe_firing(firing) -> str:
    stage = getattr(firing, "stage", "")
    rule = getattr(firing, "rule", "")
    before = getattr(firing, "before", "") or getattr(firing, "subtree", "")
    return f"[{stage}] {rule}: {before}"


def _indent(text: str) -> str:
    return "\n".join("  " + line for line in text.splitlines())
