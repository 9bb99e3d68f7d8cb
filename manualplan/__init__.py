"""manualplan: from appliance-manual instructions to checked robot task plans.

    import manualplan
    plan = manualplan.compile("Press the red button.")       # a str is the manual's text
    plan = manualplan.compile(Path("manual.txt"))              # a Path is a file
    trees = [s.tree for s in manualplan.parse(Path("manual.txt"))]
    report = manualplan.simulate(plan, "thermos_pot")

The names below come from `manualplan.api` and the stages, each imported on first use, so
`import manualplan` costs nothing (the command line's start-up stays fast).
"""

from __future__ import annotations

__version__ = "0.1.0"

# name: the module it comes from
_EXPORTS = {
    "compile": "manualplan.api", "simulate": "manualplan.api",
    "Pipeline": "manualplan.api", "load_plan": "manualplan.api",
    "NoSentencesError": "manualplan.api",
    "Plan": "manualplan.plan.model", "Report": "manualplan.sim.report",
    "Tree": "manualplan.trees.tree",
    "ManualplanError": "manualplan.errors", "SourceError": "manualplan.errors",
}

__all__ = ["__version__", "parse", *_EXPORTS]


def __getattr__(name: str):
    import importlib

    if name == "parse":
        # The parse stage's package, which is callable as the API's parse (see its doc):
        # importing it anywhere would make `manualplan.parse` the package anyway.
        return importlib.import_module("manualplan.parse")
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
