"""`--env.type=robosuite`: LeRobot's EnvConfig for our robosuite tasks.

    lerobot-eval --policy.path=CKPT --env.type=robosuite --env.task=ObstacleReach --eval.n_episodes=10
    lerobot-train ... --env.type=robosuite --env.task=ObstacleReach --env_eval_freq=5000

and `--env.type=metaworld_eval`: LeRobot's Meta-World env with per-episode records and camera noise.

`make_env` builds it through the gymnasium registry (`lerobot_diffuser/<task>-v0`, registered on
import of `lerobot_diffuser.envs`) with `gym_kwargs`, so gymnasium's TimeLimit supplies the
`_max_episode_steps` that `lerobot-eval` reads.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from lerobot.configs import FeatureType, PolicyFeature
from lerobot.envs.configs import EnvConfig
from lerobot.envs.configs import MetaworldEnv as MetaworldEnvConfig
from lerobot.utils.constants import ACTION, OBS_ENV_STATE, OBS_IMAGES, OBS_STATE

from lerobot_diffuser.config_checks import check_finite
from lerobot_diffuser.envs.spec import (
    ACTION_NAMES,
    OBS_TYPES,
    RENDER_QUALITIES,
    STATE_NAMES,
    TASKS,
)
from lerobot_diffuser.envs.tasks import get_task

GYM_NAMESPACE = "lerobot_diffuser"


def gym_id(task: str) -> str:
    return f"{GYM_NAMESPACE}/{task}-v0"


@EnvConfig.register_subclass("robosuite")
@dataclass
class RobosuiteEnvConfig(EnvConfig):
    """robosuite tasks (Panda, MuJoCo, rendered headless with MUJOCO_GL=egl): ObstacleReach (reach a
    target behind an obstacle; envs/obstacle_reach.py), EdgeGrasp (grasp a cube from a raised platform whose
    edge lies on the shortest path; envs/edge_grasp.py) and Lift (robosuite's cube lift). Reward per
    step: success_reward * success - time_penalty - collision_penalty * collision (envs/reward.py).
    """

    # The task: ObstacleReach, EdgeGrasp or Lift.
    task: str | None = "ObstacleReach"
    # Control frequency in Hz (robosuite's control_freq); also the dataset's fps.
    fps: int = 20
    # Steps before the episode is truncated (gymnasium TimeLimit).
    episode_length: int = 200
    # "pixels_agent_pos" (cameras + state) or "state" (no rendering at all).
    obs_type: str = "pixels_agent_pos"
    # Put the task's privileged scene state (target / object and obstacle positions) into the observation as observation.environment_state; false keeps only the cameras and the robot's proprioception (needs obs_type=pixels_agent_pos). Scripted experts, mpc and the collision filter still read the scene from the simulator.
    privileged_state: bool = True
    # Comma-separated robosuite camera names; each becomes observation.images.<name> (robomimic's pair: agentview,robot0_eye_in_hand).
    camera_name: str = "agentview"
    # Camera frame height in pixels.
    observation_height: int = 84
    # Camera frame width in pixels.
    observation_width: int = 84
    # "fast" (collision meshes, no shadows, reflections or multisampling: ~3-4 ms a frame on CPU, see envs/camera.py) or "full" (robosuite's look, ~25-50 ms).
    render_quality: str = "fast"
    # "OSC_POSITION" (action dx, dy, dz, gripper) or "OSC_POSE" (7-d action).
    controller: str = "OSC_POSITION"
    # End the episode on its first successful step.
    terminate_on_success: bool = True
    # Reward on a successful step.
    success_reward: float = 1.0
    # Reward subtracted on every step.
    time_penalty: float = 0.01
    # Reward subtracted on a step with a collision (ObstacleReach: robot-obstacle, EdgeGrasp: robot-platform or robot-table, Lift: robot-table contact).
    collision_penalty: float = 0.1
    # Filled from obs_type, camera_name and the frame size; not a flag to set.
    features: dict[str, PolicyFeature] = field(default_factory=dict)
    # Filled with the features: env key -> LeRobot key; not a flag to set.
    features_map: dict[str, str] = field(default_factory=dict)

    def __post_init__(self):
        check_finite(self, "--env.")
        for name, value, choices in (
            ("--env.task", self.task, TASKS),
            ("--env.obs_type", self.obs_type, OBS_TYPES),
            ("--env.render_quality", self.render_quality, RENDER_QUALITIES),
            ("--env.controller", self.controller, tuple(ACTION_NAMES)),
        ):
            if value not in choices:
                raise ValueError(f"{name}={value!r} is not supported; expected one of {', '.join(choices)}.")
        if not self.privileged_state and self.obs_type != "pixels_agent_pos":
            raise ValueError(
                f"--env.privileged_state=false with --env.obs_type={self.obs_type!r} leaves the policy only the robot's "
                "own state; pass --env.obs_type=pixels_agent_pos so that the cameras show the scene."
            )
        if self.episode_length < 1:
            raise ValueError(f"--env.episode_length={self.episode_length} must be at least 1.")
        self.features = {
            ACTION: PolicyFeature(type=FeatureType.ACTION, shape=(len(ACTION_NAMES[self.controller]),)),
            "agent_pos": PolicyFeature(type=FeatureType.STATE, shape=(len(STATE_NAMES),)),
        }
        self.features_map = {ACTION: ACTION, "agent_pos": OBS_STATE}
        if self.privileged_state:
            n_env = len(get_task(self.task).env_state_names)
            self.features["environment_state"] = PolicyFeature(type=FeatureType.ENV, shape=(n_env,))
            self.features_map["environment_state"] = OBS_ENV_STATE
        if self.obs_type == "pixels_agent_pos":
            for cam in self.cameras:
                key = f"pixels/{cam}"
                self.features[key] = PolicyFeature(
                    type=FeatureType.VISUAL, shape=(self.observation_height, self.observation_width, 3)
                )
                self.features_map[key] = f"{OBS_IMAGES}.{cam}"

    @property
    def cameras(self) -> list[str]:
        return [c.strip() for c in self.camera_name.split(",") if c.strip()]

    @property
    def package_name(self) -> str:
        return "lerobot_diffuser.envs"

    @property
    def gym_id(self) -> str:
        return gym_id(self.task)

    @property
    def task_reward_weights(self) -> dict[str, float]:
        return {
            "success_reward": self.success_reward,
            "time_penalty": self.time_penalty,
            "collision_penalty": self.collision_penalty,
        }

    @property
    def gym_kwargs(self) -> dict:
        return {
            "obs_type": self.obs_type,
            "privileged_state": self.privileged_state,
            "camera_name": self.camera_name,
            "observation_height": self.observation_height,
            "observation_width": self.observation_width,
            "render_quality": self.render_quality,
            "controller": self.controller,
            "control_freq": self.fps,
            "terminate_on_success": self.terminate_on_success,
            "max_episode_steps": self.episode_length,
            **self.task_reward_weights,
        }


METAWORLD_GYM_ID = f"{GYM_NAMESPACE}/metaworld-v0"
# Meta-World's own episode limit (`max_path_length`): what `lerobot-eval --env.type=metaworld` runs.
METAWORLD_MAX_STEPS = 500


@EnvConfig.register_subclass("metaworld_eval")
@dataclass
class MetaworldEvalConfig(MetaworldEnvConfig):
    """LeRobot's Meta-World env (`--env.type=metaworld`: the same MetaworldEnv class, camera, observation and
    success) with what an evaluation panel needs: one record per episode for failure labels, a camera-noise
    perturbation, and an honoured episode length. At the defaults a policy sees exactly what
    `--env.type=metaworld` gives it. One task per run (no difficulty groups)."""

    # A Meta-World task, one of its 50 `-v3` names (e.g. reach-v3, drawer-open-v3, pick-place-v3).
    task: str = "reach-v3"
    # Steps before an episode is truncated; 500 is Meta-World's limit and what `--env.type=metaworld` runs.
    episode_length: int = METAWORLD_MAX_STEPS
    # Std of Gaussian noise added to every camera pixel, in uint8 levels (0-255), drawn from the episode's seed; 0 = none.
    pixel_noise: float = 0.0
    # A JSON-lines file each finished episode appends one record to (seed, steps, success, object-to-goal distances); empty = none.
    episode_log: str = ""

    def __post_init__(self):
        check_finite(self, "--env.")
        from lerobot_diffuser.envs.metaworld_env import check_task

        check_task(self.task, "--env.task")
        if not 1 <= self.episode_length <= METAWORLD_MAX_STEPS:
            raise ValueError(f"--env.episode_length={self.episode_length}: expected 1 to {METAWORLD_MAX_STEPS} "
                             "(Meta-World's own limit).")
        if self.pixel_noise < 0:
            raise ValueError(f"--env.pixel_noise={self.pixel_noise}: expected a standard deviation >= 0.")
        if self.obs_type != "pixels_agent_pos":
            raise ValueError(f"--env.obs_type={self.obs_type!r}: expected pixels_agent_pos (the camera and agent_pos).")
        super().__post_init__()

    @property
    def package_name(self) -> str:
        return "lerobot_diffuser.envs"

    @property
    def gym_id(self) -> str:
        return METAWORLD_GYM_ID

    @property
    def gym_kwargs(self) -> dict:
        return {"task": self.task, "pixel_noise": self.pixel_noise, "episode_log": self.episode_log,
                "episode_length": self.episode_length, "max_episode_steps": self.episode_length}

    def create_envs(self, n_envs: int, use_async_envs: bool = False):
        # LeRobot's default single-task path (gym.make of gym_id, gymnasium's TimeLimit supplying the
        # `_max_episode_steps` lerobot-eval reads), not Meta-World's difficulty-group builder.
        return EnvConfig.create_envs(self, n_envs, use_async_envs)
