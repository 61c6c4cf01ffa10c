"""experiments/2026-12-18-head-for-noisy-sensors/swap_inverse_dynamics.py: one Decision Diffuser's planner with another's head."""

import json
from pathlib import Path

import pytest
import torch
from cli_helpers import load_benchmark
from policy_helpers import current_observation, policy_and_batch

from lerobot_diffuser.policies.decision_diffuser.modeling_decision_diffuser import DecisionDiffuserPolicy


def load_script():
    return load_benchmark("experiments/2026-12-18-head-for-noisy-sensors/swap_inverse_dynamics.py")


def saved_checkpoint(folder: Path, dataset: Path, seed: int):
    torch.manual_seed(seed)
    policy, batch, preprocessor, postprocessor, _ = policy_and_batch("decision_diffuser", dataset)
    for item in (policy, preprocessor, postprocessor):
        item.save_pretrained(folder)
    return policy, batch


def test_a_checkpoint_gets_another_ones_head_and_keeps_the_rest(pusht_state_dataset, tmp_path, capsys):
    swap = load_script()
    planner, batch = saved_checkpoint(tmp_path / "a", pusht_state_dataset, seed=1)
    head, _ = saved_checkpoint(tmp_path / "b", pusht_state_dataset, seed=2)
    swap.main(["--planner", str(tmp_path / "a"), "--head", str(tmp_path / "b"), "--output", str(tmp_path / "ab")])

    composed = DecisionDiffuserPolicy.from_pretrained(tmp_path / "ab")
    mine, theirs, base = composed.state_dict(), head.state_dict(), planner.state_dict()
    swapped = [k for k in mine if ".inverse_dynamics." in k]
    assert swapped and any(k.startswith("ema.") for k in swapped)  # the weight average's copy too
    assert all(torch.equal(mine[k], theirs[k]) and not torch.equal(mine[k], base[k]) for k in swapped)
    assert all(torch.equal(mine[k], base[k]) for k in mine if k not in swapped)
    record = json.loads((tmp_path / "ab" / "composed_from.json").read_text())
    assert record["head"] == str(tmp_path / "b") and sorted(record["swapped"]) == sorted(swapped)

    # Same seed, same plan (A's U-Net), other actions (B's head on that plan).
    planner.eval(), composed.eval()
    observation = current_observation(batch)
    torch.manual_seed(5)
    ours = composed.predict_action_chunk(observation)
    torch.manual_seed(5)
    base_actions = planner.predict_action_chunk(observation)
    assert (composed.last_plan.candidate_states == planner.last_plan.candidate_states).all()
    assert not torch.equal(ours, base_actions)

    # Nothing is overwritten (one line, exit status 2); different data is refused.
    with pytest.raises(SystemExit) as exit_info:
        swap.main(["--planner", str(tmp_path / "a"), "--head", str(tmp_path / "b"), "--output", str(tmp_path / "ab")])
    assert exit_info.value.code == 2 and "exists" in capsys.readouterr().err
    stats = next(p for p in (tmp_path / "b").glob("*normalizer*.safetensors"))
    from safetensors.torch import load_file, save_file

    tensors = load_file(stats)
    key = next(iter(tensors))
    tensors[key] = tensors[key] + 1
    save_file(tensors, stats)
    with pytest.raises(SystemExit):
        swap.main(["--planner", str(tmp_path / "a"), "--head", str(tmp_path / "b"), "--output", str(tmp_path / "ab2")])
    assert "not trained on the same data" in capsys.readouterr().err
    assert not (tmp_path / "ab2").exists()
