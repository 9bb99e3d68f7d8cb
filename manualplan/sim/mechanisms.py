"""A world's causal links (`causes:` in the manifest), simulated: when a trigger button is
pressed past its threshold, a spring pushes the target part's joint until the part reaches
its stop ("depress the water marking button and the hot water tank will open").

`Mechanisms` watches the triggers as a station observer (every sample period of every
motion) and sets the spring as a `JointDrive` of the station (a constant effort towards the
stop, as a released spring gives over a short swing); nothing in the
world is staged. The executor reads what fired during a step (`fired_since`) and waits for a
moving part to come to rest (`busy`) before measuring it.
"""

from __future__ import annotations

from dataclasses import dataclass

from manualplan.sim.scene import JointDrive, Station
from manualplan.sim.world import Cause, World, joint_of

EFFORT = 0.5          # N·m (N for a prismatic part): a cover's released spring, enough to
                      # swing it against its hinge's damping, too weak to fight a hand
AT_STOP = 0.03        # rad from the stop where the spring has done its work
TIMEOUT = 2.0         # s a spring acts at most (a blocked part does not spring forever)


@dataclass(frozen=True)
class Fired:
    """A causal link that fired: when, and the target's joint position at that moment."""

    cause: Cause
    time: float
    start: float


class Mechanisms:
    """The world's causal links running on a station (registered as its observer)."""

    def __init__(self, world: World, station: Station):
        self.station = station
        self.links = []
        for cause in world.causes:
            press = world.element(cause.trigger).press
            target = world.element(cause.target)
            part = target.hinge or target.lift
            joint = joint_of(station.plant, part.joint)
            limit = (joint.position_upper_limits() if cause.raising
                     else joint.position_lower_limits())[0]
            self.links.append((cause, joint_of(station.plant, press.joint), press, joint, limit))
        self.armed = [True] * len(self.links)
        self.started: dict[str, float] = {}       # target → when its spring started
        self.fired: list[Fired] = []
        if self.links:
            station.observers.append(self.observe)

    def observe(self, station: Station) -> None:
        """Fire a link whose trigger passed its threshold (once per press: re-armed when the
        key is back out), and take a spring off a part that reached its stop."""
        context = station.plant_context
        for k, (cause, trigger, press, joint, limit) in enumerate(self.links):
            travel = trigger.GetOnePosition(context)
            if self.armed[k] and travel >= press.threshold:
                self.armed[k] = False
                position = joint.GetOnePosition(context)
                self.fired.append(Fired(cause, station.time, float(position)))
                station.set_drive(cause.target, JointDrive(
                    joint.velocity_start(), EFFORT if cause.raising else -EFFORT))
                self.started[cause.target] = station.time
            elif not self.armed[k] and travel <= press.release:
                self.armed[k] = True
            if cause.target in self.started:
                done = abs(limit - joint.GetOnePosition(context)) < AT_STOP
                if done or station.time - self.started[cause.target] > TIMEOUT:
                    station.set_drive(cause.target, None)
                    del self.started[cause.target]

    @property
    def busy(self) -> bool:
        """Whether a released part is still springing towards its stop."""
        return bool(self.started)

    def settle(self) -> None:
        """Simulate, holding the robot, until no released part is moving any more."""
        while self.busy:
            self.station.settle(0.1)

    def fired_since(self, time: float) -> list[Fired]:
        """The links that fired at or after `time`."""
        return [f for f in self.fired if f.time >= time]
