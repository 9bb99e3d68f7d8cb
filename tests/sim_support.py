"""What the simulation tests share: where the PR2 model is, their marks, and small plan builders.

Import it after `pytest.importorskip("pydrake")`.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from manualplan.plan.model import ActionKind, Location, ObjectRef, Plan, Step

ROOT = Path(__file__).resolve().parents[1]
DRAKE_MODELS = Path(os.environ.get("MANUALPLAN_DRAKE_MODELS", ROOT.parent / "shared" / "drake_models"))

# Every simulation test is slow and needs a local copy of Drake's PR2 model.
SIM_MARKS = [
    pytest.mark.slow,
    pytest.mark.skipif(not (DRAKE_MODELS / "pr2_description").is_dir(),
                       reason=f"no local drake_models at {DRAKE_MODELS} (the PR2 model)"),
]


def step(kind: str, head: str, mods=(), *, location=None, times=1, id="s1") -> Step:
    """A one-object step; `location` is (relation, "modifiers head")."""
    loc = None
    if location is not None:
        relation, where = location
        loc = Location(relation, ObjectRef(where.split()[-1], tuple(where.split()[:-1])))
    return Step(id=id, sentence=1, action=kind, kind=ActionKind(kind),
                object=ObjectRef(head, tuple(mods)), location=loc, times=times)


def plan_of(*steps: Step) -> Plan:
    return Plan(source="<test>", title=None, steps=tuple(steps))


def executor_for(world: str):
    """An executor on `worlds/<world>.yaml` with the local PR2 model."""
    from manualplan.sim.executor import Executor
    from manualplan.sim.scene import StationConfig
    from manualplan.sim.world import load_world
    return Executor(load_world(ROOT / "worlds" / f"{world}.yaml"),
                    StationConfig(drake_models=DRAKE_MODELS))
