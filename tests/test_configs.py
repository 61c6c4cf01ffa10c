"""The configs/ that reproduce the README's comparisons parse into the commands' own config classes."""

import json
from pathlib import Path

import draccus
import pytest

import lerobot_diffuser  # noqa: F401  (registers the policy and env types, as LeRobot's plugin discovery does)

CONFIGS = Path(__file__).parent.parent / "configs"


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


def test_eval_config_parses_and_names_every_trained_row():
    from lerobot_diffuser.evaluation.config import EvalConfig
    from lerobot_diffuser.evaluation.panel import parse_seed_panel

    cfg = draccus.parse(EvalConfig, str(CONFIGS / "eval" / "obstacle_reach.yaml"), args=[])
    trained = {json.loads(p.read_text())["output_dir"] for p in (CONFIGS / "train").glob("*.json")}
    assert {v for v in cfg.policies.values() if v != "builtin"} == trained
    assert len(parse_seed_panel(cfg.seeds)) == 50 and min(parse_seed_panel(cfg.seeds)) >= 1_000_000
