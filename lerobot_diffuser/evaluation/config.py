"""`lerobot-diffuser-eval` settings: one draccus dataclass, every field documented (shown by --help).

    lerobot-diffuser-eval --config_path=configs/eval/obstacle_reach_4000_hold_headline.yaml
    lerobot-diffuser-eval --env.type=robosuite --env.task=ObstacleReach \\
        --policies='{dd: CKPT_DIR, diffuser: CKPT_DIR, dp: CKPT_DIR, mpc: builtin, expert: builtin}' \\
        --seeds=test --perturbations='[none, obs_noise=0.02, action_delay=2]' --output_dir=OUT
    lerobot-diffuser-eval --replay=OUT

Kept free of torch, robosuite and MuJoCo imports so that `--help` and argument errors are instant.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from lerobot.envs.configs import EnvConfig

from lerobot_diffuser.config_checks import check_finite
from lerobot_diffuser.envs.configs import RobosuiteEnvConfig
from lerobot_diffuser.errors import EvaluationError
from lerobot_diffuser.evaluation.panel import parse_seed_panel
from lerobot_diffuser.evaluation.perturbations import parse_perturbation

BUILTIN = "builtin"
BUILTIN_POLICIES = ("mpc", "expert")


@dataclass
class MPCConfig:
    """The built-in `mpc` baseline: cross-entropy-method MPC over action sequences (see baselines.py)."""

    # Planned control steps per plan (default 30: about 37 cm of travel at full speed).
    horizon: int = 30
    # Steps per piece of the piecewise-constant action sequences (default 5).
    knot_steps: int = 5
    # Action sequences sampled per CEM iteration (default 256).
    samples: int = 256
    # CEM iterations per plan (default 4).
    iterations: int = 4
    # Lowest-cost sequences refitted per iteration (default 24).
    elites: int = 24
    # Planned actions executed before replanning (default 2).
    execute_steps: int = 2
    # Initial std of the sampled actions, in action units (default 0.6).
    action_std: float = 0.6
    # Cost of one planned step in contact with the obstacle, in metres of target distance (default 5.0).
    collision_cost: float = 5.0
    # Extra clearance in metres that the model counts as contact (default 0.01).
    collision_margin: float = 0.01

    def __post_init__(self):
        check_finite(self, "--mpc.")


@dataclass
class ExpertBaselineConfig:
    """The built-in `expert` oracle row: the scripted expert with privileged scene geometry."""

    # Mode -> probability; default: only the modes that keep clear of the obstacle (over and around).
    proportions: dict[str, float] | None = None
    # Gaussian noise on each position command, in action units (default 0.0: a clean oracle).
    noise_std: float = 0.0

    def __post_init__(self):
        check_finite(self, "--expert.")


@dataclass
class FailureRulesConfig:
    """Thresholds of the failure-label rules (evaluation/failures.py)."""

    # Distance (state units: metres in robosuite) between the observed and the chosen plan's position
    # beyond which execution "left the plan" (default 0.03).
    tracking_tolerance: float = 0.03
    # Drift of the planned environment state (target/obstacle) from the observed one that counts as a
    # wrong scene representation (default 0.05).
    representation_tolerance: float = 0.05
    # Fraction of the training data's range by which an observation may leave it before it counts as
    # outside the data (default 0.1).
    data_range_margin: float = 0.1
    # A plan slower than this (ms) is a timing failure; None = only the policy's own latency budget (default None).
    latency_budget_ms: float | None = None

    def __post_init__(self):
        check_finite(self, "--failure.")


@dataclass
class EvalConfig:
    """Flags of lerobot-diffuser-eval (closed-loop evaluation over one shared seed panel)."""

    # The task: any --env.type LeRobot can make (robosuite tasks and pusht are tested); default robosuite ObstacleReach.
    env: EnvConfig = field(default_factory=RobosuiteEnvConfig)
    # Row name -> LeRobot checkpoint folder (pretrained_model, or a lerobot-train output_dir) with optional policy flags for this row ("PATH --num_candidates=16"), or "builtin" for mpc / expert. With --config_path these rows are added to the file's (a row of the same name replaces the file's; draccus merges the two): to run fewer rows, write a config with only those.
    policies: dict[str, str] = field(default_factory=dict)
    # Seed panel: "test" (1000000:1000050), "validation" (2000000:2000050), "A:B", or a list "[1,5,9]" (default test).
    seeds: str = "test"
    # Run even where panel seeds were used to collect a checkpoint's training data (a diagnostic: how a planner does on its own demonstrations); the report says which rows and seeds, and such an artifact is no held-out result (default false).
    allow_training_seeds: bool = False
    # Perturbations, each applied to every policy: none, obs_noise=S, action_delay=K, n_action_steps=K, horizon=H,
    # denoising_steps=N, obstacle_shift=M, obstacle_scale=F, platform_raise=M, distractor (default [none]).
    perturbations: list[str] = field(default_factory=lambda: ["none"])
    # Artifact folder (config.json, seeds.json, metrics.json, episodes.parquet, failures.json, report.md, plots).
    output_dir: Path | None = None
    # Also write rollouts.rrd (Rerun): camera, states, actions, every candidate plan coloured by verdict (default false).
    rerun: bool = False
    # Continue an interrupted run in output_dir (same config and checkpoints), skipping finished episodes (default false).
    resume: bool = False
    # Replace an existing output_dir (default false).
    overwrite: bool = False
    # Re-render report.md, metrics and plots of an existing artifact folder from its files alone; nothing is run.
    replay: Path | None = None
    # Torch device for LeRobot policies (default cpu).
    device: str = "cpu"
    # Processes that run episodes at once, one (policy, perturbation) job each; the artifact is the same as with one (default 1).
    workers: int = 1
    # Torch threads per process: a planner's numbers, and so a closed loop, differ in the last bits with the thread count, so it is fixed; None = torch's default (default 1).
    torch_threads: int | None = 1
    # Steps per episode; None = the env's own limit (--env.episode_length) (default None).
    max_steps: int | None = None
    # Episodes drawn in the two path plots per policy (default 2).
    plot_episodes: int = 2
    # Built-in MPC baseline settings.
    mpc: MPCConfig = field(default_factory=MPCConfig)
    # Built-in expert baseline settings.
    expert: ExpertBaselineConfig = field(default_factory=ExpertBaselineConfig)
    # Failure-label rule thresholds.
    failure: FailureRulesConfig = field(default_factory=FailureRulesConfig)

    def __post_init__(self):
        check_finite(self)
        if self.replay is not None:
            return
        if not self.policies:
            raise EvaluationError(
                "--policies is empty; pass row names and checkpoints, e.g. "
                "--policies='{dd: outputs/train/dd/checkpoints/last/pretrained_model, mpc: builtin}'."
            )
        for name, source in self.policies.items():
            # A row's name is part of its file names (parts/<row>__<perturbation>__<seed>.parquet) and of its
            # metrics keys (<row>|<perturbation>): letters, digits, '.', '-' and single '_' only.
            if not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9._-]*", str(name)) or "__" in str(name):
                raise EvaluationError(
                    f"--policies: row name {name!r} is not a plain name; use letters, digits, '.', '-' and single "
                    f"'_' (it names the row's files), e.g. {re.sub(r'[^A-Za-z0-9.-]+', '_', str(name)).strip('_') or 'row1'!r}."
                )
            if source == BUILTIN and name not in BUILTIN_POLICIES:
                raise EvaluationError(
                    f"--policies: {name}: builtin is only available for {', '.join(BUILTIN_POLICIES)}; "
                    f"give {name} a checkpoint folder instead."
                )
        if self.output_dir is None:
            raise EvaluationError("--output_dir is required (the artifact folder), e.g. --output_dir=outputs/eval/run1.")
        if self.resume and self.overwrite:
            raise EvaluationError("--resume=true and --overwrite=true contradict each other; pass only one.")
        if self.max_steps is not None and self.max_steps < 1:
            raise EvaluationError(f"--max_steps={self.max_steps} must be at least 1 (or null for the env's limit).")
        if self.torch_threads is not None and self.torch_threads < 1:
            raise EvaluationError(f"--torch_threads={self.torch_threads} must be at least 1 (or null for torch's default).")
        if self.workers < 1:
            raise EvaluationError(f"--workers={self.workers} must be at least 1.")
        if self.workers > 1 and self.rerun:
            raise EvaluationError(
                "--rerun=true writes one recording from one process; run it with --workers=1, or drop --rerun."
            )
        if self.plot_episodes < 0:
            raise EvaluationError(f"--plot_episodes={self.plot_episodes} must be >= 0.")
        # Parse now so that a typo stops the command before any checkpoint is loaded.
        parse_seed_panel(self.seeds)
        names = [parse_perturbation(p).name for p in self.perturbations]
        if len(set(names)) != len(names) or not names:
            raise EvaluationError(f"--perturbations={self.perturbations} must be a non-empty list without repeats.")
