"""experiments/2026-12-20-camera-target-reading/plan_target_error.py: where a row's plans end against where the target is."""

import importlib.util
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from cli_helpers import run_cli


SCRIPT = Path(__file__).resolve().parents[1] / "experiments" / "2026-12-20-camera-target-reading" / "plan_target_error.py"


def load_script():
    """Import the experiment's script (not a package) from its file."""
    spec = importlib.util.spec_from_file_location("plan_target_error", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def trace_row(seed: int, step: int, position, target, plan: list | None, success: bool) -> dict:
    """One step of a harness trace, with only the columns the script reads."""
    return {
        "policy": "dd", "perturbation": "none", "seed": seed, "step": step,
        "state": np.concatenate([position, [0.0]]),
        "scene": json.dumps({"target_pos": np.asarray(target).tolist()}), "planned": plan is not None,
        "plan_positions": json.dumps([np.asarray(p).tolist() for p in plan]) if plan is not None else "[]",
        "success": success,
    }


def write_artifact(folder: Path, follows: tuple[float, float, float], seeds=range(12)) -> Path:
    """Episodes whose plans on the approach end at mean + follows * (target - mean) per axis; the
    plans made far from the target (and after success) end elsewhere and must not count."""
    rng = np.random.default_rng(0)
    mean, rows = np.array([0.09, 0.0, 0.86]), []
    for seed in seeds:
        target = mean + rng.uniform(-0.03, 0.03, size=3)
        end = mean + np.asarray(follows) * (target - mean)
        succeeds = seed % 3 != 0
        for step, (distance, planned, success) in enumerate([(0.3, True, False), (0.05, True, False), (0.04, False, False),
                                                             (0.02, True, succeeds), (0.01, succeeds, succeeds)]):
            far = step == 0 or step == 4
            plan = [[0.0, 0.0, 0.0], end + (5.0 if far else 0.0)] if planned else None
            rows.append(trace_row(seed, step, target + [distance, 0.0, 0.0], target, plan, success))
    folder.mkdir()
    pd.DataFrame(rows).to_parquet(folder / "episodes.parquet")
    return folder


def test_the_slope_says_which_axes_the_plans_follow(tmp_path, capsys):
    script = load_script()
    artifact = write_artifact(tmp_path / "run", follows=(0.0, 1.0, 0.5))
    script.main(["--artifact", str(artifact), "--json"])
    (record,) = json.loads(capsys.readouterr().out)["plan_ends"]
    assert record["episodes"] == 12
    assert record["slope_x"] == pytest.approx(0.0, abs=1e-9)
    assert record["slope_y"] == pytest.approx(1.0)
    assert record["slope_z"] == pytest.approx(0.5)
    assert record["mae_y_cm"] == pytest.approx(0.0, abs=1e-9) and record["mae_x_cm"] > 0.5
    # Seeds 0, 3, 6, 9 never succeed: their ends against their targets, in centimetres.
    assert sorted(record["failed"]) == ["0", "3", "6", "9"]


def test_it_reads_a_real_artifact(tmp_path, capsys):
    """The columns the script reads are the harness's: an ObstacleReach run of the built-in MPC."""
    out = tmp_path / "mpc"
    run_cli("lerobot-diffuser-eval", "--env.type=robosuite", "--env.task=ObstacleReach", "--env.obs_type=state",
            "--policies={mpc: builtin}", "--seeds=[100,101,102]", "--max_steps=60", f"--output_dir={out}")
    script = load_script()
    script.main(["--artifact", str(out), "--json"])
    report = json.loads(capsys.readouterr().out)
    (record,) = report["plan_ends"]
    assert record["policy"] == "mpc" and record["episodes"] >= 1
    (following,) = report["following"]
    assert following["policy"] == "mpc" and following["plans"] >= 1


@pytest.mark.parametrize(("flags", "expected"), [
    (["--artifact", "{missing}"], "has no episodes.parquet"),
    (["--artifact", "{run}", "--perturbation", "obs_noise=0.01"], "is not in"),
    (["--artifact", "{run}", "--radius", "0"], "must be positive"),
    (["--artifact", "{run}", "--target_key", "goal"], "is not in the scene"),
    (["--artifact", "{old}"], "has no column plan_positions"),
])
def test_bad_inputs_are_refused_in_one_line(tmp_path, capsys, flags, expected):
    script = load_script()
    run = write_artifact(tmp_path / "run", follows=(1.0, 1.0, 1.0), seeds=range(3))
    old = tmp_path / "old"
    old.mkdir()
    pd.read_parquet(run / "episodes.parquet").drop(columns=["plan_positions"]).to_parquet(old / "episodes.parquet")
    argv = [f.format(missing=tmp_path / "nothing", run=run, old=old) for f in flags]
    with pytest.raises(SystemExit) as exit_:
        script.main(argv)
    assert exit_.value.code == 2
    assert expected in capsys.readouterr().err.strip().splitlines()[-1]


def write_following_artifact(folder: Path, gains: tuple[float, float, float], seeds=range(6)) -> Path:
    """Episodes that replan every 2 steps: near the target each step moves the robot by `gains` x the
    plan's step per axis; the plan made far from the target (step 0) and the one after success (step 6)
    are followed exactly and must not count."""
    rng = np.random.default_rng(1)
    target, rows = np.array([0.09, 0.0, 0.86]), []
    for seed in seeds:
        position = target + [0.3, 0.0, 0.0]
        for step in range(9):
            if step == 2:
                position = target + [0.05, 0.0, 0.0]  # arrived near the target
            planned = step % 2 == 0
            if planned:
                plan_step = rng.uniform(-0.01, 0.01, size=3)
                plan = [position + k * plan_step for k in range(3)]
                follows = np.asarray(gains) if 2 <= step < 6 else np.ones(3)
            rows.append(trace_row(seed, step, position, target, plan if planned else None, step >= 6))
            position = position + follows * plan_step
    folder.mkdir()
    pd.DataFrame(rows).to_parquet(folder / "episodes.parquet")
    return folder


def test_the_gain_says_which_axes_the_executed_steps_follow(tmp_path, capsys):
    script = load_script()
    artifact = write_following_artifact(tmp_path / "run", gains=(1.0, 0.5, 0.0))
    script.main(["--artifact", str(artifact), "--json"])
    (record,) = json.loads(capsys.readouterr().out)["following"]
    # Plans at steps 2 and 4 are near the target and before success; step 0's is far, step 6's after success.
    assert record["plans"] == 12 and record["steps_per_plan"] == 2.0
    assert record["gain_x"] == pytest.approx(1.0)
    assert record["gain_y"] == pytest.approx(0.5)
    assert record["gain_z"] == pytest.approx(0.0, abs=1e-9)
    assert record["executed_step_cm"] < record["planned_step_cm"]
    assert record["miss_cm"] > 0.0
