"""`make demo` as a newcomer runs it, at a size that checks every step's command line (not the scores).

About 1.5 minutes on 2 cores: three `lerobot-train` runs at LeRobot's default data-loader workers, each
paying LeRobot's import and its workers' start. `make demo-cameras` (the same steps with the camera
flags) is not run here: its policies' camera paths are trained and evaluated by test_train_eval_cli."""

import os
import subprocess
import sys


def test_make_demo_runs_every_step_and_prints_the_table(tmp_path):
    out = tmp_path / "demo"
    command = [sys.executable, "-m", "lerobot_diffuser.demo", f"--output_dir={out}", "--episodes=2", "--steps=2",
               "--seeds=1", "--episode_length=20"]
    result = subprocess.run(command, capture_output=True, text=True, env={**os.environ, "HF_HUB_OFFLINE": "1"})
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    table = result.stdout.split("demo finished in", 1)[1]
    for policy in ("diffuser", "decision_diffuser", "diffusion", "mpc", "expert"):
        assert f"\n{policy} " in table, table
    # What the demo says it wrote is there: the artifact, its Rerun recording, the checkpoints.
    for path in ("eval/report.md", "eval/metrics.json", "eval/rollouts.rrd", "obstacle_reach_rtg/meta/info.json",
                 "train_decision_diffuser/checkpoints/last/pretrained_model/config.json"):
        assert (out / path).is_file(), path
    # Every training ran at LeRobot's default data-loader workers (the demo never pins --num_workers).
    assert "--num_workers" not in result.stdout
    assert "pipeline check" not in result.stdout  # said by the camera demo only
