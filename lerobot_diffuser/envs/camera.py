"""Upright, cheap camera frames from a robosuite sim.

Measured on the project's 2-core CPU machines (Mesa llvmpipe through EGL, 84x84 `agentview`):
robosuite's defaults cost ~25-50 ms a frame. Most of it is vertex work on the Panda's visual
meshes (~168k triangles; its collision meshes have ~15k); the rest is the floor's planar
reflection (a second scene pass), shadow maps and 4x multisampling. `render_quality="fast"` (the
default) draws the robot with its collision meshes recoloured grey (it then shows exactly the
geometry that collides), and turns off reflections, shadows, the skybox and multisampling: ~3-4
ms a frame, and at 84x84 the picture is hard to tell apart from the full one.
`render_quality="full"` keeps robosuite's look. Geom groups are only a rendering attribute in
MuJoCo (collision uses contype/conaffinity), so moving the robot's geoms between groups changes
nothing in the physics.

`mujoco.Renderer` returns images upright (it undoes OpenGL's bottom-up row order); robosuite's own
camera observations are upside down, which is why they are not used here.
"""

from __future__ import annotations

import atexit
import weakref

import mujoco
import numpy as np

from lerobot_diffuser.envs.spec import RENDER_QUALITIES
from lerobot_diffuser.mujoco_utils import body_subtree_geoms

_VISUAL_GROUP, _ROBOT_COLLISION_GROUP, _HIDDEN_GROUP = 1, 2, 3
_ARM_RGBA = (0.92, 0.92, 0.94, 1.0)
_GRIPPER_RGBA = (0.25, 0.25, 0.28, 1.0)


def use_robot_collision_meshes(model: mujoco.MjModel, robot_root_body: int, gripper_root_body: int) -> None:
    """Hide the robot's visual meshes and show its collision geoms (grey) in their place."""
    robot = body_subtree_geoms(model, robot_root_body)
    gripper = body_subtree_geoms(model, gripper_root_body)
    for geom in np.flatnonzero(robot):
        if model.geom_group[geom] == _VISUAL_GROUP and model.geom_type[geom] == mujoco.mjtGeom.mjGEOM_MESH:
            model.geom_group[geom] = _HIDDEN_GROUP
        elif model.geom_group[geom] == 0:
            model.geom_group[geom] = _ROBOT_COLLISION_GROUP
            model.geom_rgba[geom] = _GRIPPER_RGBA if gripper[geom] else _ARM_RGBA


_LIVE_RENDERERS: "weakref.WeakSet[CameraRenderer]" = weakref.WeakSet()
_EXIT_HOOK_REGISTERED = False


def _close_live_renderers() -> None:
    for renderer in list(_LIVE_RENDERERS):
        renderer.close()


class CameraRenderer:
    """Renders named cameras of one MuJoCo model/data pair at a fixed size, upright, uint8 HWC."""

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, height: int, width: int, quality: str):
        if quality not in RENDER_QUALITIES:
            raise ValueError(f"render_quality={quality!r} is not supported; expected one of {RENDER_QUALITIES}.")
        self._fast = quality == "fast"
        if self._fast:
            # Must be set before the GL context exists: they size its buffers. A zero-size shadow
            # map also frees the 4096^2 depth texture robosuite asks for.
            model.vis.quality.shadowsize = 0
            model.vis.quality.offsamples = 0
        model.vis.global_.offwidth = max(model.vis.global_.offwidth, width)
        model.vis.global_.offheight = max(model.vis.global_.offheight, height)
        self._data = data
        self._renderer = mujoco.Renderer(model, height=height, width=width)
        self._option = mujoco.MjvOption()
        self._option.geomgroup[:] = 0
        self._option.geomgroup[_VISUAL_GROUP] = 1
        self._option.geomgroup[_ROBOT_COLLISION_GROUP] = 1
        _LIVE_RENDERERS.add(self)
        global _EXIT_HOOK_REGISTERED
        if not _EXIT_HOOK_REGISTERED:
            # mujoco registers eglTerminate at exit when it creates its first EGL context; our hook,
            # registered after it, runs before it (atexit is LIFO) and frees contexts that were never
            # closed, instead of leaving them to __del__ during interpreter teardown (noisy errors).
            atexit.register(_close_live_renderers)
            _EXIT_HOOK_REGISTERED = True

    def render(self, camera: str) -> np.ndarray:
        self._renderer.update_scene(self._data, camera=camera, scene_option=self._option)
        if self._fast:
            flags = self._renderer.scene.flags
            flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
            flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
            flags[mujoco.mjtRndFlag.mjRND_SKYBOX] = 0
        return self._renderer.render()

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
