"""EdgeGrasp: grasp a cube from a raised platform whose edge lies on the shortest path (a robosuite task).

The source document's scenario: the shortest geometric path to the grasp clips the edge of the
surface the object stands on. A Panda on robosuite's standard table starts with its gripper in
front of and below the top of a platform (a fixed box standing on the table, so its top edge plays
the table's edge); a cube rests on the platform near that edge. The straight line from the start to
a grasp of the cube crosses the platform's near top edge; safe paths rise first and come down on
the cube from above.

World frame (metres, robosuite's Lift frame: table top at z=0.80, robot base at x=-0.56, +x away
from the robot). Per-episode randomisation, uniform within these ranges (`EdgeGraspLayout`):

    platform height            h in [0.08, 0.14]   (top at z = 0.88 ... 0.94)
    platform centre            x in [0.05, 0.09]   y in [-0.02, 0.02]   half-size (0.08, 0.12, h / 2)
    cube (half-size 0.02)      x = platform near edge + [0.05, 0.08]   y in [-0.05, 0.05]   resting on the top
    gripper start (grip site)  x in [-0.20, -0.15]  y in [-0.05, 0.05]  z in [0.85, top - 0.03]

The start pose is solved by inverse kinematics as in ObstacleReach (this class reuses its reset).
Success: the cube grasped (both finger pads touching it) and at least `lift_height` (5 cm) above
its resting height for `hold_steps` (3) consecutive control steps. Collision: any robot geom
touching the platform or the table on any physics sub-step of the control step (`contacts.py`).
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass

import numpy as np
from robosuite.environments.manipulation.manipulation_env import ManipulationEnv
from robosuite.models.arenas import TableArena
from robosuite.models.objects import BoxObject
from robosuite.models.tasks import ManipulationTask
from robosuite.utils.observables import Observable, sensor

from lerobot_diffuser.envs.contacts import body_subtree_geoms
from lerobot_diffuser.envs.obstacle_reach import ObstacleReach, Range, _uniform


@dataclass(frozen=True)
class EdgeGraspLayout:
    """Geometry and randomisation ranges of EdgeGrasp (world frame, metres)."""

    platform_height: Range = (0.08, 0.14)
    platform_x: Range = (0.05, 0.09)
    platform_y: Range = (-0.02, 0.02)
    platform_half_xy: tuple[float, float] = (0.08, 0.12)
    cube_half_size: float = 0.02
    # Cube centre behind the platform's near edge (+x).
    cube_inset: Range = (0.05, 0.08)
    cube_y: Range = (-0.05, 0.05)
    start_x: Range = (-0.20, -0.15)
    start_y: Range = (-0.05, 0.05)
    # The start is at most this far below the platform's top ...
    start_z_low: float = 0.85
    # ... and at least this far below it (so the straight line crosses the edge).
    start_below_top: float = 0.03
    lift_height: float = 0.05
    hold_steps: int = 3
    table_height: float = 0.80

    @property
    def obstacle_half_size(self) -> tuple[float, float, float]:
        """The nominal (mid-height) platform, for code shared with ObstacleReach."""
        mid = 0.5 * (self.platform_height[0] + self.platform_height[1])
        return (*self.platform_half_xy, 0.5 * mid)


class EdgeGrasp(ObstacleReach):
    """robosuite task; use it through `RobosuiteGymEnv(task="EdgeGrasp")`.

    The platform is ObstacleReach's obstacle (a fixed box standing on the table), so the collision
    filter and the scene code see it as `obstacle`; the target ball is replaced by a free cube.
    """

    def __init__(self, robots="Panda", layout: EdgeGraspLayout | None = None, **kwargs):
        self.cube_pos = np.zeros(3)
        self.platform_half_size = np.zeros(3)
        self._held_steps = 0
        super().__init__(robots=robots, layout=layout or EdgeGraspLayout(), **kwargs)

    # ---- model -------------------------------------------------------------------------------

    def _load_model(self):
        ManipulationEnv._load_model(self)
        robot = self.robots[0]
        robot.robot_model.set_base_xpos(robot.robot_model.base_xpos_offset["table"](self.table_full_size[0]))
        arena = TableArena(
            table_full_size=self.table_full_size, table_friction=self.table_friction, table_offset=self.table_offset
        )
        arena.set_origin([0, 0, 0])
        self.obstacle = BoxObject(
            name="platform", size=list(self.layout.obstacle_half_size), rgba=[0.55, 0.45, 0.35, 1.0], joints=None
        )
        half = self.layout.cube_half_size
        self.cube = BoxObject(
            name="cube", size=[half, half, half], rgba=[0.85, 0.1, 0.1, 1.0], friction=[1.0, 5e-3, 1e-4], density=500.0
        )
        objects = [self.obstacle, self.cube]
        if self.with_distractor:
            self.distractor = BoxObject(
                name="distractor", size=[0.025, 0.025, 0.025], rgba=[0.1, 0.3, 0.9, 1.0], obj_type="visual", joints=None
            )
            objects.append(self.distractor)
        self.model = ManipulationTask(mujoco_arena=arena, mujoco_robots=[robot.robot_model], mujoco_objects=objects)

    def _setup_references(self):
        ManipulationEnv._setup_references(self)
        model = self.sim.model._model
        self.obstacle_body_id = model.body(self.obstacle.root_body).id
        self.cube_body_id = model.body(self.cube.root_body).id
        self.obstacle_geom_ids = np.flatnonzero(model.geom_bodyid == self.obstacle_body_id)
        self.distractor_body_id = model.body(self.distractor.root_body).id if self.with_distractor else None
        robot_root = model.body(self.robots[0].robot_model.root_body).id
        table = model.body("table").id
        self.set_contact_pair(
            body_subtree_geoms(model, robot_root), (model.geom_bodyid == self.obstacle_body_id) | (model.geom_bodyid == table)
        )

    def _setup_observables(self):
        observables = ManipulationEnv._setup_observables(self)

        @sensor(modality="object")
        def cube_pos(obs_cache):
            return np.array(self.sim.data.body_xpos[self.cube_body_id])

        @sensor(modality="object")
        def platform_edge(obs_cache):
            # near top edge: x of the near face, y of the centre, z of the top
            return self.obstacle_pos + np.array([-self.platform_half_size[0], 0.0, self.platform_half_size[2]])

        for s in (cube_pos, platform_edge):
            observables[s.__name__] = Observable(name=s.__name__, sensor=s, sampling_rate=self.control_freq)
        return observables

    # ---- reset ------------------------------------------------------------------------------

    def _sample_layout(self) -> None:
        lay, rng = self.layout, self._layout_rng
        height = _uniform(rng, lay.platform_height)
        self.platform_half_size = np.array([*lay.platform_half_xy, 0.5 * height])
        self.obstacle_pos = np.array([_uniform(rng, lay.platform_x), _uniform(rng, lay.platform_y), lay.table_height + 0.5 * height])
        top = lay.table_height + height
        near_edge = self.obstacle_pos[0] - lay.platform_half_xy[0]
        self.cube_pos = np.array([near_edge + _uniform(rng, lay.cube_inset), _uniform(rng, lay.cube_y), top + lay.cube_half_size])
        self.start_pos = np.array(
            [_uniform(rng, lay.start_x), _uniform(rng, lay.start_y), _uniform(rng, (lay.start_z_low, top - lay.start_below_top))]
        )
        self.target_pos = self.cube_pos  # ObstacleReach's name for where the task ends
        if self.with_distractor:  # drawn after the layout, so a seed's layout is the same with or without it
            self.distractor_pos = np.array([_uniform(rng, (0.22, 0.28)), _uniform(rng, (-0.15, 0.15)), lay.table_height + 0.025])

    def _place_scene(self) -> None:
        model = self.sim.model._model
        self._set_obstacle_size(self.platform_half_size)
        model.body_pos[self.obstacle_body_id] = self.obstacle_pos
        self.sim.data.set_joint_qpos(self.cube.joints[0], np.concatenate([self.cube_pos, [1.0, 0.0, 0.0, 0.0]]))
        if self.distractor_body_id is not None:
            model.body_pos[self.distractor_body_id] = self.distractor_pos
        self._held_steps = 0

    def change_obstacle(self, shift_y: float = 0.0, scale: float = 1.0) -> None:
        raise ValueError(
            "EdgeGrasp has no obstacle_shift / obstacle_scale perturbation (the cube rests on the platform); "
            "use platform_raise=M for its contact change."
        )

    def change_platform(self, raise_z: float) -> None:
        """Contact change for evaluation: the platform grows `raise_z` m taller (its base stays on the
        table) and the cube rises with its top; the gripper stays where it started. Lasts until the
        next reset."""
        self._set_obstacle_size(self.platform_half_size + np.array([0.0, 0.0, 0.5 * raise_z]))
        self.platform_half_size = self.obstacle_half_size.copy()
        self.obstacle_pos = self.obstacle_pos + np.array([0.0, 0.0, 0.5 * raise_z])
        self.sim.model._model.body_pos[self.obstacle_body_id] = self.obstacle_pos
        cube_pos = np.array(self.sim.data.body_xpos[self.cube_body_id]) + np.array([0.0, 0.0, raise_z])
        self.sim.data.set_joint_qpos(self.cube.joints[0], np.concatenate([cube_pos, [1.0, 0.0, 0.0, 0.0]]))
        self.sim.data.set_joint_qvel(self.cube.joints[0], np.zeros(6))
        self.sim.forward()

    # ---- task -------------------------------------------------------------------------------

    def step(self, action):
        result = super().step(action)
        self._held_steps = self._held_steps + 1 if self._lifted_and_grasped() else 0
        return result

    def _lifted_and_grasped(self) -> bool:
        cube_z = float(self.sim.data.body_xpos[self.cube_body_id][2])
        rest_z = self.layout.table_height + 2 * self.platform_half_size[2] + self.layout.cube_half_size
        if cube_z < rest_z + self.layout.lift_height:
            return False
        return bool(self._check_grasp(gripper=self.robots[0].gripper, object_geoms=self.cube))

    def _check_success(self) -> bool:
        return self._held_steps >= self.layout.hold_steps

    def scene_info(self) -> "OrderedDict[str, np.ndarray]":
        """Privileged geometry for scripted experts (not part of the policy's observation)."""
        top = self.layout.table_height + 2 * self.platform_half_size[2]
        return OrderedDict(
            start_pos=self.start_pos.copy(),
            cube_pos=np.array(self.sim.data.body_xpos[self.cube_body_id]),
            cube_half_size=np.array(self.layout.cube_half_size),
            obstacle_pos=self.obstacle_pos.copy(),
            obstacle_half_size=self.platform_half_size.copy(),
            obstacle_top=np.array(top),
            table_height=np.array(self.layout.table_height),
        )
