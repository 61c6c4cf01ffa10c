"""`lerobot-diffuser-synthesize`: new state-based episodes sampled from a trained planner.

Each episode starts from the first frame of an episode drawn from a dataset (by default the one the
checkpoint was trained on) and chains the planner's own plans, as it does in closed loop with the plan
standing in for the world: the planner plans from the current state (Decision Diffuser at
`--target_return`, Diffuser ranking its candidates by its value head where it has one), each step writes
the current state and the action the policy executes (Diffuser's planned action, Decision Diffuser's
inverse dynamics), and the next state is the chosen plan's next state. Every plan's candidates pass the
checkpoint's feasibility filters (or `--feasibility.*`, the collision check included where a scene is
given); an episode in which some plan had no feasible candidate is rejected, counted by the filters that
refused it, and never written.

The output is a new LeRobotDataset (the source and the checkpoint are only read) with the planner's state
features and `action`, a `synthetic` column in its episodes table, a dataset card, and
`meta/synthesis.json`: the generator checkpoint, the start-state dataset and its episodes' env seeds (the
training-seed guard of the evaluation follows them, `data/provenance.py`), the seed, the filters, the
counts. The planners generate states, not images: a checkpoint that observes a camera is refused.
"""

import json
import shutil
import sys
from collections import Counter
from dataclasses import asdict, dataclass
from pathlib import Path

import draccus
import numpy as np

from lerobot_diffuser.cli import check_config_file, exit_on_user_error
from lerobot_diffuser.compat import dataset_layout
from lerobot_diffuser.config_checks import check_finite
from lerobot_diffuser.data.provenance import SYNTHESIS_FILE, training_seeds
from lerobot_diffuser.errors import UserInputError
from lerobot_diffuser.feasibility.config import FeasibilityConfig

SYNTHETIC_COLUMN = "synthetic"


class SynthesisError(UserInputError, ValueError):
    """A synthesis request that cannot be served as asked."""


@dataclass
class SynthesizeConfig:
    """What `lerobot-diffuser-synthesize` samples, from which planner, and where it writes."""

    # The generator: a planner checkpoint folder (e.g. outputs/train/x/checkpoints/last/pretrained_model).
    policy_path: str
    # The new dataset's id, e.g. local/obstacle_reach_synthetic.
    repo_id: str
    # The new dataset's folder (must not exist; the source is never modified).
    root: str
    # Episodes drawn; those every plan of which passes the filters are written, the others counted.
    episodes: int = 10
    # Frames per episode.
    episode_length: int = 40
    # Seed of the start-state draws and of the planner's noise.
    seed: int = 0
    # Dataset the start states come from (its local folder); None = the one the checkpoint was trained on.
    dataset_root: str | None = None
    # Decision Diffuser: the return asked for; None = the checkpoint's target_return.
    target_return: float | None = None
    # The checks of every plan's candidates (--feasibility.*); None = the checkpoint's own.
    feasibility: FeasibilityConfig | None = None

    def __post_init__(self):
        check_finite(self)
        for name in ("episodes", "episode_length"):
            if getattr(self, name) < 1:
                raise SynthesisError(f"--{name}={getattr(self, name)}: expected a positive number.")


def _load_generator(cfg: SynthesizeConfig):
    from lerobot.configs.policies import PreTrainedConfig
    from lerobot.policies.factory import get_policy_class, make_pre_post_processors

    path = Path(cfg.policy_path)
    if not (path / "config.json").is_file():
        raise SynthesisError(
            f"--policy_path={path}: expected a checkpoint folder holding config.json (e.g. "
            "outputs/train/NAME/checkpoints/last/pretrained_model)."
        )
    config = PreTrainedConfig.from_pretrained(path)
    if config.type not in ("diffuser", "decision_diffuser"):
        raise SynthesisError(f"--policy_path={path} is a {config.type} checkpoint; synthesize from a diffuser or decision_diffuser one.")
    if cfg.feasibility is not None:
        config.feasibility = cfg.feasibility
    if cfg.target_return is not None and config.type == "decision_diffuser":
        config.target_return = cfg.target_return
    policy = get_policy_class(config.type).from_pretrained(path, config=config)
    if policy.config.image_features:
        raise SynthesisError(
            f"--policy_path={path} observes cameras ({', '.join(sorted(policy.config.image_features))}): the planners "
            "generate states, not images, so they cannot write its episodes. Synthesize from a state-based checkpoint."
        )
    preprocessor, postprocessor = make_pre_post_processors(policy.config, pretrained_path=str(path))
    policy.eval()
    return policy, preprocessor, postprocessor


def _source_root(cfg: SynthesizeConfig) -> Path:
    if cfg.dataset_root is not None:
        root = Path(cfg.dataset_root)
    else:
        train_config = Path(cfg.policy_path) / "train_config.json"
        root = json.loads(train_config.read_text())["dataset"].get("root") if train_config.is_file() else None
        if root is None:
            raise SynthesisError(
                f"--policy_path={cfg.policy_path} does not say which local dataset it was trained on; pass "
                "--dataset_root=DIR, the folder of the dataset to draw start states from."
            )
        root = Path(root)
    if not (root / "meta" / "info.json").is_file():
        raise SynthesisError(f"--dataset_root={root}: expected a LeRobotDataset folder holding meta/info.json.")
    return root


def _start_states(root: Path, keys: list[str]) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """The first frame of every episode: (episode indices, {key: (E, dim)})."""
    table = dataset_layout.read_frame_columns(root, ["episode_index", "frame_index", *keys])
    first = np.flatnonzero(table["frame_index"].to_numpy() == 0)
    episodes = table["episode_index"].to_numpy()[first]
    return episodes, {key: np.asarray(table[key].to_pylist(), dtype=np.float32)[first] for key in keys}


def _rejection(record) -> str | None:
    """Why a plan had no feasible candidate (the filters that refused the chosen one), or None."""
    if record.status[0] in ("feasible", "no_filters"):
        return None
    verdicts = record.verdicts[0][int(record.chosen_index[0])] if record.verdicts else []
    refused = sorted({v.filter_name for v in verdicts if not v.feasible})
    return "+".join(refused) or "no feasible candidate"


def _episode(policy, preprocessor, postprocessor, start: dict[str, np.ndarray], length: int):
    """(frames as {key: (length, dim)}, None) or (None, the reason it was rejected)."""
    import torch

    policy.reset()
    state = dict(start)
    frames = {key: [] for key in [*start, "action"]}
    for _ in range(length):
        planned = policy.will_plan()
        observation = {key: torch.as_tensor(value)[None] for key, value in state.items()}
        action = postprocessor(policy.select_action(preprocessor(observation)))  # select_action runs without grad
        record = policy.last_plan
        if planned and (reason := _rejection(record)) is not None:
            return None, reason
        for key, value in state.items():
            frames[key].append(value)
        frames["action"].append(action[0].detach().cpu().numpy().astype(np.float32))
        # The chosen plan's next state (step 0 of a plan is the state it started from).
        step = min(record.executed_steps, record.candidate_states.shape[2] - 1)
        following = record.candidate_states[0, int(record.chosen_index[0]), step]
        offset = 0
        for key, dim in record.state_keys:
            state[key] = np.asarray(following[offset : offset + dim], dtype=np.float32)
            offset += dim
    return {key: np.stack(values) for key, values in frames.items()}, None


def synthesize(cfg: SynthesizeConfig) -> dict:
    """Sample, check and write; returns the provenance written to meta/synthesis.json."""
    import torch
    from lerobot.datasets import LeRobotDataset, LeRobotDatasetMetadata

    out = Path(cfg.root)
    if out.exists():
        raise SynthesisError(f"--root={out} already exists; choose a new folder (the output is always a new dataset).")
    policy, preprocessor, postprocessor = _load_generator(cfg)
    source = _source_root(cfg)
    meta = LeRobotDatasetMetadata("local/source", root=source)
    keys = list(policy.config.planned_state_features)
    missing = [key for key in [*keys, "action"] if key not in meta.features]
    if missing:
        raise SynthesisError(f"--dataset_root={source} lacks {missing}, which the checkpoint plans; pass the dataset it was trained on.")
    start_episodes, starts = _start_states(source, keys)
    rng = np.random.default_rng(cfg.seed)
    torch.manual_seed(cfg.seed)

    written, rejected, drawn_from = [], Counter(), []
    for _ in range(cfg.episodes):
        pick = int(rng.integers(len(start_episodes)))
        frames, reason = _episode(policy, preprocessor, postprocessor, {key: starts[key][pick] for key in keys}, cfg.episode_length)
        if frames is None:
            rejected[reason] += 1
            continue
        written.append(frames)
        drawn_from.append(int(start_episodes[pick]))
    counts = {"drawn": cfg.episodes, "written": len(written), "rejected": dict(sorted(rejected.items()))}
    if not written:
        raise SynthesisError(
            f"every one of the {cfg.episodes} episodes was rejected ({counts['rejected']}): nothing written. Check the "
            "filters (--feasibility.*) against the checkpoint's plans, or train the checkpoint longer."
        )

    seeds, how = training_seeds(source)
    provenance = {
        "synthetic": True,
        "generator": {"checkpoint": str(Path(cfg.policy_path).resolve()), "type": policy.config.type},
        "source": {"root": str(source.resolve()), "start_episodes": drawn_from,
                   "episode_seeds": sorted(seeds) if seeds is not None else None, "episode_seeds_from": how},
        "seed": cfg.seed,
        "episode_length": cfg.episode_length,
        "target_return": getattr(policy.config, "target_return", None),
        "feasibility": asdict(policy.config.feasibility),
        "counts": counts,
    }
    features = {key: dict(meta.features[key]) for key in [*keys, "action"]}
    try:
        dataset = LeRobotDataset.create(cfg.repo_id, fps=meta.fps, features=features, root=out, use_videos=False)
        for frames, episode in zip(written, drawn_from, strict=True):
            task = meta.episodes[episode]["tasks"][0]
            for t in range(cfg.episode_length):
                dataset.add_frame({**{key: frames[key][t] for key in features}, "task": task})
            dataset.save_episode()
        dataset.finalize()
        dataset_layout.rewrite_episode_files(out, lambda table: table.__setitem__(SYNTHETIC_COLUMN, True))
        (out / SYNTHESIS_FILE).write_text(json.dumps(provenance, indent=2))
        _write_card(out, cfg.repo_id, provenance)
    except BaseException:
        shutil.rmtree(out, ignore_errors=True)
        raise
    return provenance


def _write_card(root: Path, repo_id: str, provenance: dict) -> None:
    from lerobot.datasets.io_utils import load_info
    from lerobot.datasets.utils import create_lerobot_dataset_card

    counts = provenance["counts"]
    description = (
        f"Synthetic state-based episodes sampled from the {provenance['generator']['type']} checkpoint "
        f"{provenance['generator']['checkpoint']} by lerobot-diffuser-synthesize (seed {provenance['seed']}), from start "
        f"states of {provenance['source']['root']}: {counts['written']} of {counts['drawn']} episodes passed the "
        f"feasibility filters (rejected: {counts['rejected'] or 'none'}). The states are the planner's plans, not "
        f"measurements: no simulator or robot produced them. Provenance: {SYNTHESIS_FILE}."
    )
    card = create_lerobot_dataset_card(
        dataset_info=load_info(root), repo_id=repo_id, tags=["LeRobot", "lerobot-diffuser", "synthetic"],
        dataset_description=description,
    )
    card.save(Path(root) / "README.md")


@exit_on_user_error
def main() -> None:
    from lerobot.utils.utils import init_logging

    init_logging()
    check_config_file(sys.argv[1:])
    cfg = draccus.parse(SynthesizeConfig)
    provenance = synthesize(cfg)
    counts = provenance["counts"]
    print(f"synthesized {counts['written']} of {counts['drawn']} episodes (rejected: {counts['rejected'] or 'none'}); "
          f"wrote {cfg.repo_id} to {cfg.root}")


if __name__ == "__main__":
    main()
