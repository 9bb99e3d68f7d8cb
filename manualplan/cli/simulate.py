"""`manualplan simulate PLAN.json|MANUAL.txt --world NAME|WORLD.yaml`: a simulated PR2 carries
out the plan with physics, step by step, and reports what each step achieved."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from manualplan.errors import ManualplanError


def add_arguments(p: argparse.ArgumentParser) -> None:
    """Describe `manualplan simulate` on its parser: what it does, its arguments, its `run`."""
    from manualplan.api import CONTACT_MODELS
    from manualplan.cli.shared import add_compile_options, add_quiet
    from manualplan.data import shipped_worlds

    p.description = (
        "Run a plan (or a manual, compiled first) on a simulated PR2 in a world; exit 1 when "
        "a step failed.")
    p.epilog = ("On a terminal, stderr shows each step as it runs and how it ended; stdout "
                "(or -o OUT) carries the report alone.")
    p.add_argument("plan", help="a plan (manualplan.plan/1 JSON) or a manual (text) to compile; "
                                "- reads standard input")
    p.add_argument("--world", required=True, metavar="NAME|WORLD.yaml",
                   help=f"the world: a shipped one by name ({', '.join(shipped_worlds())}) "
                        "or a file of Drake model directives plus the manualplan manifest")
    p.add_argument("--format", choices=["table", "json"], default="table")
    p.add_argument("--meshcat", action="store_true",
                   help="serve Drake's Meshcat view on localhost and print its URL")
    p.add_argument("--record", metavar="FILE.html", help="write a standalone replay (Meshcat HTML)")
    p.add_argument("--drake-models", metavar="DIR",
                   help="local copy of Drake's drake_models package (else MANUALPLAN_DRAKE_MODELS, "
                        "else Drake fetches it)")
    p.add_argument("--time-step", type=time_step, default=None, metavar="S",
                   help="plant time step in seconds (default 0.005)")
    p.add_argument("--contact", choices=CONTACT_MODELS, default=None,
                   help="contact model (default hydroelastic_with_fallback)")
    p.add_argument("--skip-unknown", action="store_true",
                   help="skip (with the reason) steps naming objects the world lacks, instead "
                        "of refusing the plan")
    p.add_argument("-o", "--output", metavar="OUT", help="write the report here instead of stdout")
    group = p.add_argument_group("compiling a manual (not for a plan)")
    add_compile_options(group)
    add_quiet(p)
    p.set_defaults(run=run)


def time_step(text: str) -> float:
    """`--time-step S`: seconds, in the range simulate accepts."""
    from manualplan.api import MAX_TIME_STEP, MIN_TIME_STEP

    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not MIN_TIME_STEP <= value <= MAX_TIME_STEP:
        raise argparse.ArgumentTypeError(
            f"{text}: give a step between {MIN_TIME_STEP} and {MAX_TIME_STEP} s")
    return value


def compile_options(args: argparse.Namespace) -> dict[str, tuple[str, object]]:
    """The options for compiling a manual that the command line gives, only those given:
    flag -> (the Python API's keyword, value)."""
    given = {"--rules": ("rules", args.rules), "--lexicon": ("lexicon", args.lexicon),
             "--parser": ("parser", args.parser if args.parser != "pcfg" else None),
             "--stanza-dir": ("stanza_dir", args.stanza_dir),
             "--no-cache": ("cache", False if args.no_cache else None)}
    return {flag: option for flag, option in given.items() if option[1] is not None}


def run(args: argparse.Namespace) -> int:
    """Run `manualplan simulate` with the parsed `args`; the exit code (130 after Ctrl-C,
    with the report of the steps done so far)."""
    from manualplan.api import looks_like_json, plan_of, station_config, world_of
    from manualplan.cli.progress import Progress
    from manualplan.errors import printable
    from manualplan.io import check_output_path, read_input, write_text

    # Output paths are checked before the (long) run, whose report would be lost after it.
    for option, path in (("-o", args.output), ("--record", args.record)):
        if path:
            check_output_path(path, option, inputs=[args.plan, args.world])
    if args.output and args.record and Path(args.output).resolve() == Path(args.record).resolve():
        raise ManualplanError(f"-o and --record name the same file, {args.output}")
    text, source = read_input(args.plan)
    is_plan = looks_like_json(text, source)
    options = compile_options(args)
    if is_plan and options:
        raise ManualplanError(f"{', '.join(options)}: for compiling a manual; {source} is a "
                              "plan (JSON)")
    with Progress.for_command(args.quiet) as progress:
        with progress.task("reading the plan" if is_plan else f"compiling {source}"):
            plan = plan_of(text, source, dict(options.values()))
        if not plan.steps:
            raise ManualplanError(f"{source}: the plan has no steps to simulate")
        world = world_of(args.world)
        from manualplan.sim.executor import Executor, check_plan

        # Unknown objects are reported before the (slow) scene is built.
        check_plan(world, plan, skip_unknown=args.skip_unknown)
        meshcat = start_meshcat() if (args.meshcat or args.record) else None
        config = station_config(time_step=args.time_step, contact=args.contact,
                                drake_models=args.drake_models, meshcat=meshcat)
        with progress.task(f"building the scene: {world.path.name} and the PR2 in Drake"):
            executor = Executor(world, config, skip_unknown=args.skip_unknown)
        if meshcat is not None and args.record:
            executor.station.start_recording()
        report = run_steps(executor, plan, progress)
    if meshcat is not None and args.record:
        executor.station.stop_recording()
        write_text(args.record, meshcat.StaticHtml())
        print(f"replay written to {args.record}", file=sys.stderr)
    rendered = (report.to_json_text() if args.format == "json"
                else printable(report.to_table())) + "\n"    # a plan's text may hold escape codes
    if args.output:
        write_text(args.output, rendered)
    else:
        sys.stdout.write(rendered)
        sys.stdout.flush()
    if report.interrupted:
        print("interrupted: the report covers the steps done before Ctrl-C", file=sys.stderr)
        return 130
    if args.meshcat:
        keep_serving(meshcat)
    return 0 if report.ok else 1


def run_steps(executor, plan, progress):
    """Run the plan's steps on the executor, showing which step runs (its primitive) and,
    as each ends, a line saying how; the report."""
    steps = plan.steps

    def heading(k: int) -> str:
        step = steps[k]
        return f"running step {step.id}: {step.action} {_object(step)} [{step.kind.value}]"

    with progress.task(heading(0), total=len(steps)) as task:
        def on_step(report) -> None:
            progress.note(step_line(report))
            following = task.done + 1
            task.advance(description=heading(following) if following < len(steps)
                         else "writing the report")

        return executor.run(plan, on_step=on_step)


def _object(step) -> str:
    text = step.object.name if step.object else ""
    if step.location is not None:
        text += f" {step.location.relation} {step.location.object.name}"
    return text.strip()


def step_line(report) -> str:
    """How one step ended, as the progress display notes it."""
    what = f"step {report.id}: {report.action} {report.object} [{report.kind}]".rstrip()
    why = report.effect.message if report.effect and report.effect.message else report.reason
    took = f", {report.wall_time:.1f} s" if report.wall_time else ""
    return f"{what}: {report.status.value}{took}" + (f" ({why})" if why else "")


def start_meshcat():
    """Start Drake's Meshcat viewer and print its URL; a clear error if it cannot start."""
    from pydrake.geometry import StartMeshcat

    try:
        meshcat = StartMeshcat()
    except RuntimeError as e:
        raise ManualplanError(f"could not start Meshcat: {e}") from None
    print(f"Meshcat: {meshcat.web_url()}", file=sys.stderr, flush=True)
    return meshcat


def keep_serving(meshcat) -> None:
    """Keep the Meshcat server up until Enter or Ctrl-C; don't block a non-interactive run."""
    if not sys.stdin.isatty():
        return
    print(f"Meshcat still serving at {meshcat.web_url()}; press Enter to quit.",
          file=sys.stderr, flush=True)
    try:
        sys.stdin.readline()
    except KeyboardInterrupt:
        pass
