"""Named perturbations: each one transform, applied identically to every policy of a run.

    none                 the task as collected
    obs_noise=S          Gaussian noise (std S, in the observation's units: metres for robosuite) on
                         the robot state and the environment state every policy sees, every step
    action_delay=K       the env executes the action chosen K steps earlier; during the first K steps
                         it repeats the first action (a command that arrives K steps late)
    n_action_steps=K     LeRobot policies execute K actions per plan (MPC: K per plan)
    horizon=H            LeRobot policies plan H steps (policies without a horizon: n/a)
    denoising_steps=N    diffusion policies denoise in N steps (others: n/a)
    obstacle_shift=M     ObstacleReach's obstacle moves M metres along +y after the reset (contact change)
    obstacle_scale=F     ObstacleReach's obstacle grows by factor F, standing on the table (contact change)
    platform_raise=M     EdgeGrasp's platform grows M metres taller after the reset, the cube riding on
                         its top (contact change: the edge the paths must clear is higher)
    distractor           a red box appears on the table, visible to cameras only (policies without a
                         camera: n/a)

A perturbation that cannot apply to a policy is reported as n/a with the reason, never skipped
silently: `check_applicable` says why.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass

import numpy as np

from lerobot_diffuser.errors import EvaluationError

# name -> (value type, meaning of the value); None = takes no value
KINDS = {
    "none": None,
    "obs_noise": float,
    "action_delay": int,
    "n_action_steps": int,
    "horizon": int,
    "denoising_steps": int,
    "obstacle_shift": float,
    "obstacle_scale": float,
    "platform_raise": float,
    "distractor": None,
}
POLICY_CONFIG_FIELDS = {"n_action_steps": "n_action_steps", "horizon": "horizon", "denoising_steps": "num_inference_steps"}
SCENE_PERTURBATIONS = ("obstacle_shift", "obstacle_scale", "platform_raise", "distractor")


@dataclass(frozen=True)
class Perturbation:
    kind: str
    value: float | int | None = None

    @property
    def name(self) -> str:
        return self.kind if self.value is None else f"{self.kind}={self.value}"

    @property
    def observation_only(self) -> bool:
        """Changes only what the policy perceives (for the `perception` failure rule)."""
        return self.kind in ("obs_noise", "distractor")

    def rng(self, seed: int) -> np.random.Generator:
        """The perturbation's own random stream for one episode: the same for every policy."""
        return np.random.default_rng(np.random.SeedSequence([seed, zlib.crc32(self.name.encode())]))

    def policy_overrides(self) -> dict[str, int]:
        """Config fields to set on a LeRobot policy before it is built."""
        if self.kind in POLICY_CONFIG_FIELDS:
            return {POLICY_CONFIG_FIELDS[self.kind]: int(self.value)}
        return {}

    def env_kwargs(self) -> dict:
        return {"distractor": True} if self.kind == "distractor" else {}

    def perturb_observation(self, observation: dict, rng: np.random.Generator) -> dict:
        if self.kind != "obs_noise":
            return observation
        noisy = dict(observation)
        for key in ("agent_pos", "environment_state"):
            if key in observation:
                value = np.asarray(observation[key])
                noisy[key] = (value + rng.normal(0.0, float(self.value), size=value.shape)).astype(value.dtype)
        return noisy


def parse_perturbation(spec: str) -> Perturbation:
    text = str(spec).strip()
    kind, _, raw = text.partition("=")
    kind = kind.strip()
    if kind not in KINDS:
        raise EvaluationError(
            f"--perturbations: unknown perturbation {text!r}; expected one of "
            f"{', '.join(k if KINDS[k] is None else k + '=V' for k in KINDS)}."
        )
    value_type = KINDS[kind]
    if value_type is None:
        if raw:
            raise EvaluationError(f"--perturbations: {kind} takes no value; write just {kind!r}.")
        return Perturbation(kind)
    try:
        value = value_type(raw)
    except ValueError:
        raise EvaluationError(
            f"--perturbations: {text!r} needs a {value_type.__name__} value, e.g. {kind}="
            f"{'2' if value_type is int else '0.02'}."
        ) from None
    bad = (
        (kind in ("obs_noise",) and value < 0)
        or (kind in ("action_delay",) and value < 0)
        or (kind == "platform_raise" and not 0 <= value <= 0.1)
        or (kind in ("n_action_steps", "horizon", "denoising_steps") and value < 1)
        or (kind == "obstacle_scale" and value <= 0)
    )
    if bad:
        raise EvaluationError(f"--perturbations: {text!r} is out of range (noise, delay >= 0; steps >= 1; scale > 0; "
                              "platform_raise in [0, 0.1] m).")
    return Perturbation(kind, value)


def check_applicable(perturbation: Perturbation, agent_kind: str, env_task: str | None, has_camera: bool,
                     policy_fields: set[str]) -> str | None:
    """None if `perturbation` applies to this policy and env; otherwise the reason it is n/a."""
    kind = perturbation.kind
    if kind in SCENE_PERTURBATIONS:
        from lerobot_diffuser.envs.tasks import TASKS

        supported = TASKS[env_task].scene_perturbations if env_task in TASKS else ()
        if kind not in supported:
            able = ", ".join(name for name, task in sorted(TASKS.items()) if kind in task.scene_perturbations)
            return f"{kind} changes the scene of {able}; the env is {env_task or 'not a robosuite task'}"
    if kind == "distractor" and not has_camera:
        return "the distractor is visible to cameras only and this policy observes no camera"
    if kind in POLICY_CONFIG_FIELDS:
        if agent_kind == "expert":
            return f"{kind} is a planner setting; the scripted expert has none"
        if agent_kind == "mpc":
            return None if kind == "n_action_steps" else f"{kind} is a diffusion-policy setting; mpc has no such knob"
        field = POLICY_CONFIG_FIELDS[kind]
        if field not in policy_fields:
            return f"this policy's config has no `{field}`"
    return None
