"""`manualplan doctor`: what this installation has and lacks, and how to get what it lacks
(spaCy's `info`/`validate` habit).

It looks, never fetches: the versions of manualplan, its parser model, Drake and stanza; the
Python packages manualplan requires; the shipped rules, lexicon, model and worlds; and, per
feature, the data it needs: Drake's `drake_models` package (the PR2) for `simulate`, a stanza
English model for `--parser stanza`, nltk's WSJ sample for `train-parser`/`eval-parser`.
Each missing piece comes with the exact command that gets it. Exit status: 0 when every
required piece is found (what every command needs, plus the features named with `--need`),
1 when one is missing.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

from manualplan.cli.shared import add_quiet

# The features `--need` can make required, and the commands they are for.
FEATURES = {
    "simulate": "simulate",
    "stanza": "--parser stanza",
    "train": "train-parser, eval-parser",
    "cache": "re-runs without parsing again",
}
CORE = "every command"


@dataclass(frozen=True)
class Finding:
    """One piece doctor looked for: whether it is there, what it is (a version, a path) or
    what is wrong, what needs it, and the command that gets it when it is missing."""

    piece: str
    found: bool
    detail: str
    needed_for: str          # CORE, or one of FEATURES' keys
    fix: str = ""

    def required(self, needed: frozenset[str]) -> bool:
        """Whether a missing piece fails the run: core pieces, and those of `needed` features."""
        return self.needed_for == CORE or self.needed_for in needed


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Describe `manualplan doctor` on its parser: what it does, its arguments, its `run`."""
    parser.description = (
        "Show the versions of manualplan, its parser model, Drake and stanza, and check that "
        "the pieces each feature needs are installed; say how to get each missing one. "
        "Nothing is downloaded.")
    parser.epilog = ("Exit status: 0 every required piece found (what every command needs, "
                     "and the features named with --need), 1 one is missing.")
    parser.add_argument("--need", action="append", default=[], choices=sorted(FEATURES),
                        metavar="FEATURE",
                        help="also require what FEATURE needs: " + "; ".join(
                            f"{name} ({used})" for name, used in FEATURES.items())
                        + " (repeatable)")
    parser.add_argument("--json", action="store_true", help="the findings as one JSON object")
    add_quiet(parser)
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run `manualplan doctor` with the parsed `args`; the exit code."""
    from manualplan.cli.progress import Progress

    needed = frozenset(args.need)
    with Progress.for_command(args.quiet) as progress:
        with progress.task("versions"):
            header = versions()
        findings = []
        for what, check in CHECKS.items():
            with progress.task(f"looking at {what}"):
                findings += check()
    missing = [f for f in findings if not f.found and f.required(needed)]
    if args.json:
        import json
        print(json.dumps({"versions": header, "ok": not missing,
                          "findings": [dict(asdict(f), required=f.required(needed))
                                       for f in findings]}, indent=2))
    else:
        sys.stdout.write(render(header, findings, needed, missing))
    return 1 if missing else 0


def render(header: dict[str, str], findings: list[Finding], needed: frozenset[str],
           missing: list[Finding]) -> str:
    """The report for people: the versions, a line per piece, how to get what is missing."""
    lines = [f"{name:<14}{value}" for name, value in header.items()]
    lines.append("")
    for f in findings:
        if f.found:
            mark = "ok"
        else:
            mark = "MISSING" if f.required(needed) else "absent"
        used = "" if f.needed_for == CORE else f"  [for {FEATURES[f.needed_for]}]"
        lines.append(f"{mark:<8} {f.piece}: {f.detail}{used}")
        if not f.found and f.fix:
            lines.append(f"{'':<8}   get it: {f.fix}")
    lines.append("")
    if missing:
        lines.append(f"{len(missing)} required piece{'s' if len(missing) != 1 else ''} "
                     "missing (see 'get it' above)")
    else:
        optional = [f for f in findings if not f.found]
        lines.append("all required pieces found" + (
            f"; {len(optional)} optional one{'s' if len(optional) != 1 else ''} absent "
            "(--need FEATURE makes a feature's pieces required)" if optional else ""))
    return "\n".join(lines) + "\n"


# -- what is looked at ---------------------------------------------------------------------

def versions() -> dict[str, str]:
    """manualplan's version and place, Python's, the parser model's id, Drake's and stanza's."""
    import platform

    import manualplan

    return {
        "manualplan": f"{manualplan.__version__} ({Path(manualplan.__file__).parent})",
        "python": f"{platform.python_version()} ({sys.executable})",
        "parser model": _parser_model_id(),
        "drake": _distribution_version("drake") or "not installed",
        "stanza": _distribution_version("stanza") or "not installed",
    }


def _parser_model_id() -> str:
    from manualplan.parse.pcfg.model import DEFAULT_MODEL_PATH
    from manualplan.parse.pcfg.parser import PcfgParser

    if not DEFAULT_MODEL_PATH.is_file():
        return f"missing ({DEFAULT_MODEL_PATH})"
    return f"{PcfgParser.default_model_id()} ({DEFAULT_MODEL_PATH})"


def _distribution_version(name: str) -> str | None:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(name)
    except PackageNotFoundError:
        return None


def _pip(requirement: str) -> str:
    return f"{sys.executable} -m pip install '{requirement}'"


def check_python_packages() -> list[Finding]:
    """Each Python package manualplan requires (not the extras'), installed at a version
    its requirement allows."""
    from importlib.metadata import PackageNotFoundError, requires

    try:
        wanted = [r for r in requires("manualplan") or [] if "extra ==" not in r]
    except PackageNotFoundError:     # run from a source tree that was never installed
        return [Finding("manualplan's installation", False, "manualplan is not installed, so "
                        "its requirements are unknown", CORE, _pip("-e .") + "  (in the checkout)")]
    return [_requirement_finding(r) for r in wanted]


def _requirement_finding(requirement: str) -> Finding:
    name, spec = _split_requirement(requirement)
    have = _distribution_version(name)
    if have is None:
        return Finding(f"package {name}", False, f"not installed (manualplan needs {name}{spec})",
                       CORE, _pip(requirement))
    if spec and not _satisfies(have, spec):
        return Finding(f"package {name}", False, f"{have} installed, manualplan needs {name}{spec}",
                       CORE, _pip(requirement))
    return Finding(f"package {name}", True, have, CORE)


def _split_requirement(requirement: str) -> tuple[str, str]:
    import re

    match = re.match(r"\s*([A-Za-z0-9][A-Za-z0-9._-]*)\s*(.*)", requirement)
    return match.group(1), match.group(2).split(";")[0].strip()


def _satisfies(version: str, spec: str) -> bool:
    try:
        from packaging.specifiers import SpecifierSet
    except ImportError:      # packaging is not a requirement: without it, don't judge
        return True
    return SpecifierSet(spec).contains(version, prereleases=True)


def check_shipped_data() -> list[Finding]:
    """The data manualplan ships: rules (they load), the verb lexicon, the parser model, the
    worlds and models."""
    from manualplan.data import lexicon_path, models_dir, rules_dir, shipped_worlds, worlds_dir
    from manualplan.errors import ManualplanError
    from manualplan.parse.pcfg.model import DEFAULT_MODEL_PATH
    from manualplan.plan.lexicon import load_lexicon
    from manualplan.rules import load_rules

    fix = _reinstall_command()

    def loads(piece: str, path: Path, load: Callable[[], object], describe: Callable) -> Finding:
        try:
            return Finding(piece, True, describe(load()), CORE)
        except ManualplanError as e:
            return Finding(piece, False, f"{path}: {str(e).splitlines()[0]}", CORE, fix)

    worlds = shipped_worlds()
    package_xml = models_dir() / "package.xml"
    return [
        loads("shipped rules", rules_dir(), lambda: load_rules(rules_dir()),
              lambda rs: f"{len(rs.rules)} rules in {len(rs.stages)} stages ({rules_dir()})"),
        loads("verb lexicon", lexicon_path(), lambda: load_lexicon(),
              lambda lex: f"{len(lex.entries)} verbs ({lexicon_path()})"),
        Finding("parser model", True, str(DEFAULT_MODEL_PATH), CORE) if DEFAULT_MODEL_PATH.is_file()
        else Finding("parser model", False, f"no {DEFAULT_MODEL_PATH}", CORE,
                     f"{fix}, or rebuild it: manualplan train-parser"),
        Finding("shipped worlds", bool(worlds), ", ".join(worlds) or f"none in {worlds_dir()}",
                CORE, "" if worlds else fix),
        Finding("shipped models", package_xml.is_file(), str(models_dir()) if package_xml.is_file()
                else f"no {package_xml}", CORE, "" if package_xml.is_file() else fix),
    ]


def _reinstall_command() -> str:
    """How to get the shipped data back: in a checkout (an editable install) from git, else
    by reinstalling the package."""
    from manualplan.data import rules_dir

    checkout = rules_dir().parent
    if (checkout / "pyproject.toml").is_file():
        return f"git -C {checkout} checkout -- rules models worlds manualplan/parse/pcfg/model"
    return f"{sys.executable} -m pip install --force-reinstall --no-deps manualplan"


def check_parse_cache() -> list[Finding]:
    """Whether the parse cache's directory can be written (without it nothing is cached)."""
    from manualplan.parse.cache import default_cache_directory

    directory = default_cache_directory()
    existing = next((p for p in (directory, *directory.parents) if p.exists()), None)
    if existing is not None and existing.is_dir() and os.access(existing, os.W_OK):
        return [Finding("parse cache", True, str(directory), "cache")]
    return [Finding("parse cache", False, f"{directory} cannot be written (every run parses "
                    "afresh)", "cache", "export MANUALPLAN_CACHE_DIR=/a/writable/directory")]


def check_drake() -> list[Finding]:
    """pydrake loads, and Drake's drake_models package (the PR2) is on disk: named by
    $MANUALPLAN_DRAKE_MODELS, or in Drake's own download cache."""
    from manualplan.errors import ManualplanError
    from manualplan.sim.scene import PR2_RELATIVE, resolve_drake_models

    findings = []
    try:
        from pydrake.multibody.parsing import PackageMap  # noqa: F401
        findings.append(Finding("pydrake", True, "loads", "simulate"))
    except ImportError as e:
        findings.append(Finding("pydrake", False, f"does not load: {e}", "simulate",
                                _pip("drake>=1.51")))
    fetch = (f"{sys.executable} -c \"from pydrake.multibody.parsing import PackageMap; "
             "print(PackageMap().GetPath('drake_models'))\"  (downloads into Drake's cache), "
             "or export MANUALPLAN_DRAKE_MODELS=DIR with a local copy")
    try:
        local = resolve_drake_models(None)
    except ManualplanError as e:         # $MANUALPLAN_DRAKE_MODELS names a folder without it
        findings.append(Finding("drake_models (the PR2)", False, str(e), "simulate", fetch))
        return findings
    if local is not None:
        findings.append(Finding("drake_models (the PR2)", True,
                                f"{local.resolve()} ($MANUALPLAN_DRAKE_MODELS)", "simulate"))
        return findings
    cached = sorted(drake_cache().glob(f"package_map/*/{PR2_RELATIVE}"))
    if cached:
        root = cached[0].parents[len(PR2_RELATIVE.parts) - 1]
        findings.append(Finding("drake_models (the PR2)", True, f"{root} (Drake's cache)",
                                "simulate"))
    else:
        findings.append(Finding(
            "drake_models (the PR2)", False, "no local copy ($MANUALPLAN_DRAKE_MODELS unset) "
            f"and none in Drake's cache {drake_cache()}; simulate would download it (network)",
            "simulate", fetch))
    return findings


def drake_cache() -> Path:
    """Where Drake keeps the packages it downloads ($TEST_TMPDIR, $XDG_CACHE_HOME or
    ~/.cache, then drake/), as its find_cache looks."""
    for variable in ("TEST_TMPDIR", "XDG_CACHE_HOME"):
        if os.environ.get(variable):
            return Path(os.environ[variable]).expanduser() / "drake"
    return Path.home() / ".cache" / "drake"


def check_stanza() -> list[Finding]:
    """stanza is installed and an English constituency model is on disk where `--parser
    stanza` looks ($STANZA_RESOURCES_DIR, else stanza's default directory)."""
    version = _distribution_version("stanza")
    if version is None:
        return [Finding("stanza", False, "not installed", "stanza", _pip("manualplan[stanza]"))]
    from manualplan.errors import ManualplanError
    from manualplan.parse.stanza_backend import STANZA_PROCESSORS, locate_models

    try:
        from manualplan.parse.stanza_backend import default_resources_dir
        directory, _ = default_resources_dir()
        models = locate_models(directory, download=False)
    except ImportError as e:
        return [Finding("stanza", False, f"{version} installed but does not load: {e}", "stanza",
                        _pip("manualplan[stanza]"))]
    except ManualplanError:
        return [Finding("stanza", True, version, "stanza"),
                Finding("stanza English model", False, f"none in {directory}", "stanza",
                        f"{sys.executable} -c \"import stanza; stanza.download('en', "
                        f"model_dir='{directory}', processors='{STANZA_PROCESSORS}')\"")]
    where = models.constituency or models.resources_dir
    return [Finding("stanza", True, version, "stanza"),
            Finding("stanza English model", True, str(where), "stanza")]


def check_wsj() -> list[Finding]:
    """nltk finds its Penn Treebank WSJ sample (what train-parser and eval-parser read)."""
    from nltk.corpus import treebank

    try:
        root = treebank.root
    except LookupError:
        import nltk.data
        return [Finding("nltk WSJ sample (treebank)", False,
                        f"not in nltk's data path ({os.pathsep.join(nltk.data.path)})", "train",
                        f"{sys.executable} -m nltk.downloader treebank  (or set NLTK_DATA to a "
                        "directory holding corpora/treebank.zip)")]
    return [Finding("nltk WSJ sample (treebank)", True, str(root), "train")]


# What is looked at, in the order the report lists it.
CHECKS: dict[str, Callable[[], list[Finding]]] = {
    "the Python packages": check_python_packages, "the shipped data": check_shipped_data,
    "the parse cache": check_parse_cache, "Drake": check_drake, "stanza": check_stanza,
    "nltk's data": check_wsj,
}
