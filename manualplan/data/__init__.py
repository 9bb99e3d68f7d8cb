"""Where the data manualplan ships lives: the rule files and verb lexicon, the appliance
models, and the worlds.

In a checkout they are the top-level folders `rules/`, `models/` and `worlds/`, which people
edit; `pyproject.toml` maps them into the package as `manualplan.data.rules`,
`manualplan.data.models` and `manualplan.data.worlds`, so a wheel carries them and an
editable install reads the checkout's own files. Everything here is found through
`importlib.resources`, never through the location of a source file.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

# The Drake package the shipped models form (`models/package.xml`): world files load them as
# `package://manualplan/<file>.sdf`.
MODELS_PACKAGE = "manualplan"


def _folder(name: str) -> Path:
    # pip installs wheels unzipped, so the resource folder is a real directory Drake can read.
    return Path(str(files(f"{__name__}.{name}")))


def rules_dir() -> Path:
    """The shipped `.rules` files (the default of `--rules`)."""
    return _folder("rules")


def lexicon_path() -> Path:
    """The shipped verb lexicon (the default of `--lexicon`)."""
    return rules_dir() / "verbs.tsv"


def models_dir() -> Path:
    """The shipped SDFormat models: the root of the Drake package `manualplan`."""
    return _folder("models")


def worlds_dir() -> Path:
    """The shipped worlds, one YAML file each."""
    return _folder("worlds")


def shipped_worlds() -> dict[str, Path]:
    """The shipped worlds by name (`thermos_pot` → its file)."""
    return {p.stem: p for p in sorted(worlds_dir().glob("*.yaml"))}


def world_file(world: str | Path) -> Path:
    """The file of a world given as a path, or by the name of a shipped world (`thermos_pot`);
    a clear error naming the shipped worlds when it is neither."""
    from manualplan.errors import ManualplanError

    path = Path(world)
    if not isinstance(world, str) or path.exists() or path.suffix or "/" in str(world):
        return path
    shipped = shipped_worlds()
    if world in shipped:
        return shipped[world]
    raise ManualplanError(f"world {world!r}: no such file, and no shipped world of that name "
                          f"(shipped: {', '.join(shipped)})")
