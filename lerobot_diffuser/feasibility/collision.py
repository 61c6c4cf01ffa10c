"""Collision filter: does a candidate's planned motion bring robot geoms into contact with the scene?

The check runs MuJoCo's own narrow phase (`mj_geomDistance`, any geom type) on a *private copy*
of a scene's state: the live simulation is never touched. The planned motion is the planned
end-effector path (state dims `position_dims`); the robot geoms that follow it (by default the
gripper's) are translated along it with their current orientation, which is exact for
position-only control (robosuite's OSC_POSITION keeps the hand's orientation) and an
approximation otherwise. Arm links behind the wrist are not moved, so they are not checked.
Between consecutive planned positions the path is sampled every `max_segment` metres, so a thin
obstacle cannot be skipped over.

Scenes come from a live MuJoCo simulation (`MujocoScene.from_sim`, e.g. our robosuite envs:
`MujocoScene.from_robosuite_env`) or, for a real robot, from an MJCF of the robot and its static
scene (`MujocoScene.from_mjcf`).
"""

import mujoco
import numpy as np

from lerobot_diffuser.feasibility.filters import (
    CandidateBatch,
    FeasibilityFilter,
    FilterResult,
    register_filter,
)
from lerobot_diffuser.mujoco_utils import body_subtree_geoms


def subtree_geoms(model: mujoco.MjModel, root_body: int) -> np.ndarray:
    """Ids of the geoms on `root_body` and its descendants."""
    return np.flatnonzero(body_subtree_geoms(model, root_body))


class MujocoScene:
    """A snapshot for collision queries: model, a private data copy, moving and obstacle geoms.

    moving_geoms: geom ids that follow the planned end-effector position (e.g. the gripper).
    obstacle_geoms: geom ids they must not touch.
    eef_position: current world position of the point whose planned path the state describes.
    """

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, moving_geoms, obstacle_geoms, eef_position):
        self.model = model
        self.data = data
        # Only geoms that take part in collisions (robosuite bodies also carry visual-only meshes).
        collides = (model.geom_contype != 0) | (model.geom_conaffinity != 0)
        self.moving_geoms = np.asarray([g for g in moving_geoms if collides[g]], dtype=int)
        self.obstacle_geoms = np.asarray([g for g in obstacle_geoms if collides[g]], dtype=int)
        if len(self.moving_geoms) == 0 or len(self.obstacle_geoms) == 0:
            raise ValueError(
                "A collision scene needs at least one collidable moving (robot) geom and one collidable obstacle "
                f"geom; got {len(self.moving_geoms)} and {len(self.obstacle_geoms)} (geoms with contype = conaffinity = 0 "
                "are visual only)."
            )
        self.eef_position = np.asarray(eef_position, dtype=np.float64).copy()
        self._base_xpos = data.geom_xpos[self.moving_geoms].copy()
        self._moving_offsets = self._base_xpos - self.eef_position
        self._moving_radius = model.geom_rbound[self.moving_geoms]
        self._obstacle_xpos = data.geom_xpos[self.obstacle_geoms].copy()
        self._obstacle_radius = model.geom_rbound[self.obstacle_geoms]
        self._obstacle_xmat = data.geom_xmat[self.obstacle_geoms].reshape(-1, 3, 3).copy()
        self._obstacle_half = model.geom_size[self.obstacle_geoms].copy()
        self._obstacle_is_box = model.geom_type[self.obstacle_geoms] == mujoco.mjtGeom.mjGEOM_BOX
        self._pair_shape = (len(self.moving_geoms), len(self.obstacle_geoms))
        self._fromto = np.zeros(6)

    @classmethod
    def from_sim(cls, model, live_data, moving_geoms, obstacle_geoms, eef_site: str) -> "MujocoScene":
        """Copy the live data (qpos, qvel, mocap, ...) into a private MjData; never writes to `live_data`."""
        data = mujoco.MjData(model)
        mujoco.mj_copyData(data, model, live_data)
        mujoco.mj_kinematics(model, data)
        return cls(model, data, moving_geoms, obstacle_geoms, data.site(eef_site).xpos)

    @classmethod
    def from_mjcf(cls, path: str, moving_body: str, obstacle_bodies: list[str], eef_site: str, qpos=None) -> "MujocoScene":
        """A robot + static scene MJCF (for a real robot): moving geoms = `moving_body`'s subtree."""
        model = mujoco.MjModel.from_xml_path(str(path))
        data = mujoco.MjData(model)
        if qpos is not None:
            data.qpos[:] = qpos
        mujoco.mj_kinematics(model, data)
        obstacles = np.concatenate([subtree_geoms(model, model.body(name).id) for name in obstacle_bodies])
        return cls(model, data, subtree_geoms(model, model.body(moving_body).id), obstacles, data.site(eef_site).xpos)

    @classmethod
    def from_robosuite_env(cls, env, obstacle_bodies: list[str] | None = None) -> "MujocoScene":
        """Our robosuite gym env (or its robosuite env): gripper geoms vs the named obstacle bodies.

        Default obstacles: ObstacleReach's obstacle. The gripper is the robot's gripper model.
        """
        robosuite_env = getattr(env, "robosuite_env", env)
        model, live_data = robosuite_env.sim.model._model, robosuite_env.sim.data._data
        robot = robosuite_env.robots[0]
        gripper = robot.gripper[robot.arms[0]] if isinstance(robot.gripper, dict) else robot.gripper
        moving = subtree_geoms(model, model.body(gripper.root_body).id)
        if obstacle_bodies is None:
            obstacle_bodies = [robosuite_env.obstacle.root_body]
        obstacles = np.concatenate([subtree_geoms(model, model.body(name).id) for name in obstacle_bodies])
        eef_site = gripper.important_sites["grip_site"]
        return cls.from_sim(model, live_data, moving, obstacles, eef_site)

    def _lower_bounds(self, moved: np.ndarray) -> np.ndarray:
        """Cheap lower bounds (M, G, O) on the distance of each moved geom to each obstacle geom.

        The moved geom is its bounding sphere; a box obstacle is its exact box (the common case:
        tables, walls, blocks), any other obstacle its bounding sphere. Only pairs whose bound is
        under the margin go to MuJoCo's exact narrow phase.
        """
        offset = moved[:, :, None] - self._obstacle_xpos[None, None]  # (M, G, O, 3)
        sphere_gap = np.linalg.norm(offset, axis=-1) - self._obstacle_radius[None, None]
        local = np.abs(np.einsum("mgoi,oij->mgoj", offset, self._obstacle_xmat))  # box frame
        box_gap = np.linalg.norm(np.maximum(local - self._obstacle_half[None, None], 0.0), axis=-1)
        gap = np.where(self._obstacle_is_box[None, None], box_gap, sphere_gap)
        return gap - self._moving_radius[None, :, None]

    def first_contact(self, paths: np.ndarray, margin: float) -> tuple[np.ndarray, np.ndarray]:
        """For each path (C, P, 3) of planned end-effector positions: the smallest robot-obstacle
        distance found, and the index of the first position within `margin` (-1 if none).

        A path stops being checked at its first contact: one is enough to reject it.
        """
        num_paths, num_points = paths.shape[:2]
        moved = paths.reshape(-1, 1, 3) + self._moving_offsets[None]  # (C * P, G, 3)
        bounds = self._lower_bounds(moved).reshape(num_paths, num_points, *self._pair_shape)
        closest = bounds.min(axis=(2, 3))  # a lower bound; replaced by exact distances below
        first_hit = np.full(num_paths, -1)
        candidates_near = bounds < margin
        xpos = self.data.geom_xpos
        saved = xpos[self.moving_geoms].copy()
        moved = moved.reshape(num_paths, num_points, -1, 3)
        try:
            for c in np.nonzero(candidates_near.any(axis=(1, 2, 3)))[0]:
                for p in np.nonzero(candidates_near[c].any(axis=(1, 2)))[0]:
                    xpos[self.moving_geoms] = moved[c, p]
                    # distmax above the margin: MuJoCo returns distmax for anything farther.
                    exact = min(
                        mujoco.mj_geomDistance(
                            self.model, self.data, int(self.moving_geoms[g]), int(self.obstacle_geoms[o]), margin + 0.01, self._fromto
                        )
                        for g, o in zip(*np.nonzero(candidates_near[c, p]), strict=True)
                    )
                    closest[c, p] = exact
                    if exact <= margin:
                        first_hit[c] = p
                        break
        finally:
            xpos[self.moving_geoms] = saved
        near_bound = np.where(candidates_near.any(axis=(2, 3)), margin, closest)  # unverified near pairs are >= margin
        path_closest = np.where(first_hit >= 0, closest[np.arange(num_paths), first_hit], near_bound.min(axis=1))
        return path_closest, first_hit


@register_filter
class Collision(FeasibilityFilter):
    """Rejects candidates whose planned end-effector path brings robot geoms within `margin` of an obstacle."""

    name = "collision"

    @classmethod
    def from_config(cls, config, action_min, action_max, scene=None):
        return cls(scene, config.collision_position_dims, config.collision_margin) if config.collision else None

    def __init__(self, scene: MujocoScene | None = None, position_dims=(0, 1, 2), margin: float = 0.0, max_segment: float = 0.01):
        self.scene = scene
        self.position_dims = list(position_dims)
        self.margin = margin
        self.max_segment = max_segment

    def check(self, candidates: CandidateBatch) -> FilterResult:
        shape = candidates.shape
        if self.scene is None:  # nothing to check against: reject nothing, and say so in every verdict
            unchecked = "unchecked: no collision scene (set_collision_scene or --policy.feasibility.collision_mjcf)"
            return FilterResult(np.ones(shape, bool), np.zeros(shape), np.full(shape, unchecked, dtype=object))
        path = candidates.states[..., self.position_dims].astype(np.float64)  # (B, N, H, 3)
        step = np.linalg.norm(np.diff(path, axis=2), axis=-1).max()
        per_segment = max(1, int(np.ceil(step / self.max_segment)))
        fractions = np.arange(per_segment) / per_segment
        dense = path[:, :, :-1, None] + fractions[:, None] * np.diff(path, axis=2)[:, :, :, None]
        dense = np.concatenate([dense.reshape(*shape, -1, 3), path[:, :, -1:]], axis=2)  # (B, N, P, 3)
        closest, first_hit = self.scene.first_contact(dense.reshape(-1, *dense.shape[2:]), self.margin)
        closest, first_hit = closest.reshape(shape), first_hit.reshape(shape)
        feasible = first_hit < 0
        reasons = np.full(shape, "", dtype=object)
        for b, n in zip(*np.nonzero(~feasible), strict=True):
            reasons[b, n] = (
                f"robot geoms within {closest[b, n]:.4f} m of an obstacle (margin {self.margin} m) "
                f"at planned step {first_hit[b, n] / per_segment:.1f}"
            )
        return FilterResult(feasible, np.where(feasible, 0.0, self.margin - closest), reasons)
