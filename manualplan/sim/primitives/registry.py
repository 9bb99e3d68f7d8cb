"""Which primitive carries out a step: every module of this package that lists instances in
a module-level `PRIMITIVES` is registered, so a new primitive is one new module.

A kind may be carried out by several primitives that act through different affordances
("lift" raises a lift part by its handle, or picks a graspable object up); the element
decides (`Registry.choose`). Kinds no primitive claims are skipped with the reason in
`NOT_SIMULATED`; a primitive that claims one of them is refused until its entry is removed,
so a reason never outlives its primitive.
"""

from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass
from functools import cache
from types import ModuleType

from manualplan.errors import ManualplanError
from manualplan.plan.model import ActionKind
from manualplan.sim.primitives.base import Primitive
from manualplan.sim.world import AFFORDANCES, KINDS, Element

# Kinds no primitive carries out, with the reason a skipped step gives.
NOT_SIMULATED = {
    ActionKind.POUR: "pouring liquids is not simulated",
    ActionKind.FILL: "filling with water is not simulated (no liquids in the scene)",
    ActionKind.PLUG: "the PR2 here has no cable or outlet to plug into",
    ActionKind.UNPLUG: "the PR2 here has no cable or outlet to unplug",
}
NO_PRIMITIVE = "no primitive for this action"     # the other kinds' reason (`other`)


@dataclass(frozen=True)
class Registry:
    """The registered primitives, in module-name order, and what each kind maps to."""

    primitives: tuple[Primitive, ...]

    def for_kind(self, kind: ActionKind) -> tuple[Primitive, ...]:
        """The primitives that carry out `kind` (empty: the kind is not simulated)."""
        return tuple(p for p in self.primitives if kind in p.kinds)

    def choose(self, kind: ActionKind, element: Element) -> Primitive | None:
        """The primitive for `kind` on `element`: among those the element offers an
        affordance to, the one acting through its kind's own affordance (a lift part's
        `lift`), else the first; None when the element offers none of them."""
        usable = [p for p in self.for_kind(kind) if p.applies_to(element)]
        own = KINDS.get(element.kind)
        return next((p for p in usable if own in p.affordances), usable[0] if usable else None)

    @staticmethod
    def not_simulated(kind: ActionKind) -> str:
        """Why a step of a kind no primitive claims is skipped."""
        return NOT_SIMULATED.get(kind, NO_PRIMITIVE)


def collect(modules: list[ModuleType]) -> Registry:
    """The registry of the primitives these modules list, checked: each declares kinds and
    known affordances, claims no kind `NOT_SIMULATED` gives a reason for, and no two share
    a kind through the same affordance (the element could not decide between them)."""
    primitives: list[Primitive] = []
    claimed: dict[tuple[ActionKind, str], str] = {}
    for module in modules:
        for primitive in getattr(module, "PRIMITIVES", ()):
            name = f"{module.__name__}.{type(primitive).__name__}"
            if not isinstance(primitive, Primitive) or not primitive.kinds \
                    or not (primitive.affordances or not primitive.needs_element):
                raise ManualplanError(f"{name}: a primitive is a Primitive with kinds and "
                                      "affordances (or one that needs no element)")
            unknown = set(primitive.affordances) - set(AFFORDANCES)
            if unknown:
                raise ManualplanError(f"{name}: no element affordance {sorted(unknown)}; "
                                      f"affordances are {', '.join(AFFORDANCES)}")
            for kind in primitive.kinds:
                if kind in NOT_SIMULATED:
                    raise ManualplanError(
                        f"{name} carries out {kind.value!r}: remove its entry from "
                        "NOT_SIMULATED in manualplan/sim/primitives/registry.py")
                for affordance in primitive.affordances:
                    other = claimed.setdefault((kind, affordance), name)
                    if other != name:
                        raise ManualplanError(f"{name} and {other} both carry out "
                                              f"{kind.value!r} through {affordance!r}")
            primitives.append(primitive)
    return Registry(tuple(primitives))


def package_modules(package: ModuleType) -> list[ModuleType]:
    """Every module of a package, imported, in name order."""
    names = sorted(m.name for m in pkgutil.iter_modules(package.__path__) if not m.ispkg)
    return [importlib.import_module(f"{package.__name__}.{n}") for n in names]


@cache
def registry() -> Registry:
    """The primitives of `manualplan.sim.primitives`, found once per process."""
    from manualplan.sim import primitives

    return collect(package_modules(primitives))
