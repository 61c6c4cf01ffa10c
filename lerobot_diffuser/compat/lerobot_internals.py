"""The private LeRobot names this package reads, each behind one function.

- `_make_noise_scheduler` (policies/diffusion/modeling_diffusion.py): diffusers' DDPM / DDIM from
  a config, as Diffusion Policy builds them; our samplers use the same factory.
- `NormalizerProcessorStep._apply_transform`: LeRobot's normaliser math, applied to the planned
  states and actions the plan record reports in physical units (not re-derived here).
- `NormalizerProcessorStep._tensor_stats`: a checkpoint's training-data min / max of
  `observation.state`, which the failure rules compare observations against.
- `policy._queues` and `DiffusionPolicy.diffusion.num_inference_steps`: whether a LeRobot policy
  (Diffusion Policy, ACT, ...) plans at this step, and its number of denoising steps, which
  Diffusion Policy copies from its config at construction. Our planners answer both through
  public methods (`PlannerPolicy.will_plan`; their config).
- `MetaworldEnv._env` (envs/metaworld.py): the Meta-World env LeRobot wraps, whose full 39-d observation
  Meta-World's scripted expert reads (LeRobot's env returns only the camera and the 4-d `agent_pos`).
"""

from __future__ import annotations

from lerobot.policies.diffusion.modeling_diffusion import _make_noise_scheduler as make_noise_scheduler  # noqa: F401
from lerobot.processor.normalize_processor import NormalizerProcessorStep
from lerobot.utils.constants import ACTION


def normalizer_transform(step: NormalizerProcessorStep, tensor, key: str, feature_type, *, inverse: bool):
    """LeRobot's (un)normalisation of one feature by a normaliser step."""
    return step._apply_transform(tensor, key, feature_type, inverse=inverse)


def normalizer_stats(step) -> dict:
    """key -> {stat: tensor} of a normaliser step in a processor pipeline ({} for other steps)."""
    return getattr(step, "_tensor_stats", None) or {}


def will_plan(policy) -> bool:
    """Whether the policy's next `select_action` computes a new chunk (its action queue is empty)."""
    public = getattr(policy, "will_plan", None)
    if callable(public):
        return public()
    queues = getattr(policy, "_queues", None)
    return queues is None or ACTION not in queues or len(queues[ACTION]) == 0


def set_num_inference_steps(policy, steps: int) -> None:
    """Diffusion Policy keeps a copy of `num_inference_steps` in its model; set it there too."""
    model = getattr(policy, "diffusion", None)
    if model is not None and hasattr(model, "num_inference_steps"):
        model.num_inference_steps = steps


def metaworld_full_observation(env):
    """Meta-World's own observation (hand, gripper, object and goal positions) of LeRobot's MetaworldEnv."""
    return env._env._get_obs()
