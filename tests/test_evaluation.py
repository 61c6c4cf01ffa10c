"""What a user does with lerobot-diffuser-eval: a tiny trained planner next to the built-in baselines,
on a small held-out panel, then replay, resume and Rerun; plus the refusals."""

import json
import signal
import subprocess
import time

import pandas as pd
import pytest
from cli_helpers import BIN, built_once, run_cli, run_in_process, train_args

ENV = ["--env.type=robosuite", "--env.task=ObstacleReach", "--env.obs_type=state"]
ARTIFACT = ("config.json", "seeds.json", "metrics.json", "episodes.parquet", "failures.json", "report.md",
            "success_collision.png", "paths.png")


@pytest.fixture(scope="module")
def reach_checkpoint(tmp_path_factory):
    """A 2-episode ObstacleReach collection (seeds 0, 1) and a diffuser trained on it for 2 steps,
    drawing 3 candidates checked by the collision filter."""
    from lerobot_diffuser.data.collect import CollectConfig, collect
    from lerobot_diffuser.envs import RobosuiteEnvConfig

    def build(base):
        env_config = RobosuiteEnvConfig(task="ObstacleReach", obs_type="state", episode_length=40)
        collect(CollectConfig(env=env_config, episodes=2, repo_id="local/reach_state", root=base / "data"))
        run_cli("lerobot-train", *train_args(
            "diffuser", base / "data", base / "train", 2, "--policy.num_candidates=3",
            "--policy.feasibility.collision=true", repo_id="local/reach_state",
        ))

    return built_once(tmp_path_factory, "reach_checkpoint", build) / "train"


def eval_args(checkpoint, out, *extra):
    return [*ENV, f"--policies={{diffuser: {checkpoint}, mpc: builtin}}", "--seeds=[5,6]", "--max_steps=24",
            "--perturbations=[none, horizon=10]", f"--output_dir={out}", *extra]


def _metrics_without_latency(out):
    rows = json.loads((out / "metrics.json").read_text())["rows"]
    return {k: {m: v for m, v in row.items() if not m.startswith("plan_latency")} for k, row in rows.items()}


@pytest.fixture(scope="module")
def first_run(reach_checkpoint, tmp_path_factory):
    def build(base):
        result = run_cli("lerobot-diffuser-eval", *eval_args(reach_checkpoint, base / "run", "--rerun=true"))
        assert "artifact in" in result.stdout.splitlines()[-1]

    return built_once(tmp_path_factory, "first_run", build) / "run"


def test_artifact_replay_rerun_and_determinism(reach_checkpoint, first_run, tmp_path):
    out = first_run
    for name in ARTIFACT:
        assert (out / name).stat().st_size > 0, name

    config = json.loads((out / "config.json").read_text())
    assert config["checkpoints"]["diffuser"]["sha256"] and config["git_commit"] is not None
    assert config["seeds"] == [5, 6]
    # horizon=10 is not a multiple of 2**len(down_dims)=4 for the tiny U-Net: n/a with the config's reason;
    # and mpc has no horizon at all.
    assert "multiple of" in config["not_applicable"]["diffuser|horizon=10"]
    assert "mpc|horizon=10" in config["not_applicable"]

    trace = pd.read_parquet(out / "episodes.parquet")
    assert set(trace.policy) == {"diffuser", "mpc"} and set(trace.seed) == {5, 6}
    plans = trace[(trace.policy == "diffuser") & trace.planned]
    assert len(plans) and (plans.n_candidates == 3).all()
    # The candidates' spread is recorded at every planning step, and the report says whether it predicts failure.
    assert plans.path_disagreement.notna().all() and (plans.path_disagreement >= 0).all()
    assert trace[trace.policy == "mpc"].path_disagreement.isna().all()
    # The harness handed the planner the live scene: every candidate has a collision verdict.
    assert all(reason != "unchecked" for reasons in plans.candidate_reasons for reason in reasons)
    metrics = json.loads((out / "metrics.json").read_text())["rows"]
    assert metrics["diffuser|none"]["n_episodes"] == 2 and metrics["diffuser|none"]["success_rate"]["low"] is not None
    failures = json.loads((out / "failures.json").read_text())
    assert all(f["label"] in ("perception", "representation", "dynamics", "planning", "control", "data_coverage",
                              "timing", "evaluation") and f["evidence"] for f in failures)
    assert "## Postmortem" in (out / "report.md").read_text()
    # Every perturbed row is n/a, so there is no "Against `none`" comparison to print (not an empty table).
    assert "## Against" not in (out / "report.md").read_text()
    assert "disagreement" in metrics["diffuser|none"] and metrics["mpc|none"]["disagreement"] is None

    # --replay re-renders the report from the artifact alone.
    report = (out / "report.md").read_text()
    (out / "report.md").unlink()
    (out / "metrics.json").unlink()
    run_cli("lerobot-diffuser-eval", f"--replay={out}")
    assert (out / "report.md").read_text() == report

    # The .rrd is valid and holds candidate and chosen plans, read back with rerun's own reader.
    subprocess.run([str(BIN / "rerun"), "rrd", "verify", str(out / "rollouts.rrd")], check=True, capture_output=True)
    from rerun.experimental import RrdReader

    entities = str(RrdReader(str(out / "rollouts.rrd")).store().schema())
    assert "/diffuser/none/seed_5/plan/candidates" in entities
    assert "/diffuser/none/seed_5/plan/chosen" in entities
    assert "/diffuser/none/seed_5/plan/disagreement_m" in entities
    assert "/mpc/none/seed_6/executed_path" in entities

    # The same panel, checkpoint and config give the same metrics (latency is wall-clock, not compared).
    again = tmp_path / "again"
    run_cli("lerobot-diffuser-eval", *eval_args(reach_checkpoint, again))
    assert _metrics_without_latency(again) == _metrics_without_latency(out)


def test_interrupted_run_leaves_an_artifact_and_resume_completes_it(reach_checkpoint, first_run, tmp_path):
    full = first_run
    out = tmp_path / "interrupted"
    process = subprocess.Popen([str(BIN / "lerobot-diffuser-eval"), *eval_args(reach_checkpoint, out)],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 300
    while time.time() < deadline and len(list((out / "parts").glob("*.parquet"))) < 1 and process.poll() is None:
        time.sleep(0.2)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=120)
    if process.returncode != 0:  # it may have finished first on a fast machine
        assert "--resume=true" in stderr.strip().splitlines()[-1]
        assert json.loads((out / "metrics.json").read_text())["rows"]
    run_cli("lerobot-diffuser-eval", *eval_args(reach_checkpoint, out, "--resume=true"))
    assert _metrics_without_latency(out) == _metrics_without_latency(full)

    # A changed config is refused on --resume; an existing folder without either flag too.
    changed = run_in_process("lerobot-diffuser-eval", *eval_args(reach_checkpoint, out, "--resume=true",
                              "--max_steps=10"))
    assert changed.returncode == 2 and "max_steps" in changed.stderr.strip().splitlines()[-1]
    again = run_in_process("lerobot-diffuser-eval", *eval_args(reach_checkpoint, out))
    assert again.returncode == 2 and "--overwrite=true" in again.stderr.strip().splitlines()[-1]


@pytest.mark.parametrize(
    ("flags", "expected"),
    [
        (["--seeds=0:2"], "were used to collect the training data"),
        (["--env.task=Lift"], "observation.environment_state is (6,) in the checkpoint but (7,) in the env"),
        (["--perturbations=[warp_drive]"], "unknown perturbation 'warp_drive'"),
        (["--env.obs_type=pixels_agent_pos", "--env.privileged_state=false"],
         "observation.environment_state (6,) is missing from the env"),
    ],
)
def test_bad_inputs_are_refused_before_any_episode(reach_checkpoint, tmp_path, flags, expected):
    out = tmp_path / "refused"
    base = [a for a in eval_args(reach_checkpoint, out) if not any(a.startswith(f.split("=")[0] + "=") for f in flags)]
    result = run_in_process("lerobot-diffuser-eval", *base, *flags)
    assert result.returncode == 2, result.stderr[-2000:]
    assert expected in result.stderr.strip().splitlines()[-1]
    assert not (out / "parts").exists() or not any((out / "parts").iterdir())


def test_mpc_reaches_the_target_on_most_seeds(tmp_path):
    out = tmp_path / "mpc"
    run_cli("lerobot-diffuser-eval", *ENV, "--policies={mpc: builtin, expert: builtin}", "--seeds=[100,101,102,103]",
            f"--output_dir={out}")
    rows = json.loads((out / "metrics.json").read_text())["rows"]
    assert rows["mpc|none"]["success_rate"]["value"] >= 0.75
    assert rows["expert|none"]["success_rate"]["value"] >= 0.75


def test_edge_grasp_expert_row_and_mpc_not_applicable_with_its_reason(tmp_path):
    out = tmp_path / "edge"
    run_cli("lerobot-diffuser-eval", "--env.type=robosuite", "--env.task=EdgeGrasp", "--env.obs_type=state",
            "--policies={mpc: builtin, expert: builtin}", "--seeds=[100,101]",
            "--perturbations=[none, platform_raise=0.03, obstacle_shift=0.03]", f"--output_dir={out}")
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["rows"]["expert|none"]["success_rate"]["value"] == 1.0
    # The contact change of this task: the oracle still grasps from the taller platform ...
    assert metrics["rows"]["expert|platform_raise=0.03"]["success_rate"]["value"] == 1.0
    # ... and ObstacleReach's is n/a here, with the task it belongs to.
    assert "ObstacleReach" in metrics["not_applicable"]["expert|obstacle_shift=0.03"]
    assert "EdgeGrasp" in metrics["not_applicable"]["mpc|none"]
    assert "mpc" not in {key.split("|")[0] for key in metrics["rows"]}
    assert "| expert | platform_raise=0.03 |" in (out / "report.md").read_text().split("## Against `none`")[1]


def test_pusht_runs_with_the_metrics_it_can_give(pusht_state_dataset, tmp_path):
    """Any env LeRobot makes: pusht has success but no collision signal, so collision metrics are n/a.
    A dataset not collected by us (PushT's scripted episodes): the training-seed check cannot be made,
    and the user is told on the terminal."""
    run_cli("lerobot-train", *train_args("decision_diffuser", pusht_state_dataset, tmp_path / "train", 2))
    out = tmp_path / "eval"
    result = run_cli("lerobot-diffuser-eval", "--env.type=pusht", "--env.obs_type=environment_state_agent_pos",
                     f"--policies={{dd: {tmp_path / 'train'}}}", "--seeds=[7]", "--max_steps=10", f"--output_dir={out}")
    warnings = [line for line in result.stderr.splitlines() if line.startswith("warning: dd: training seeds unknown")]
    assert warnings and "panel disjointness not checked" in warnings[0], result.stderr[-2000:]
    row = json.loads((out / "metrics.json").read_text())["rows"]["dd|none"]
    assert row["n_episodes"] == 1 and row["success_rate"]["value"] is not None
    assert row["collision_rate"]["value"] is None
    assert "pusht" in (out / "report.md").read_text()


def test_one_checkpoint_gives_several_rows_through_policy_flags(reach_checkpoint, tmp_path):
    out = tmp_path / "rows"
    run_cli("lerobot-diffuser-eval", *ENV, f"--policies={{one: {reach_checkpoint}, five: '{reach_checkpoint} --num_candidates=5 --warm_start_timestep=29'}}",
            "--seeds=[5]", "--max_steps=8", "--perturbations=[none, n_action_steps=2]", f"--output_dir={out}")
    steps = pd.read_parquet(out / "episodes.parquet")
    planned = steps[steps["n_candidates"] > 0]
    assert set(planned[planned["policy"] == "one"]["n_candidates"]) == {3}  # the checkpoint's own setting
    assert set(planned[planned["policy"] == "five"]["n_candidates"]) == {5}
    # Each row's settings as its policy was built: the row flag for its policy, the perturbation for its row only.
    rows = json.loads((out / "metrics.json").read_text())["rows"]
    ran = {key: (row["settings"]["num_candidates"], row["settings"]["n_action_steps"], row["settings"]["horizon"])
           for key, row in rows.items()}
    assert ran == {"one|none": (3, 4, 8), "one|n_action_steps=2": (3, 2, 8),
                   "five|none": (5, 4, 8), "five|n_action_steps=2": (5, 2, 8)}
    assert rows["one|none"]["settings"]["num_inference_steps"] == 10  # the default, resolved where the config says none
    # Diffuser's unset warm_start, resolved (on at 10 DDIM steps), and the timestep each row re-noises to.
    assert {key: (row["settings"]["warm_start"], row["settings"]["warm_start_timestep"]) for key, row in rows.items()} == {
        "one|none": (True, 39), "one|n_action_steps=2": (True, 39), "five|none": (True, 29), "five|n_action_steps=2": (True, 29)}
    report = (out / "report.md").read_text().split("## Settings that ran")[1]
    assert "| five | n_action_steps=2 | horizon 8, n_action_steps 2, num_inference_steps 10, num_candidates 5," in report
    assert json.loads((out / "config.json").read_text())["checkpoints"]["five"]["overrides"] == ["--num_candidates=5", "--warm_start_timestep=29"]

    bad = run_in_process("lerobot-diffuser-eval", *ENV, f"--policies={{x: '{reach_checkpoint} --warp_drive=1'}}",
                          "--seeds=[5]", f"--output_dir={tmp_path / 'bad'}")
    assert bad.returncode == 2 and "x: --warp_drive is not a field of the checkpoint's DiffuserConfig" in bad.stderr.strip().splitlines()[-1]


def test_episodes_in_several_processes_give_the_same_artifact(reach_checkpoint, first_run, tmp_path):
    """--workers=2: jobs (policy x perturbation) run in two processes; the metrics are those of one."""
    out = tmp_path / "parallel"
    run_cli("lerobot-diffuser-eval", *eval_args(reach_checkpoint, out, "--workers=2"))
    assert _metrics_without_latency(out) == _metrics_without_latency(first_run)
    assert json.loads((out / "config.json").read_text())["not_applicable"].keys() == \
        json.loads((first_run / "config.json").read_text())["not_applicable"].keys()
    refused = run_in_process("lerobot-diffuser-eval", *eval_args(reach_checkpoint, tmp_path / "x", "--workers=2",
                              "--rerun=true"))
    assert refused.returncode == 2 and "--rerun=true writes one recording" in refused.stderr.strip().splitlines()[-1]


def test_lerobot_eval_steps_two_async_robosuite_envs(reach_checkpoint, tmp_path):
    """`lerobot-eval --eval.batch_size=2` with LeRobot's default async vector env (forkserver processes):
    our env config pickles into them and registers its gym ids there."""
    out = tmp_path / "lerobot_eval"
    run_cli("lerobot-eval", f"--policy.path={reach_checkpoint / 'checkpoints' / 'last' / 'pretrained_model'}", *ENV,
            "--env.episode_length=10", "--eval.n_episodes=2", "--eval.batch_size=2", "--policy.device=cpu",
            f"--output_dir={out}")
    assert json.loads((out / "eval_info.json").read_text())["overall"]["n_episodes"] == 2
