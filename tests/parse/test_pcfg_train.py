"""Training: reproducible model files, clean splits, the imperative generator, the CLI."""

from __future__ import annotations

import dataclasses
import functools
import re
import zipfile

import numpy as np
import pytest

from manualplan.cli.main import main
from manualplan.errors import ManualplanError
from manualplan.parse.pcfg import PcfgParser, corpus, train
from manualplan.parse.pcfg.imperatives import base_form, imperatives_from, to_imperative
from manualplan.parse.pcfg.logprob import log_ratio, total
from manualplan.parse.pcfg.model import DEFAULT_MODEL_PATH, model_id
from manualplan.trees import Tree
from tests.support import REPO

SMALL = dataclasses.replace(train.TrainingSettings(), wsj_files=corpus.WSJ_TRAIN_FILES[:6])


def nested(ptb: str):
    return Tree.from_ptb(ptb).to_nested()


def test_training_is_reproducible_and_loadable(tmp_path, wsj):
    paths = []
    for name in ("a.npz", "b.npz"):
        trees, weights, counts = train.training_set(SMALL)
        model = train.train_model(trees, weights, SMALL, counts)
        model.save(tmp_path / name)
        paths.append(tmp_path / name)
    assert paths[0].read_bytes() == paths[1].read_bytes()
    parser = PcfgParser.load(paths[0])
    outcome = parser.parse(["Press", "the", "button", "."])
    assert outcome.tree.words() == ["Press", "the", "button", "."]


def test_splits_never_overlap_training():
    assert not set(train.TrainingSettings().wsj_files) & set(corpus.WSJ_TEST_FILES)
    assert corpus.WSJ_TEST_FILES[0] == "wsj_0170.mrg" and corpus.WSJ_TEST_FILES[-1] == "wsj_0199.mrg"
    train_sentences = {" ".join(Tree(t).words()) for t in corpus.instruction_trees("train")}
    test_sentences = {" ".join(Tree(t).words()) for t in corpus.instruction_trees("test")}
    assert not train_sentences & test_sentences
    # The paper's Text 1/Text 2 are acceptance tests: never training data.
    paper = []
    for name in ("thermos_pot.txt", "coffee_maker.txt"):
        for line in (REPO / "examples" / name).read_text(encoding="utf-8").splitlines():
            match = re.match(r"\d+\.\s+(.*)", line)
            if match:
                paper.append(re.sub(r"\W+", "", match.group(1)).lower())
    trained = {re.sub(r"\W+", "", s).lower() for s in train_sentences}
    assert not trained & set(paper)


def test_imperative_generator():
    attested = frozenset({"sell", "buy", "take", "carry"})
    tree = nested("(ROOT (S (NP (DT The) (NN company)) (VP (VBZ sells) (NP (NNS cars))) (. .)))")
    assert Tree(to_imperative(tree, attested)).to_ptb() == \
        "(ROOT (S (VP (VB Sell) (NP (NNS cars))) (. .)))"
    negated = nested("(ROOT (S (NP (PRP He)) (VP (VBZ does) (RB n't) (VP (VB buy) (NP (NN it)))) (. .)))")
    assert Tree(to_imperative(negated, attested)).to_ptb() == \
        "(ROOT (S (VP (VB Do) (RB not) (VP (VB buy) (NP (NN it)))) (. .)))"
    auxiliary = nested("(ROOT (S (NP (PRP It)) (VP (VBZ is) (ADJP (JJ red))) (. .)))")
    assert to_imperative(auxiliary, attested) is None
    assert base_form("took", "VBD", attested) == "take"
    assert base_form("carries", "VBZ", attested) == "carry"
    assert base_form("flies", "VBZ", attested) is None       # not attested as VB


def test_imperatives_made_from_wsj_lead_with_a_verb(wsj):
    trees = corpus.wsj_trees(corpus.WSJ_TRAIN_FILES[:60])
    made = imperatives_from(trees)
    assert len(made) > 0.1 * len(trees)
    for t in made:
        tags = Tree(t).tagged_words()
        assert tags[0][1] == "VB" and tags[0][0][0].isupper()


def test_cli_train_writes_to_the_user_path_by_default_and_eval_scores_it(
        tmp_path, monkeypatch, capsys, wsj):
    monkeypatch.setattr(train, "TrainingSettings", functools.partial(
        train.TrainingSettings, wsj_files=corpus.WSJ_TRAIN_FILES[:4]))
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    shipped = DEFAULT_MODEL_PATH.read_bytes()
    assert main(["train-parser", "--no-download"]) == 0
    out = tmp_path / "data" / "manualplan" / "pcfg-en-instructions.npz"
    assert out.is_file() and DEFAULT_MODEL_PATH.read_bytes() == shipped
    assert f"wrote {out}" in capsys.readouterr().out
    assert main(["eval-parser", "--model", str(out), "--split", "wsj", "--limit", "5"]) == 0
    assert re.search(r"WSJ 0170-0199 <= 25 tokens: 5 sentences, P [\d.]+ R [\d.]+ F1 [\d.]+",
                     capsys.readouterr().out)


def test_cli_errors(tmp_path, monkeypatch, capsys):
    assert main(["eval-parser", "--model", str(tmp_path / "missing.npz")]) == 2
    assert "parser model not found" in capsys.readouterr().err
    monkeypatch.setattr(corpus, "_treebank_reader", lambda: None)
    assert main(["train-parser", "--out", str(tmp_path / "x.npz"), "--no-download"]) == 2
    err = capsys.readouterr().err
    assert "nltk.downloader treebank" in err and "Traceback" not in err
    for weight in ("-1", "nan", "inf"):
        assert main(["train-parser", "--out", str(tmp_path / "x.npz"),
                     "--imperative-weight", weight]) == 2
        assert "weights must be finite numbers >= 0" in capsys.readouterr().err


@pytest.mark.parametrize("option, value", [("--limit", "-3"), ("--limit", "0"),
                                           ("--max-length", "-5"), ("--max-length", "x")])
def test_eval_parser_rejects_counts_below_one(capsys, option, value):
    with pytest.raises(SystemExit) as exit_info:
        main(["eval-parser", option, value])
    assert exit_info.value.code == 2
    assert f"argument {option}: expected a whole number >= 1" in capsys.readouterr().err


def test_eval_parser_without_wsj_scores_the_instruction_split(monkeypatch, capsys):
    monkeypatch.setattr(corpus, "_treebank_reader", lambda: None)
    assert main(["eval-parser", "--limit", "3"]) == 0
    out = capsys.readouterr().out
    assert re.search(r"WSJ 0170-0199 <= 25 tokens: not scored: .*nltk.downloader treebank", out)
    assert re.search(r"instructions test: 3 sentences, P [\d.]+ R [\d.]+ F1 [\d.]+", out)
    assert re.search(r"instructions test in capitals: 3 sentences, P [\d.]+ R [\d.]+ F1", out)
    assert re.search(r"instructions test in Title Case: 3 sentences, P [\d.]+ R [\d.]+ F1", out)
    assert main(["eval-parser", "--split", "wsj"]) == 2     # asked for WSJ alone: an error
    assert "nltk.downloader treebank" in capsys.readouterr().err


def test_log_probabilities_are_correctly_rounded():
    # The log of the float64 ratio (math.log, numpy's log) is one unit in the last place
    # off for each of these on some machine or other: a trained model must not depend on
    # which machine computed it.
    assert log_ratio(3, 353) == -4.767855768265187
    assert log_ratio(2, 3) == -0.4054651081081644
    assert log_ratio(34, 35) == -0.02898753687325229
    assert log_ratio(5, 5) == 0.0
    assert total([1e16, 1.0, -1e16, 1.0]) == total([1.0, 1.0, 1e16, -1e16]) == 2.0
    with pytest.raises(ValueError):
        log_ratio(0, 3)


def test_model_id_is_the_arrays_not_the_compressed_bytes(tmp_path):
    """Two files with the same arrays, deflated differently (another zlib build), have one
    identity; a changed value or a damaged file does not pass for the model."""
    def write(path, level, score):
        with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED, compresslevel=level) as archive:
            archive.writestr("meta.npy", b"settings" * 100)
            archive.writestr("binary_score.npy", np.array([score, -1.0]).tobytes())
    (tmp_path / "other").mkdir()
    write(tmp_path / "m.npz", 9, -0.5)
    write(tmp_path / "other" / "m.npz", 1, -0.5)
    assert (tmp_path / "m.npz").read_bytes() != (tmp_path / "other" / "m.npz").read_bytes()
    assert model_id(tmp_path / "m.npz") == model_id(tmp_path / "other" / "m.npz")
    assert re.fullmatch(r"m@[0-9a-f]{12}", model_id(tmp_path / "m.npz"))
    write(tmp_path / "other" / "m.npz", 9, np.nextafter(-0.5, 0))
    assert model_id(tmp_path / "m.npz") != model_id(tmp_path / "other" / "m.npz")
    (tmp_path / "bad.npz").write_bytes(b"not a zip file")
    with pytest.raises(ManualplanError, match="corrupt parser model"):
        model_id(tmp_path / "bad.npz")


def test_eval_parser_by_construction(capsys):
    assert main(["eval-parser", "--split", "instructions", "--limit", "40", "--by-construction"]) == 0
    out = capsys.readouterr().out
    assert re.search(r"\n  imperative: \d+ sentences, F1 [\d.]+, tags [\d.]+ %, exact [\d.]+ %, "
                     r"imperative verb VB [\d.]+ % of \d+\n", out)
    assert re.search(r"\n  list line: no final punctuation: \d+ sentences, F1 ", out)
    assert "WSJ" not in out
