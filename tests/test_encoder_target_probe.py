"""experiments/2026-12-20-camera-target-reading/encoder_target_probe.py: whether a camera planner's embedding holds a label."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest
import torch
from policy_helpers import policy_and_batch


SCRIPT = Path(__file__).resolve().parents[1] / "experiments" / "2026-12-20-camera-target-reading" / "encoder_target_probe.py"


def load_script():
    """Import the experiment's script (not a package) from its file."""
    spec = importlib.util.spec_from_file_location("encoder_target_probe", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_probe_scores_a_readable_label_near_one_and_an_absent_one_near_zero():
    probe = load_script()
    rng = np.random.default_rng(0)
    labels = rng.normal(size=(400, 2))
    features = np.stack([2.0 * labels[:, 0] + 0.05 * rng.normal(size=400), rng.normal(size=400), np.ones(400)], axis=1)
    train = np.arange(400) % 4 != 0
    scores = probe.ridge_r2(features, labels, train, {"held out": ~train, "none": np.zeros(400, bool)}, alpha=1.0)
    readable, absent = scores["held out"]
    assert readable > 0.99 and abs(absent) < 0.1
    assert all(np.isnan(scores["none"]))  # too few frames to score: not a number, not a zero


def saved_camera_checkpoint(folder: Path, dataset: Path) -> Path:
    torch.manual_seed(0)
    policy, _, preprocessor, postprocessor, _ = policy_and_batch("decision_diffuser", dataset, n_obs_steps=1)
    for item in (policy, preprocessor, postprocessor):
        item.save_pretrained(folder)
    return folder


def test_a_real_checkpoint_and_dataset_give_one_row_per_feature_set(pusht_image_dataset, tmp_path, capsys):
    probe = load_script()
    checkpoint = saved_camera_checkpoint(tmp_path / "dd", pusht_image_dataset)
    out = tmp_path / "probe.json"
    # The label is the agent's own position: the state part of the embedding must give it back
    # (it is the normalised state, linear in it), which checks that the parts are sliced right.
    probe.main(["--policy", str(checkpoint), "--dataset", str(pusht_image_dataset), "--label_key", "observation.state",
                "--label_names", "x,y", "--every", "1", "--alpha", "0.001", "--reference_steps", "2", "--json", str(out)])
    table = capsys.readouterr().out
    import json

    rows = {row["features"]: row for row in json.loads(out.read_text())}
    assert set(rows) == {"image", "cameras", "state", "cameras, trained for the label (2 steps)"}
    assert rows["state"]["dim"] == 2 and rows["image"]["dim"] == rows["cameras"]["dim"] > 0
    assert rows["cameras, trained for the label (2 steps)"]["dim"] == rows["cameras"]["dim"]
    assert min(rows["state"]["r2"]["all"]) > 0.99
    assert set(rows["state"]["r2"]) == {"all", "first"}  # two label columns: no distance to a target
    assert "| dd | image |" in table and "| dd | state | 2 |" in table


def test_refusals_are_one_line(pusht_image_dataset, pusht_state_dataset, tmp_path, capsys):
    probe = load_script()
    checkpoint = saved_camera_checkpoint(tmp_path / "dd", pusht_image_dataset)
    cases = [
        (["--label_key", "observation.environment_state"], "has no 'observation.environment_state'"),
        (["--label_key", "observation.state", "--label_names", "x,z"], "['z'] are not among"),
        (["--label_key", "observation.state", "--every", "0"], "--every must be a positive integer"),
        (["--label_key", "observation.state", "--reference_steps", "-1"], "--reference_steps must be 0"),
        (["--label_key", "observation.state", "--label_names", "x,y", "--reference_steps", "1", "--reference_cameras", "sideview"],
         "--dataset has no ['observation.images.sideview']"),
        (["--label_key", "observation.state", "--labels", str(tmp_path)], "is not a LeRobotDataset"),
    ]
    for extra, expected in cases:
        with pytest.raises(SystemExit) as exit_info:
            probe.main(["--policy", str(checkpoint), "--dataset", str(pusht_image_dataset), *extra])
        assert exit_info.value.code == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and expected in err[0], err
    state_only = tmp_path / "state_dd"
    torch.manual_seed(0)
    policy, _, preprocessor, postprocessor, _ = policy_and_batch("decision_diffuser", pusht_state_dataset, n_obs_steps=1)
    for item in (policy, preprocessor, postprocessor):
        item.save_pretrained(state_only)
    with pytest.raises(SystemExit):
        probe.main(["--policy", str(state_only), "--dataset", str(pusht_state_dataset), "--label_key", "observation.state",
                    "--label_names", "x,y"])
    assert "reads no camera" in capsys.readouterr().err
