"""An evaluation that cannot silently measure the wrong thing: the seed panel is the one written,
training seeds are refused along the README's own path (collect, label, train, evaluate), damaged
inputs are named in one line before anything is written, SIGTERM leaves what Ctrl-C leaves, and
non-finite or mistyped settings are refused."""

import dataclasses
import json
import math
import os
import shutil
import signal
import subprocess
import time
import typing
from pathlib import Path

import pytest
from cli_helpers import BIN, LEROBOT_COMMANDS, OWN_COMMANDS, run_cli, run_in_process, train_args

from lerobot_diffuser.errors import EvaluationError
from lerobot_diffuser.evaluation.config import ExpertBaselineConfig, FailureRulesConfig, MPCConfig
from lerobot_diffuser.evaluation.panel import parse_seed_panel, raw_seed_spec

ENV = ["--env.type=robosuite", "--env.task=ObstacleReach", "--env.obs_type=state"]


def run(command: str, *args: str, timeout: int = 600) -> tuple[subprocess.CompletedProcess, list[str]]:
    """A command's result and its stderr lines: ours and LeRobot's train and eval in this process
    (`run_in_process`; what each installed script does as a process, tests/test_cli_errors.py), any
    other as a subprocess."""
    if command in OWN_COMMANDS or command in LEROBOT_COMMANDS:
        result = run_in_process(command, *args)
        return result, result.stderr.strip().splitlines()
    result = subprocess.run([str(BIN / command), *args], capture_output=True, text=True, timeout=timeout)
    return result, result.stderr.strip().splitlines()


def assert_one_line_error(result: subprocess.CompletedProcess, lines: list[str], *fragments: str) -> None:
    output = f"--- stdout\n{result.stdout[-3000:]}\n--- stderr\n{result.stderr[-3000:]}"
    assert result.returncode == 2, output
    errors = [line for line in lines if line.startswith("error:")]
    assert len(errors) == 1 and lines[-1] == errors[0], output
    assert "Traceback" not in result.stderr, output
    for fragment in fragments:
        assert fragment in errors[0], output


# --- 1. seed panels as written -------------------------------------------------------------------


@pytest.mark.parametrize(
    ("argv", "expected"),
    [
        (["--seeds=2:5"], "2:5"),
        (["--seeds", "2:5"], "2:5"),
        (["--seeds=1:2", "--seeds=5:2"], "5:2"),  # argparse keeps the last
        (["--seeds=[3, 7]"], "[3, 7]"),
        ([], None),
    ],
)
def test_the_seed_flag_is_read_as_written(argv, expected):
    assert raw_seed_spec(argv, None) == expected


def test_a_config_files_seeds_are_read_as_written(tmp_path):
    config = tmp_path / "eval.yaml"
    config.write_text("seeds: 2:5\npolicies: {expert: builtin}\n")
    assert raw_seed_spec([], str(config)) == "2:5"
    config.write_text("seeds: [1, 60]\n")
    assert raw_seed_spec([], str(config)) == "[1,60]"
    assert raw_seed_spec(["--seeds=7"], str(config)) == "7"  # the command line wins, as in draccus


def test_panels_parse_every_documented_form_and_refuse_empty_or_reversed_ranges():
    assert parse_seed_panel("2:5") == [2, 3, 4]
    assert parse_seed_panel("[3,7,11]") == [3, 7, 11]
    assert parse_seed_panel("125") == [125]
    assert parse_seed_panel("test")[0] == 1_000_000 and len(parse_seed_panel("validation")) == 50
    for bad in ("5:2", "3:3", "[]", "[1, 1]", "-1:2", "a:b"):
        with pytest.raises(EvaluationError, match="is not a seed panel"):
            parse_seed_panel(bad)
    with pytest.raises(EvaluationError, match="quote it"):
        parse_seed_panel(125)  # what draccus hands over for an unquoted 2:5


@pytest.mark.parametrize("name", ["dd/new", "dd__old", "a|b", "_x", "my row"])
def test_a_row_name_that_would_name_files_wrongly_is_refused(name, tmp_path):
    from lerobot_diffuser.evaluation.config import EvalConfig

    with pytest.raises(EvaluationError, match=r"row name .* is not a plain name.*e\.g\."):
        EvalConfig(policies={name: "outputs/train/x"}, output_dir=tmp_path / "out")
    EvalConfig(policies={"dd_new.v2-b": "outputs/train/x"}, output_dir=tmp_path / "out")


def test_the_command_runs_the_panel_written_and_prints_it(tmp_path):
    out = tmp_path / "expert"
    result = run_cli("lerobot-diffuser-eval", *ENV, "--policies={expert: builtin}", "--seeds=2:5", "--max_steps=2",
                     f"--output_dir={out}")
    assert json.loads((out / "seeds.json").read_text())["seeds"] == [2, 3, 4]
    assert "--seeds=2:5: 3 seeds, first 2, last 4" in result.stdout

    config = tmp_path / "eval.yaml"
    config.write_text(f"seeds: 2:5\npolicies: {{expert: builtin}}\nmax_steps: 2\noutput_dir: {tmp_path / 'from_file'}\n")
    run_cli("lerobot-diffuser-eval", *ENV, f"--config_path={config}")
    assert json.loads((tmp_path / "from_file" / "seeds.json").read_text())["seeds"] == [2, 3, 4]

    result, lines = run("lerobot-diffuser-eval", *ENV, "--policies={expert: builtin}", "--seeds=5:2",
                        f"--output_dir={tmp_path / 'reversed'}")
    assert_one_line_error(result, lines, "--seeds='5:2' is not a seed panel")
    assert not (tmp_path / "reversed").exists()


# --- 2. training seeds refused along collect -> label -> train -> evaluate ----------------------


@pytest.fixture(scope="module")
def labelled_checkpoint(tmp_path_factory):
    """The README's path: a 2-episode ObstacleReach collection (seeds 0, 1), its labelled copy, and
    a tiny diffuser trained on the copy for 2 steps."""
    base = tmp_path_factory.mktemp("chain")
    run_cli("lerobot-diffuser-collect", "--env.task=ObstacleReach", "--env.obs_type=state", "--env.episode_length=30",
            "--episodes=2", "--repo_id=local/reach", f"--root={base / 'raw'}")
    run_cli("lerobot-diffuser-label-returns", "--repo_id=local/reach", f"--root={base / 'raw'}",
            "--output_repo_id=local/reach_rtg", f"--output_root={base / 'rtg'}", "--reward.type=composite",
            "--reward.success_bonus=1.0", "--reward.time_penalty=0.01", "--reward.collision_penalty=0.5")
    run_cli("lerobot-train", *train_args("diffuser", base / "rtg", base / "train", 2, "--policy.num_candidates=2",
                                         repo_id="local/reach_rtg"))
    return base


def test_the_labelled_copy_records_its_collection(labelled_checkpoint):
    source = json.loads((labelled_checkpoint / "rtg" / "meta" / "returns.json").read_text())["source"]
    assert Path(source["root"]) == (labelled_checkpoint / "raw").resolve()
    assert source["collection"]["episode_seeds"] == [0, 1]
    assert source["collection"]["record"]["task"] == "ObstacleReach"
    assert "seeds 0-1" in (labelled_checkpoint / "rtg" / "README.md").read_text()


def test_evaluating_on_a_training_seed_is_refused_even_after_the_collection_moved(labelled_checkpoint, tmp_path):
    checkpoint = labelled_checkpoint / "train"
    result, lines = run("lerobot-diffuser-eval", *ENV, f"--policies={{diffuser: {checkpoint}}}", "--seeds=[1, 9]",
                        f"--output_dir={tmp_path / 'refused'}")
    assert_one_line_error(result, lines, "1 panel seeds (1) were used to collect the training data of diffuser",
                          "--allow_training_seeds=true")
    assert not (tmp_path / "refused").exists()

    # The labelled copy carries the seeds itself: moving the raw collection away changes nothing.
    moved = labelled_checkpoint / "raw_moved"
    (labelled_checkpoint / "raw").rename(moved)
    try:
        result, lines = run("lerobot-diffuser-eval", *ENV, f"--policies={{diffuser: {checkpoint}}}", "--seeds=0:2",
                            f"--output_dir={tmp_path / 'refused'}")
        assert_one_line_error(result, lines, "2 panel seeds (0, 1)", "collection record in")
    finally:
        moved.rename(labelled_checkpoint / "raw")


def test_a_diagnostic_on_training_seeds_runs_only_when_asked_and_says_so(labelled_checkpoint, tmp_path):
    checkpoint, out = labelled_checkpoint / "train", tmp_path / "diagnostic"
    result = run_cli("lerobot-diffuser-eval", *ENV, f"--policies={{diffuser: {checkpoint}}}", "--seeds=[1, 9]",
                     "--max_steps=3", "--allow_training_seeds=true", f"--output_dir={out}")
    said = "1 panel seeds (1) were used to collect the training data of diffuser"
    assert f"warning: {said}" in result.stderr and "not a held-out result" in result.stderr, result.stderr[-2000:]
    report = (out / "report.md").read_text()
    assert f"- note: {said}" in report and "--allow_training_seeds=true" in report
    assert sorted(json.loads((out / "seeds.json").read_text())["seeds"]) == [1, 9]


# --- 3, 4. damaged inputs named in one line ------------------------------------------------------


def test_a_truncated_checkpoint_is_named_before_anything_is_written(labelled_checkpoint, tmp_path):
    damaged = tmp_path / "damaged"
    shutil.copytree(labelled_checkpoint / "train" / "checkpoints" / "last" / "pretrained_model", damaged)
    weights = damaged / "model.safetensors"
    weights.write_bytes(weights.read_bytes()[: weights.stat().st_size // 2])
    out = tmp_path / "eval"
    result, lines = run("lerobot-diffuser-eval", *ENV, f"--policies={{diffuser: {damaged}, mpc: builtin}}",
                        "--seeds=[5]", f"--output_dir={out}")
    assert_one_line_error(result, lines, f"--policies: diffuser: {weights} is not a readable safetensors file",
                          f"the checkpoint at {damaged} is damaged")
    assert not out.exists()


def test_replay_of_a_damaged_artifact_and_bad_config_files_end_in_one_line(tmp_path):
    out = tmp_path / "artifact"
    run_cli("lerobot-diffuser-eval", *ENV, "--policies={expert: builtin}", "--seeds=[3]", "--max_steps=2",
            f"--output_dir={out}")
    trace = out / "episodes.parquet"
    trace.write_bytes(trace.read_bytes()[:-64])
    result, lines = run("lerobot-diffuser-eval", f"--replay={out}")
    assert_one_line_error(result, lines, f"{trace} is not a readable parquet file", "--resume=true")

    for name, text, fragment in [
        ("empty.yaml", "", "is empty"),
        ("broken.yaml", "seeds: [1, 2\n", "is not valid YAML"),
        ("list.yaml", "- seeds\n", "holds a list, not a mapping of flags"),
    ]:
        path = tmp_path / name
        path.write_text(text)
        result, lines = run("lerobot-diffuser-eval", f"--config_path={path}")
        assert_one_line_error(result, lines, f"--config_path={path} {fragment}")
    result, lines = run("lerobot-diffuser-eval", f"--config_path={tmp_path / 'missing.yaml'}")
    assert_one_line_error(result, lines, "is not a file")


# --- 5. SIGTERM is an interrupt ------------------------------------------------------------------


def _terminate_after_first_part(command: list[str], ready) -> subprocess.CompletedProcess:
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 300
    while time.time() < deadline and not ready() and process.poll() is None:
        time.sleep(0.2)
    sent = f"SIGTERM sent after {time.time() - deadline + 300:.1f} s, ready={ready()}, running={process.poll() is None}"
    process.send_signal(signal.SIGTERM)
    stdout, stderr = process.communicate(timeout=120)
    return subprocess.CompletedProcess(command, process.returncode, stdout, f"[test] {sent}\n{stderr}")


def test_sigterm_leaves_a_valid_artifact_that_resume_completes(tmp_path):
    out = tmp_path / "terminated"
    # 20 episodes: one parquet per finished episode, the signal goes at the first, 19 are left to resume.
    args = [*ENV, "--policies={expert: builtin}", "--seeds=3:23", "--max_steps=40", f"--output_dir={out}"]
    result = _terminate_after_first_part([str(BIN / "lerobot-diffuser-eval"), *args],
                                         lambda: len(list((out / "parts").glob("*.parquet"))) >= 1)
    assert result.returncode != 0, f"finished before the signal: give it more seeds\n{result.stderr[-1500:]}"
    assert "holds a valid artifact of the finished episodes" in result.stderr.strip().splitlines()[-1], result.stderr[-2000:]
    rows = json.loads((out / "metrics.json").read_text())["rows"]
    assert 1 <= rows["expert|none"]["n_episodes"] < 20
    run_cli("lerobot-diffuser-eval", *args, "--resume=true")
    assert json.loads((out / "metrics.json").read_text())["rows"]["expert|none"]["n_episodes"] == 20


def test_sigterm_in_the_collector_keeps_the_finished_episodes(tmp_path):
    root = tmp_path / "ds"
    args = ["--env.obs_type=state", "--env.episode_length=30", "--episodes=20", f"--root={root}"]  # the signal at the first
    episodes = root / "meta" / "collection_episodes.jsonl"
    result = _terminate_after_first_part([str(BIN / "lerobot-diffuser-collect"), *args],
                                         lambda: episodes.exists() and episodes.read_text().count("\n") >= 1)
    assert result.returncode != 0, f"finished before the signal: give it more episodes\n{result.stderr[-1500:]}"
    last = result.stderr.strip().splitlines()[-1]
    assert "complete episodes" in last and "--resume=true" in last, result.stderr[-2000:]
    run_cli("lerobot-diffuser-collect", *args, "--resume=true")
    assert json.loads((root / "meta" / "info.json").read_text())["total_episodes"] == 20


def test_an_interrupt_inside_a_simulator_step_is_raised_when_the_step_returns():
    """Python runs a signal handler wherever the interpreter is; raised inside numba's controller
    call (robosuite's OSC) it became a SystemError and lost the interrupt (seen in CI). Inside a
    held section the interrupt waits for the section to end; a second one is raised at once."""
    from lerobot_diffuser.signals import interrupt_on_sigterm, interrupts_held

    previous = {s: signal.getsignal(s) for s in (signal.SIGTERM, signal.SIGINT)}
    try:
        interrupt_on_sigterm()
        reached = []
        with pytest.raises(KeyboardInterrupt):
            with interrupts_held():
                os.kill(os.getpid(), signal.SIGTERM)
                for _ in range(1000):  # the handler runs here, in Python code inside the section
                    reached.append(1)
                reached.append("end of the step")
        assert reached[-1] == "end of the step"
        with pytest.raises(KeyboardInterrupt), interrupts_held():
            os.kill(os.getpid(), signal.SIGTERM)
            sum(range(1000))
            os.kill(os.getpid(), signal.SIGTERM)  # a second interrupt does not wait
            sum(range(1000))
            pytest.fail("the second interrupt was held")
        with pytest.raises(KeyboardInterrupt):  # outside a section: at once, as before
            os.kill(os.getpid(), signal.SIGTERM)
            sum(range(1000))
        with interrupts_held():  # nothing pending: nothing raised
            pass
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


# --- 6. non-finite settings ----------------------------------------------------------------------


def _our_configs():
    from test_cli_errors import OUR_CONFIGS

    from lerobot_diffuser.evaluation.config import EvalConfig

    return [*OUR_CONFIGS, EvalConfig, MPCConfig, ExpertBaselineConfig, FailureRulesConfig]


def _float_fields(config_class) -> list[str]:
    types = typing.get_type_hints(config_class)
    names = []
    for f in dataclasses.fields(config_class):
        hint = types[f.name]
        args = typing.get_args(hint)
        if hint is float or float in args or any(float in typing.get_args(a) for a in args):
            names.append(f.name)
    return names


# The configs that need other fields set before their own checks run.
_REQUIRED = {"LabelReturnsConfig": {"repo_id": "local/x"}, "SynthesizeConfig": {"policy_path": "x", "repo_id": "local/x", "root": "x"},
             "MetaworldCollectConfig": {"task": "reach-v3", "repo_id": "local/x", "root": "x"},
             "MetaworldBenchmarkConfig": {"task": "reach-v3"}}


@pytest.mark.parametrize("config_class", [c for c in _our_configs() if _float_fields(c)], ids=lambda c: c.__name__)
def test_every_float_field_refuses_nan_and_infinity(config_class):
    from lerobot_diffuser.returns.specs import DatasetReward

    required = dict(_REQUIRED.get(config_class.__name__, {}))
    if config_class.__name__ == "LabelReturnsConfig":
        required["reward"] = DatasetReward()
    for name in _float_fields(config_class):
        default = getattr(config_class(**required), name)
        bad = [math.nan] * len(default) if isinstance(default, (list, tuple)) and default else math.inf
        # A field with a sentence of its own for a bad value (the labeller's discount) may say it its way.
        with pytest.raises(ValueError, match=rf"{name}=.* (is not a finite number|expected a discount in)"):
            config_class(**required, **{name: bad})


def test_lerobot_train_refuses_a_nan_guide_scale(pusht_state_dataset, tmp_path):
    out = tmp_path / "train"
    result, lines = run("lerobot-train", *train_args("diffuser", pusht_state_dataset, out, 2, "--policy.guide_scale=nan"))
    assert_one_line_error(result, lines, "--policy.guide_scale=nan is not a finite number")
    assert not out.exists()


# --- 7. a mistyped row flag ---------------------------------------------------------------------


def test_a_mistyped_row_flag_names_the_nearest_field(labelled_checkpoint, tmp_path):
    checkpoint = labelled_checkpoint / "train"
    result, lines = run("lerobot-diffuser-eval", *ENV, f"--policies={{x: '{checkpoint} --num_candidatez=2'}}",
                        "--seeds=[5]", f"--output_dir={tmp_path / 'bad'}")
    assert_one_line_error(result, lines, "--policies: x: --num_candidatez is not a field of the checkpoint's "
                                         "DiffuserConfig; did you mean --num_candidates?")
    assert "(2)" not in result.stderr
    result, lines = run("lerobot-diffuser-eval", *ENV, f"--policies={{x: '{checkpoint} --feasibility.colision=true'}}",
                        "--seeds=[5]", f"--output_dir={tmp_path / 'bad'}")
    assert_one_line_error(result, lines, "did you mean --feasibility.collision?")
    result, lines = run("lerobot-diffuser-eval", *ENV, f"--policies={{x: '{checkpoint} --num_candidates=0'}}",
                        "--seeds=[5]", f"--output_dir={tmp_path / 'bad'}")
    assert_one_line_error(result, lines, "`num_candidates` must be >= 1, got 0.")
    assert not (tmp_path / "bad").exists()
