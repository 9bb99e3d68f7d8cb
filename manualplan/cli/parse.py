"""`manualplan parse FILE`: one constituency tree per sentence of a manual.

Output forms:
- ptb (default): one tree per line, nothing else, so the output reads back as
  a tree file (`manualplan match PATTERN out.mrg`);
- pretty: `# title: ...` first when the manual has one, then per sentence a
  `# sentence N (step S): text` comment line and the indented tree;
- json: JSON Lines, one object per sentence (index, text, span, marker, step, label,
  tokens with spans, tree, warnings, fallback, parser, model, source, title).

Warnings (e.g. a sentence that got a flat fallback tree) go to stderr as
`FILE:line:col: warning: ...`. Exit status: 0 all parsed, 1 some sentence
needed a fallback tree (all trees are still printed), 2 unusable input.
"""

from __future__ import annotations

import argparse
import json
import sys


def add_arguments(p: argparse.ArgumentParser) -> None:
    """Describe `manualplan parse` on its parser: what it does, its arguments, its `run`."""
    from manualplan.cli.shared import MANUAL_HELP, add_parser_options, add_quiet

    p.description = "Segment a manual into sentences and print one parse tree per sentence."
    p.epilog = (
        "The title line is not a sentence; --format pretty shows it as '# title: ...'. "
        "Warnings go to stderr. Exit status: 0 every sentence parsed, 1 some sentence got "
        "only a fallback (e.g. flat) tree, 2 unusable input.")
    p.add_argument("file", metavar="FILE", help=MANUAL_HELP)
    p.add_argument("--pretokenized", action="store_true",
                   help="FILE holds one sentence per line, tokens separated by spaces")
    p.add_argument("--format", choices=["ptb", "pretty", "json"], default="ptb",
                   help="ptb: one tree per line (default); pretty: indented; json: JSON Lines")
    add_parser_options(p)
    add_quiet(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run `manualplan parse` with the parsed `args`; the exit code."""
    from manualplan.api import NoSentencesError
    from manualplan.cli.progress import Progress
    from manualplan.cli.shared import parser_options
    from manualplan.errors import position_of, printable
    from manualplan.io import read_input
    from manualplan.parse import ParseCache, get_parser, parse_document
    from manualplan.text import pretokenized, segment

    text, source = read_input(args.file)
    doc = (pretokenized if args.pretokenized else segment)(text, source)
    if not doc.sentences:
        raise NoSentencesError(source, doc.title, text)

    def warn(message: str) -> None:
        print(f"manualplan parse: warning: {message}", file=sys.stderr)

    parser = get_parser(args.parser, **parser_options(args))
    cache = None if args.no_cache else ParseCache.default(warn=warn)
    try:
        with Progress.for_command(args.quiet) as progress, \
                progress.task(f"parsing {len(doc.sentences)} sentences of {source}"):
            parsed = parse_document(doc, parser, cache)
    finally:
        if cache is not None:
            cache.close()

    out = sys.stdout
    if args.format == "pretty" and doc.title:
        out.write(printable(f"# title: {doc.title}\n"))
    for n, item in enumerate(parsed):
        for message in item.warnings:
            where = position_of(doc.text, item.sentence.span[0], doc.source)
            print(f"{where}: warning: sentence {item.sentence.index}: {message}", file=sys.stderr)
        if args.format == "ptb":
            out.write(item.tree.to_ptb() + "\n")
        elif args.format == "pretty":
            if n:
                out.write("\n")
            out.write(printable(f"# {_heading(item.sentence)}\n{item.tree.pretty()}\n"))
        else:
            out.write(json.dumps(sentence_json(doc, item, parser), ensure_ascii=False) + "\n")
    return 1 if any(item.fallback for item in parsed) else 0


def sentence_json(doc, item, parser) -> dict:
    """The JSON line `manualplan parse --format json` writes for one parsed sentence."""
    s = item.sentence
    return {
        "source": doc.source, "title": doc.title, "index": s.index, "text": s.text,
        "span": list(s.span), "marker": s.marker, "step": s.step, "label": s.label,
        "label_span": list(s.label_span) if s.label_span else None,
        "tokens": [{"text": t.text, "original": t.original, "span": list(t.span)}
                   for t in s.tokens],
        "tree": item.tree.to_ptb(), "warnings": list(item.warnings), "fallback": item.fallback,
        "parser": parser.name, "model": parser.model,
    }


def _heading(sentence) -> str:
    step = f" (step {sentence.step})" if sentence.step is not None else ""
    text = " ".join(sentence.text.split())
    return f"sentence {sentence.index}{step}: {text}"
