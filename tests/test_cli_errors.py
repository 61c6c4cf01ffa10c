"""A newcomer's mistakes, one per command: each ends with one `error:` sentence as the last line,
exit status 2, no traceback and nothing written; the logs say each thing once; every flag of our
configs has help text. One case per console script runs the installed script in a process of its own,
as the user does; the others call its `main()` in this process (`run_in_process`, through the same
`sys.excepthook` that ends the script): a process of its own pays LeRobot's import, about 10 s of CPU."""

import dataclasses
import io
import os
import subprocess
import typing
from contextlib import redirect_stdout
from pathlib import Path

import numpy as np
import pytest
from cli_helpers import BIN, LEROBOT_COMMANDS, OWN_COMMANDS, run_in_process
from draccus.utils import is_choice_type

from lerobot_diffuser.data.check import DatasetDamagedError, check_dataset_files
from lerobot_diffuser.data.collect import CollectConfig
from lerobot_diffuser.data.experts import ExpertConfig
from lerobot_diffuser.data.metaworld_collect import MetaworldCollectConfig
from lerobot_diffuser.data.synthesize import SynthesizeConfig
from lerobot_diffuser.envs.configs import MetaworldEvalConfig, RobosuiteEnvConfig
from lerobot_diffuser.evaluation.config import EvalConfig, ExpertBaselineConfig, FailureRulesConfig, MPCConfig
from lerobot_diffuser.evaluation.metaworld_benchmark import MetaworldBenchmarkConfig
from lerobot_diffuser.feasibility.config import FeasibilityConfig
from lerobot_diffuser.policies.common.configuration_planner import PlannerConfig
from lerobot_diffuser.policies.decision_diffuser.configuration_decision_diffuser import DecisionDiffuserConfig
from lerobot_diffuser.policies.diffuser.configuration_diffuser import DiffuserConfig
from lerobot_diffuser.returns.label import LabelReturnsConfig
from lerobot_diffuser.returns.specs import CompositeReward, DatasetReward, SparseSuccessReward
from lerobot_diffuser.robots import RobosuiteExpertConfig, RobosuitePandaConfig


def run_command(
    command: str, *args: str, home: Path, cwd: Path | None = None, process: bool = False
) -> tuple[subprocess.CompletedProcess, list[str]]:
    """The command's result and stderr lines. `process=True` (one test per console script here, and any
    script `run_in_process` does not know): the installed script in a process of its own, which is what
    ends in one line through `sys.excepthook`; otherwise its `main()` in this process, through the same hook."""
    if not process and (command in OWN_COMMANDS or command in LEROBOT_COMMANDS):
        result = run_in_process(command, *args)
        return result, result.stderr.strip().splitlines()
    env = {**os.environ, "HF_LEROBOT_HOME": str(home / "hf_lerobot_home")}
    result = subprocess.run([str(BIN / command), *args], capture_output=True, text=True, timeout=300, env=env, cwd=cwd)
    return result, result.stderr.strip().splitlines()


def assert_one_line_error(result: subprocess.CompletedProcess, lines: list[str], sentence: str) -> None:
    output = f"--- stdout\n{result.stdout[-3000:]}\n--- stderr\n{result.stderr[-3000:]}"
    assert result.returncode == 2, output
    assert lines and lines[-1] == f"error: {sentence}", output
    assert "Traceback" not in result.stderr, output


@pytest.fixture(scope="module")
def tiny_dataset(tmp_path_factory) -> Path:
    """A two-episode state-only LeRobotDataset with a reward column."""
    from lerobot.datasets import LeRobotDataset

    root = tmp_path_factory.mktemp("data") / "tiny"
    scalar = {"dtype": "float32", "shape": (1,), "names": None}
    features = {
        "observation.state": {"dtype": "float32", "shape": (2,), "names": None},
        "action": {"dtype": "float32", "shape": (2,), "names": None},
        "next.reward": scalar,
    }
    dataset = LeRobotDataset.create("local/tiny", fps=10, features=features, root=root, use_videos=False)
    for _ in range(2):
        for _ in range(3):
            dataset.add_frame(
                {
                    "observation.state": np.zeros(2, np.float32),
                    "action": np.zeros(2, np.float32),
                    "next.reward": np.ones(1, np.float32),
                    "task": "reach",
                }
            )
        dataset.save_episode()
    dataset.finalize()
    return root


def test_a_crop_that_lerobot_would_replace_after_a_resize_is_refused(tmp_path):
    # DiffusionConfig (our planners' base) derives the crop from crop_ratio once resize_shape is set.
    result, lines = run_command(
        "lerobot-train", "--policy.type=decision_diffuser", "--policy.resize_shape=[96,96]", "--policy.crop_shape=[84,84]",
        "--dataset.repo_id=local/x", f"--dataset.root={tmp_path / 'data'}", f"--output_dir={tmp_path / 'out'}", home=tmp_path)
    assert_one_line_error(result, lines, (
        "--policy.crop_shape=[84, 84] is not used with --policy.resize_shape=[96, 96]: the crop is resize_shape times "
        "--policy.crop_ratio (1.0, no crop). Pass --policy.crop_ratio instead, e.g. 0.875."))


def test_lerobot_train_prints_the_policy_configs_own_message(tmp_path):
    result, lines = run_command(
        "lerobot-train", "--policy.type=diffuser", "--policy.horizon=15", "--dataset.repo_id=local/x",
        f"--dataset.root={tmp_path / 'data'}", f"--output_dir={tmp_path / 'out'}", home=tmp_path,
        process=True,
    )
    assert_one_line_error(
        result, lines,
        "`horizon` (15) must be a multiple of 2**len(down_dims) = 8 (the U-Net halves the time axis 3 times for "
        "down_dims=(64, 128, 256)). Use e.g. --policy.horizon=8 or fewer --policy.down_dims.",
    )
    # LeRobot builds its dataset config twice while parsing, and picks a video decoder each time.
    assert len([line for line in lines if "torchcodec" in line]) <= 1, result.stderr
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(
    ("command", "args", "sentence"),
    [
        ("lerobot-train", ["--policy.type=decision_diffuser", "--policy.train_value=maybe"],
         "--policy.train_value: 'maybe' is not true or false; pass one, e.g. --policy.train_value=false (the default)."),
        ("lerobot-train", ["--policy.type=diffuser", "--policy.down_dims=abc"],
         "--policy.down_dims: 'abc' is not a list of integers; pass one, e.g. --policy.down_dims=[64,128,256] (the default)."),
        ("lerobot-train", ["--policy.type=decision_diffuser", "--policy.n_action_steps=all"],
         "--policy.n_action_steps: 'all' is not an integer or null; pass one, e.g. --policy.n_action_steps=null (the default)."),
        ("lerobot-diffuser-collect", ["--episodes=many"],
         "--episodes: 'many' is not an integer; pass one, e.g. --episodes=EPISODES_DEFAULT (the default)."),
    ],
)
def test_a_value_of_the_wrong_type_names_the_flag_its_type_and_default(tmp_path, command, args, sentence):
    from lerobot_diffuser.data.collect import CollectConfig

    if command == "lerobot-train":
        args = [*args, "--dataset.repo_id=local/x", f"--dataset.root={tmp_path / 'data'}", f"--output_dir={tmp_path / 'out'}"]
    else:
        args = [*args, f"--root={tmp_path / 'out'}"]
    result, lines = run_command(command, *args, home=tmp_path)
    assert_one_line_error(result, lines, sentence.replace("EPISODES_DEFAULT", str(CollectConfig.episodes)))
    assert not (tmp_path / "out").exists()


def test_lerobot_s_own_policies_keep_lerobot_s_parse_errors(tmp_path):
    """A guest: the sentence above is for our configs; LeRobot's Diffusion Policy keeps LeRobot's message."""
    result, _ = run_command("lerobot-train", "--policy.type=diffusion", "--policy.horizon=abc", "--dataset.repo_id=local/x",
                            f"--dataset.root={tmp_path / 'data'}", f"--output_dir={tmp_path / 'out'}", home=tmp_path)
    assert result.returncode != 0 and "Couldn't parse 'abc' into an int" in result.stderr
    assert "is not an integer; pass one" not in result.stderr


@pytest.mark.parametrize(
    ("flag", "sentence"),
    [
        ("--episodes=0", "--episodes=0 must be at least 1."),
        ("--env.task=PickPlace", "--env.task='PickPlace' is not supported; expected one of EdgeGrasp, Lift, ObstacleReach."),
        ("--env.type=pusht", "argument --env.type: invalid choice: 'pusht' (choose from 'robosuite')"),
    ],
)
def test_collect_bad_flag(tmp_path, flag, sentence):
    result, lines = run_command("lerobot-diffuser-collect", flag, f"--root={tmp_path / 'ds'}", home=tmp_path)
    assert_one_line_error(result, lines, sentence)
    assert not (tmp_path / "ds").exists()


def test_synthesize_without_a_checkpoint_names_the_folder_it_needs(tmp_path):
    # The installed script, in a process of its own (its one-line exit is the point).
    result, lines = run_command("lerobot-diffuser-synthesize", f"--policy_path={tmp_path / 'nothing'}", "--repo_id=local/x",
                                f"--root={tmp_path / 'x'}", home=tmp_path, process=True)
    assert_one_line_error(result, lines, f"--policy_path={tmp_path / 'nothing'}: expected a checkpoint folder holding "
                          "config.json (e.g. outputs/train/NAME/checkpoints/last/pretrained_model).")
    assert not (tmp_path / "x").exists()


@pytest.mark.parametrize("flag, sentence", [
    ("--episodes=0", "--episodes=0: expected a positive number."),
    ("--episode_length=abc", "--episode_length: 'abc' is not an integer; pass one, e.g. --episode_length=40 (the default)."),
])
def test_synthesize_bad_flag(tmp_path, flag, sentence):
    result, lines = run_command("lerobot-diffuser-synthesize", "--policy_path=x", "--repo_id=local/x", f"--root={tmp_path / 'x'}",
                                flag, home=tmp_path)
    assert_one_line_error(result, lines, sentence)


def test_collect_metaworld_bad_flag(tmp_path):
    # The installed script, in a process of its own (its one-line exit is the point).
    result, lines = run_command("lerobot-diffuser-collect-metaworld", "--task=reach-v3", "--repo_id=local/x",
                                f"--root={tmp_path / 'x'}", "--action_noise=-1", home=tmp_path, process=True)
    assert_one_line_error(result, lines, "--action_noise=-1.0: expected a standard deviation >= 0.")
    assert not (tmp_path / "x").exists()


def test_metaworld_runner_bad_flag(tmp_path):
    result, lines = run_command("lerobot-diffuser-metaworld", "--task=push-v2", f"--output_dir={tmp_path / 'x'}", home=tmp_path)
    assert_one_line_error(result, lines, (
        "--task=push-v2: not a Meta-World task of this LeRobot; expected one of its 50 names, e.g. assembly-v3, basketball-v3, "
        "bin-picking-v3 (lerobot/envs/metaworld_config.json lists them)."))
    assert not (tmp_path / "x").exists()
    result, lines = run_command("lerobot-diffuser-metaworld", "--task=reach-v3", f"--output_dir={tmp_path / 'x'}",
                                f"--join={tmp_path / 'results.json'}", home=tmp_path)
    assert_one_line_error(result, lines, (
        f"--join={tmp_path / 'results.json'}: expected the results.json of an earlier lerobot-diffuser-metaworld run (with "
        "its config and rows); check the path."))
    assert not (tmp_path / "x").exists()  # refused before the run's folder is made
    # draccus reads a list flag as YAML, where an unquoted item with brackets is a nested list gone wrong
    result, lines = run_command("lerobot-diffuser-metaworld", "--task=reach-v3", "--train_args=[--policy.down_dims=[16,32]]",
                                home=tmp_path)
    assert_one_line_error(result, lines, (
        "--train_args=[--policy.down_dims=[16,32]]: not a value YAML can read (expected ',' or ']', but got '['); quote each "
        "list item that holds brackets or commas, e.g. '[\"--policy.down_dims=[16,32]\"]'."))


def test_policy_server_bad_flag(tmp_path):
    # LeRobot's server module writes a logs/ folder into the working directory.
    result, lines = run_command("lerobot-diffuser-policy-server", "--port=abc", home=tmp_path, cwd=tmp_path)
    assert_one_line_error(result, lines, "`port`: Couldn't parse 'abc' into an int (ValueError: invalid literal for int() with base 10: 'abc')")


def test_collect_root_that_is_a_file(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    result, lines = run_command("lerobot-diffuser-collect", f"--root={tmp_path / 'notes.txt'}", home=tmp_path, process=True)
    assert_one_line_error(
        result, lines,
        f"--root={tmp_path / 'notes.txt'} is a file; the dataset needs a folder. Pass a new folder or one holding a dataset.",
    )
    assert (tmp_path / "notes.txt").read_text() == "mine"


def test_lerobot_eval_prints_the_feasibility_configs_own_message(tmp_path):
    checkpoint = tmp_path / "checkpoint"
    checkpoint.mkdir()
    DiffuserConfig(device="cpu")._save_pretrained(checkpoint)
    result, lines = run_command(
        "lerobot-eval", f"--policy.path={checkpoint}", "--env.type=robosuite", "--policy.feasibility.fallback=hold",
        f"--output_dir={tmp_path / 'eval'}", home=tmp_path, process=True,
    )
    assert_one_line_error(
        result, lines,
        "--policy.feasibility.fallback=hold needs --policy.feasibility.hold_action=[...] (the action that holds "
        "position for your controller, e.g. zeros for a delta controller).",
    )
    assert not (tmp_path / "eval").exists()


def test_label_returns_without_reward_type_lists_the_choices(tiny_dataset, tmp_path):
    result, lines = run_command(
        "lerobot-diffuser-label-returns", "--repo_id=local/tiny", f"--root={tiny_dataset}",
        f"--output_root={tmp_path / 'out'}", home=tmp_path, process=True,
    )
    assert_one_line_error(result, lines, "--reward.type is required: one of dataset, sparse_success, composite.")
    assert not (tmp_path / "out").exists()


def test_label_returns_on_a_truncated_parquet_file_names_it(tiny_dataset, tmp_path):
    import shutil

    broken = tmp_path / "broken"
    shutil.copytree(tiny_dataset, broken)
    data_file = next((broken / "data").glob("*/*.parquet"))
    data_file.write_bytes(data_file.read_bytes()[:-100])
    result, lines = run_command(
        "lerobot-diffuser-label-returns", "--repo_id=local/tiny", f"--root={broken}", "--reward.type=dataset",
        f"--output_root={tmp_path / 'out'}", home=tmp_path,
    )
    assert_one_line_error(
        result, lines,
        f"{data_file} is not a readable parquet file (Parquet magic bytes not found in footer): the dataset at "
        f"{broken} is damaged. Download it again (remove the folder and leave --root out to fetch it from the Hub) "
        "or record it again.",
    )
    assert not (tmp_path / "out").exists()


def test_damaged_datasets_are_named_with_the_file(tiny_dataset, tmp_path):
    import json
    import shutil

    assert check_dataset_files(tiny_dataset)["total_frames"] == 6

    def damaged(change) -> str:
        root = tmp_path / f"case{len(list(tmp_path.iterdir()))}"
        shutil.copytree(tiny_dataset, root)
        change(root)
        with pytest.raises(DatasetDamagedError) as error:
            check_dataset_files(root)
        return str(error.value).replace(str(root), "ROOT")

    def rewrite_info(root, **changes):
        info = json.loads((root / "meta/info.json").read_text())
        (root / "meta/info.json").write_text(json.dumps({**info, **changes}))

    assert damaged(lambda r: (r / "meta/info.json").write_text("{not json")).startswith(
        "ROOT/meta/info.json is not valid JSON (Expecting property name enclosed in double quotes: line 1 column 2 (char 1))"
    )
    assert damaged(lambda r: rewrite_info(r, total_frames=7)).startswith(
        "ROOT/meta/info.json says 7 frames but data/ holds 6: the dataset at ROOT is damaged."
    )
    assert "codebase_version v2.1" in damaged(lambda r: rewrite_info(r, codebase_version="v2.1"))
    assert damaged(lambda r: next((r / "data").glob("*/*.parquet")).unlink()).startswith(
        "ROOT/data/chunk-000/file-000.parquet is missing (meta/episodes refers to it)"
    )
    assert damaged(lambda r: (r / "meta/tasks.parquet").unlink()).startswith("ROOT/meta/tasks.parquet is missing")


def test_logs_say_each_thing_once(tmp_path):
    """A collection imports robosuite (whose logger used to print every warning twice)."""
    result = subprocess.run(
        [str(BIN / "lerobot-diffuser-collect"), "--episodes=1", "--env.obs_type=state", "--env.episode_length=2",
         f"--root={tmp_path / 'ds'}"],
        capture_output=True, text=True, timeout=300, env={**os.environ, "HF_LEROBOT_HOME": str(tmp_path)},
    )
    assert result.returncode == 0, result.stderr[-3000:]
    lines = [line for line in result.stderr.splitlines() if line.strip() and "it/s" not in line and "s/it" not in line]
    assert len(lines) == len(set(lines)), result.stderr
    assert "Traceback" not in result.stderr and "robosuite_models" not in result.stderr


# --- help -------------------------------------------------------------------------------------

OUR_CONFIGS = [
    DiffuserConfig, DecisionDiffuserConfig, FeasibilityConfig, RobosuiteEnvConfig, CollectConfig, ExpertConfig,
    LabelReturnsConfig, DatasetReward, SparseSuccessReward, CompositeReward, RobosuitePandaConfig, RobosuiteExpertConfig,
    SynthesizeConfig, MetaworldCollectConfig, MetaworldEvalConfig, MetaworldBenchmarkConfig,
]


def _own_fields(config_class) -> list[str]:
    """Flags declared by a class of this package (the rest are LeRobot's); nested configs have their own."""
    types = typing.get_type_hints(config_class)
    names = []
    for f in dataclasses.fields(config_class):
        owner = next(k for k in config_class.__mro__ if f.name in vars(k).get("__annotations__", {}))
        hint = types[f.name]
        if type(None) in typing.get_args(hint):  # an optional nested config, e.g. `FeasibilityConfig | None`
            hint = next(arg for arg in typing.get_args(hint) if arg is not type(None))
        nested = isinstance(hint, type) and (dataclasses.is_dataclass(hint) or is_choice_type(hint))
        if owner.__module__.startswith("lerobot_diffuser") and not nested:
            names.append(f.name)
    return names


@pytest.mark.parametrize("config_class", OUR_CONFIGS, ids=lambda c: c.__name__)
def test_every_field_has_help(config_class):
    """argparse appends "(default: ...)" to every flag with help text (not to a flag without)."""
    from draccus.wrappers import DataclassWrapper
    from draccus.wrappers.field_wrapper import FieldWrapper

    fields = {child.name: child for child in DataclassWrapper(config_class)._children if isinstance(child, FieldWrapper)}
    missing = [name for name in _own_fields(config_class) if not (fields[name].help or "").strip()]
    assert not missing, f"{config_class.__name__}: no help text for {missing} (write a comment right above the field)"


# Every dataclass of this package that draccus parses (the eval command's configs and the planners' base too).
PARSED_CONFIGS = [*OUR_CONFIGS, PlannerConfig, EvalConfig, MPCConfig, ExpertBaselineConfig, FailureRulesConfig]


@pytest.mark.parametrize("config_class", PARSED_CONFIGS, ids=lambda c: c.__name__)
def test_draccus_finds_each_field_at_its_own_definition(config_class):
    """draccus takes a field's --help from around the first line of the class's source that reads like
    `name: type = default`, docstrings and methods included: a docstring entry "horizon: steps planned"
    would take the place of the field's own line and give it that line's (empty) comment. No line before
    a field's definition may read like it (draccus's lookup is used as it ships, not replaced)."""
    import ast
    import inspect
    import textwrap

    from draccus.wrappers.docstring import _contains_attribute_definition

    lines = inspect.getsource(config_class).splitlines()
    body = ast.parse(textwrap.dedent("\n".join(lines))).body[0].body
    definitions = {n.target.id: n.lineno - 1 for n in body if isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name)}
    assert definitions
    for name, line in definitions.items():
        found = next(i for i, text in enumerate(lines) if _contains_attribute_definition(text) and text.split(":", 1)[0].strip() == name)
        assert found == line, f"{config_class.__name__}.{name}: draccus reads line {found + 1} of the class ({lines[found].strip()!r}) as its definition"


def test_lerobot_train_help_shows_our_text_for_our_flags():
    from lerobot.configs.parser import print_scoped_help
    from lerobot.configs.train import TrainPipelineConfig

    out = io.StringIO()
    with redirect_stdout(out):
        print_scoped_help(TrainPipelineConfig, ["--policy.type=decision_diffuser"])
    text = " ".join(out.getvalue().split())
    assert "--policy.n_obs_steps int Frames of camera / state history" in text
    assert "--policy.target_return float Return asked for at inference" in text
    assert "--policy.condition_dropout float Probability of dropping the return condition" in text


def test_collect_help_offers_only_robosuite(tmp_path):
    result = subprocess.run([str(BIN / "lerobot-diffuser-collect"), "--help"], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    text = " ".join(result.stdout.split())
    assert "--env.type {robosuite}" in text
    assert "--episodes int Episodes the dataset holds at the end" in text and "(default: 200)" in text
    assert "--env.task [str] The task: ObstacleReach, EdgeGrasp or Lift. (default: ObstacleReach)" in text
    assert "--env.type=robosuite, the default and only choice" in text
