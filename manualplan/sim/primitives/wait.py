"""wait: the robot holds still while simulated time passes, as long as the step's duration
says ("Wait 20 minutes", "Allow it to cool for 10 minutes").

A long wait is not simulated second by second: the world is simulated until it is at rest
(at least `PHYSICS` s, at most `REST_CAP` s), and the clock is then moved on by the rest of
the wait (`Station.fast_forward`): with the robot holding still and nothing moving, physics
would change only the clock. An hour's wait costs about a second of computing. The effect
says how much was simulated and how much fast-forwarded; a world still moving when the cap
is reached is fast-forwarded all the same, and the effect says so with its fastest speed.
"""

from __future__ import annotations

from manualplan.plan.model import ActionKind
from manualplan.sim.primitives.base import Effect, Primitive, StepSkipped, Task, rounded

PHYSICS = 1.0       # s of every wait simulated with physics (all of a shorter one)
REST_CAP = 10.0     # s of physics at most, waiting for the world to come to rest
AT_REST = 1e-3      # m/s or rad/s: the fastest speed in the plant that counts as at rest
REST_CHECK = 0.1    # s between checks for rest


class Wait(Primitive):
    """wait the step's duration, the robot holding still; no element needed."""

    kinds = (ActionKind.WAIT,)
    needs_element = False

    def run(self, task: Task) -> Effect:
        """Hold still for the step's duration (physics until the world is at rest, then the
        clock moved on)."""
        duration = task.step.duration
        if duration is None:
            until = f" ({task.step.until.text}: not observable here)" if task.step.until else ""
            raise StepSkipped(f"{task.step.action!r} gives no duration to wait{until}")
        station = task.motion.station
        start = station.time
        station.hold(station.commanded_positions())
        station.settle(min(duration.seconds, PHYSICS))
        while (station.time - start < min(duration.seconds, REST_CAP)
               and station.fastest_speed() > AT_REST):
            station.settle(min(REST_CHECK, duration.seconds - (station.time - start)))
        simulated = station.time - start
        speed = station.fastest_speed()
        rest = max(0.0, duration.seconds - simulated)
        if rest > 0:
            station.fast_forward(rest)
        measured = {"waited_s": rounded(duration.seconds, 3), "simulated_s": rounded(simulated, 3),
                    "fast_forwarded_s": rounded(rest, 3), "fastest_speed": rounded(speed, 5)}
        how = f"waited {duration.text} ({duration.seconds:g} s)"
        if rest > 0:
            state = "the world at rest" if speed <= AT_REST else \
                f"the world still moving at {speed:.3f} m/s"
            how += (f": {simulated:.1f} s simulated, {rest:.0f} s fast-forwarded with the robot "
                    f"holding still ({state})")
        return Effect(True, measured, how)


PRIMITIVES = (Wait(),)
