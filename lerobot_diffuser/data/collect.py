"""`lerobot-diffuser-collect`: scripted-expert demonstrations into a LeRobotDataset v3.

    lerobot-diffuser-collect --env.type=robosuite --env.task=ObstacleReach --episodes=200 \\
        --repo_id=local/obstacle_reach --root=DIR [--seed=0] [--use_videos=false] \\
        [--expert.noise_std=0.05] [--hold_steps=0] [--overwrite=false | --resume=false] [--push_to_hub=false]

Episode i resets the env with seed `seed + i` and draws the expert's mode and noise from
`SeedSequence([seed, i])`, so a collection is a pure function of its flags: `--resume=true`
continues an interrupted run up to `--episodes` and gives the same dataset as an uninterrupted
one. An existing dataset is never silently extended or mixed: without `--resume` or
`--overwrite` the command refuses, and `--resume` refuses unless the stored collection settings
(meta/collection.json) match the flags. Every episode is kept, successful or not (`next.success`
says which). The dataset card (README.md) is rewritten after every run.

A recorded frame is (observation, action, what followed the action), so an episode that ends on
success ends with the observation *before* the successful action: no recorded state meets the
success check. `--hold_steps=K` records K more steps after success with the expert holding at its
goal (ordinary transitions: `next.success` holds on each, so a success-bonus label pays on each),
which gives a planner of states a successful state to plan to.
"""


import json
import logging
import shlex
import shutil
import sys
import time
from dataclasses import dataclass, field
from importlib.metadata import version
from pathlib import Path

import datasets
import draccus
import numpy as np
from lerobot.datasets.lerobot_dataset import LeRobotDataset
from lerobot.datasets.video_utils import VideoEncodingManager
from lerobot.utils.constants import (
    ACTION,
    HF_LEROBOT_HOME,
    OBS_ENV_STATE,
    OBS_IMAGES,
    OBS_STATE,
)
from tqdm import tqdm

from lerobot_diffuser.cli import check_config_file, exit_on_user_error
from lerobot_diffuser.data.scheduling import keep_scheduling
from lerobot_diffuser.signals import interrupt_on_sigterm
from lerobot_diffuser.config_checks import check_finite
from lerobot_diffuser.data.card import card_kwargs, write_card
from lerobot_diffuser.data.check import check_dataset_files
from lerobot_diffuser.data.experts import ExpertConfig, make_expert
from lerobot_diffuser.data.provenance import COLLECTION_FILE, EPISODES_FILE
from lerobot_diffuser.envs import RobosuiteEnvConfig, make_robosuite_env
from lerobot_diffuser.errors import UserInputError
from lerobot_diffuser.envs.spec import (
    ACTION_NAMES,
    STATE_NAMES,
)
from lerobot_diffuser.envs.tasks import get_task

# Flags that do not change what is collected; everything else must match to --resume.
_RUN_ONLY_FLAGS = {"episodes", "overwrite", "resume", "push_to_hub", "private", "root", "image_writer_threads"}
RECOLLECT = "Collect it again with the same flags and --overwrite=true."


class CollectionError(UserInputError, ValueError):
    """A flag or an existing folder that lerobot-diffuser-collect refuses to work with."""


class CollectEnvConfig(draccus.ChoiceRegistry):
    """The `--env.type` choices of lerobot-diffuser-collect: the envs it has scripted experts for.

    A registry of its own, so that `--help` and the parser offer these and not every EnvConfig
    LeRobot knows; `robosuite` is the default, so `--env.task=Lift` needs no `--env.type`.
    """

    @classmethod
    def default_choice_name(cls) -> str:
        return "robosuite"


CollectEnvConfig.register_subclass("robosuite", RobosuiteEnvConfig)


@dataclass
class CollectConfig:
    """Flags of lerobot-diffuser-collect: which task, how many episodes, and where they go."""

    # The task (--env.type=robosuite, the default and only choice): ObstacleReach, EdgeGrasp or Lift, with its --env.* settings.
    env: CollectEnvConfig = field(default_factory=RobosuiteEnvConfig)
    # Episodes the dataset holds at the end (with --resume=true: in total, not new ones).
    episodes: int = 200
    # Dataset id, e.g. local/obstacle_reach (your_hf_user/name to push it to the Hub).
    repo_id: str = "local/obstacle_reach"
    # Dataset folder; None = $HF_LEROBOT_HOME/<repo_id>.
    root: Path | None = None
    # Episode i resets the env with seed `seed + i` and draws the expert's mode from it.
    seed: int = 0
    # Scripted-expert settings.
    expert: ExpertConfig = field(default_factory=ExpertConfig)
    # Frames recorded after the success check first holds, the expert holding at the goal (0: an episode ends with the observation before its successful action, as a LeRobot recording does, so no recorded state meets the success check; a planner of states then has no successful state to plan to).
    hold_steps: int = 0
    # Store cameras as MP4 video (true) or as PNG images in the parquet files (false: small datasets decode faster).
    use_videos: bool = False
    # Delete an existing dataset at the root first.
    overwrite: bool = False
    # Continue an existing collection at the root, made with the same flags, up to --episodes.
    resume: bool = False
    # Push the dataset to the Hub when done (LeRobotDataset.push_to_hub; needs `huggingface-cli login`).
    push_to_hub: bool = False
    # Make the pushed Hub repository private.
    private: bool = False
    # Threads that PNG-encode camera frames while the simulation runs.
    image_writer_threads: int = 4

    def __post_init__(self):
        check_finite(self)
        if not isinstance(self.env, RobosuiteEnvConfig):
            raise ValueError(
                f"--env.type={self.env.type!r} has no scripted expert; lerobot-diffuser-collect supports "
                "--env.type=robosuite with --env.task=ObstacleReach or --env.task=Lift."
            )
        if self.episodes < 1:
            raise ValueError(f"--episodes={self.episodes} must be at least 1.")
        if self.hold_steps < 0:
            raise ValueError(f"--hold_steps={self.hold_steps} must be 0 or more (frames recorded after success).")
        if self.overwrite and self.resume:
            raise ValueError("--overwrite=true and --resume=true contradict each other; pass only one.")
        if "/" not in self.repo_id:
            raise ValueError(f"--repo_id={self.repo_id!r} must look like 'owner/name', e.g. local/obstacle_reach.")
        self.expert.resolved_proportions(self.env.task)  # validates mode names early

    @property
    def dataset_root(self) -> Path:
        return Path(self.root) if self.root is not None else HF_LEROBOT_HOME / self.repo_id


def dataset_features(env_cfg: RobosuiteEnvConfig, use_videos: bool) -> dict:
    features = {}
    if env_cfg.obs_type == "pixels_agent_pos":
        for cam in env_cfg.cameras:
            features[f"{OBS_IMAGES}.{cam}"] = {
                "dtype": "video" if use_videos else "image",
                "shape": (env_cfg.observation_height, env_cfg.observation_width, 3),
                "names": ["height", "width", "channels"],
            }
    features[OBS_STATE] = {"dtype": "float32", "shape": (len(STATE_NAMES),), "names": list(STATE_NAMES)}
    if env_cfg.privileged_state:
        env_names = get_task(env_cfg.task).env_state_names
        features[OBS_ENV_STATE] = {"dtype": "float32", "shape": (len(env_names),), "names": list(env_names)}
    act_names = ACTION_NAMES[env_cfg.controller]
    features[ACTION] = {"dtype": "float32", "shape": (len(act_names),), "names": list(act_names)}
    for key, dtype in (("next.reward", "float32"), ("next.done", "bool"), ("next.success", "bool"), ("next.collision", "bool")):
        features[key] = {"dtype": dtype, "shape": (1,), "names": None}
    return features


def _feature_meanings(task: str) -> dict[str, str]:
    return {
        OBS_STATE: "grip-site position (m), quaternion (x, y, z, w; hemisphere of the home pose), finger opening (m)",
        OBS_ENV_STATE: ", ".join(get_task(task).env_state_names) + " (m, world frame)",
        "next.reward": "reward after this frame's action (see below)",
        "next.done": "episode ends after this frame's action",
        "next.success": "success check holds after this frame's action",
        "next.collision": f"{get_task(task).collision_meaning} during this frame's action",
    }


def reproduce_command(cfg: CollectConfig) -> str:
    """The flags that differ from the defaults, always with env type/task, episodes, repo, root, seed."""
    mine = draccus.encode(cfg)
    defaults = draccus.encode(CollectConfig(env=RobosuiteEnvConfig(task=cfg.env.task)))
    args = ["--env.type=robosuite", f"--env.task={cfg.env.task}", f"--episodes={cfg.episodes}", f"--repo_id={cfg.repo_id}"]
    if cfg.root is not None:
        args.append(f"--root={cfg.root}")
    args.append(f"--seed={cfg.seed}")
    for group in ("env", "expert"):
        for key, value in mine[group].items():
            if key in ("type", "task", "features", "features_map") or value == defaults[group].get(key):
                continue
            args.append(f"--{group}.{key}={json.dumps(value) if isinstance(value, dict) else value}")
    if cfg.hold_steps:
        args.append(f"--hold_steps={cfg.hold_steps}")
    if cfg.use_videos:
        args.append("--use_videos=true")
    return "lerobot-diffuser-collect " + " ".join(shlex.quote(a) for a in args)


def collection_record(cfg: CollectConfig, features: dict) -> dict:
    encoded = draccus.encode(cfg)
    settings = {k: v for k, v in encoded.items() if k not in _RUN_ONLY_FLAGS}
    settings["env"] = {k: v for k, v in settings["env"].items() if k not in ("features", "features_map")}
    return {
        "tool": "lerobot-diffuser-collect",
        "settings": settings,
        "task": cfg.env.task,
        "task_description": get_task(cfg.env.task).description,
        "env": settings["env"],
        "seed": cfg.seed,
        "expert": {"noise_std": cfg.expert.noise_std, "proportions": cfg.expert.resolved_proportions(cfg.env.task)},
        "reward": cfg.env.task_reward_weights,
        "collision_meaning": get_task(cfg.env.task).collision_meaning,
        "after_success": make_expert(cfg.env.task, cfg.expert).after_success,
        "features": {k: {**v, "shape": list(v["shape"])} for k, v in features.items()},
        "feature_meanings": _feature_meanings(cfg.env.task),
        "command": reproduce_command(cfg),
        "versions": {p: version(p) for p in ("lerobot", "robosuite", "mujoco", "lerobot_policy_diffuser")},
    }


def _read_episode_records(root: Path) -> list[dict]:
    path = root / EPISODES_FILE
    if not path.exists():
        return []
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


def _prepare_root(cfg: CollectConfig) -> tuple[bool, list[dict]]:
    """Returns (resuming, existing episode records); refuses to mix or clobber datasets."""
    root = cfg.dataset_root
    if root.exists() and not root.is_dir():
        raise CollectionError(
            f"--root={root} is a file; the dataset needs a folder. Pass a new folder or one holding a dataset."
        )
    exists = root.exists() and any(root.iterdir())
    if not exists:
        if cfg.resume:
            raise CollectionError(f"--resume=true but there is no dataset at {root}; drop --resume to start one.")
        return False, []
    is_dataset = (root / "meta" / "info.json").exists()
    if cfg.overwrite:
        if not is_dataset:
            raise CollectionError(
                f"--overwrite=true refuses to delete {root}: it is not a LeRobot dataset (no meta/info.json). "
                "Pick another --root or empty the folder yourself."
            )
        shutil.rmtree(root)
        return False, []
    if not cfg.resume:
        raise CollectionError(
            f"{root} already holds {'a dataset' if is_dataset else 'files'}. Pass --overwrite=true to replace it, "
            "--resume=true to continue that collection, or choose another --root / --repo_id."
        )
    stored_path = root / COLLECTION_FILE
    if not stored_path.exists():
        raise CollectionError(f"--resume=true: {root} was not written by lerobot-diffuser-collect (no {COLLECTION_FILE}).")
    info = check_dataset_files(root, fix=RECOLLECT)
    try:
        stored = json.loads(stored_path.read_text())["settings"]
    except (json.JSONDecodeError, KeyError, TypeError):
        raise CollectionError(f"--resume=true: {stored_path} is damaged (no collection settings). {RECOLLECT}") from None
    stored.setdefault("hold_steps", 0)  # collections from before --hold_steps existed recorded none
    wanted = collection_record(cfg, dataset_features(cfg.env, cfg.use_videos))["settings"]
    if stored != wanted:
        diff = sorted(k for k in set(stored) | set(wanted) if stored.get(k) != wanted.get(k))
        raise CollectionError(
            f"--resume=true: the flags differ from the collection stored in {stored_path} in {diff} "
            f"(stored: { {k: stored.get(k) for k in diff} }). Resume with the original flags, or use --overwrite=true."
        )
    records = _read_episode_records(root)[: info["total_episodes"]]
    if len(records) != info["total_episodes"]:
        raise CollectionError(
            f"--resume=true: {root} holds {info['total_episodes']} episodes but {EPISODES_FILE} describes "
            f"{len(records)}; the dataset was not closed cleanly. Recollect with --overwrite=true."
        )
    return True, records


def run_episode(
    env, expert, dataset: LeRobotDataset | None, seed: int, episode_rng: np.random.Generator, hold_steps: int = 0
) -> dict:
    """One expert episode; with `hold_steps`, that many more steps are taken (and recorded) after the
    success check first holds (the expert's `hold`: ObstacleReach's stays at the target, Lift's and
    EdgeGrasp's lift on), unless the time limit comes first."""
    obs, _ = env.reset(seed=seed)
    mode = expert.reset(env.unwrapped.scene_info(), episode_rng)
    task = env.unwrapped.task_description
    total, length, ending, held = 0.0, 0, False, 0
    while True:
        state = env.unwrapped.with_environment_state(obs)
        action = expert.hold(state) if ending else expert.act(state)
        next_obs, reward, terminated, truncated, info = env.step(action)
        held += int(ending)
        # `terminated` means the success check ended the episode (--env.terminate_on_success); the
        # hold steps run after that, recorded as ordinary transitions, unless the time limit comes first.
        ending = ending or terminated
        done = truncated or (ending and held >= hold_steps)
        if dataset is not None:
            frame = {f"{OBS_IMAGES}.{cam}": img for cam, img in obs.get("pixels", {}).items()}
            frame[OBS_STATE] = obs["agent_pos"]
            if "environment_state" in obs:
                frame[OBS_ENV_STATE] = obs["environment_state"]
            frame[ACTION] = action.astype(np.float32)
            frame["next.reward"] = np.array([reward], dtype=np.float32)
            frame["next.done"] = np.array([done])
            frame["next.success"] = np.array([info["is_success"]])
            frame["next.collision"] = np.array([info["collision"]])
            frame["task"] = task
            dataset.add_frame(frame)
        total += reward
        length += 1
        obs = next_obs
        if done:
            break
    return {
        "seed": seed,
        "mode": mode,
        "length": length,
        "success": ending or bool(info["is_success"]),
        "held_steps": held,
        "n_collisions": int(info["n_collisions"]),
        "return": float(total),
    }


def collect(cfg: CollectConfig) -> LeRobotDataset:
    root = cfg.dataset_root
    resuming, records = _prepare_root(cfg)
    features = dataset_features(cfg.env, cfg.use_videos)
    has_cameras = any(ft["dtype"] in ("image", "video") for ft in features.values())
    threads = cfg.image_writer_threads if has_cameras else 0
    # Collection encodes and never decodes: naming the decoder spares LeRobot's torchcodec probe.
    if resuming:
        dataset = LeRobotDataset.resume(cfg.repo_id, root=root, image_writer_threads=threads, video_backend="pyav")
    else:
        dataset = LeRobotDataset.create(
            cfg.repo_id,
            fps=cfg.env.fps,
            features=features,
            root=root,
            robot_type="panda",
            use_videos=cfg.use_videos,
            image_writer_threads=threads,
            video_backend="pyav",
        )
    collection = collection_record(cfg, features)
    (root / COLLECTION_FILE).write_text(json.dumps(collection, indent=2))
    start = len(records)
    env = make_robosuite_env(cfg.env)
    expert = make_expert(cfg.env.task, cfg.expert, action_dim=env.action_space.shape[0])
    frames, t0 = 0, time.perf_counter()
    progress = tqdm(range(start, cfg.episodes), initial=start, total=cfg.episodes, desc=f"collect {cfg.env.task}")
    try:
        # VideoEncodingManager finalizes the dataset even on Ctrl-C, dropping the unfinished
        # episode, so what is on disk is always a valid dataset that --resume=true can continue.
        # keep_scheduling: LeRobot's AV1 encoder leaves this thread at real-time priority when run as root.
        with keep_scheduling(), VideoEncodingManager(dataset), (root / EPISODES_FILE).open("a") as episode_log:
            for index in progress:
                episode_rng = np.random.default_rng(np.random.SeedSequence([cfg.seed, index]))
                record = run_episode(env, expert, dataset, cfg.seed + index, episode_rng, cfg.hold_steps)
                with keep_scheduling():
                    dataset.save_episode()
                record = {"episode_index": index, **record}
                episode_log.write(json.dumps(record) + "\n")
                episode_log.flush()
                records.append(record)
                frames += record["length"]
                progress.set_postfix(
                    success=f"{np.mean([r['success'] for r in records]):.0%}",
                    collided=f"{np.mean([r['n_collisions'] > 0 for r in records]):.0%}",
                    fps=f"{frames / (time.perf_counter() - t0):.0f}",
                )
    except KeyboardInterrupt:
        write_card(root, cfg.repo_id, collection, records)
        raise SystemExit(
            f"lerobot-diffuser-collect: interrupted; {root} holds {len(records)} complete episodes. "
            f"Continue with the same flags plus --resume=true."
        ) from None
    finally:
        env.close()
    elapsed = time.perf_counter() - t0
    write_card(root, cfg.repo_id, collection, records)
    success = np.mean([r["success"] for r in records])
    collided = np.mean([r["n_collisions"] > 0 for r in records])
    print(
        f"lerobot-diffuser-collect: {cfg.episodes - start} new episodes ({frames} frames, {frames / elapsed:.1f} frames/s); "
        f"dataset {cfg.repo_id} now holds {len(records)} episodes, success {success:.0%}, "
        f"episodes with collisions {collided:.0%}; written to {root}"
    )
    if cfg.push_to_hub:
        dataset.push_to_hub(private=cfg.private, **card_kwargs(collection, records))
        print(f"pushed to https://huggingface.co/datasets/{cfg.repo_id}")
    return dataset


def collect_cli(cfg: CollectConfig) -> LeRobotDataset:
    # robosuite logs every controller load at INFO and HF datasets draws a bar per episode: keep
    # the terminal to our one progress bar.
    from robosuite.utils.log_utils import ROBOSUITE_DEFAULT_LOGGER

    ROBOSUITE_DEFAULT_LOGGER.setLevel(logging.WARNING)
    datasets.disable_progress_bars()
    return collect(cfg)


@exit_on_user_error
def main():
    interrupt_on_sigterm()
    # draccus's own parser: its --help lists every --env.* flag of the one env type we support.
    check_config_file(sys.argv[1:])
    collect_cli(draccus.parse(CollectConfig))


if __name__ == "__main__":
    main()
