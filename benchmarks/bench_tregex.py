"""Tregex matching speed: manualplan vs nltk.tgrep vs pytregex on the WSJ sample.

    NLTK_DATA=../shared/nltk_data .venv/bin/python benchmarks/bench_tregex.py [--trees N]
        [--skip-pytregex] [--profile] [--quiet]

Runs the same 20 patterns (dominance, sisters, precedence, regex labels, heads, negation)
over the 3,914 trees of nltk's Penn Treebank sample with each tool, checks that they find
the same nodes where their semantics agree, and prints trees per second per tool and the
ratios. Tree conversion is done before timing. Our per-tree caches (label index, leaf
edges, heads) live on the tree: by default they are kept across patterns, as when a rule
set runs many patterns over one parse; `--cold` clears them before every pattern, as for
the fresh trees Tsurgeon makes, so their cost is counted every time. Times are CPU
seconds of this process (time.process_time), steadier than wall time on a shared machine.
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import sys
import time
import warnings
from collections import Counter
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from manualplan.cli.progress import Progress  # noqa: E402
from manualplan.rules.tregex import compile_pattern  # noqa: E402
from manualplan.trees import Tree  # noqa: E402

BASIC = r"(?:[-=|#^~_\[]|$)"  # where Stanford's basic category ends

# (Tregex pattern, nltk.tgrep spelling or None where tgrep has no equivalent)
PATTERNS: list[tuple[str, str | None]] = [
    ("NP < DT", "NP < DT"),
    ("@NP < (DT $+ JJ)", f"/^NP{BASIC}/ < (DT $. JJ)"),
    ("@VP < (/^VB/ $++ @NP)", f"/^VP{BASIC}/ < (/^VB/ $.. /^NP{BASIC}/)"),
    ("S < (@NP $++ @VP)", f"S < (/^NP{BASIC}/ $.. /^VP{BASIC}/)"),
    ("@NP << NNP", f"/^NP{BASIC}/ << NNP"),
    ("@PP >> @VP", f"/^PP{BASIC}/ >> /^VP{BASIC}/"),
    ("/^NN/ . /^VB/", "/^NN/ . /^VB/"),
    ("JJ .. NNS", "JJ .. NNS"),
    ("/^VB/ , MD", "/^VB/ , MD"),
    ("@NP !< DT", f"/^NP{BASIC}/ !< DT"),
    ("@VP !<< @NP", f"/^VP{BASIC}/ !<< /^NP{BASIC}/"),
    ("NP <, DT <- NN", "NP <, DT <- NN"),
    ("NP <: /^NN/", "NP <: /^NN/"),
    ("@VP <<: /^VB/", f"/^VP{BASIC}/ <<: /^VB/"),
    ("IN $+ @NP", f"IN $. /^NP{BASIC}/"),
    ("S <2 @VP", f"S <2 /^VP{BASIC}/"),
    (r"/^S/ < (-NONE- < /^\*T\*/)", r"/^S/ < (-NONE- < /^\*T\*/)"),
    ("@NP !<< /^VB/ > @PP", f"/^NP{BASIC}/ !<< /^VB/ > /^PP{BASIC}/"),
    ("NP <<# NN", None),
    ("VP <# VBD $-- @NP", None),
]


def load_trees(limit: int | None):
    try:
        from nltk.corpus import treebank
        trees = list(treebank.parsed_sents())
    except LookupError:
        sys.exit("the WSJ sample is missing: set NLTK_DATA=../shared/nltk_data (it needs "
                 "corpora/treebank.zip), or run `python -m nltk.downloader treebank`")
    return trees[:limit] if limit else trees


def clear_caches(trees: list[Tree]) -> None:
    for t in trees:
        t._memo = None
        t._label_index = None


def run_ours(pattern: str, trees: list[Tree]):
    p = compile_pattern(pattern)
    found: list[set[int]] = []
    matches = 0
    for t in trees:
        nodes = set()
        for m in p.matches(t):
            matches += 1
            nodes.add(m.node)
        found.append(nodes)
    return found, matches


def run_tgrep(pattern: str, ptrees, positions):
    from nltk.tgrep import tgrep_compile, tgrep_positions
    compiled = tgrep_compile(pattern)
    found = []
    for i, hits in enumerate(tgrep_positions(compiled, ptrees, search_leaves=False)):
        index = positions[i]
        found.append({index[p] for p in hits})
    return found


def run_pytregex(pattern: str, ptrees_pytregex, node_index):
    from pytregex.tregex import TregexPattern
    hits = TregexPattern(pattern).findall(ptrees_pytregex)
    found: list[set[int]] = [set() for _ in ptrees_pytregex]
    for node in hits:
        tree_i, n = node_index[id(node)]
        found[tree_i].add(n)
    return found, len(hits)


def timed(fn, *args):
    # CPU time of this process: the machine is shared, and wall time mostly measures the
    # neighbours (the tools are single-threaded, so CPU time is what they cost).
    start = time.process_time()
    out = fn(*args)
    return out, time.process_time() - start


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trees", type=int, default=None, help="use only the first N trees")
    ap.add_argument("--skip-pytregex", action="store_true")
    ap.add_argument("--skip-tgrep", action="store_true")
    ap.add_argument("--cold", action="store_true",
                    help="clear our per-tree caches before every pattern")
    ap.add_argument("--profile", action="store_true", help="cProfile our matcher over all patterns")
    ap.add_argument("-q", "--quiet", action="store_true", help="show no progress")
    args = ap.parse_args()
    warnings.simplefilter("ignore")
    with Progress.for_command(args.quiet) as progress:
        return compare(args, progress)


def compare(args, progress) -> int:
    """Each pattern with each tool: a row per pattern, then the totals and the agreement."""
    with progress.task("reading the WSJ trees"):
        nltk_trees = load_trees(args.trees)
        ours = [Tree.from_nltk(t) for t in nltk_trees]
    n = len(nltk_trees)
    print(f"{n} WSJ trees, {sum(len(t) for t in ours):,} nodes; {len(PATTERNS)} patterns; "
          f"our per-tree caches {'cleared per pattern' if args.cold else 'kept across patterns'}\n")

    if args.profile:
        prof = cProfile.Profile(time.process_time)
        prof.enable()
        for pat, _ in PATTERNS:
            if args.cold:
                clear_caches(ours)
            run_ours(pat, ours)
        prof.disable()
        pstats.Stats(prof).sort_stats("tottime").print_stats(15)
        return 0

    from nltk.tree import ParentedTree
    with progress.task("converting the trees for nltk.tgrep and pytregex"):
        ptrees = [ParentedTree.convert(t) for t in nltk_trees]
        # nltk treepositions() is preorder with leaves, like our node numbering.
        positions = [{pos: i for i, pos in enumerate(t.treepositions())} for t in ptrees]
        py_trees, py_index = [], {}
        if not args.skip_pytregex:
            from pytregex.tree import Tree as PyTree
            for i, t in enumerate(ours):
                (pt,) = list(PyTree.fromstring(t.to_ptb()))
                py_trees.append(pt)
                for j, node in enumerate(pt.preorder_iter()):
                    py_index[id(node)] = (i, j)

    totals = Counter()
    header = f"{'pattern':34} {'matches':>8} {'ours t/s':>10} {'tgrep t/s':>10} {'pytregex t/s':>12} {'x tgrep':>8} {'x pytregex':>10}"
    print(header)
    print("-" * len(header))
    notes = []
    for pat, tgrep_pat in progress.track(PATTERNS, "patterns, each with each tool"):
        if args.cold:
            clear_caches(ours)
        (found, matches), t_ours = timed(run_ours, pat, ours)
        totals["ours"] += t_ours
        row = f"{pat[:34]:34} {matches:8d} {n / t_ours:10.0f}"
        t_tgrep = None
        if tgrep_pat is not None and not args.skip_tgrep:
            found_tg, t_tgrep = timed(run_tgrep, tgrep_pat, ptrees, positions)
            totals["tgrep"] += t_tgrep
            totals["ours_tgrep"] += t_ours
            diff = sum(1 for a, b in zip(found, found_tg) if a != b)
            if diff:
                notes.append(f"{pat!r}: differs from tgrep on {diff} trees")
            row += f" {n / t_tgrep:10.0f}"
        else:
            row += f" {'-':>10}"
        t_py = None
        if not args.skip_pytregex:
            try:
                (found_py, _), t_py = timed(run_pytregex, pat, py_trees, py_index)
            except BaseException as e:  # pytregex exits or raises on what it cannot parse
                notes.append(f"{pat!r}: pytregex failed: {type(e).__name__}: {e}")
            else:
                totals["pytregex"] += t_py
                totals["ours_py"] += t_ours
                diff = sum(1 for a, b in zip(found, found_py) if a != b)
                if diff:
                    notes.append(f"{pat!r}: differs from pytregex on {diff} trees")
        row += f" {n / t_py:12.0f}" if t_py else f" {'-':>12}"
        row += f" {t_tgrep / t_ours:8.1f}" if t_tgrep else f" {'-':>8}"
        row += f" {t_py / t_ours:10.1f}" if t_py else f" {'-':>10}"
        print(row, flush=True)

    print("-" * len(header))
    print(f"ours: {len(PATTERNS) * n / totals['ours']:,.0f} tree-patterns/s over all {len(PATTERNS)} patterns")
    if totals["tgrep"]:
        print(f"vs nltk.tgrep (shared patterns): {totals['tgrep'] / totals['ours_tgrep']:.1f}x faster")
    if totals["pytregex"]:
        print(f"vs pytregex (patterns it ran): {totals['pytregex'] / totals['ours_py']:.1f}x faster")
    print("\nagreement:", "all tools found the same nodes" if not notes else "")
    for note in notes:
        print("  " + note)
    if any("pytregex on" in note for note in notes):
        print("  why pytregex differs: its basic category cuts a label only at '-', Stanford's "
              "at the first of -=|#^~_[ (so @NP misses NP=2, and `-NONE-` becomes ''); its "
              "head rules work on those categories too. We follow Stanford.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
