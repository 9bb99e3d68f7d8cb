"""Collision-checked motion: every joint-space segment the robot plays is checked with
Drake's `SceneGraphCollisionChecker` (edge checks on the station's own plant, the held
object attached to the gripper), and a transit that collides is routed through safe
postures.

The checker sees the world as it is when the motion is planned. A segment of a contact
motion may touch only the bodies its keyframe names (the button and its panel, the part a
handle moves, the surface an object is set down on); a transit (the stance move to the
first keyframe of a primitive, the way back to the ready posture) may touch nothing.

Why a planner of our own rather than a sampling planner or trajectory optimisation: the
PR2's transits here are always between a posture near the counter and the ready posture it
starts in, and folding the arm to a tucked posture before the base moves (and unfolding it
after) is the motion a PR2 operator would use; it is deterministic, takes milliseconds of
edge checks, and every segment of it is still checked. pydrake has no sampling planner,
its trajectory optimisation with collision constraints takes seconds per motion, and OMPL
would be a heavy dependency for paths of three segments. A transit none of the routes
clears fails with the bodies in the way named.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from manualplan.sim.scene import GRIPPER_JOINT, RIGHT_ARM, Station

EDGE_STEP = 0.05          # rad (or m) between the configurations an edge check tests
PADDING = 0.005           # m kept between the robot (and what it holds) and the world
# The arm folded in front of the torso, low and close (the PR2's usual "tuck"), for moving
# the base near the counter with nothing sticking out.
RIGHT_TUCKED = {"r_shoulder_pan_joint": -0.05, "r_shoulder_lift_joint": 1.25,
                "r_upper_arm_roll_joint": -1.55, "r_elbow_flex_joint": -2.1,
                "r_forearm_roll_joint": -1.4, "r_wrist_flex_joint": -1.8,
                "r_wrist_roll_joint": 0.2}


@dataclass(frozen=True)
class Collision:
    """Where a segment first collides: how far along it (0–1) and the two bodies."""

    fraction: float
    robot_body: str
    other_body: str

    def __str__(self) -> str:
        return f"{self.robot_body} would hit {self.other_body}"


class CollisionChecks:
    """Edge checks of the robot's motions against the world, on the station's plant."""

    def __init__(self, station: Station, padding: float = PADDING):
        import logging

        from pydrake.planning import SceneGraphCollisionChecker

        self.station = station
        plant = station.plant
        drake_log = logging.getLogger("drake")
        level = drake_log.level
        drake_log.setLevel(logging.WARNING)       # not its "allocating contexts" line
        try:
            self.checker = SceneGraphCollisionChecker(
                model=station.diagram, robot_model_instances=[station.robot],
                edge_step_size=EDGE_STEP, env_collision_padding=padding,
                self_collision_padding=0.0)
        finally:
            drake_log.setLevel(level)
        # Filters as a body × body matrix (1: filtered), set whole: setting pairs one by one
        # costs milliseconds each.
        self.robot_indices = [int(b.index()) for b in station.robot_bodies]
        nominal = self.checker.GetFilteredCollisionMatrix().copy()
        nominal[np.ix_(self.robot_indices, self.robot_indices)] = 1   # the PR2's hulls overlap
        np.fill_diagonal(nominal, -1)
        self.nominal = nominal
        self.current_exempt: frozenset[int] | None = None
        self.holding = None
        self.holder = station.tool_frame.body()
        self.actuated_starts = [j.position_start() for j in station.actuated_joints]
        gripper = station.actuated_index(GRIPPER_JOINT)
        self.fingers = [(j.position_start(), gripper) for j in map(
            plant.get_joint, plant.GetJointIndices(station.robot))
            if j.name().startswith("r_gripper") and j.num_positions() == 1]

    # --- what the robot carries -------------------------------------------------------
    def hold(self, body) -> None:
        """Carry `body`: its shapes move with the gripper in every check from now on."""
        station = self.station
        inspector = station.scene_graph.model_inspector()
        X_HB = station.body_pose(self.holder).inverse() @ station.body_pose(body)
        for g in station.plant.GetCollisionGeometriesForBody(body):
            self.checker.AddCollisionShapeToBody("held", self.holder, inspector.GetShape(g),
                                                 X_HB @ inspector.GetPoseInFrame(g))
        self.holding = body
        self.current_exempt = None
        self._restore()

    def release(self) -> None:
        """Carry nothing any more."""
        self.checker.RemoveAllAddedCollisionShapes("held")
        self.holding = None
        self.current_exempt = None
        self._restore()

    def _restore(self, exempt: tuple = ()) -> None:
        """The filters for the next checks: the nominal ones, the held object's own body
        out of the checks (its copy rides on the gripper), and the robot may touch `exempt`."""
        others = frozenset(int(b.index()) for b in (*exempt, self.holding) if b is not None)
        if others == self.current_exempt:
            return
        matrix = self.nominal.copy()
        for other in others:
            matrix[self.robot_indices, other] = matrix[other, self.robot_indices] = 1
        self.checker.SetCollisionFilterMatrix(matrix)
        self.current_exempt = others

    # --- checks ------------------------------------------------------------------------
    def configuration(self, posture: np.ndarray) -> np.ndarray:
        """The plant's positions now with the robot at the actuated `posture` (the
        fingers the gripper joint drives follow it)."""
        q = self.station.positions()
        q[self.actuated_starts] = posture
        for start, k in self.fingers:
            q[start] = posture[k]
        for body in self.station.plant.GetFloatingBaseBodies():   # the checker wants unit q
            b = self.station.plant.get_body(body)
            if b.has_quaternion_dofs():
                i = b.floating_positions_start()
                q[i:i + 4] /= np.linalg.norm(q[i:i + 4])
        return q

    def collision(self, a: np.ndarray, b: np.ndarray, exempt: tuple = ()) -> Collision | None:
        """Where the straight joint-space segment between postures `a` and `b` first
        collides (touching only `exempt` is allowed), or None when it is free."""
        self._restore(exempt)
        try:
            qa, qb = self.configuration(a), self.configuration(b)
            if self.checker.CheckEdgeCollisionFree(qa, qb):
                return None
            measure = self.checker.MeasureEdgeCollisionFree(qa, qb)
            fraction = measure.alpha_or(-1.0) if measure.partially_free() else 0.0
            step = EDGE_STEP / max(measure.distance(), 1e-9)
            at = self.checker.InterpolateBetweenConfigurations(qa, qb, min(1.0, fraction + step))
            return self._at(at, max(fraction, 0.0))
        finally:
            self._restore()

    def _at(self, q: np.ndarray, fraction: float) -> Collision:
        clearance = self.checker.CalcRobotClearance(q, 0.05)
        distances = clearance.distances()
        plant = self.station.plant
        if len(distances) == 0:
            return Collision(fraction, "the robot", "something")
        k = int(np.argmin(distances))
        name = lambda i: self.station.scoped_body_name(plant.get_body(i))  # noqa: E731
        return Collision(fraction, name(clearance.robot_indices()[k]),
                         name(clearance.other_indices()[k]))

    # --- transits ----------------------------------------------------------------------
    def route(self, start: np.ndarray, goal: np.ndarray) -> tuple[list[np.ndarray], Collision | None]:
        """Postures from `start` to `goal` (ending with `goal`) whose every segment is
        free: straight there, else with the arm folded (ready, then tucked) while the base
        and torso move. ([], the first collision of the straight route) when none is."""
        direct = self.collision(start, goal)
        if direct is None:
            return [goal], None
        home = self.station.home_actuated_positions()
        ready = {n: home[self.station.actuated_index(n)] for n in RIGHT_ARM}
        for arm in (ready, RIGHT_TUCKED):
            folded_here, folded_there = self.with_arm(start, arm), self.with_arm(goal, arm)
            path = [folded_here, folded_there, goal]
            points = [start, *path]
            if all(self.collision(p, q) is None for p, q in zip(points, points[1:])):
                return path, None
        return [], direct

    def with_arm(self, posture: np.ndarray, arm: dict[str, float]) -> np.ndarray:
        """`posture` with the right arm at `arm` (joint → rad; the others as they are)."""
        folded = posture.copy()
        for name in RIGHT_ARM:
            if name in arm:
                folded[self.station.actuated_index(name)] = arm[name]
        return folded
