"""Built-in baselines: `mpc` (what known dynamics buy) and `expert` (the scripted oracle).

`mpc` is cross-entropy-method MPC over action sequences on ObstacleReach. Rolling out a copy of
the robosuite simulator is far too slow for sampling (one physics step costs about as much as a
whole plan should), so its model is the task's kinematics, readable in a few lines:

- the gripper follows robosuite's OSC_POSITION controller as a first-order lag: commanded velocity
  `OSC_GAIN * action` per step (measured: 1.25 cm per step at action 1), reached with rate `LAG`
  (v <- v + LAG * (OSC_GAIN * a - v); the current velocity is the last observed displacement);
- the hand is a box around the grip site (from the gripper's MuJoCo collision geoms at reset) and
  contact is that box overlapping the obstacle box (`collision_margin` of clearance).

Sequences are piecewise constant over `knot_steps` steps (so that a detour, rise then cross, is
a point of a small search space). The cost of a sequence is the task reward turned into a cost with a distance-to-target shaping
term: sum over the horizon of (distance to the target + collision_cost x contact), with the
target, the gripper and the obstacle position from the observation and the obstacle's size from
the scene. The arm behind the wrist is not modelled. Each plan leaves a `PlanRecord` whose
candidates are the final elites (predicted grip-site path as the planned state), so the harness
and Rerun show MPC's plans as they show the diffusion planners'.
"""

from __future__ import annotations

import time

import numpy as np

from lerobot_diffuser.data.experts import ExpertConfig
from lerobot_diffuser.envs.tasks import TASKS, get_task
from lerobot_diffuser.errors import EvaluationError
from lerobot_diffuser.evaluation.config import ExpertBaselineConfig, MPCConfig
from lerobot_diffuser.plan_record import PlanRecord

OSC_GAIN = 0.0125  # metres per step per action unit at steady state (robosuite OSC_POSITION, 20 Hz)
LAG = 0.5  # fraction of the velocity error closed per step


def hand_box(env) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) offsets from the grip site of the world-axis box around the gripper's collision geoms.

    Each geom contributes its MuJoCo bounding box (`geom_aabb`, in the geom's frame) rotated into
    the world; the hand keeps its top-down orientation under OSC_POSITION, so the box is fixed."""
    from lerobot_diffuser.feasibility.collision import MujocoScene

    scene = MujocoScene.from_robosuite_env(env)
    model, data, geoms = scene.model, scene.data, scene.moving_geoms
    rotation = data.geom_xmat[geoms].reshape(-1, 3, 3)
    centre = data.geom_xpos[geoms] + np.einsum("gij,gj->gi", rotation, model.geom_aabb[geoms, :3])
    half = np.einsum("gij,gj->gi", np.abs(rotation), model.geom_aabb[geoms, 3:])
    offsets = centre - scene.eef_position
    return (offsets - half).min(axis=0), (offsets + half).max(axis=0)


class MPCAgent:
    """CEM-MPC on ObstacleReach's kinematic model (see the module docstring)."""

    kind = "mpc"

    def __init__(self, config: MPCConfig, env_task: str | None):
        if env_task not in TASKS or not get_task(env_task).has_mpc_model:
            modelled = ", ".join(name for name, t in sorted(TASKS.items()) if t.has_mpc_model)
            raise EvaluationError(
                f"--policies: mpc: builtin has a model of {modelled} only; the env task is {env_task!r}. "
                "Drop mpc from --policies for this env."
            )
        if config.elites > config.samples or config.horizon < 1 or config.execute_steps < 1:
            raise EvaluationError("--mpc: need elites <= samples, horizon >= 1 and execute_steps >= 1.")
        self.config = config
        self.n_action_steps = config.execute_steps
        self.last_plan: PlanRecord | None = None
        self.has_camera = False
        self.config_fields: set[str] = set()

    def reset(self, env, seed: int) -> None:
        self._rng = np.random.default_rng(np.random.SeedSequence([seed, 7]))
        self._hand_low, self._hand_high = hand_box(env)
        self._half = np.asarray(env.scene_info()["obstacle_half_size"], dtype=float)
        self._queue: list[np.ndarray] = []
        self._mean = np.zeros((-(-self.config.horizon // self.config.knot_steps), 3))
        self._previous_pos = None
        self.last_plan = None

    def will_plan(self) -> bool:
        return not self._queue

    def act(self, observation: dict, env) -> np.ndarray:
        pos = np.asarray(observation["agent_pos"][:3], dtype=float)
        velocity = np.zeros(3) if self._previous_pos is None else pos - self._previous_pos
        self._previous_pos = pos
        self._half = np.asarray(env.scene_info()["obstacle_half_size"], dtype=float)
        if not self._queue:
            env_state = np.asarray(env.with_environment_state(observation)["environment_state"], dtype=float)
            self._plan(pos, velocity, target=env_state[:3], obstacle=env_state[3:6])
        else:
            self.last_plan = None
        return self._queue.pop(0)

    # ---- CEM ---------------------------------------------------------------------------------

    def rollout(self, pos: np.ndarray, velocity: np.ndarray, actions: np.ndarray) -> np.ndarray:
        """Predicted grip-site positions (S, H + 1, 3) for action sequences (S, H, 3); index 0 = now."""
        paths = np.empty((actions.shape[0], actions.shape[1] + 1, 3))
        paths[:, 0] = pos
        v = np.broadcast_to(velocity, (actions.shape[0], 3)).copy()
        for k in range(actions.shape[1]):
            v += LAG * (OSC_GAIN * actions[:, k] - v)
            paths[:, k + 1] = paths[:, k] + v
        return paths

    def contact(self, paths: np.ndarray, obstacle: np.ndarray) -> np.ndarray:
        """(S, H + 1) bool: the hand box overlaps the obstacle box (plus margin)."""
        m = self.config.collision_margin
        low = paths + self._hand_low - m
        high = paths + self._hand_high + m
        return np.all((low < obstacle + self._half) & (high > obstacle - self._half), axis=-1)

    def cost(self, paths: np.ndarray, target: np.ndarray, obstacle: np.ndarray) -> np.ndarray:
        distance = np.linalg.norm(paths[:, 1:] - target, axis=-1)
        return (distance + self.config.collision_cost * self.contact(paths, obstacle)[:, 1:]).sum(axis=1)

    def _plan(self, pos, velocity, target, obstacle) -> None:
        cfg, t0 = self.config, time.perf_counter()
        # Sequences are piecewise constant over `knot_steps` (a rise-then-cross detour is two knots).
        n_knots = -(-cfg.horizon // cfg.knot_steps)
        mean = np.concatenate([self._mean[1:], self._mean[-1:]])  # warm start: the previous plan, one knot on
        std = np.full_like(mean, cfg.action_std)
        for _ in range(cfg.iterations):
            knots = np.clip(mean + std * self._rng.standard_normal((cfg.samples, n_knots, 3)), -1.0, 1.0)
            knots[0] = np.clip(mean, -1.0, 1.0)  # keep the previous solution in the pool
            samples = np.repeat(knots, cfg.knot_steps, axis=1)[:, : cfg.horizon]
            costs = self.cost(self.rollout(pos, velocity, samples), target, obstacle)
            elite_index = np.argsort(costs)[: cfg.elites]
            mean, std = knots[elite_index].mean(axis=0), knots[elite_index].std(axis=0) + 0.05
        self._mean = mean
        elites = samples[elite_index]
        paths = self.rollout(pos, velocity, elites)
        best = elites[0]
        gripper = np.ones((cfg.horizon, 1))  # closed, as the collection's experts
        actions = np.concatenate([elites, np.broadcast_to(gripper, (len(elites), cfg.horizon, 1))], axis=-1)
        chunk = np.concatenate([best, gripper], axis=-1)[: cfg.execute_steps].astype(np.float32)
        self._queue = list(chunk)
        elapsed = 1e3 * (time.perf_counter() - t0)
        self.last_plan = PlanRecord(
            observation={"eef_position": pos[None]},
            conditioning={"target": target[None], "obstacle": obstacle[None]},
            candidate_actions=actions[None].astype(np.float32),
            candidate_states=paths[None, :, :-1].astype(np.float32),
            state_keys=[("eef_position", 3)],
            scores=-costs[elite_index][None],
            chosen_index=np.array([0]),
            executed_actions=chunk[None],
            status=["no_filters"],
            timings_ms={"denoise": elapsed, "total": elapsed},
        )


class ExpertAgent:
    """The scripted expert of the collection with privileged scene geometry: an oracle row.

    By default only its collision-free modes run (over, around left / right): the row shows what
    the task allows, not the deliberately colliding demonstrations that are in the data."""

    kind = "expert"

    def __init__(self, config: ExpertBaselineConfig, env_task: str | None, action_dim: int):
        if env_task not in TASKS:
            raise EvaluationError(
                f"--policies: expert: builtin needs a robosuite task with a scripted expert "
                f"({', '.join(sorted(TASKS))}); the env task is {env_task!r}."
            )
        task = get_task(env_task)
        proportions = config.proportions
        if proportions is None:
            proportions = {m: p for m, p in task.default_proportions.items() if m not in task.colliding_modes}
        self.expert = task.make_expert(ExpertConfig(noise_std=config.noise_std, proportions=proportions), action_dim)
        self.last_plan = None
        self.n_action_steps = None
        self.has_camera = False
        self.config_fields: set[str] = set()

    def reset(self, env, seed: int) -> None:
        self.expert.reset(env.scene_info(), np.random.default_rng(np.random.SeedSequence([seed, 11])))

    def will_plan(self) -> bool:
        return False

    def act(self, observation: dict, env) -> np.ndarray:
        return self.expert.act(env.with_environment_state(observation))
