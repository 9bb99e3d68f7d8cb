"""`--parser stanza`: stanza's neural constituency parser behind manualplan's backend protocol.

Where the model comes from (`locate_models`):

- an explicit `model_path` (and `pretrain_path`): a constituency model file, e.g. one you trained;
- a stanza resources directory (`resources_dir`, i.e. `--stanza-dir`, else `$STANZA_RESOURCES_DIR`)
  holding stanza's English models as `stanza.download` leaves them (`resources.json`, `en/...`),
  or a bare layout `en/constituency/<name>.pt` [+ `en/pretrain/<name>.pt`, `en/forward_charlm/`,
  `en/backward_charlm/`]. A directory you name is read with no network access;
- otherwise stanza's default directory, where stanza's own downloader fetches the English
  tokenize/pos/constituency models on first use (showing its progress).

With stanza's English POS model at hand, stanza tags the words; with a bare constituency model
the words are tagged by `tagger` (default: manualplan's PCFG tagger) and given to stanza
pretagged. Either way the leaves of the returned tree are exactly the input PTB tokens; a line
in capitals or Title Case is parsed as its ordinary-case form (`manualplan.parse.casing`).
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from manualplan.errors import ManualplanError
from manualplan.parse.backend import ParseOutcome
from manualplan.parse.casing import ordinary_case
from manualplan.trees import Nested, Tree

Tagger = Callable[[Sequence[str]], Sequence[str]]

INSTALL_HINT = "install the stanza extra: pip install manualplan[stanza]"
STANZA_PROCESSORS = "tokenize,pos,constituency"
LANG = "en"

# What stanza's English models saw in training for PTB's escaped tokens.
_PLAIN_FORMS = {"``": '"', "''": '"', "-LRB-": "(", "-RRB-": ")", "-LSB-": "[", "-RSB-": "]",
                "-LCB-": "{", "-RCB-": "}"}


@dataclass(frozen=True)
class StanzaModels:
    """Where one parser's model files are.

    `resources_dir` set and the model paths None: a full stanza installation (its own
    resources.json names the files and stanza tags the words). Model paths set: a bare
    constituency model that takes pretagged words.
    """

    resources_dir: Path
    constituency: Path | None = None
    pretrain: Path | None = None
    forward_charlm: Path | None = None
    backward_charlm: Path | None = None
    may_download: bool = False      # stanza's default directory: fetch missing files on load

    @property
    def pretagged(self) -> bool:
        """Whether the model is a bare constituency model that needs tags given."""
        return self.constituency is not None


def default_resources_dir() -> tuple[Path, bool]:
    """stanza's resources directory, and whether the user named it (then: no downloads)."""
    named = os.environ.get("STANZA_RESOURCES_DIR")
    if named:
        return Path(named).expanduser(), True
    from stanza.resources.common import DEFAULT_MODEL_DIR
    return Path(DEFAULT_MODEL_DIR), False


def has_stanza_english(resources_dir: Path) -> bool:
    """True when `resources_dir` is a stanza installation that lists English constituency models."""
    index = resources_dir / "resources.json"
    if not index.is_file():
        return False
    try:
        resources = json.loads(index.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise ManualplanError(f"{index}: not a readable stanza resources.json ({e})") from None
    english = resources.get(LANG) if isinstance(resources, dict) else None
    return isinstance(english, dict) and "constituency" in english


def _single_model(folder: Path, what: str) -> Path | None:
    files = sorted(folder.glob("*.pt")) if folder.is_dir() else []
    if len(files) > 1:
        raise ManualplanError(
            f"{folder}: {len(files)} {what} files ({', '.join(f.name for f in files)}); "
            "keep one, or name the model file with model_path")
    return files[0] if files else None


def bare_models(resources_dir: Path) -> StanzaModels | None:
    """A bare `en/constituency/<name>.pt` layout in `resources_dir`, or None."""
    root = resources_dir / LANG
    constituency = _single_model(root / "constituency", "constituency model")
    if constituency is None:
        return None
    return StanzaModels(
        resources_dir=resources_dir, constituency=constituency,
        pretrain=_single_model(root / "pretrain", "pretrain"),
        forward_charlm=_single_model(root / "forward_charlm", "forward charlm"),
        backward_charlm=_single_model(root / "backward_charlm", "backward charlm"))


def locate_models(resources_dir: str | os.PathLike | None = None,
                  model_path: str | os.PathLike | None = None,
                  pretrain_path: str | os.PathLike | None = None,
                  download: bool | None = None) -> StanzaModels:
    """Find (and, for stanza's default directory only, download) the models to parse with."""
    if model_path is not None:
        return _explicit_models(Path(model_path), pretrain_path, resources_dir)
    if resources_dir is not None:
        directory, named = Path(resources_dir).expanduser(), True
    else:
        directory, named = default_resources_dir()
    may_download = (not named) if download is None else download
    if named and not directory.is_dir():
        raise ManualplanError(f"stanza model directory {directory} does not exist")
    if has_stanza_english(directory):
        return StanzaModels(resources_dir=directory, may_download=may_download)
    bare = bare_models(directory)
    if bare is not None:
        return bare
    if not may_download:
        raise ManualplanError(
            f"no stanza English constituency model in {directory}; fetch one there with "
            f"python -c \"import stanza; stanza.download('en', model_dir='{directory}', "
            f"processors='{STANZA_PROCESSORS}')\", or leave out --stanza-dir / "
            "STANZA_RESOURCES_DIR to download into stanza's default directory on first use")
    download_english(directory)
    return StanzaModels(resources_dir=directory, may_download=may_download)


def _explicit_models(model: Path, pretrain_path, resources_dir) -> StanzaModels:
    if not model.is_file():
        raise ManualplanError(f"stanza constituency model {model} does not exist")
    pretrain = Path(pretrain_path) if pretrain_path is not None else None
    if pretrain is not None and not pretrain.is_file():
        raise ManualplanError(f"stanza pretrain file {pretrain} does not exist")
    return StanzaModels(resources_dir=Path(resources_dir or model.parent), constituency=model,
                        pretrain=pretrain)


def download_english(directory: Path) -> None:
    """stanza's own downloader, with its progress bars, into `directory`."""
    import stanza
    print(f"manualplan: downloading stanza's English {STANZA_PROCESSORS} models into {directory} "
          "(first use only)", flush=True)
    try:
        stanza.download(LANG, model_dir=str(directory), processors=STANZA_PROCESSORS,
                        logging_level="INFO")
    except Exception as e:  # network, disk, HTTP: all end the same way for the user
        raise ManualplanError(
            f"could not download stanza's English models into {directory}: {e}; download them "
            "where there is network access and pass that directory with --stanza-dir") from None


def model_identity(models: StanzaModels) -> str:
    """Names the model exactly enough for the parse cache: a new model file, a new key."""
    import stanza
    if models.constituency is None:
        return f"stanza-{stanza.__version__}:en-{_default_package(models.resources_dir)}"
    with open(models.constituency, "rb") as f:
        head = f.read(1 << 20)
    digest = hashlib.sha1(head + str(models.constituency.stat().st_size).encode()).hexdigest()[:12]
    return f"stanza-{stanza.__version__}:{models.constituency.stem}:{digest}"


def _default_package(resources_dir: Path) -> str:
    """The English constituency package stanza's resources.json picks by default."""
    try:
        english = json.loads((resources_dir / "resources.json").read_text(encoding="utf-8"))[LANG]
        return str(english["default_processors"]["constituency"])
    except (OSError, ValueError, KeyError, TypeError):
        return "default"


def stanza_to_nested(node) -> Nested:
    """A stanza ParseTree as manualplan's nested (label, children) form."""
    if not node.children:
        return node.label
    return (node.label, [stanza_to_nested(child) for child in node.children])


def with_leaves(nested: Nested, words: Sequence[str]) -> Nested:
    """`nested` with its leaves replaced, left to right, by `words` (same count)."""
    leaves = iter(words)

    def walk(n: Nested) -> Nested:
        if isinstance(n, str):
            return next(leaves)
        label, kids = n
        return (label, [walk(k) for k in kids])

    return walk(nested)


def count_leaves(nested: Nested) -> int:
    """The number of words in a nested tree."""
    if isinstance(nested, str):
        return 1
    return sum(count_leaves(k) for k in nested[1])


def rooted(nested: Nested) -> Nested:
    """`nested` under a ROOT node, unless it already is one."""
    if isinstance(nested, tuple) and nested[0] == "ROOT":
        return nested
    return ("ROOT", [nested])


def _require_stanza():
    try:
        import stanza  # noqa: F401
        import torch  # noqa: F401
    except ModuleNotFoundError as e:
        raise ManualplanError(f"the stanza parser needs {e.name!r}, not installed; {INSTALL_HINT}") \
            from None
    return stanza


def _pcfg_tagger() -> Tagger:
    try:
        from manualplan.parse.pcfg import PcfgParser
        return PcfgParser.load_default().tag
    except ManualplanError as e:
        raise ManualplanError(f"this stanza model needs tagged words and manualplan's PCFG tagger "
                              f"is unavailable: {e}") from None


class StanzaParser:
    """The `stanza` parser backend: `parse(tokens) -> ParseOutcome` with a (ROOT ...) tree."""

    name = "stanza"
    max_tokens = 200

    def __init__(self, resources_dir: str | os.PathLike | None = None, *,
                 model_path: str | os.PathLike | None = None,
                 pretrain_path: str | os.PathLike | None = None,
                 tagger: Tagger | None = None, download: bool | None = None):
        stanza = _require_stanza()
        self.models = locate_models(resources_dir, model_path, pretrain_path, download)
        self.model = model_identity(self.models)
        self._tagger = tagger
        self._scratch: tempfile.TemporaryDirectory | None = None
        try:
            self._pipeline = self._build_pipeline(stanza)
        except ManualplanError:
            raise
        except Exception as e:  # stanza reports missing/corrupt files with many exception types
            where = self.models.constituency or self.models.resources_dir
            raise ManualplanError(f"could not load the stanza model from {where}: {e}") from None

    def _build_pipeline(self, stanza):
        common = dict(lang=LANG, use_gpu=False)
        if not self.models.pretagged:
            from stanza.pipeline.core import DownloadMethod
            download = DownloadMethod.REUSE_RESOURCES if self.models.may_download else None
            return stanza.Pipeline(dir=str(self.models.resources_dir), processors=STANZA_PROCESSORS,
                                   tokenize_pretokenized=True, download_method=download,
                                   logging_level="WARN", **common)
        if self._tagger is None:
            self._tagger = _pcfg_tagger()
        # A bare model has no resources.json to go with it; stanza only needs one to exist.
        self._scratch = tempfile.TemporaryDirectory(prefix="manualplan-stanza-")
        index = Path(self._scratch.name) / "resources.json"
        index.write_text("{}", encoding="utf-8")
        paths = {"constituency_model_path": self.models.constituency,
                 "constituency_pretrain_path": self.models.pretrain,
                 "constituency_forward_charlm_path": self.models.forward_charlm,
                 "constituency_backward_charlm_path": self.models.backward_charlm}
        # logging_level ERROR: stanza warns that an empty resources.json knows no "en".
        return stanza.Pipeline(dir=self._scratch.name, resources_filepath=str(index),
                               processors="constituency", constituency_pretagged=True,
                               allow_unknown_language=True, download_method=None,
                               logging_level="ERROR",
                               **{k: str(v) for k, v in paths.items() if v is not None}, **common)

    def tag(self, tokens: Sequence[str]) -> list[str]:
        """Tags for `tokens`: stanza's own, or the given tagger's for a bare model."""
        tokens = ordinary_case(tokens)
        if self.models.pretagged:
            return list(self._tagger(tokens))
        document = self._pipeline([[_PLAIN_FORMS.get(t, t) for t in tokens]],
                                  processors="tokenize,pos")
        return [word.xpos for word in document.sentences[0].words]

    def parse(self, tokens: Sequence[str]) -> ParseOutcome:
        """A (ROOT ...) tree over `tokens`."""
        return self.parse_many([tokens])[0]

    def parse_many(self, sentences: Sequence[Sequence[str]]) -> list[ParseOutcome]:
        """Several sentences in one stanza batch: much faster per sentence than `parse`."""
        sentences = [list(tokens) for tokens in sentences]
        if any(not tokens for tokens in sentences):
            raise ManualplanError("cannot parse an empty sentence")
        if not sentences:
            return []
        # Lines in capitals or Title Case are parsed in ordinary case; the leaves stay as given.
        views = [ordinary_case(tokens) for tokens in sentences]
        return [self._outcome(tokens, tree)
                for tokens, tree in zip(sentences, self._parse_batch(views))]

    @staticmethod
    def _outcome(tokens: list[str], stanza_tree) -> ParseOutcome:
        nested = stanza_to_nested(stanza_tree)
        if count_leaves(nested) != len(tokens):
            raise ManualplanError(f"stanza returned {count_leaves(nested)} leaves for "
                                  f"{len(tokens)} tokens: {stanza_tree}")
        return ParseOutcome(Tree(rooted(with_leaves(nested, tokens))))

    def _parse_batch(self, sentences: list[list[str]]) -> list:
        if not self.models.pretagged:
            document = self._pipeline([[_PLAIN_FORMS.get(t, t) for t in tokens] for tokens in sentences])
            return [sentence.constituency for sentence in document.sentences]
        from stanza.models.common.doc import Document
        batch = []
        for tokens in sentences:
            tags = list(self._tagger(tokens))
            if len(tags) != len(tokens):
                raise ManualplanError(f"the tagger gave {len(tags)} tags for {len(tokens)} tokens")
            batch.append([{"id": i, "text": word, "upos": tag, "xpos": tag}
                          for i, (word, tag) in enumerate(zip(tokens, tags), 1)])
        document = self._pipeline(Document(batch))
        return [sentence.constituency for sentence in document.sentences]
