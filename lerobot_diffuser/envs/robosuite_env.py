"""A gymnasium env around robosuite's Lift and our ObstacleReach and EdgeGrasp, shaped for LeRobot.

Observation (a dict; `lerobot.envs.utils.preprocess_observation` maps it onto LeRobot keys):

    "pixels": {camera: uint8 (H, W, 3), upright}   -> observation.images.<camera>
    "agent_pos": float32 (8,)                       -> observation.state
        [eef_x, eef_y, eef_z, eef_qx, eef_qy, eef_qz, eef_qw, gripper_opening]
        grip-site position (m, world frame), grip-site orientation as a unit quaternion in
        (x, y, z, w) order with its sign fixed to the hemisphere of the top-down home pose
        (q . q_home >= 0; q and -q are the same rotation, and a sign flip would look like a jump
        to a planner), and finger separation (m; ~0 closed, ~0.08 open).
    "environment_state": float32                    -> observation.environment_state
        Lift (7,): cube position (3) and quaternion (x, y, z, w; w >= 0)
        ObstacleReach (6,): target centre (3) and obstacle centre (3)
        EdgeGrasp (6,): cube centre (3) and the platform's near top edge (x of the near face, y of
            the centre, z of the top)
    Left out with privileged_state=False (the policy then sees the scene only in its cameras).

Action: robosuite's delta OSC command in [-1, 1], robot-base frame (= world axes for these
scenes). `OSC_POSITION` (default) gives (4,) = [dx, dy, dz, gripper]; each unit of dx/dy/dz moves
the controller's goal 5 cm; gripper -1 opens, +1 closes. Orientation is held at the home pose
(top-down), which is all either task needs. `OSC_POSE` gives (7,) = [dx, dy, dz, dax, day, daz,
gripper] with 0.5 rad per unit of axis-angle rotation.

info: `is_success` (task check after this step), `collision` (the task's contact pair touched
on any physics sub-step of this step), `n_collisions` (steps with collision so far this episode).
"""

from __future__ import annotations

import contextlib
import copy

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from robosuite.controllers import load_composite_controller_config

from lerobot_diffuser.envs.camera import CameraRenderer, use_robot_collision_meshes
from lerobot_diffuser.envs.reward import TaskReward
from lerobot_diffuser.envs.spec import (
    ACTION_NAMES,
    OBS_TYPES,
    RENDER_QUALITIES,
    STATE_NAMES,
    TASKS,
)
from lerobot_diffuser.envs.tasks import get_task
from lerobot_diffuser.signals import interrupts_held

# Home grip-site orientation of robosuite's Panda (x, y, z, w): the reference hemisphere.
_HOME_QUAT = np.array([0.7071, 0.7071, 0.0, 0.0])


def _check_choice(name: str, value: str, choices) -> None:
    if value not in choices:
        raise ValueError(f"{name}={value!r} is not supported; expected one of {', '.join(map(repr, choices))}.")


def controller_config(controller: str) -> dict:
    """robosuite's Panda BASIC composite controller with its arm part set to `controller`."""
    _check_choice("controller", controller, tuple(ACTION_NAMES))
    config = load_composite_controller_config(controller="BASIC", robot="Panda")
    arm = copy.deepcopy(config["body_parts"]["right"])
    if controller == "OSC_POSITION":
        arm.update(type="OSC_POSITION", output_max=[0.05] * 3, output_min=[-0.05] * 3)
        arm.pop("orientation_limits", None)
        arm.pop("uncouple_pos_ori", None)
    # Only the arm: the other parts (torso, head, base, legs, left) make robosuite warn on every reset.
    config["body_parts"] = {"right": arm}
    return config


@contextlib.contextmanager
def _global_numpy_seed(seed: int):
    """robosuite 1.5.1 samples Lift's cube size, cube pose and joint noise from the global NumPy RNG."""
    state = np.random.get_state()
    np.random.seed(seed)
    try:
        yield
    finally:
        np.random.set_state(state)


class RobosuiteGymEnv(gym.Env):
    """gymnasium env for a registered task (envs/tasks.py: Lift, ObstacleReach, EdgeGrasp); build it
    with `gym.make` or directly.

    Time limits come from gymnasium's TimeLimit wrapper (`gym.make(..., max_episode_steps=N)`):
    `lerobot-eval` reads `_max_episode_steps` from it.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(
        self,
        task: str = "ObstacleReach",
        obs_type: str = "pixels_agent_pos",
        camera_name: str = "agentview",
        observation_height: int = 84,
        observation_width: int = 84,
        render_quality: str = "fast",
        controller: str = "OSC_POSITION",
        control_freq: int = 20,
        terminate_on_success: bool = True,
        success_reward: float = 1.0,
        time_penalty: float = 0.01,
        collision_penalty: float = 0.1,
        render_mode: str | None = "rgb_array",
        distractor: bool = False,
        privileged_state: bool = True,
    ):
        super().__init__()
        _check_choice("task", task, TASKS)
        _check_choice("obs_type", obs_type, OBS_TYPES)
        _check_choice("render_quality", render_quality, RENDER_QUALITIES)
        if observation_height < 8 or observation_width < 8:
            raise ValueError(
                f"observation_height x observation_width = {observation_height}x{observation_width} is too "
                "small; use at least 8x8 (default 84x84)."
            )
        self.task = task
        self._task = get_task(task)
        self.task_description = self._task.description
        self.obs_type = obs_type
        if not privileged_state and obs_type != "pixels_agent_pos":
            raise ValueError(
                f"privileged_state=False with obs_type={obs_type!r} leaves only the robot's own state; "
                "use obs_type='pixels_agent_pos' so that the cameras show the scene."
            )
        self.privileged_state = privileged_state
        self.camera_names = [c.strip() for c in camera_name.split(",") if c.strip()]
        if obs_type == "pixels_agent_pos" and not self.camera_names:
            raise ValueError("obs_type='pixels_agent_pos' needs at least one camera in camera_name (e.g. 'agentview').")
        self.controller = controller
        self.terminate_on_success = terminate_on_success
        self.task_reward = TaskReward(success_reward, time_penalty, collision_penalty)
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": control_freq}

        kwargs = dict(
            robots="Panda",
            controller_configs=controller_config(controller),
            has_renderer=False,
            has_offscreen_renderer=False,
            use_camera_obs=False,
            control_freq=control_freq,
            horizon=10**9,
            ignore_done=True,
            hard_reset=False,  # sim.reset() instead of rebuilding the model: ~40x faster resets
            renderer="mujoco",
        )
        # robosuite draws model constants from the global NumPy RNG while building the model
        # (Lift's cube size, uniform in [0.020, 0.022] m): a fixed seed makes every process build
        # the same scene, so a seed means the same episode everywhere, not just in this process.
        with _global_numpy_seed(0), interrupts_held():  # building resets, through numba controller code
            self._env = self._task.make_robosuite_env(self.task_reward, distractor, **kwargs)
        sim = self._env.sim
        robot = self._env.robots[0]
        model = sim.model._model
        if render_quality == "fast":
            use_robot_collision_meshes(
                model, model.body(robot.robot_model.root_body).id, model.body(robot.gripper["right"].root_body).id
            )
        self._render_camera = (self.camera_names or ["agentview"])[0]
        available = sorted(model.camera(i).name for i in range(model.ncam))
        for cam in self.camera_names or [self._render_camera]:
            if cam not in available:
                raise ValueError(
                    f"camera {cam!r} does not exist in the {task} scene; available cameras: {', '.join(available)}. "
                    "Pass one of them, e.g. --env.camera_name=agentview"
                )
        # Built on first use: a state-only env that is never rendered needs no OpenGL context.
        self._camera: CameraRenderer | None = None
        self._camera_args = (model, sim.data._data, observation_height, observation_width, render_quality)

        action_dim = len(ACTION_NAMES[controller])
        self.action_space = spaces.Box(-1.0, 1.0, shape=(action_dim,), dtype=np.float32)
        obs_spaces = {
            "agent_pos": spaces.Box(-np.inf, np.inf, shape=(len(STATE_NAMES),), dtype=np.float32),
        }
        if privileged_state:
            n_env = len(self._task.env_state_names)
            obs_spaces["environment_state"] = spaces.Box(-np.inf, np.inf, shape=(n_env,), dtype=np.float32)
        if obs_type == "pixels_agent_pos":
            image = spaces.Box(0, 255, shape=(observation_height, observation_width, 3), dtype=np.uint8)
            obs_spaces["pixels"] = spaces.Dict({cam: image for cam in self.camera_names})
        self.observation_space = spaces.Dict(obs_spaces)
        self._n_collisions = 0
        self._frames: dict[str, np.ndarray] = {}
        # False leaves the cameras out of reset/step observations (a caller that steps several times per
        # frame, such as the simulated robot, renders once with `frames()`).
        self.render_frames = True

    # ---- gymnasium API ----------------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if hasattr(self._env, "set_layout_rng"):  # a task that lays out its scene from the episode's seed
            self._env.set_layout_rng(np.random.default_rng(self.np_random.integers(2**63)))
        with _global_numpy_seed(int(self.np_random.integers(2**32))), interrupts_held():
            raw = self._env.reset()
        self._n_collisions = 0
        return self._observation(raw), {"is_success": False, "collision": False, "n_collisions": 0}

    def step(self, action):
        action = np.asarray(action, dtype=np.float64).reshape(-1)
        if action.shape != self.action_space.shape:
            raise ValueError(
                f"action has shape {action.shape} but the {self.controller} controller expects "
                f"{self.action_space.shape} = {ACTION_NAMES[self.controller]}; pass --env.controller to match "
                "the dataset the policy was trained on."
            )
        with interrupts_held():  # an interrupt inside numba's controller code would be lost as a SystemError
            raw, _, _, _ = self._env.step(np.clip(action, -1.0, 1.0))
        success = bool(self._env._check_success())
        collision = bool(self._env.contact_this_step)
        self._n_collisions += int(collision)
        reward = self.task_reward(success, collision)
        terminated = success and self.terminate_on_success
        info = {"is_success": success, "collision": collision, "n_collisions": self._n_collisions}
        return self._observation(raw), reward, terminated, False, info

    def render(self):
        frame = self._frames.get(self._render_camera)
        return frame if frame is not None else self._render(self._render_camera)

    def close(self):
        if getattr(self, "_camera", None) is not None:
            self._camera.close()
            self._camera = None
        if getattr(self, "_env", None) is not None:
            self._env.close()
            self._env = None

    # ---- helpers ----------------------------------------------------------------------------

    def _observation(self, raw: dict) -> dict:
        quat = np.asarray(raw["robot0_eef_quat_site"], dtype=np.float64)
        if quat @ _HOME_QUAT < 0:
            quat = -quat
        fingers = raw["robot0_gripper_qpos"]
        state = np.concatenate([raw["robot0_eef_pos"], quat, [fingers[0] - fingers[1]]]).astype(np.float32)
        self._environment_state = self._task.environment_state(raw).astype(np.float32)
        obs = {"agent_pos": state}
        if self.privileged_state:
            obs["environment_state"] = self._environment_state.copy()
        self._frames = {}
        if self.obs_type == "pixels_agent_pos" and self.render_frames:
            obs["pixels"] = self.frames()
        return obs

    def frames(self) -> dict[str, np.ndarray]:
        """Each observed camera's frame of the scene as it is now."""
        self._frames = {cam: self._render(cam) for cam in self.camera_names}
        return dict(self._frames)

    def _render(self, camera: str) -> np.ndarray:
        if self._camera is None:
            self._camera = CameraRenderer(*self._camera_args)
        return self._camera.render(camera)

    def environment_state(self) -> np.ndarray:
        """The task's scene state at the last observation (what observation.environment_state holds
        when privileged_state is on), for scripted experts and mpc, which may read the scene whatever
        the policy observes."""
        return self._environment_state.copy()

    def with_environment_state(self, observation: dict) -> dict:
        """`observation` with the scene state added if it was left out (privileged_state=False)."""
        if "environment_state" in observation:
            return observation
        return {**observation, "environment_state": self.environment_state()}

    def scene_info(self) -> dict[str, np.ndarray]:
        """Privileged geometry for scripted experts (never part of what a policy observes)."""
        return self._task.scene_info(self._env)

    def change_obstacle(self, shift_y: float = 0.0, scale: float = 1.0) -> dict:
        """Move / enlarge the obstacle now (an evaluation perturbation, for tasks that support it);
        returns the new observation, which shows the moved obstacle."""
        if not hasattr(self._env, "change_obstacle"):
            raise ValueError(f"change_obstacle needs a task with an obstacle (ObstacleReach); this env is {self.task}.")
        self._env.change_obstacle(shift_y, scale)
        return self._observation(self._env._get_observations(force_update=True))

    def change_platform(self, raise_z: float) -> dict:
        """Make EdgeGrasp's platform `raise_z` metres taller now, the cube riding on it (an evaluation
        perturbation); returns the new observation, which shows the taller platform."""
        if not hasattr(self._env, "change_platform"):
            raise ValueError(f"change_platform needs a task with a platform (EdgeGrasp); this env is {self.task}.")
        self._env.change_platform(raise_z)
        return self._observation(self._env._get_observations(force_update=True))

    @property
    def robosuite_env(self):
        """The wrapped robosuite env (for inspection and tests)."""
        return self._env
