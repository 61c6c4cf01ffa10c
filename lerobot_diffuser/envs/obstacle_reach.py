"""ObstacleReach: bring the gripper to a target on the far side of an obstacle (a robosuite task).

The scenario that motivates planning with feasibility checks: the shortest geometric path clips
an obstacle. A Panda on robosuite's standard table starts with its gripper on the near side of a
wall-like box standing on the table; the target (a green, non-colliding ball) floats just above
the table on the far side. The straight line from start to target goes through the wall; safe
paths go over it or around either end.

World frame (metres, robosuite's Lift frame: table top at z=0.80, robot base at x=-0.56, +x away
from the robot). Per-episode randomisation, uniform within these ranges (`ObstacleReachLayout`):

    gripper start (grip site)  x in [-0.20, -0.14]  y in [-0.05, 0.05]  z in [0.86, 0.90]
    target centre              x in [ 0.06,  0.12]  y in [-0.05, 0.05]  z in [0.84, 0.88]
    obstacle centre            x = -0.04            y in [-0.02, 0.02]  z = 0.86
    obstacle half-size         (0.02, 0.07, 0.06): 4 cm thick, 14 cm wide, top at z = 0.92

The start is reached by solving inverse kinematics for the sampled grip-site position (with the
robot's home orientation) and writing the joint angles directly: no settling steps, so a reset
costs about as much as robosuite's own soft reset. Success: grip site within `success_radius`
(3 cm) of the target centre. Collision: any robot geom touching the obstacle on any physics
sub-step of the control step (see `contacts.py`).
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass

import mujoco
import numpy as np
from robosuite.environments.manipulation.manipulation_env import ManipulationEnv
from robosuite.models.arenas import TableArena
from robosuite.models.objects import BallObject, BoxObject
from robosuite.models.tasks import ManipulationTask
from robosuite.utils.observables import Observable, sensor

from lerobot_diffuser.envs.contacts import ContactMonitorMixin, body_subtree_geoms
from lerobot_diffuser.envs.reward import TaskReward

Range = tuple[float, float]


@dataclass(frozen=True)
class ObstacleReachLayout:
    """Geometry and randomisation ranges of ObstacleReach (world frame, metres)."""

    start_x: Range = (-0.20, -0.14)
    start_y: Range = (-0.05, 0.05)
    start_z: Range = (0.86, 0.90)
    target_x: Range = (0.06, 0.12)
    target_y: Range = (-0.05, 0.05)
    target_z: Range = (0.84, 0.88)
    obstacle_x: float = -0.04
    obstacle_y: Range = (-0.02, 0.02)
    obstacle_half_size: tuple[float, float, float] = (0.02, 0.07, 0.06)
    target_radius: float = 0.02
    success_radius: float = 0.03
    table_height: float = 0.80

    @property
    def obstacle_top(self) -> float:
        return self.table_height + 2 * self.obstacle_half_size[2]


def _uniform(rng: np.random.Generator, bounds: Range) -> float:
    return float(rng.uniform(bounds[0], bounds[1]))


class ObstacleReach(ContactMonitorMixin, ManipulationEnv):
    """robosuite task; use it through `RobosuiteGymEnv(task="ObstacleReach")`.

    Extra arguments over `ManipulationEnv`: `layout` (ObstacleReachLayout) and `task_reward`
    (TaskReward). Call `set_layout_rng(generator)` before `reset()` to make the sampled layout
    reproducible; robosuite itself draws nothing from the global NumPy RNG for this task
    (initialization_noise is off: the IK start pose is the randomisation).
    """

    def __init__(
        self,
        robots="Panda",
        layout: ObstacleReachLayout | None = None,
        task_reward: TaskReward | None = None,
        table_full_size=(0.8, 0.8, 0.05),
        table_friction=(1.0, 5e-3, 1e-4),
        distractor: bool = False,
        **kwargs,
    ):
        self.layout = layout or ObstacleReachLayout()
        # An evaluation perturbation: a visual-only red box on the table (cameras see it, nothing touches it).
        self.with_distractor = distractor
        self.distractor_pos = np.zeros(3)
        self.obstacle_half_size = np.array(self.layout.obstacle_half_size)
        self.task_reward = task_reward or TaskReward()
        self.table_full_size = table_full_size
        self.table_friction = table_friction
        self.table_offset = np.array((0.0, 0.0, self.layout.table_height))
        self._layout_rng = np.random.default_rng()
        self._ik_data = None
        self._home_qpos = None
        self._home_site_quat = None
        self.target_pos = np.zeros(3)
        self.obstacle_pos = np.zeros(3)
        self.start_pos = np.zeros(3)
        kwargs.setdefault("initialization_noise", None)
        super().__init__(robots=robots, **kwargs)

    def set_layout_rng(self, rng: np.random.Generator) -> None:
        self._layout_rng = rng

    # ---- model -------------------------------------------------------------------------------

    def _load_model(self):
        super()._load_model()
        robot = self.robots[0]
        robot.robot_model.set_base_xpos(robot.robot_model.base_xpos_offset["table"](self.table_full_size[0]))
        arena = TableArena(
            table_full_size=self.table_full_size,
            table_friction=self.table_friction,
            table_offset=self.table_offset,
        )
        arena.set_origin([0, 0, 0])
        self.obstacle = BoxObject(
            name="obstacle",
            size=list(self.layout.obstacle_half_size),
            rgba=[0.35, 0.35, 0.75, 1.0],
            joints=None,
        )
        self.target = BallObject(
            name="target",
            size=[self.layout.target_radius],
            rgba=[0.1, 0.9, 0.1, 0.8],
            obj_type="visual",
            joints=None,
        )
        objects = [self.obstacle, self.target]
        if self.with_distractor:
            self.distractor = BoxObject(
                name="distractor", size=[0.025, 0.025, 0.025], rgba=[0.9, 0.15, 0.1, 1.0], obj_type="visual", joints=None
            )
            objects.append(self.distractor)
        self.model = ManipulationTask(
            mujoco_arena=arena,
            mujoco_robots=[robot.robot_model],
            mujoco_objects=objects,
        )

    def _setup_references(self):
        super()._setup_references()
        model = self.sim.model._model
        self.obstacle_body_id = model.body(self.obstacle.root_body).id
        self.target_body_id = model.body(self.target.root_body).id
        self.obstacle_geom_ids = np.flatnonzero(model.geom_bodyid == self.obstacle_body_id)
        self.distractor_body_id = model.body(self.distractor.root_body).id if self.with_distractor else None
        robot_root = model.body(self.robots[0].robot_model.root_body).id
        self.set_contact_pair(body_subtree_geoms(model, robot_root), model.geom_bodyid == self.obstacle_body_id)

    def _setup_observables(self):
        observables = super()._setup_observables()

        @sensor(modality="object")
        def target_pos(obs_cache):
            return np.array(self.target_pos)

        @sensor(modality="object")
        def obstacle_pos(obs_cache):
            return np.array(self.obstacle_pos)

        for s in (target_pos, obstacle_pos):
            observables[s.__name__] = Observable(name=s.__name__, sensor=s, sampling_rate=self.control_freq)
        return observables

    # ---- reset ------------------------------------------------------------------------------

    def _reset_internal(self):
        if not self.deterministic_reset and self._ik_data is not None:
            self._sample_layout()
            self.robots[0].init_qpos = self._solve_start_qpos(self.start_pos)
        super()._reset_internal()
        if self._ik_data is None:
            # First reset (inside robosuite's constructor): remember the home pose, then sample.
            model = self.sim.model._model
            self._ik_data = mujoco.MjData(model)
            self._home_qpos = np.array(self.robots[0].init_qpos, dtype=float)
            self._ik_data.qpos[:] = self.sim.data._data.qpos
            self._ik_data.qpos[np.asarray(self.robots[0]._ref_joint_pos_indexes)] = self._home_qpos
            mujoco.mj_kinematics(model, self._ik_data)
            self._home_site_quat = np.empty(4)
            mujoco.mju_mat2Quat(self._home_site_quat, self._ik_data.site_xmat[self._grip_site_id()])
            self._sample_layout()
            self.robots[0].init_qpos = self._solve_start_qpos(self.start_pos)
            self.robots[0].reset(deterministic=False)
        self._place_scene()
        self.sim.forward()

    def _place_scene(self) -> None:
        """Put the sampled layout into the model (after the robot's reset, before sim.forward)."""
        model = self.sim.model._model
        self._set_obstacle_size(np.array(self.layout.obstacle_half_size))  # undo an earlier obstacle_scale
        model.body_pos[self.obstacle_body_id] = self.obstacle_pos
        model.body_pos[self.target_body_id] = self.target_pos
        if self.distractor_body_id is not None:
            model.body_pos[self.distractor_body_id] = self.distractor_pos

    def _set_obstacle_size(self, half_size: np.ndarray) -> None:
        model = self.sim.model._model
        self.obstacle_half_size = np.asarray(half_size, dtype=float)
        for geom in self.obstacle_geom_ids:
            model.geom_size[geom] = self.obstacle_half_size
            model.geom_rbound[geom] = np.linalg.norm(self.obstacle_half_size)
            model.geom_aabb[geom, 3:] = self.obstacle_half_size

    def change_obstacle(self, shift_y: float = 0.0, scale: float = 1.0) -> None:
        """Contact change for evaluation: move the obstacle `shift_y` m along +y and scale its size by
        `scale`, standing on the table. Lasts until the next reset."""
        self._set_obstacle_size(np.array(self.layout.obstacle_half_size) * scale)
        self.obstacle_pos = self.obstacle_pos + np.array([0.0, shift_y, 0.0])
        self.obstacle_pos[2] = self.layout.table_height + self.obstacle_half_size[2]
        self.sim.model._model.body_pos[self.obstacle_body_id] = self.obstacle_pos
        self.sim.forward()

    def _sample_layout(self) -> None:
        lay, rng = self.layout, self._layout_rng
        self.start_pos = np.array([_uniform(rng, lay.start_x), _uniform(rng, lay.start_y), _uniform(rng, lay.start_z)])
        self.target_pos = np.array(
            [_uniform(rng, lay.target_x), _uniform(rng, lay.target_y), _uniform(rng, lay.target_z)]
        )
        self.obstacle_pos = np.array(
            [lay.obstacle_x, _uniform(rng, lay.obstacle_y), lay.table_height + lay.obstacle_half_size[2]]
        )
        if self.with_distractor:  # drawn after the layout, so a seed's layout is the same with or without it
            self.distractor_pos = np.array(
                [_uniform(rng, (0.16, 0.26)), _uniform(rng, (-0.15, 0.15)), lay.table_height + 0.025]
            )

    def _grip_site_id(self) -> int:
        return self.robots[0].eef_site_id["right"]

    def _solve_start_qpos(self, site_pos: np.ndarray, iterations: int = 200) -> np.ndarray:
        """Damped least-squares IK for the grip site at `site_pos` with the home orientation."""
        model, data = self.sim.model._model, self._ik_data
        robot = self.robots[0]
        qpos_idx = np.asarray(robot._ref_joint_pos_indexes)
        dof_idx = np.asarray(robot._ref_joint_vel_indexes)
        low, high = model.jnt_range[np.asarray(robot._ref_joint_indexes)].T
        site = self._grip_site_id()
        data.qpos[:] = self.sim.data._data.qpos
        data.qpos[qpos_idx] = self._home_qpos
        jacp, jacr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
        quat, neg, dquat, rot_err = np.empty(4), np.empty(4), np.empty(4), np.empty(3)
        for _ in range(iterations):
            mujoco.mj_kinematics(model, data)
            mujoco.mj_comPos(model, data)
            pos_err = site_pos - data.site_xpos[site]
            mujoco.mju_mat2Quat(quat, data.site_xmat[site])
            mujoco.mju_negQuat(neg, quat)
            mujoco.mju_mulQuat(dquat, self._home_site_quat, neg)
            mujoco.mju_quat2Vel(rot_err, dquat, 1.0)
            if np.linalg.norm(pos_err) < 1e-4 and np.linalg.norm(rot_err) < 1e-3:
                break
            mujoco.mj_jacSite(model, data, jacp, jacr, site)
            jac = np.vstack([jacp[:, dof_idx], jacr[:, dof_idx]])
            err = np.concatenate([pos_err, rot_err])
            step = jac.T @ np.linalg.solve(jac @ jac.T + 1e-4 * np.eye(6), err)
            data.qpos[qpos_idx] = np.clip(data.qpos[qpos_idx] + step, low, high)
        return np.array(data.qpos[qpos_idx])

    # ---- task -------------------------------------------------------------------------------

    def gripper_pos(self) -> np.ndarray:
        return np.array(self.sim.data.site_xpos[self._grip_site_id()])

    def _check_success(self) -> bool:
        return bool(np.linalg.norm(self.gripper_pos() - self.target_pos) < self.layout.success_radius)

    def reward(self, action=None) -> float:
        return self.task_reward(self._check_success(), self.contact_this_step)

    def scene_info(self) -> "OrderedDict[str, np.ndarray]":
        """Privileged geometry for scripted experts (not part of the policy's observation)."""
        return OrderedDict(
            start_pos=self.start_pos.copy(),
            target_pos=self.target_pos.copy(),
            obstacle_pos=self.obstacle_pos.copy(),
            obstacle_half_size=np.array(self.obstacle_half_size),
            obstacle_top=np.array(self.layout.table_height + 2 * self.obstacle_half_size[2]),
        )
