"""What several commands share: the manual argument (a file, or `-` for standard input), the
parser options (`--parser`, `--stanza-dir`, `--no-cache`), the compile options (`--rules`,
`--lexicon`), and `--quiet`."""

from __future__ import annotations

import argparse

MANUAL_HELP = "the manual (UTF-8 text); - reads standard input"


def add_parser_options(p: argparse.ArgumentParser) -> None:
    """`--parser`, `--stanza-dir` and `--no-cache`."""
    p.add_argument("--parser", choices=["pcfg", "stanza"], default="pcfg",
                   help="pcfg: the built-in parser (default); stanza: stanza's neural parser")
    p.add_argument("--stanza-dir", metavar="DIR",
                   help="local stanza resources for --parser stanza (nothing is downloaded)")
    p.add_argument("--no-cache", action="store_true", help="don't read or write the parse cache")


def add_compile_options(p: argparse.ArgumentParser) -> None:
    """The parser options, `--rules` and `--lexicon`: what `compile` and `simulate MANUAL`
    compile with."""
    p.add_argument("--rules", metavar="DIR",
                   help="rule directory or .rules file (default: the shipped rules/)")
    p.add_argument("--lexicon", metavar="FILE",
                   help="verb lexicon (default: verbs.tsv in the --rules directory when it has "
                        "one, else the shipped rules/verbs.tsv)")
    add_parser_options(p)


def add_quiet(p: argparse.ArgumentParser) -> None:
    """`-q/--quiet`: no progress display."""
    p.add_argument("-q", "--quiet", action="store_true",
                   help="show no progress (it is shown on stderr only when that is a terminal)")


def parser_options(args: argparse.Namespace) -> dict:
    """The keyword options of `get_parser` the command line gives."""
    from manualplan.errors import ManualplanError

    if args.stanza_dir and args.parser != "stanza":
        raise ManualplanError("--stanza-dir is for --parser stanza")
    return {"resources_dir": args.stanza_dir} if args.stanza_dir else {}


def load_compiler(args: argparse.Namespace):
    """The `Compiler` the command line's `--rules`, `--lexicon` and parser options choose."""
    from manualplan.plan.pipeline import Compiler

    return Compiler.load(rules=args.rules, lexicon=args.lexicon, parser=args.parser,
                         parser_options=parser_options(args), use_cache=not args.no_cache)
