"""The weight average both papers plan with: advanced by lerobot-train, saved, planned with, resumed."""

import dataclasses

import torch
from cli_helpers import run_cli, train_args
from policy_helpers import current_observation, policy_and_batch
from safetensors.torch import load_file
from torch import nn

from lerobot_diffuser.policies.common.ema import WeightAverage
from lerobot_diffuser.policies.diffuser.modeling_diffuser import DiffuserPolicy

EMA = "ema.averaged."


def test_average_copies_during_warm_up_then_decays():
    model = nn.Linear(1, 1, bias=False)
    model.config = None
    average = WeightAverage(model, decay=0.75, start_step=2)
    for value in (1.0, 2.0):
        model.weight.data.fill_(value)
        average.update(model)
        assert average.averaged.weight.item() == value  # warm-up: a plain copy
    model.weight.data.fill_(6.0)
    average.update(model)
    assert average.averaged.weight.item() == 0.75 * 2.0 + 0.25 * 6.0
    assert int(average.num_updates) == 3 and not average.averaged.weight.requires_grad


def test_policy_plans_with_the_average_once_it_has_one(pusht_state_dataset):
    policy, batch, *_ = policy_and_batch("diffuser", pusht_state_dataset, ema_start_step=0, ema_decay=0.5)
    assert policy.planning_model is policy.model  # never updated (e.g. a custom training loop)
    policy.update()
    assert policy.planning_model is policy.ema.averaged
    assert sum(p.numel() for p in policy.get_optim_params()) == sum(p.numel() for p in policy.model.parameters())
    policy.config.num_candidates = 3  # settings changed on the policy reach the averaged model
    policy.eval()
    policy.predict_action_chunk(current_observation(batch))
    assert policy.last_plan.num_candidates == 3


def _planning_chunk(policy, observation):
    torch.manual_seed(3)
    return policy.predict_action_chunk(observation)


def test_lerobot_train_saves_the_average_plans_with_it_and_resumes_it(pusht_state_dataset, tmp_path):
    out = tmp_path / "train"
    decay = 0.9
    ema_flags = [f"--policy.ema_decay={decay}", "--policy.ema_start_step=0", "--policy.optimizer_lr=0.01"]
    run_cli("lerobot-train", *train_args("diffuser", pusht_state_dataset, out, 2, *ema_flags))
    checkpoint = out / "checkpoints" / "000002" / "pretrained_model"
    saved = load_file(checkpoint / "model.safetensors")
    assert int(saved["ema.num_updates"]) == 2  # one update per optimiser step
    trained = {k: v for k, v in saved.items() if k.startswith("model.")}
    averaged = {k: saved[EMA + k[len("model."):]] for k in trained}
    assert any(not torch.equal(trained[k], averaged[k]) for k in trained)

    # from_pretrained plans with the averaged weights: the same plans as the trained-weights policy
    # given the averaged weights by hand.
    policy = DiffuserPolicy.from_pretrained(checkpoint)
    assert policy.planning_model is policy.ema.averaged
    plain = DiffuserPolicy.from_pretrained(checkpoint, config=dataclasses.replace(policy.config, ema_decay=None))
    assert plain.ema is None and plain.planning_model is plain.model
    _, batch, *_ = policy_and_batch("diffuser", pusht_state_dataset, batch_size=2)
    observation = current_observation(batch)
    with_trained_weights = _planning_chunk(plain, observation)
    plain.model.load_state_dict({k[len(EMA):]: v for k, v in saved.items() if k.startswith(EMA)})
    with_averaged_weights = _planning_chunk(plain, observation)
    assert torch.equal(_planning_chunk(policy, observation), with_averaged_weights)
    assert not torch.equal(with_trained_weights, with_averaged_weights)

    # --resume continues the average: ema_4 = d^2 ema_2 + d (1 - d) w_3 + (1 - d) w_4, exactly. A
    # restarted average would have started from the step-2 trained weights instead of ema_2.
    run_cli("lerobot-train", f"--config_path={checkpoint / 'train_config.json'}", "--resume=true", "--steps=4", "--save_freq=1")
    step_3, step_4 = (load_file(out / "checkpoints" / f"00000{s}" / "pretrained_model" / "model.safetensors") for s in (3, 4))
    assert int(step_4["ema.num_updates"]) == 4
    for key in trained:
        recent = decay * (1 - decay) * step_3[key] + (1 - decay) * step_4[key]
        resumed_average = step_4[EMA + key[len("model."):]]
        torch.testing.assert_close(resumed_average, decay**2 * averaged[key] + recent, rtol=1e-5, atol=1e-6)
    restarted = [decay**2 * trained[k] + decay * (1 - decay) * step_3[k] + (1 - decay) * step_4[k] for k in trained]
    assert any(not torch.allclose(step_4[EMA + k[len("model."):]], r, atol=1e-6) for k, r in zip(trained, restarted))
