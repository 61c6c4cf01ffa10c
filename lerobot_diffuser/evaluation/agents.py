"""Any LeRobot policy checkpoint as an evaluation row, loaded and run exactly as `lerobot-eval` does.

`LeRobotAgent` loads a checkpoint with LeRobot's own `make_policy` (from_pretrained) and
`make_pre_post_processors(pretrained_path=...)`, converts each env observation with LeRobot's
`preprocess_observation` and the env's processors, and calls `select_action` under
`torch.inference_mode()`. What it adds: the perturbation's config overrides (validated by the
config's own checks), a feature check against the env before any episode, the live collision
scene for planners whose collision filter is on, and which steps planned.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import shlex
from pathlib import Path

import numpy as np

from lerobot_diffuser.compat.lerobot_internals import normalizer_stats, set_num_inference_steps, will_plan
from lerobot_diffuser.errors import EvaluationError

_CHECKPOINT_FILES = ("config.json", "model.safetensors")


def resolve_checkpoint(name: str, source: str) -> Path:
    """A pretrained_model folder, or a lerobot-train output_dir (its checkpoints/last/pretrained_model)."""
    path = Path(source).expanduser()
    for candidate in (path, path / "pretrained_model", path / "checkpoints" / "last" / "pretrained_model"):
        if all((candidate / f).is_file() for f in _CHECKPOINT_FILES):
            return candidate.resolve()
    raise EvaluationError(
        f"--policies: {name}: {source} is not a LeRobot checkpoint (no config.json and model.safetensors there or in "
        "checkpoints/last/pretrained_model); pass a lerobot-train output_dir or its pretrained_model folder."
    )


def split_row_source(name: str, source: str) -> tuple[str, list[str]]:
    """`PATH [--field=value ...]`: a checkpoint and the config flags this row runs it with.

    The flags are lerobot-train's `--policy.*` flags without the `policy.` prefix (e.g.
    `--num_candidates=16 --feasibility.collision=true`), applied by LeRobot's own
    `PreTrainedConfig.from_pretrained(..., cli_overrides=...)`, so one checkpoint can be several rows.
    """
    parts = shlex.split(source)
    if not parts:
        raise EvaluationError(f"--policies: {name} has no checkpoint; expected PATH [--field=value ...] or builtin.")
    flags = [part.replace("--policy.", "--", 1) for part in parts[1:]]
    bad = [flag for flag in flags if not (flag.startswith("--") and "=" in flag)]
    if bad:
        raise EvaluationError(
            f"--policies: {name}: {bad[0]!r} is not a config flag; expected PATH followed by --field=value flags "
            "(e.g. 'outputs/train/dd --num_candidates=16')."
        )
    return parts[0], flags


def _check_override_names(name: str, config_class, overrides: list[str]) -> None:
    """Name a row flag that is no field of the checkpoint's config, with the nearest one that is."""
    import difflib
    import typing

    for flag in overrides:
        parts = flag[2:].split("=", 1)[0].split(".")
        cls = config_class
        for depth, part in enumerate(parts):
            fields = {f.name for f in dataclasses.fields(cls)} if dataclasses.is_dataclass(cls) else set()
            if part not in fields:
                prefix = ".".join(parts[:depth])
                nearest = difflib.get_close_matches(part, sorted(fields), n=1, cutoff=0.5)
                hint = f"did you mean --{prefix + '.' if prefix else ''}{nearest[0]}?" if nearest else (
                    "use the checkpoint's own policy fields, e.g. --num_candidates=16.")
                raise EvaluationError(
                    f"--policies: {name}: --{'.'.join(parts[:depth + 1])} is not a field of the checkpoint's "
                    f"{config_class.__name__}; {hint}"
                )
            cls = typing.get_type_hints(cls).get(part)


def load_row_config(name: str, path: Path, overrides: list[str]):
    """The checkpoint's config with the row's flags applied (one error line for a bad flag)."""
    import tempfile

    import draccus
    from lerobot.configs.policies import PreTrainedConfig

    from lerobot_diffuser.compat.draccus_errors import user_message

    config = PreTrainedConfig.from_pretrained(path)
    if not overrides:
        return config
    config_class = type(config)
    _check_override_names(name, config_class, overrides)
    # What PreTrainedConfig.from_pretrained(path, cli_overrides=...) does (the saved config without
    # its type tag, parsed for its class with the flags on top), but with draccus's exit_on_error
    # off: LeRobot's call prints draccus's error and exits, so its message could not be ours alone.
    saved = json.loads((path / "config.json").read_text())
    saved.pop("type", None)
    with tempfile.TemporaryDirectory() as folder:
        config_file = Path(folder) / "config.json"
        config_file.write_text(json.dumps(saved))
        try:
            with draccus.config_type("json"):
                return draccus.parse(config_class, str(config_file), args=overrides, exit_on_error=False)
        except Exception as error:  # noqa: BLE001  (draccus's parsing and decoding errors, a config's own check)
            raise EvaluationError(f"--policies: {name}: the flags {overrides} do not fit the checkpoint's config: {user_message(error)}") from None


def check_checkpoint_files(name: str, path: Path) -> None:
    """Read every file of a checkpoint as LeRobot will (weights and processor states with
    safetensors, configs as JSON), so that a truncated or corrupt file is named in one line before
    the first episode, not as a traceback under a progress bar after the artifact was started."""
    from safetensors.torch import load_file

    for file in sorted(p for p in path.iterdir() if p.is_file()):
        try:
            if file.suffix == ".safetensors":
                load_file(file)
            elif file.suffix == ".json":
                json.loads(file.read_text())
        except Exception as error:  # noqa: BLE001  (safetensors and json raise several kinds)
            kind = "safetensors" if file.suffix == ".safetensors" else "JSON"
            reason = " ".join(str(error).split()) or type(error).__name__
            raise EvaluationError(
                f"--policies: {name}: {file} is not a readable {kind} file ({reason}): the checkpoint at {path} is "
                "damaged. Copy it again or point the row at another checkpoint (e.g. an earlier one under checkpoints/)."
            ) from None


def checkpoint_hash(path: Path) -> str:
    """sha256 over the checkpoint's files (weights, config, processors): what --resume compares."""
    digest = hashlib.sha256()
    for file in sorted(p for p in path.iterdir() if p.is_file()):
        digest.update(file.name.encode())
        with file.open("rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                digest.update(block)
    return digest.hexdigest()


def training_dataset_root(path: Path) -> Path | None:
    train_config = path / "train_config.json"
    if not train_config.exists():
        return None
    root = json.loads(train_config.read_text()).get("dataset", {}).get("root")
    return Path(root) if root else None


class LeRobotAgent:
    """One LeRobot checkpoint under one perturbation's overrides."""

    kind = "lerobot"

    def __init__(self, name: str, path: Path, env_cfg, device: str, overrides: dict[str, int], row_flags: list[str] = ()):
        import torch
        from lerobot.envs.factory import make_env_pre_post_processors
        from lerobot.policies.factory import make_policy, make_pre_post_processors

        self.name, self.path = name, path
        config = load_row_config(name, path, list(row_flags))
        config.pretrained_path = path
        config.device = device
        if overrides:
            # dataclasses.replace re-runs the config's own validation (e.g. horizon multiple of 2**len(down_dims)).
            config = dataclasses.replace(config, **overrides)
            config.pretrained_path = path
        self.config = config
        check_features(name, config, env_cfg)
        self.policy = make_policy(cfg=config, env_cfg=env_cfg).eval()
        if overrides.get("num_inference_steps"):
            set_num_inference_steps(self.policy, overrides["num_inference_steps"])
        self.preprocessor, self.postprocessor = make_pre_post_processors(
            policy_cfg=config, pretrained_path=str(path), preprocessor_overrides={"device_processor": {"device": device}}
        )
        self.env_preprocessor, self.env_postprocessor = make_env_pre_post_processors(env_cfg=env_cfg, policy_cfg=config)
        self._torch = torch
        self.has_camera = bool(config.image_features)
        self.config_fields = {f.name for f in dataclasses.fields(config)}
        self.sampling = sampling_settings(self.policy)
        # As built: a policy may resolve it when made (Decision Diffuser's unset n_action_steps and guidance_weight).
        self.n_action_steps = self.sampling.get("n_action_steps")
        feasibility = getattr(config, "feasibility", None)
        self.uses_collision_scene = bool(feasibility is not None and feasibility.collision and not feasibility.collision_mjcf)
        self.latency_budget_ms = getattr(feasibility, "latency_budget_ms", None)
        self.state_range = _state_range(self.preprocessor)
        self.last_plan = None
        self._task = ""

    def reset(self, env, seed: int) -> None:
        self.policy.reset()
        self._torch.manual_seed(seed)  # the same sampling noise for every run of this panel
        self._task = getattr(env, "task_description", "") or getattr(env, "task", "") or ""
        self.last_plan = None

    def will_plan(self) -> bool:
        return will_plan(self.policy)

    def act(self, observation: dict, env) -> np.ndarray:
        from lerobot.envs.utils import preprocess_observation
        from lerobot.utils.constants import ACTION

        if self.uses_collision_scene and self.will_plan() and hasattr(env, "robosuite_env"):
            from lerobot_diffuser.feasibility.collision import MujocoScene

            # A private copy of the live scene: the filter checks the real obstacle, wherever it is now.
            self.policy.set_collision_scene(MujocoScene.from_robosuite_env(env))
        before = getattr(self.policy, "last_plan", None)
        batch = preprocess_observation(_batched(observation))
        batch["task"] = [self._task]
        batch = self.preprocessor(self.env_preprocessor(batch))
        with self._torch.inference_mode():
            action = self.policy.select_action(batch)
        action = self.env_postprocessor({ACTION: self.postprocessor(action)})[ACTION]
        after = getattr(self.policy, "last_plan", None)
        self.last_plan = after if after is not None and after is not before else None
        return action.to("cpu").numpy()[0]


# The settings a row samples with, read from the built policy: after the checkpoint, the row's flags, the
# perturbation's overrides and whatever the policy resolves when made (Decision Diffuser's unset n_action_steps and guidance_weight,
# a planner's unset warm_start; the timestep a warm start re-noises to only where it warm-starts).
SAMPLING_FIELDS = ("horizon", "n_action_steps", "num_inference_steps", "num_candidates", "sampling_temperature",
                   "guidance_weight", "target_return", "conditions", "condition_targets", "condition_weights",
                   "state_filter_gain")


def sampling_settings(policy) -> dict:
    """The SAMPLING_FIELDS the policy's config has and sets (None = not used), as JSON values."""
    config = policy.config
    settings = {}
    for name in SAMPLING_FIELDS:
        value = getattr(config, name, None)
        if value is not None:
            settings[name] = list(value) if isinstance(value, tuple) else value
    if hasattr(config, "warm_start_enabled"):  # ours: warm_start resolved (None = on wherever the schedule allows it)
        settings["warm_start"] = bool(config.warm_start_enabled)
        if settings["warm_start"]:
            settings["warm_start_timestep"] = config.warm_start_timestep
    model = getattr(policy, "diffusion", None)  # LeRobot's Diffusion Policy resolves None steps in its model
    if model is not None and getattr(model, "num_inference_steps", None) is not None:
        settings["num_inference_steps"] = int(model.num_inference_steps)
    elif "num_inference_steps" not in settings and getattr(config, "num_train_timesteps", None):
        settings["num_inference_steps"] = config.num_train_timesteps  # ours: None = every training step
    return settings


def _batched(observation: dict) -> dict:
    out = {}
    for key, value in observation.items():
        out[key] = _batched(value) if isinstance(value, dict) else np.asarray(value)[None]
    return out


def _state_range(preprocessor) -> tuple[np.ndarray, np.ndarray] | None:
    """The training data's min / max of observation.state, from the checkpoint's normaliser."""
    from lerobot.utils.constants import OBS_STATE

    for step in getattr(preprocessor, "steps", []):
        stats = normalizer_stats(step)
        if OBS_STATE in stats and "min" in stats[OBS_STATE] and "max" in stats[OBS_STATE]:
            return stats[OBS_STATE]["min"].cpu().numpy(), stats[OBS_STATE]["max"].cpu().numpy()
    return None


def check_features(name: str, config, env_cfg) -> None:
    """Refuse a checkpoint whose inputs the env does not provide (missing camera, other state size)."""
    from lerobot.envs.utils import env_to_policy_features

    from lerobot.configs import FeatureType
    from lerobot.utils.constants import OBS_STATE

    env_features = env_to_policy_features(env_cfg)
    problems = []
    for key, feature in config.input_features.items():
        # LeRobot's policies read cameras, environment state and observation.state; another STATE-typed
        # key (e.g. a returns-to-go label that a dataset carries) is not read, and lerobot-eval does not ask for it.
        required = feature.type in (FeatureType.VISUAL, FeatureType.ENV) or key == OBS_STATE
        if key not in env_features and required:
            problems.append(f"{key} {tuple(feature.shape)} is missing from the env")
        elif key in env_features and tuple(env_features[key].shape) != tuple(feature.shape):
            problems.append(f"{key} is {tuple(feature.shape)} in the checkpoint but {tuple(env_features[key].shape)} in the env")
    for key, feature in config.output_features.items():
        if key in env_features and tuple(env_features[key].shape) != tuple(feature.shape):
            problems.append(f"{key} is {tuple(feature.shape)} in the checkpoint but {tuple(env_features[key].shape)} in the env")
    if problems:
        env_side = ", ".join(f"{k} {tuple(v.shape)}" for k, v in env_features.items())
        raise EvaluationError(
            f"--policies: {name}: the checkpoint does not fit --env.type={env_cfg.type}: {'; '.join(problems)} "
            f"(env provides {env_side}). Match --env.obs_type / --env.privileged_state / camera / size flags to the training data."
        )
