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
    return json.dumps(plan_schema(), indent=2, ensure_ascii=False) + "\n"


def is_current(path: Path = SCHEMA_PATH) -> bool:
    """Whether the file at `path` holds the generated schema."""
    try:
        return path.read_text(encoding="utf-8") == schema_text()
    except FileNotFoundError:
        return False


def main(argv: list[str] | None = None) -> int:
    """Rewrite the schema file, or with --check only say whether it is current."""
    parser = argparse.ArgumentParser(prog=REGENERATE,
                                     description="Republish plan.schema.json from plan/model.py.")
    parser.add_argument("--check", action="store_true",
                        help="don't write; exit 1 if the file differs from the generated schema")
    args = parser.parse_args(argv)
    if args.check:
        if is_current(SCHEMA_PATH):
            return 0
        print(f"{SCHEMA_PATH}: out of date with manualplan/plan/model.py; run `{REGENERATE}`",
              file=sys.stderr)
        return 1
    write_text(SCHEMA_PATH, schema_text())
    print(f"wrote {SCHEMA_PATH}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
