"""Every config in configs/ (the recipes and the README's tables) and experiments/ (everything else) parses into
the commands' own config classes, and every eval row is trained by a config of one of the two folders."""

import dataclasses
import json
import re
from pathlib import Path

import draccus

import lerobot_diffuser  # noqa: F401  (registers the policy and env types, as LeRobot's plugin discovery does)

ROOT = Path(__file__).parent.parent
CONFIGS = ROOT / "configs"
EXPERIMENTS = ROOT / "experiments"
# "Your dataset" templates: train configs whose fields a user must set read SET_ME; no row evaluates them.
TEMPLATES = CONFIGS / "your_dataset"
TEMPLATE_FIELDS = {"dataset.repo_id", "dataset.root", "output_dir"}
# At most this many files in configs/ (README included): recipes and the README's tables only.
MAX_CONFIG_FILES = 25
# A policy field an experiment used and a later commit removed: its folder's README says which commit had it.
REMOVED_FIELD = re.compile(r"^`--policy\.(\w+)` was removed after commit ([0-9a-f]{7,40}); check out that commit to rerun these configs\.$", re.M)


def train_configs(with_templates: bool = False) -> list[Path]:
    paths = sorted([*(CONFIGS / "train").glob("*.json"), *EXPERIMENTS.glob("*/*.json")])
    return paths + sorted(TEMPLATES.glob("*.json")) if with_templates else paths


def eval_configs() -> list[Path]:
    return sorted([*(CONFIGS / "eval").glob("*.yaml"), *EXPERIMENTS.glob("*/*.yaml")])


def name(path: Path) -> str:
    return str(path.relative_to(ROOT))


def trained_by(location: str) -> str | None:
    """The train config output_dir that makes a row's checkpoint: the output_dir itself or one of its checkpoints/."""
    for output_dir in (json.loads(p.read_text())["output_dir"] for p in train_configs()):
        if location == output_dir or location.startswith(output_dir + "/checkpoints/"):
            return output_dir
    return None


def composed_by(location: str, config_text: str) -> list[str | None] | None:
    """A row on a checkpoint composed by swap_inverse_dynamics.py: the config must give the command that
    writes it; returns what makes its two inputs (each a train config's output_dir)."""
    command = re.search(rf"swap_inverse_dynamics\.py --planner (\S+) --head (\S+) --output {re.escape(location)}\s", config_text)
    return None if command is None else [trained_by(command[1]), trained_by(command[2])]


def made_by(location: str, config_text: str) -> list[str | None]:
    composed = composed_by(location, config_text)
    return [trained_by(location)] if composed is None else composed


def flatten(tree: dict, prefix: str = "") -> dict:
    out = {}
    for key, value in tree.items():
        out.update(flatten(value, f"{prefix}{key}.") if isinstance(value, dict) else {f"{prefix}{key}": value})
    return out


def removed_fields(folder: Path) -> set[str]:
    """The policy fields an experiments/ folder's README lists as removed (none for configs/)."""
    readme = folder / "README.md"
    if folder.parent != EXPERIMENTS or not readme.exists():
        return set()
    return {field for field, _ in REMOVED_FIELD.findall(readme.read_text())}


def train_config_errors(path: Path) -> list[str]:
    from lerobot.configs.policies import PreTrainedConfig
    from lerobot.configs.train import TrainPipelineConfig

    raw = json.loads(path.read_text())
    errors = []
    removed = removed_fields(path.parent)
    current = {f.name for f in dataclasses.fields(PreTrainedConfig.get_choice_class(raw["policy"]["type"]))}
    if removed & current:
        errors.append(f"its README lists {sorted(removed & current)} as removed, but they are fields")
    # A field its folder's README lists as removed is parsed away (the config stays as it ran);
    # any other field the policy does not have is still an error.
    parsed = {**raw, "policy": {k: v for k, v in raw["policy"].items() if k not in removed}}
    # What `--config_path=<file>` with no other flag decodes to: draccus.parse(args=[]) loads the file and
    # decodes it (draccus.decode), after building an argparse parser of every registered class's fields
    # with their help (about 0.7 s a config here, the whole cost of this test), which no file can change.
    cfg = draccus.decode(TrainPipelineConfig, parsed)
    if cfg.policy.type != raw["policy"]["type"]:
        errors.append(f"policy.type {cfg.policy.type!r} against the file's {raw['policy']['type']!r}")
    if cfg.policy.push_to_hub is not False or cfg.policy.pretrained_backbone_weights is not None:
        errors.append("not offline-safe (push_to_hub must be false, pretrained_backbone_weights null)")
    marked = {key for key, value in flatten(raw).items() if isinstance(value, str) and value.startswith("SET_ME")}
    expected = TEMPLATE_FIELDS if path.parent == TEMPLATES else set()
    if marked != expected:
        errors.append(f"fields marked SET_ME {sorted(marked)}, expected {sorted(expected)}")
    return errors


def eval_config_errors(path: Path) -> tuple[list[str], set]:
    """What is wrong with one eval config, and the train output_dirs its rows use."""
    from lerobot_diffuser.evaluation.agents import split_row_source
    from lerobot_diffuser.evaluation.config import EvalConfig
    from lerobot_diffuser.evaluation.panel import parse_seed_panel

    cfg = draccus.load(EvalConfig, str(path))  # what --config_path=<file> decodes to (train_config_errors)
    rows = {name: split_row_source(name, source) for name, source in cfg.policies.items() if source != "builtin"}
    text = path.read_text()
    errors = []
    untrained = {row: location for row, (location, _) in rows.items() if None in made_by(location, text)}
    if untrained:
        errors.append(f"rows trained by no config: {untrained}")
    panel = set(parse_seed_panel(cfg.seeds))
    # results on the held-out test panel; tuning on (part of) the validation panel, or on more seeds
    # above it (never below, where the test panel and the collections' seeds lie), never the other way round;
    # only a "training_seeds" diagnostic runs on the collections' seeds (below both panels), and says so
    if cfg.allow_training_seeds != ("training_seeds" in path.stem):
        errors.append(f"allow_training_seeds={cfg.allow_training_seeds} against its name")
    if "validation" in path.stem:
        if not (min(panel) >= min(parse_seed_panel("validation")) and panel.isdisjoint(parse_seed_panel("test"))):
            errors.append("a validation config whose seeds are not on or above the validation panel")
    elif "training_seeds" in path.stem:
        if not (max(panel) < min(parse_seed_panel("test")) and max(panel) < min(parse_seed_panel("validation"))):
            errors.append("a training_seeds config whose seeds reach a held-out panel")
    elif panel != set(parse_seed_panel("test")):
        errors.append("a result config not on the test panel")
    used = {made for n, s in cfg.policies.items() if s != "builtin" for made in made_by(split_row_source(n, s)[0], text)}
    return errors, used


def test_every_config_parses_and_every_row_is_trained_by_a_config():
    failures: dict[str, list[str]] = {}
    used = set()
    for path in train_configs(with_templates=True):
        try:
            errors = train_config_errors(path)
        except (Exception, SystemExit) as error:  # draccus exits on a field it does not know
            errors = [f"does not parse: {type(error).__name__}: {error}"]
        if errors:
            failures[name(path)] = errors
    for path in eval_configs():
        try:
            errors, rows = eval_config_errors(path)
            used |= rows
        except (Exception, SystemExit) as error:
            errors = [f"does not parse: {type(error).__name__}: {error}"]
        if errors:
            failures[name(path)] = errors
    for path in train_configs():
        if json.loads(path.read_text())["output_dir"] not in used:
            failures.setdefault(name(path), []).append("its output_dir is evaluated by no eval config")
    stray = sorted(name(p) for p in [*CONFIGS.rglob("*"), *EXPERIMENTS.rglob("*")] if p.is_file()
                   and p.suffix not in {".json", ".yaml", ".md", ".py"})
    if stray:
        failures["(other files)"] = stray
    assert not failures, "\n".join(f"{file}: {'; '.join(errors)}" for file, errors in sorted(failures.items()))


def test_configs_holds_only_recipes_and_the_readmes_tables():
    files = sorted(name(p) for p in CONFIGS.rglob("*") if p.is_file())
    assert len(files) <= MAX_CONFIG_FILES, files
    assert sorted(p.name for p in TEMPLATES.glob("*.json")) == ["decision_diffuser.json", "diffuser.json", "diffusion.json"]


def test_baselines_eval_config_parses():
    from lerobot_diffuser.evaluation.config import EvalConfig

    path = EXPERIMENTS / "2026-12-15-state-planners-at-1000-steps" / "baselines.yaml"
    cfg = draccus.parse(EvalConfig, str(path), args=[])
    assert set(cfg.policies.values()) == {"builtin"} and cfg.seeds == "test"


def test_policies_on_the_command_line_add_to_the_config_files_rows_as_the_help_says():
    # A user who passes --policies beside --config_path gets the file's rows too (draccus merges the dicts;
    # a row of the same name is replaced): --help says so, and this pins the behaviour it describes.
    from lerobot_diffuser.evaluation.config import EvalConfig

    path = EXPERIMENTS / "2026-12-18-guidance-weight-state" / "obstacle_reach_4000_hold_guidance.yaml"
    cfg = draccus.parse(EvalConfig, str(path), args=["--policies={decision_diffuser: outputs/other, mpc: builtin}"])
    assert cfg.policies["decision_diffuser"] == "outputs/other"
    assert cfg.policies["mpc"] == "builtin"
    assert set(cfg.policies) == {"decision_diffuser", "decision_diffuser_w3", "mpc"}


def test_the_meta_world_recipe_is_the_runners_defaults_spelled_out():
    # configs/metaworld.yaml is the published recipe; `lerobot-diffuser-metaworld --task=X` alone runs the same.
    from lerobot_diffuser.evaluation.metaworld_benchmark import MetaworldBenchmarkConfig

    from_file = draccus.parse(MetaworldBenchmarkConfig, str(CONFIGS / "metaworld.yaml"), args=["--task=drawer-open-v3"])
    assert dataclasses.asdict(from_file) == dataclasses.asdict(MetaworldBenchmarkConfig(task="drawer-open-v3"))
    assert from_file.output_dir == "outputs/metaworld/drawer-open-v3" and set(from_file.policies) == {
        "diffusion", "diffuser", "decision_diffuser"}
    from lerobot.configs.train import TrainPipelineConfig

    for policy, flags in from_file.policies.items():  # each policy's flags are lerobot-train's own
        cfg = draccus.parse(TrainPipelineConfig, args=["--dataset.repo_id=local/x", *from_file.train_args, *flags, "--output_dir=x"])
        assert cfg.policy.type == policy and cfg.steps == 2000 and cfg.batch_size == 32
        assert tuple(cfg.policy.resize_shape) == (96, 96) and tuple(cfg.policy.crop_shape) == (84, 84)
        assert cfg.policy.n_action_steps == 8 and cfg.policy.n_obs_steps == 1 and cfg.policy.pretrained_backbone_weights is None


def test_the_previous_releases_decision_diffuser_defaults_stay_runnable_as_flags():
    # issue "Defaults that hold on tasks nobody tuned on": the reference every later default is measured against
    from lerobot.configs.train import TrainPipelineConfig

    text = (EXPERIMENTS / "2026-12-24-defaults-over-every-task" / "README.md").read_text()
    section = text.split("## The reference that does not move", 1)[1].split("\n\n")
    block = next(paragraph for paragraph in section if paragraph.startswith("    --policy."))  # the indented flags
    flags = re.findall(r"--policy\.\w+=\S+", block)
    assert len(flags) == 8
    cfg = draccus.parse(TrainPipelineConfig, args=["--dataset.repo_id=local/x", "--policy.type=decision_diffuser", *flags])
    assert (cfg.policy.guidance_weight, cfg.policy.n_action_steps, cfg.policy.state_filter_gain) == (1.2, 8, None)
    assert not cfg.policy.inverse_dynamics_observation and cfg.policy.inverse_dynamics_lr is None
