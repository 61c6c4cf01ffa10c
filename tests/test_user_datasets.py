"""The datasets LeRobot users have (schemas of public LeRobot datasets, `real_schemas.py`): label the
returns the data allows, train both planners with `lerobot-train`, plan once through the saved
checkpoint, and get an action of the dataset's shape in the dataset's units. And a checkpoint run on
frames of another size than it trained on: resized as configured, or refused in one line."""

import json
import subprocess

import draccus
import pytest
import torch
from cli_helpers import TINY_POLICY_FLAGS, run_cli, run_in_process
from lerobot.datasets import LeRobotDataset, LeRobotDatasetMetadata
from lerobot.policies.factory import make_pre_post_processors
from real_schemas import SCHEMAS, build

from lerobot_diffuser.errors import PolicyFeatureError
from lerobot_diffuser.policies.decision_diffuser.modeling_decision_diffuser import DecisionDiffuserPolicy
from lerobot_diffuser.policies.diffuser.modeling_diffuser import DiffuserPolicy
from lerobot_diffuser.returns.label import LabelReturnsConfig, label_returns
from lerobot_diffuser.returns.specs import MissingColumnError

POLICIES = {"diffuser": DiffuserPolicy, "decision_diffuser": DecisionDiffuserPolicy}
# Frames this small keep a CPU step of a 480x640 schema short; LeRobot's encoder resizes in training and at inference.
SMALL_FRAMES = "--policy.resize_shape=[48,64]"


def _train(schema, root, out, policy_type: str, *flags: str) -> subprocess.CompletedProcess:
    args = [
        f"--policy.type={policy_type}", f"--dataset.repo_id={schema.repo_id}", f"--dataset.root={root}",
        "--policy.push_to_hub=false", "--wandb.enable=false", "--steps=1", f"--output_dir={out}",
        *TINY_POLICY_FLAGS, SMALL_FRAMES, *flags,
    ]
    return run_in_process("lerobot-train", *args)  # LeRobot's main() here; its workers are spawned as ever


def _label(schema, raw_root, labelled_root, *flags: str):
    args = [f"--repo_id={schema.repo_id}", f"--root={raw_root}", f"--output_repo_id={schema.repo_id}_rtg",
            f"--output_root={labelled_root}", *flags]
    return label_returns(draccus.parse(LabelReturnsConfig, args=args), progress=False)


def _plan_once(checkpoint, root, repo_id: str, policy_type: str) -> torch.Tensor:
    """One action from the checkpoint on a dataset frame, through the checkpoint's processors."""
    policy = POLICIES[policy_type].from_pretrained(checkpoint)
    preprocessor, postprocessor = make_pre_post_processors(policy.config, pretrained_path=str(checkpoint))
    frame = LeRobotDataset(repo_id, root=root)[3]
    observation = {k: v.unsqueeze(0) for k, v in frame.items() if k.startswith("observation.") and isinstance(v, torch.Tensor)}
    with torch.no_grad():
        return postprocessor(policy.select_action(preprocessor(observation)))


@pytest.mark.parametrize("name", list(SCHEMAS))
def test_a_users_dataset_labels_trains_and_plans(name, tmp_path):
    schema = SCHEMAS[name]
    raw = build(schema, tmp_path / "raw")
    workers = [] if name == "so101" else ["--num_workers=0"]  # LeRobot's 4 spawned workers decode the videos of one schema

    if "next.reward" not in schema.extra and "next.success" not in schema.extra:
        # No return signal at all: Decision Diffuser names what it lacks and the command that adds it ...
        refused = _train(schema, raw, tmp_path / "refused", "decision_diffuser", "--num_workers=0")
        assert refused.returncode == 2, refused.stderr[-3000:]
        last = refused.stderr.strip().splitlines()[-1]
        assert "observation.episode_return" in last and "lerobot-diffuser-label-returns" in last
        # ... and the labeller says how to declare success where the data has no column for it.
        with pytest.raises(MissingColumnError, match=r"successful_episodes"):
            _label(schema, raw, tmp_path / "no_success", "--reward.type=sparse_success")

    labelled = tmp_path / "labelled"
    _label(schema, raw, labelled, *schema.label_flags)
    action_stats = LeRobotDatasetMetadata(f"{schema.repo_id}_rtg", root=labelled).stats["action"]
    low, high = torch.as_tensor(action_stats["min"]), torch.as_tensor(action_stats["max"])
    for policy_type in POLICIES:
        out = tmp_path / f"train_{policy_type}"
        result = _train(schema, labelled, out, policy_type, *workers)
        assert result.returncode == 0, f"{name} {policy_type}\n{result.stderr[-4000:]}"
        checkpoint = out / "checkpoints" / "last" / "pretrained_model"
        config = json.loads((checkpoint / "config.json").read_text())
        assert sorted(k for k in config["input_features"] if "images" in k or k == "observation.image") == sorted(schema.cameras)
        action = _plan_once(checkpoint, labelled, f"{schema.repo_id}_rtg", policy_type)
        assert action.shape == (1, schema.action_dim)
        span = high - low
        assert torch.isfinite(action).all()
        assert ((action >= low - span) & (action <= high + span)).all(), f"{action} outside the data's units [{low}, {high}]"


@pytest.fixture(scope="module")
def pusht_checkpoint(pusht_image_dataset, tmp_path_factory):
    """A decision_diffuser trained on 96x96 frames, without resize_shape."""
    out = tmp_path_factory.mktemp("camera_size") / "train"
    run_cli("lerobot-train", "--policy.type=decision_diffuser", "--dataset.repo_id=local/pusht_scripted",
            f"--dataset.root={pusht_image_dataset}", "--policy.push_to_hub=false", "--policy.device=cpu", "--steps=1",
            "--batch_size=4", "--num_workers=0", "--wandb.enable=false", f"--output_dir={out}", *TINY_POLICY_FLAGS)
    return out / "checkpoints" / "last" / "pretrained_model"


def test_a_camera_of_another_size_is_resized_as_configured_or_refused(pusht_checkpoint, pusht_image_dataset):
    from policy_helpers import current_observation, policy_and_batch

    _, batch, *_ = policy_and_batch("decision_diffuser", pusht_image_dataset, batch_size=1)
    observation = current_observation(batch)
    big = {**observation, "observation.image": torch.nn.functional.interpolate(observation["observation.image"], size=(120, 160))}

    policy = DecisionDiffuserPolicy.from_pretrained(pusht_checkpoint)
    with pytest.raises(PolicyFeatureError) as error:
        policy.select_action(big)
    message = str(error.value)
    assert "120x160" in message and "96x96" in message and "--policy.resize_shape=[96,96]" in message

    # With --policy.resize_shape (LeRobot's encoder resizes every frame), the 120x160 frame plans as
    # the same frame resized beforehand would.
    import torchvision

    from lerobot.configs.policies import PreTrainedConfig

    config = PreTrainedConfig.from_pretrained(pusht_checkpoint)
    config.resize_shape = (96, 96)  # what --policy.resize_shape=[96,96] sets in lerobot-eval
    resized = DecisionDiffuserPolicy.from_pretrained(pusht_checkpoint, config=config)
    torch.manual_seed(0)
    from_big = resized.select_action(big)
    resized.reset()
    torch.manual_seed(0)
    small = {**big, "observation.image": torchvision.transforms.Resize((96, 96))(big["observation.image"])}
    torch.testing.assert_close(from_big, resized.select_action(small))
