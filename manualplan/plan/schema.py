"""The published plan schema, `plan/plan.schema.json`, and the command that republishes it.

The schema is generated from the plan's dataclasses (`model.plan_schema`); the file is
committed so that other tools can validate plans without manualplan. After changing the model:

    python -m manualplan.plan.schema            # rewrite plan/plan.schema.json
    python -m manualplan.plan.schema --check    # exit 1 if it is out of date

tests/plan/test_plan_schema.py runs the check.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from manualplan.io import write_text
from manualplan.plan.model import plan_schema

SCHEMA_PATH = Path(__file__).with_name("plan.schema.json")
REGENERATE = "python -m manualplan.plan.schema"


def schema_text() -> str:
    """The schema file's text as the model generates it."""
    return published_text(plan_schema())


def published_text(schema: dict) -> str:
    """A generated schema as its committed file holds it."""
    return json.dumps(schema, indent=2, ensure_ascii=False) + "\n"


def is_current(path: Path = SCHEMA_PATH) -> bool:
    """Whether the file at `path` holds the generated schema."""
    return file_holds(path, schema_text())


def file_holds(path: Path, text: str) -> bool:
    """Whether the file at `path` exists and holds exactly `text`."""
    try:
        return path.read_text(encoding="utf-8") == text
    except FileNotFoundError:
        return False


def main(argv: list[str] | None = None) -> int:
    """Rewrite the schema file, or with --check only say whether it is current."""
    return publish(argv, SCHEMA_PATH, schema_text(), REGENERATE, "manualplan/plan/model.py")


def publish(argv: list[str] | None, path: Path, text: str, regenerate: str, source: str) -> int:
    """The republishing command of a generated schema file (the plan's, the report's):
    write `text` to `path`, or with --check exit 1 (naming `regenerate`) if it differs."""
    parser = argparse.ArgumentParser(prog=regenerate,
                                     description=f"Republish {path.name} from {source}.")
    parser.add_argument("--check", action="store_true",
                        help="don't write; exit 1 if the file differs from the generated schema")
    args = parser.parse_args(argv)
    if args.check:
        if file_holds(path, text):
            return 0
        print(f"{path}: out of date with {source}; run `{regenerate}`", file=sys.stderr)
        return 1
    write_text(path, text)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
