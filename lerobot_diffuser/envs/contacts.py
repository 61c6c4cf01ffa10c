"""Per-step contact monitoring for robosuite tasks, and the Lift task with it.

robosuite integrates `control_timestep / model_timestep` (25 at 20 Hz) physics sub-steps per
`env.step()`. A gripper that grazes an obstacle can touch it for a few sub-steps only, so looking
at `sim.data.contact` once after the step misses it. `ContactMonitorMixin` hooks `_pre_action`,
which robosuite calls on every sub-step after the collision pass, and ORs the result into
`contact_this_step`.
"""

from __future__ import annotations

import numpy as np
from robosuite.environments.manipulation.lift import Lift

from lerobot_diffuser.mujoco_utils import body_subtree_geoms  # noqa: F401  (re-exported for envs)


class ContactMonitorMixin:
    """Flags contact between two geom sets on any physics sub-step of the current control step.

    A robosuite env using it calls `set_contact_pair(mask_a, mask_b)` (boolean masks over the
    model's geoms) once the sim exists; `contact_this_step` is then True when any geom of set A
    touched any geom of set B during the last `step()`.
    """

    contact_this_step: bool = False
    _contact_mask_a: np.ndarray | None = None
    _contact_mask_b: np.ndarray | None = None

    def set_contact_pair(self, mask_a: np.ndarray, mask_b: np.ndarray) -> None:
        self._contact_mask_a = mask_a
        self._contact_mask_b = mask_b

    def in_contact_now(self) -> bool:
        data = self.sim.data._data
        ncon = data.ncon
        if ncon == 0 or self._contact_mask_a is None:
            return False
        geom1 = data.contact.geom1[:ncon]
        geom2 = data.contact.geom2[:ncon]
        a, b = self._contact_mask_a, self._contact_mask_b
        return bool(np.any((a[geom1] & b[geom2]) | (b[geom1] & a[geom2])))

    def step(self, action):
        self.contact_this_step = False
        return super().step(action)

    def _pre_action(self, action, policy_step=False):
        super()._pre_action(action, policy_step)
        if self.in_contact_now():
            self.contact_this_step = True

    def _reset_internal(self):
        super()._reset_internal()
        self.contact_this_step = False


class LiftWithContacts(ContactMonitorMixin, Lift):
    """robosuite's Lift, unchanged, plus a per-step robot-table contact flag.

    "Collision" in Lift means any robot geom (arm, hand or fingers) touching the table: a grasp
    that drags the fingers over the table top, or an arm that sweeps it, sets it.
    """

    def _setup_references(self):
        super()._setup_references()
        model = self.sim.model._model
        robot_root = model.body(self.robots[0].robot_model.root_body).id
        table_body = model.body("table").id
        self.set_contact_pair(body_subtree_geoms(model, robot_root), model.geom_bodyid == table_body)
