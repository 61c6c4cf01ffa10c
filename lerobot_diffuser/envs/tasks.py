"""The robosuite tasks of `--env.type=robosuite`: one class each, registered with `@register_task`.

Everything the rest of the package needs to know about a task lives on its class: its description,
the names of its environment state, what counts as a collision, how to build its robosuite env
and read its scene, its scripted expert and that expert's modes, which scene perturbations it
supports and whether the `mpc` baseline has a model of it. The env (`robosuite_env.py`), the
collector, the expert, the perturbations and the baselines read the class; a new task is one class
here (plus its robosuite env and expert). Importing this module imports neither robosuite nor
MuJoCo: they load when an env or an expert is built.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np

TASKS: dict[str, type[Task]] = {}


def register_task(task_class: type[Task]) -> type[Task]:
    TASKS[task_class.name] = task_class
    return task_class


def get_task(name: str | None) -> Task:
    if name not in TASKS:
        raise ValueError(f"--env.task={name!r} is not supported; expected one of {', '.join(sorted(TASKS))}.")
    return TASKS[name]()


class Task:
    name: ClassVar[str]
    description: ClassVar[str]
    env_state_names: ClassVar[list[str]]
    # What `info["collision"]` means in this task.
    collision_meaning: ClassVar[str]
    # Scene perturbations of the evaluation this task supports (obstacle_shift, obstacle_scale, distractor).
    scene_perturbations: ClassVar[tuple[str, ...]] = ()
    # The built-in `mpc` baseline has a kinematic model of this task.
    has_mpc_model: ClassVar[bool] = False
    # The scripted expert's modes and their default shares in a collection.
    default_proportions: ClassVar[dict[str, float]]
    # Modes that touch what a collision is by design (the `expert` oracle row leaves them out).
    colliding_modes: ClassVar[frozenset[str]] = frozenset()

    def make_robosuite_env(self, task_reward, distractor: bool, **robosuite_kwargs):
        raise NotImplementedError

    def environment_state(self, raw: dict) -> np.ndarray:
        """observation.environment_state from robosuite's raw observation dict."""
        raise NotImplementedError

    def scene_info(self, robosuite_env) -> dict[str, np.ndarray]:
        """Privileged geometry for scripted experts (never part of what a policy observes)."""
        raise NotImplementedError

    def make_expert(self, config, action_dim: int):
        raise NotImplementedError


@register_task
class ObstacleReachTask(Task):
    name = "ObstacleReach"
    description = "Bring the gripper to the green target behind the obstacle without touching the obstacle."
    env_state_names = ["target_x", "target_y", "target_z", "obstacle_x", "obstacle_y", "obstacle_z"]
    collision_meaning = "robot-obstacle contact"
    scene_perturbations = ("obstacle_shift", "obstacle_scale", "distractor")
    has_mpc_model = True
    default_proportions = {"over": 0.30, "around_left": 0.20, "around_right": 0.20, "direct": 0.15, "graze": 0.15}
    colliding_modes = frozenset({"direct", "graze"})

    def make_robosuite_env(self, task_reward, distractor, **robosuite_kwargs):
        from lerobot_diffuser.envs.obstacle_reach import ObstacleReach

        return ObstacleReach(task_reward=task_reward, distractor=distractor, **robosuite_kwargs)

    def environment_state(self, raw):
        return np.concatenate([raw["target_pos"], raw["obstacle_pos"]])

    def scene_info(self, robosuite_env):
        return dict(robosuite_env.scene_info())

    def make_expert(self, config, action_dim):
        from lerobot_diffuser.data.experts import ObstacleReachExpert

        return ObstacleReachExpert(config, action_dim=action_dim)


@register_task
class LiftTask(Task):
    name = "Lift"
    description = "Lift the red cube off the table."
    env_state_names = ["cube_x", "cube_y", "cube_z", "cube_qx", "cube_qy", "cube_qz", "cube_qw"]
    collision_meaning = "robot-table contact"
    default_proportions = {"above": 0.34, "near_side": 0.33, "far_side": 0.33}

    def make_robosuite_env(self, task_reward, distractor, **robosuite_kwargs):
        from lerobot_diffuser.envs.contacts import LiftWithContacts

        return LiftWithContacts(reward_shaping=False, **robosuite_kwargs)

    def environment_state(self, raw):
        cube_quat = np.asarray(raw["cube_quat"], dtype=np.float64)
        cube_quat = -cube_quat if cube_quat[3] < 0 else cube_quat  # one of the two equal quaternions: w >= 0
        return np.concatenate([raw["cube_pos"], cube_quat])

    def scene_info(self, robosuite_env):
        cube_body = robosuite_env.cube_body_id
        return {
            "cube_pos": np.array(robosuite_env.sim.data.body_xpos[cube_body]),
            "cube_half_size": np.array(robosuite_env.cube.size),
            "table_height": np.array(robosuite_env.model.mujoco_arena.table_offset[2]),
        }

    def make_expert(self, config, action_dim):
        from lerobot_diffuser.data.experts import LiftExpert

        return LiftExpert(config, action_dim=action_dim)


@register_task
class EdgeGraspTask(Task):
    name = "EdgeGrasp"
    description = "Pick up the red cube from the raised platform and lift it without touching the platform or the table."
    env_state_names = ["cube_x", "cube_y", "cube_z", "platform_edge_x", "platform_y", "platform_top_z"]
    collision_meaning = "robot-platform or robot-table contact"
    scene_perturbations = ("platform_raise", "distractor")
    default_proportions = {"above": 0.30, "above_left": 0.20, "above_right": 0.20, "clip": 0.15, "graze": 0.15}
    colliding_modes = frozenset({"clip", "graze"})

    def make_robosuite_env(self, task_reward, distractor, **robosuite_kwargs):
        from lerobot_diffuser.envs.edge_grasp import EdgeGrasp

        return EdgeGrasp(task_reward=task_reward, distractor=distractor, **robosuite_kwargs)

    def environment_state(self, raw):
        return np.concatenate([raw["cube_pos"], raw["platform_edge"]])

    def scene_info(self, robosuite_env):
        return dict(robosuite_env.scene_info())

    def make_expert(self, config, action_dim):
        from lerobot_diffuser.data.experts import EdgeGraspExpert

        return EdgeGraspExpert(config, action_dim=action_dim)
