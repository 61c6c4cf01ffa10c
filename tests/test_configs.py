"""The configs/ that reproduce the README's comparisons parse into the commands' own config classes."""

import json
import re
from pathlib import Path

import draccus
import pytest

import lerobot_diffuser  # noqa: F401  (registers the policy and env types, as LeRobot's plugin discovery does)

CONFIGS = Path(__file__).parent.parent / "configs"


def trained_by(location: str) -> str | None:
    """The configs/train output_dir that makes a row's checkpoint: the output_dir itself or one of its checkpoints/."""
    for output_dir in (json.loads(p.read_text())["output_dir"] for p in (CONFIGS / "train").glob("*.json")):
        if location == output_dir or location.startswith(output_dir + "/checkpoints/"):
            return output_dir
    return None


def composed_by(location: str, config_text: str) -> list[str | None] | None:
    """A row on a checkpoint composed by benchmarks/swap_inverse_dynamics.py: the config must give the
    command that writes it; returns what makes its two inputs (each a configs/train output_dir)."""
    command = re.search(rf"swap_inverse_dynamics\.py --planner (\S+) --head (\S+) --output {re.escape(location)}\s", config_text)
    return None if command is None else [trained_by(command[1]), trained_by(command[2])]


def made_by(location: str, config_text: str) -> list[str | None]:
    composed = composed_by(location, config_text)
    return [trained_by(location)] if composed is None else composed


@pytest.mark.parametrize("path", sorted((CONFIGS / "train").glob("*.json")), ids=lambda p: p.stem)
def test_train_configs_parse_as_lerobot_train_configs(path):
    from lerobot.configs.train import TrainPipelineConfig

    with draccus.config_type("json"):
        cfg = draccus.parse(TrainPipelineConfig, str(path), args=[])
    assert cfg.policy.type == json.loads(path.read_text())["policy"]["type"]
    assert cfg.policy.push_to_hub is False and cfg.policy.pretrained_backbone_weights is None  # offline-safe


def test_baselines_eval_config_parses():
    from lerobot_diffuser.evaluation.config import EvalConfig

    cfg = draccus.parse(EvalConfig, str(CONFIGS / "eval" / "baselines.yaml"), args=[])
    assert set(cfg.policies.values()) == {"builtin"} and cfg.seeds == "test"


@pytest.mark.parametrize("path", sorted((CONFIGS / "eval").glob("*.yaml")), ids=lambda p: p.stem)
def test_eval_configs_parse_and_their_rows_are_trained_by_a_config(path):
    from lerobot_diffuser.evaluation.agents import split_row_source
    from lerobot_diffuser.evaluation.config import EvalConfig
    from lerobot_diffuser.evaluation.panel import parse_seed_panel

    cfg = draccus.parse(EvalConfig, str(path), args=[])
    rows = {name: split_row_source(name, source) for name, source in cfg.policies.items() if source != "builtin"}
    text = path.read_text()
    assert {name: location for name, (location, _) in rows.items() if None in made_by(location, text)} == {}
    panel = set(parse_seed_panel(cfg.seeds))
    # results on the held-out test panel; tuning on (part of) the validation panel, or on more seeds
    # above it (never below, where the test panel and the collections' seeds lie), never the other way round;
    # only a "training_seeds" diagnostic runs on the collections' seeds (below both panels), and says so
    assert cfg.allow_training_seeds == ("training_seeds" in path.stem)
    if "validation" in path.stem:
        assert min(panel) >= min(parse_seed_panel("validation")) and panel.isdisjoint(parse_seed_panel("test"))
    elif "training_seeds" in path.stem:
        assert max(panel) < min(parse_seed_panel("test")) and max(panel) < min(parse_seed_panel("validation"))
    else:
        assert panel == set(parse_seed_panel("test"))


def test_every_trained_config_is_evaluated_somewhere():
    from lerobot_diffuser.evaluation.agents import split_row_source
    from lerobot_diffuser.evaluation.config import EvalConfig

    used = set()
    for path in (CONFIGS / "eval").glob("*.yaml"):
        cfg = draccus.parse(EvalConfig, str(path), args=[])
        text = path.read_text()
        used |= {made for n, s in cfg.policies.items() if s != "builtin" for made in made_by(split_row_source(n, s)[0], text)}
    assert {json.loads(p.read_text())["output_dir"] for p in (CONFIGS / "train").glob("*.json")} <= used


def test_policies_on_the_command_line_add_to_the_config_files_rows_as_the_help_says():
    # A user who passes --policies beside --config_path gets the file's rows too (draccus merges the dicts;
    # a row of the same name is replaced): --help says so, and this pins the behaviour it describes.
    from lerobot_diffuser.evaluation.config import EvalConfig

    path = CONFIGS / "eval" / "obstacle_reach_4000_hold_guidance.yaml"
    cfg = draccus.parse(EvalConfig, str(path), args=["--policies={decision_diffuser: outputs/other, mpc: builtin}"])
    assert cfg.policies["decision_diffuser"] == "outputs/other"
    assert cfg.policies["mpc"] == "builtin"
    assert set(cfg.policies) == {"decision_diffuser", "decision_diffuser_w3", "mpc"}
