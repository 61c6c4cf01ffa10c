"""What a user does: lerobot-train both planners on a LeRobotDataset, resume, and lerobot-eval on pusht."""

import json
import subprocess

import pytest
from cli_helpers import BIN, eval_args, run_cli, train_args
from safetensors.torch import load_file

# Both planners from the camera, and Decision Diffuser state-only (its settings chosen from the features
# differ there). Diffuser state-only trains and resumes in tests/test_ema.py and goes through
# lerobot-eval on pusht's state in tests/test_lerobot_defaults.py::test_lerobot_eval_with_two_envs.
CASES = [
    ("diffuser", "pusht_image_dataset", "pixels_agent_pos"),
    ("decision_diffuser", "pusht_image_dataset", "pixels_agent_pos"),
    ("decision_diffuser", "pusht_state_dataset", "environment_state_agent_pos"),
]


@pytest.mark.parametrize(("policy_type", "dataset_fixture", "obs_type"), CASES)
def test_train_resume_and_eval(policy_type, dataset_fixture, obs_type, request, tmp_path):
    dataset_root = request.getfixturevalue(dataset_fixture)
    out = tmp_path / "train"
    # Candidates and a feasibility filter from the command line, saved with the checkpoint and used by lerobot-eval.
    feasibility = [
        "--policy.num_candidates=2",
        "--policy.feasibility.max_state_velocity=1000000",
        "--policy.feasibility.rate_state_dims=[0,1]",  # pusht's agent position
    ]
    run_cli("lerobot-train", *train_args(policy_type, dataset_root, out, 2, *feasibility))

    checkpoint = out / "checkpoints" / "last" / "pretrained_model"
    config = json.loads((checkpoint / "config.json").read_text())
    assert config["type"] == policy_type
    assert (checkpoint / "model.safetensors").exists()
    assert config["num_candidates"] == 2 and config["feasibility"]["max_state_velocity"] == 1e6
    assert (checkpoint / "policy_preprocessor.json").exists()
    # The returns-to-go label is a condition, never an observation that the processor normalises.
    assert "observation.return_to_go" not in config["input_features"]
    assert "observation.return_to_go" in config["condition_features"]
    if policy_type == "decision_diffuser":  # the checkpoint knows what its target_return means
        assert config["return_spec"]["type"] == "dataset"
        assert config["return_normalisation"]["range"] == [0.0, 1.0]
        # The settings chosen from the features when the policy was made are the ones recorded.
        chosen = (config["guidance_weight"], config["inverse_dynamics_state_noise"])
        assert chosen == ((3.0, 0.0) if dataset_fixture == "pusht_state_dataset" else (1.2, 0.0))
        train_config = json.loads((checkpoint / "train_config.json").read_text())["policy"]
        assert (train_config["guidance_weight"], train_config["inverse_dynamics_state_noise"]) == chosen

    # --resume=true continues from the saved step to the new --steps.
    before = load_file(checkpoint / "model.safetensors")
    run_cli(
        "lerobot-train",
        f"--config_path={checkpoint / 'train_config.json'}",
        "--resume=true",
        "--steps=4",
        "--save_freq=2",
    )
    assert (out / "checkpoints" / "000004" / "pretrained_model" / "model.safetensors").exists()
    after = load_file(out / "checkpoints" / "last" / "pretrained_model" / "model.safetensors")
    assert any(not (before[k] == after[k]).all() for k in before), "resuming trained nothing"

    # A real closed-loop rollout in LeRobot's pusht simulator.
    eval_dir = tmp_path / "eval"
    run_cli("lerobot-eval", *eval_args(checkpoint, eval_dir, "--env.type=pusht", f"--env.obs_type={obs_type}"))
    info = json.loads((eval_dir / "eval_info.json").read_text())
    assert info["overall"]["n_episodes"] == 1


def test_decision_diffuser_on_unlabelled_dataset_names_the_key_and_the_command(tmp_path):
    from lerobot_diffuser.pusht_data import collect_pusht

    root = tmp_path / "unlabelled"
    collect_pusht(root, episodes=1, max_steps=10, with_images=False)
    result = subprocess.run([str(BIN / "lerobot-train"), *train_args("decision_diffuser", root, tmp_path / "out", 2)],
                            capture_output=True, text=True, timeout=600)
    # One line at the end, exit status 2, as for a bad flag: no traceback from inside LeRobot.
    assert result.returncode == 2, result.stderr[-3000:]
    last = result.stderr.strip().splitlines()[-1]
    assert last.startswith("error: decision_diffuser conditions on `observation.episode_return`, which the dataset lacks")
    assert "lerobot-diffuser-label-returns" in last
    assert "Traceback" not in result.stderr


def test_push_to_hub_goes_through_lerobot(pusht_state_dataset, tmp_path):
    """--policy.push_to_hub=true is LeRobot's own flag and check (we add no Hub code): it needs a repo id."""
    with pytest.raises(AssertionError) as error:
        run_cli(
            "lerobot-train",
            *[a for a in train_args("diffuser", pusht_state_dataset, tmp_path / "out", 2) if "push_to_hub" not in a],
            "--policy.push_to_hub=true",
        )
    assert "repo_id" in str(error.value)
