"""Scripted, deliberately multimodal experts for the robosuite tasks.

Diffusion planners earn their keep on data with several distinct ways of doing the task, so each
expert draws a *mode* per episode (from `proportions`, i.i.d. with the episode's RNG) and then
follows waypoints for that mode with a capped proportional controller on the grip site. Every
command gets Gaussian noise (`noise_std`, in action units: 0.05 = 2.5 mm of OSC goal offset) and
each episode draws its own speed, so no two demonstrations of a mode are identical.

ObstacleReach modes (default proportions; "left" is +y, the robot's left as it faces +x):

    over          0.30  rise 4-7 cm above the obstacle's top, cross, descend to the target
    around_left   0.20  pass the obstacle's +y end with 2-4 cm of clearance for the hand
    around_right  0.20  same on the -y side
    direct        0.15  straight line to the target; it hits the obstacle's face, stalls,
                        then climbs over it (collides, slowest)
    graze         0.15  an "over" path without clearance (fingertips 1-6 mm below the top):
                        the fingertips scrape the top edge (collides, fast)

Any mode that stalls (no 1 cm of progress in 8 steps) climbs 5 cm over the obstacle's top and
carries on: that is how "direct" gets past it, and how a graze that catches gets free.

So about 30% of demonstrations touch the obstacle by design and 70% do not. Lift modes (grasps
approached from different sides; gripper orientation is the home top-down one throughout):

    above      0.34  descend vertically onto the cube
    near_side  0.33  come down 10 cm on the robot's side of the cube, slide in along +x
    far_side   0.33  come down 10 cm beyond the cube, slide back in along -x

then close the gripper, wait for the fingers to settle and lift 15 cm.

EdgeGrasp modes (the cube rests on a raised platform; the start is in front of and below its top
edge, so the straight line to the grasp crosses that edge):

    above        0.30  rise 4-7 cm above the platform's top, cross to above the cube, descend
    above_left   0.20  rise while swinging 8-12 cm to +y, then come in over the cube
    above_right  0.20  same to -y
    clip         0.15  straight line to the pre-grasp above the cube: it hits the platform's
                       near face, stalls, then climbs over the edge (collides, slowest)
    graze        0.15  an "above" path without clearance (fingertips 1-6 mm below the top):
                       the fingertips scrape the near top edge (collides, fast)

then grasp and lift as in Lift.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from lerobot_diffuser.config_checks import check_finite
from lerobot_diffuser.envs.tasks import get_task

OSC_UNIT = 0.05  # metres of OSC goal offset per unit of action (robosuite's default output_max)
GRIPPER_OPEN, GRIPPER_CLOSED = -1.0, 1.0


# Half-extent of the Panda hand along y (finger axis) and depth of the fingertips below the grip
# site, measured from robosuite's collision geoms; the waypoints keep clear of the obstacle by these.
_HAND_HALF_WIDTH = 0.106
_FINGERTIP_DEPTH = 0.014


@dataclass
class ExpertConfig:
    """Scripted expert settings (`--expert.*` on lerobot-diffuser-collect); the modes of each task
    and their default proportions are in this module's docstring."""

    # Std of the Gaussian noise on each position command, in action units (1 unit = 5 cm of OSC goal offset); 0 = noise-free.
    noise_std: float = 0.05
    # Mode -> probability (renormalised), e.g. '{over: 1.0}' for one mode only; None = the task's default proportions.
    proportions: dict[str, float] | None = None

    def resolved_proportions(self, task: str) -> dict[str, float]:
        defaults = get_task(task).default_proportions
        props = dict(defaults if self.proportions is None else self.proportions)
        unknown = sorted(set(props) - set(defaults))
        if unknown:
            raise ValueError(
                f"--expert.proportions has unknown mode(s) {unknown} for task {task}; "
                f"valid modes: {sorted(defaults)}."
            )
        if any(p < 0 for p in props.values()) or sum(props.values()) <= 0:
            raise ValueError(f"--expert.proportions={props} must be non-negative and sum to more than 0.")
        total = sum(props.values())
        return {mode: p / total for mode, p in props.items() if p > 0}

    def __post_init__(self):
        check_finite(self, "--expert.")
        if self.noise_std < 0:
            raise ValueError(f"--expert.noise_std={self.noise_std} must be >= 0 (action units; default 0.05).")


@dataclass
class _Waypoints:
    points: list[np.ndarray] = field(default_factory=list)
    tolerance: float = 0.02

    def current(self, pos: np.ndarray) -> np.ndarray:
        while len(self.points) > 1 and np.linalg.norm(self.points[0] - pos) < self.tolerance:
            self.points.pop(0)
        return self.points[0]


class ScriptedExpert:
    """Base: pick a mode at `reset`, then `act(obs)` returns a robosuite OSC action."""

    task: str = ""
    # What `hold` does, in the words of a dataset card (lerobot-diffuser-collect --hold_steps).
    after_success: str = "the expert acting on as before success"

    def __init__(self, config: ExpertConfig, action_dim: int = 4):
        if action_dim not in (4, 7):
            raise ValueError(f"action_dim={action_dim}: scripted experts drive OSC_POSITION (4) or OSC_POSE (7).")
        self.config = config
        self.proportions = config.resolved_proportions(self.task)
        self.action_dim = action_dim
        self.mode = ""
        self._rng = np.random.default_rng(0)
        self._max_step = 0.02

    def reset(self, scene: dict[str, np.ndarray], rng: np.random.Generator, mode: str | None = None) -> str:
        self._rng = rng
        modes = list(self.proportions)
        self.mode = mode or modes[rng.choice(len(modes), p=np.array([self.proportions[m] for m in modes]))]
        # Cap on the commanded goal offset per step (m); the OSC tracks with lag, so the gripper
        # actually moves roughly a third of this per 50 ms step.
        self._max_step = float(rng.uniform(0.03, 0.05))
        self._plan(scene)
        return self.mode

    def _plan(self, scene: dict[str, np.ndarray]) -> None:
        raise NotImplementedError

    def hold(self, obs: dict) -> np.ndarray:
        """The action after the task succeeded (lerobot-diffuser-collect --hold_steps): by default
        the expert carries on (Lift and EdgeGrasp keep lifting with the gripper closed)."""
        return self.act(obs)

    def _command(self, pos: np.ndarray, goal: np.ndarray, gripper: float) -> np.ndarray:
        delta = goal - pos
        norm = np.linalg.norm(delta)
        if norm > self._max_step:
            delta = delta * (self._max_step / norm)
        xyz = delta / OSC_UNIT + self._rng.normal(0.0, self.config.noise_std, size=3)
        action = np.zeros(self.action_dim, dtype=np.float32)
        action[:3] = np.clip(xyz, -1.0, 1.0)
        action[-1] = gripper
        return action


class ObstacleReachExpert(ScriptedExpert):
    task = "ObstacleReach"
    after_success = "the expert holding at the target"

    def _plan(self, scene):
        rng = self._rng
        start, target = scene["start_pos"], scene["target_pos"]
        obstacle, half = scene["obstacle_pos"], scene["obstacle_half_size"]
        top = float(scene["obstacle_top"])
        front_x, back_x = obstacle[0] - half[0], obstacle[0] + half[0]
        self._target = target
        self._recovered = False
        self._recent: list[np.ndarray] = []
        self._top, self._back_x = top, back_x
        if self.mode in ("over", "graze"):
            # graze: fingertips 1-6 mm below the top edge, so they catch it and scrape across.
            clearance = rng.uniform(0.04, 0.07) if self.mode == "over" else rng.uniform(-0.006, -0.001)
            z = top + _FINGERTIP_DEPTH + clearance
            points = [
                np.array([front_x - 0.04, start[1], z]),
                np.array([back_x + 0.04, target[1], z]),
                target,
            ]
        elif self.mode in ("around_left", "around_right"):
            side = 1.0 if self.mode == "around_left" else -1.0
            y = obstacle[1] + side * (half[1] + _HAND_HALF_WIDTH + rng.uniform(0.02, 0.04))
            z = 0.5 * (start[2] + target[2])
            points = [
                np.array([front_x - 0.05, y, z]),
                np.array([back_x + 0.05, y, z]),
                target,
            ]
        else:  # direct
            points = [target]
        self._waypoints = _Waypoints(points)

    def act(self, obs: dict) -> np.ndarray:
        pos = np.asarray(obs["agent_pos"][:3], dtype=np.float64)
        if not self._recovered:
            self._recent.append(pos)
            # Stalled against the obstacle (direct, sometimes graze): climb over, then carry on.
            if len(self._recent) > 8 and np.linalg.norm(self._recent[-1] - self._recent[-9]) < 0.01:
                z = self._top + _FINGERTIP_DEPTH + 0.05
                self._waypoints = _Waypoints(
                    [np.array([pos[0], pos[1], z]), np.array([self._back_x + 0.04, self._target[1], z]), self._target]
                )
                self._recovered = True
        goal = self._waypoints.current(pos)
        return self._command(pos, goal, GRIPPER_CLOSED)

    def hold(self, obs: dict) -> np.ndarray:
        # At the target: stay there. `act` would read the standstill as a stall and climb away.
        pos = np.asarray(obs["agent_pos"][:3], dtype=np.float64)
        return self._command(pos, self._target, GRIPPER_CLOSED)


class LiftExpert(ScriptedExpert):
    task = "Lift"
    after_success = "the expert lifting on with the gripper closed"
    # Height of the grip site above the cube's centre when the fingers close.
    grasp_offset = 0.0

    def _plan(self, scene):
        cube = scene["cube_pos"]
        above = np.array([cube[0], cube[1], cube[2] + 0.10])
        if self.mode == "above":
            points = [above]
        else:
            dx = -0.10 if self.mode == "near_side" else 0.10
            points = [above + [dx, 0, 0], np.array([cube[0] + dx, cube[1], cube[2]])]
        self._waypoints = _Waypoints(points, tolerance=0.015)
        self._phase = "approach"
        self._grasp_steps = 0
        self._lift_goal = None

    def act(self, obs: dict) -> np.ndarray:
        pos = np.asarray(obs["agent_pos"][:3], dtype=np.float64)
        cube = np.asarray(obs["environment_state"][:3], dtype=np.float64)
        if self._phase == "approach":
            goal = self._waypoints.current(pos)
            if len(self._waypoints.points) == 1 and np.linalg.norm(goal - pos) < 0.015:
                self._phase = "descend"
            return self._command(pos, goal, GRIPPER_OPEN)
        if self._phase == "descend":
            goal = cube + np.array([0.0, 0.0, self.grasp_offset])
            if np.linalg.norm(goal - pos) < 0.01:
                self._phase = "grasp"
            return self._command(pos, goal, GRIPPER_OPEN)
        if self._phase == "grasp":
            self._grasp_steps += 1
            if self._grasp_steps >= 10:
                self._phase = "lift"
                self._lift_goal = pos + np.array([0.0, 0.0, 0.15])
            return self._command(pos, pos, GRIPPER_CLOSED)
        return self._command(pos, self._lift_goal, GRIPPER_CLOSED)


class EdgeGraspExpert(LiftExpert):
    task = "EdgeGrasp"
    grasp_offset = 0.004  # keeps the fingertips off the platform's top

    def _plan(self, scene):
        rng = self._rng
        start, cube = scene["start_pos"], scene["cube_pos"]
        top = float(scene["obstacle_top"])
        near_x = float(scene["obstacle_pos"][0] - scene["obstacle_half_size"][0])
        above_cube = np.array([cube[0], cube[1], max(cube[2] + 0.08, top + _FINGERTIP_DEPTH + 0.05)])
        self._top, self._above_cube = top, above_cube
        if self.mode in ("above", "graze"):
            clearance = rng.uniform(0.04, 0.07) if self.mode == "above" else rng.uniform(-0.006, -0.001)
            z = top + _FINGERTIP_DEPTH + clearance
            points = [np.array([start[0], start[1], z]), np.array([near_x + 0.01, cube[1], z]), above_cube]
            if self.mode == "graze":  # level with the edge, then across it: the fingertips scrape its top
                points = [np.array([near_x - 0.04, cube[1], z]), np.array([near_x + 0.03, cube[1], z]), above_cube]
        elif self.mode in ("above_left", "above_right"):
            side = 1.0 if self.mode == "above_left" else -1.0
            z = top + _FINGERTIP_DEPTH + rng.uniform(0.05, 0.08)
            y = cube[1] + side * rng.uniform(0.08, 0.12)
            points = [np.array([near_x - 0.06, y, z]), np.array([cube[0], y, z]), above_cube]
        else:  # clip: the shortest path, straight at the grasp
            points = [cube + np.array([0.0, 0.0, self.grasp_offset])]
        self._waypoints = _Waypoints(points, tolerance=0.015)
        self._phase = "approach"
        self._grasp_steps = 0
        self._lift_goal = None
        self._recovered = False
        self._recent: list[np.ndarray] = []

    def act(self, obs: dict) -> np.ndarray:
        pos = np.asarray(obs["agent_pos"][:3], dtype=np.float64)
        if self._phase == "approach" and not self._recovered:
            self._recent.append(pos)
            # Stalled against the platform (clip, sometimes graze): climb over the edge, then carry on.
            if len(self._recent) > 8 and np.linalg.norm(self._recent[-1] - self._recent[-9]) < 0.01:
                z = self._top + _FINGERTIP_DEPTH + 0.05
                self._waypoints = _Waypoints(
                    [np.array([pos[0] - 0.02, pos[1], z]), self._above_cube], tolerance=0.015
                )
                self._recovered = True
        return super().act(obs)


def make_expert(task: str, config: ExpertConfig, action_dim: int = 4) -> ScriptedExpert:
    """The scripted expert of a registered task (envs/tasks.py)."""
    return get_task(task).make_expert(config, action_dim)
