"""Speed and memory of the built-in PCFG parser, against nltk's ViterbiParser on the same grammar.

    NLTK_DATA=../shared/nltk_data OMP_NUM_THREADS=1 .venv/bin/python benchmarks/bench_parser.py [--quiet]

Prints sentences/s (wall and CPU) on WSJ wsj_0170-0199 sentences of <= 25 tokens and on the
instruction test split, the process's peak RSS, and the speed ratio against
`nltk.ViterbiParser` running the same annotated grammar on a few short sentences (it is slow),
checking that both find trees of the same probability.
"""

from __future__ import annotations

import argparse
import math
import os
import resource
import sys
import time
from pathlib import Path

from manualplan.cli.progress import Progress

os.environ.setdefault("NLTK_DATA", str(Path(__file__).resolve().parents[1].parent / "shared" / "nltk_data"))


def timed(parser, sentences):
    wall, cpu = time.perf_counter(), time.process_time()
    for tokens in sentences:
        parser.parse(tokens)
    return time.perf_counter() - wall, time.process_time() - cpu


def nltk_peer(parser, sentences):
    """nltk's ViterbiParser on our annotated grammar, with each sentence's lexical scores as
    lexical rules (scaled uniformly so every tag's rules sum to at most 1; a filler word takes
    the rest). Returns (seconds, [(our log-prob, nltk log-prob)])."""
    import nltk
    import numpy as np

    from manualplan.parse.pcfg.cky import viterbi

    stage = parser._annotated
    grammar = stage.grammar
    symbols = [nltk.Nonterminal(s) for s in grammar.symbols]
    rules = []
    for (a, b, c), s in zip(grammar.binary.tolist(), grammar.binary_score.tolist()):
        rules.append(nltk.ProbabilisticProduction(symbols[a], [symbols[b], symbols[c]], prob=math.exp(s)))
    for (a, b), s in zip(grammar.unary.tolist(), grammar.unary_score.tolist()):
        rules.append(nltk.ProbabilisticProduction(symbols[a], [symbols[b]], prob=math.exp(s)))
    seconds = 0.0
    pairs = []
    for tokens in sentences:
        words = [f"w{i}" for i in range(len(tokens))]  # one pseudo-word per position
        lex = stage.lexical_scores(tokens)
        scaled = lex - lex.max(axis=1, keepdims=True) - math.log(len(tokens))
        lexical = []
        for t in stage.tag_symbols.tolist():
            total = 0.0
            for i, w in enumerate(words):
                if np.isfinite(scaled[i, t]):
                    p = math.exp(scaled[i, t])
                    total += p
                    lexical.append(nltk.ProbabilisticProduction(symbols[t], [w], prob=p))
            lexical.append(nltk.ProbabilisticProduction(symbols[t], ["<filler>"], prob=1.0 - total))
        pcfg = nltk.PCFG(symbols[grammar.root], rules + lexical)
        ours, _ = viterbi(stage.compiled, scaled)
        start = time.perf_counter()
        best = list(nltk.ViterbiParser(pcfg, max_time=None).parse(words))
        seconds += time.perf_counter() - start
        pairs.append((ours, math.log(best[0].prob()) if best else -math.inf))
    return seconds, pairs


def measure(path: str, progress) -> int:
    """Child process: only the parser and the sentences, so peak RSS is the parser's own."""
    import json

    from manualplan.parse.pcfg import PcfgParser

    load = time.perf_counter()
    with progress.task("loading the parser"):
        parser = PcfgParser.load_default()
        parser.parse(["Warm", "up", "."])  # compile (or load the cached) kernels
    print(f"model {parser.model}: loaded and warmed up in {time.perf_counter() - load:.2f} s",
          flush=True)
    for name, sentences in json.loads(Path(path).read_text(encoding="utf-8")):
        wall, cpu = timed(parser, progress.track(sentences, f"parsing {name}"))
        tokens = sum(map(len, sentences))
        print(f"{name}: {len(sentences)} sentences ({tokens / len(sentences):.1f} tokens avg): "
              f"{len(sentences) / wall:.1f} sentences/s wall, {len(sentences) / cpu:.1f} /s CPU")
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"peak RSS of the parsing process: {peak:.0f} MB")
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--peer-sentences", type=int, default=3)
    ap.add_argument("--peer-max-tokens", type=int, default=7)
    ap.add_argument("-q", "--quiet", action="store_true", help="show no progress")
    ap.add_argument("--child", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        with Progress.for_command(args.quiet) as progress:
            return measure(args.child, progress)
    return compare(args)


def compare(args) -> int:
    """The parent process: the sentences, the child that times our parser on them, then our
    parser against nltk's on a few short ones. (The child draws its own progress: the
    parent's is down meanwhile, so the two never share the terminal.)"""
    import json
    import subprocess
    import tempfile

    from manualplan.parse.pcfg import PcfgParser, corpus
    from manualplan.trees import Tree

    with Progress.for_command(args.quiet) as progress, progress.task("reading the sentences"):
        wsj = [Tree(t).words() for t in corpus.wsj_trees(corpus.WSJ_TEST_FILES)]
        instructions = [Tree(t).words() for t in corpus.instruction_trees("test")]
    short = [w for w in wsj if len(w) <= 25]
    sets = [(n, s) for n, s in (("WSJ <= 25 tokens", short), ("instruction test", instructions)) if s]
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(sets, f)
    try:
        done = subprocess.run([sys.executable, __file__, "--child", f.name]
                              + (["--quiet"] if args.quiet else []))
    finally:
        os.unlink(f.name)
    if done.returncode:
        return done.returncode
    parser = PcfgParser.load_default()
    parser.parse(["Warm", "up", "."])

    peer = [w for w in short if len(w) <= args.peer_max_tokens][:args.peer_sentences]
    if peer:
        with Progress.for_command(args.quiet) as progress:
            nltk_seconds, pairs = nltk_peer(
                parser, progress.track(peer, "nltk's ViterbiParser (slow)", len(peer)))
        ours_wall, _ = timed(parser, peer)
        same = all(abs(a - b) < 1e-6 for a, b in pairs)
        print(f"peer nltk.ViterbiParser on the same grammar, {len(peer)} sentences of <= "
              f"{args.peer_max_tokens} tokens: {len(peer) / nltk_seconds:.3f} sentences/s; ours "
              f"{len(peer) / ours_wall:.1f} sentences/s: ratio {nltk_seconds / ours_wall:.0f}x; "
              f"same best probability: {same}")
        if not same:
            print(f"  log-probs (ours, nltk): {pairs}", file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
