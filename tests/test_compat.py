"""The plugin is a guest: the LeRobot and draccus internals it relies on are pinned here (a LeRobot
upgrade fails in this file first), and installing it changes nothing for LeRobot's own policies and
commands."""

import inspect
import os
import subprocess
import sys
import textwrap

import pytest
from cli_helpers import BIN

from lerobot_diffuser import compat
from lerobot_diffuser.compat import dataset_queries, draccus_errors, lerobot_internals, training_windows


def _parameters(function) -> list[tuple[str, str]]:
    return [(name, p.kind.name) for name, p in inspect.signature(function).parameters.items()]


def test_the_pinned_lerobot_is_installed():
    assert compat.installed_lerobot_version() == compat.LEROBOT_VERSION


def test_the_internals_we_rely_on_keep_their_signatures():
    from lerobot.datasets.dataset_reader import DatasetReader
    from lerobot.processor.normalize_processor import NormalizerProcessorStep

    positional = "POSITIONAL_OR_KEYWORD"
    expected = {
        lerobot_internals.make_noise_scheduler: [("name", positional), ("kwargs", "VAR_KEYWORD")],
        NormalizerProcessorStep._apply_transform: [
            ("self", positional), ("tensor", positional), ("key", positional), ("feature_type", positional),
            ("inverse", "KEYWORD_ONLY"),
        ],
        dataset_queries._lerobot_reader_init: [
            ("self", positional), ("meta", positional), ("root", positional), ("episodes", positional),
            ("tolerance_s", positional), ("video_backend", positional), ("delta_timestamps", positional),
            ("image_transforms", positional), ("return_uint8", positional), ("depth_output_unit", positional),
        ],
        DatasetReader._query_hf_dataset: [("self", positional), ("query_indices", positional)],
        training_windows._lerobot_resolve_delta_timestamps: [("cfg", positional), ("ds_meta", positional)],
        draccus_errors._draccus_decode_dataclass: [("cls", positional), ("d", positional), ("path", positional)],
        draccus_errors._draccus_decode_choice_class: [("cls", positional), ("raw_value", positional), ("path", positional)],
        draccus_errors._draccus_parse_known_args: [
            ("self", positional), ("args", positional), ("namespace", positional), ("is_parse_args", "KEYWORD_ONLY"),
        ],
    }
    # lerobot_diffuser/async_server.py overrides these methods of LeRobot's policy server (our command only).
    from lerobot.async_inference.policy_server import PolicyServer

    expected.update({
        PolicyServer._reset_server: [("self", positional)],
        PolicyServer._enqueue_observation: [("self", positional), ("obs", positional)],
        PolicyServer._predict_action_chunk: [("self", positional), ("observation_t", positional)],
        PolicyServer._get_action_chunk: [("self", positional), ("observation", positional)],
    })
    for function, parameters in expected.items():
        assert _parameters(function) == parameters, function.__qualname__
    # The private attributes read, and the reader's attributes the one-column query uses.
    assert "_tensor_stats" in {f.name for f in __import__("dataclasses").fields(NormalizerProcessorStep)}
    source = inspect.getsource(DatasetReader)
    for attribute in ("self.hf_dataset", "self._meta", "self._absolute_to_relative_idx"):
        assert attribute in source, attribute


def test_importing_the_package_changes_only_what_it_scopes():
    """LeRobot's functions are wrapped, never replaced for everyone: the wrappers hand every other
    caller to LeRobot's own code."""
    from draccus.parsers import decoding
    from lerobot.datasets import factory

    assert factory.resolve_delta_timestamps.__wrapped__ is training_windows._lerobot_resolve_delta_timestamps
    from lerobot.datasets.dataset_reader import DatasetReader

    assert DatasetReader.__init__.__wrapped__ is dataset_queries._lerobot_reader_init
    assert "_query_hf_dataset" not in vars(DatasetReader) or DatasetReader._query_hf_dataset is dataset_queries._lerobot_query_hf_dataset
    assert decoding.decode_dataclass is draccus_errors._decode_dataclass


def test_a_user_input_error_in_a_lerobot_command_exits_2_through_normal_interpreter_exit(tmp_path):
    """No os._exit: finally blocks and atexit handlers (a robot's disconnect, a logger's flush) run."""
    script = textwrap.dedent("""
        import atexit, sys
        import lerobot_diffuser
        from lerobot_diffuser.errors import PolicyFeatureError
        atexit.register(lambda: print("atexit ran", flush=True))
        try:
            raise PolicyFeatureError("the dataset has no observation.state")
        finally:
            print("finally ran", flush=True)
    """)
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert result.returncode == 2, result.stderr[-2000:]
    assert result.stdout.split() == ["finally", "ran", "atexit", "ran"]
    assert result.stderr.strip().splitlines()[-1] == "error: the dataset has no observation.state"
    assert "Traceback" not in result.stderr


# LeRobot's lerobot-train without our package: its plugin discovery does not see our distribution.
WITHOUT_PLUGIN = textwrap.dedent("""
    import importlib.metadata as metadata
    import sys
    _distributions = metadata.distributions
    metadata.distributions = lambda **kw: [
        d for d in _distributions(**kw) if (d.metadata.get("Name") or "") != "lerobot_policy_diffuser"
    ]
    from lerobot.scripts.lerobot_train import main
    sys.argv = ["lerobot-train", *sys.argv[1:]]
    try:
        main()
    finally:
        assert "lerobot_diffuser" not in sys.modules, "the plugin was imported"
""")


def _lerobot_train(with_plugin: bool, *args: str) -> subprocess.CompletedProcess:
    command = [str(BIN / "lerobot-train")] if with_plugin else [sys.executable, "-c", WITHOUT_PLUGIN]
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "WANDB_MODE": "disabled"}
    env.pop(dataset_queries.OPT_IN, None)
    return subprocess.run([*command, *args], capture_output=True, text=True, timeout=600, env=env)


def _diffusion_args(dataset, out) -> list[str]:
    return [
        "--policy.type=diffusion", "--dataset.repo_id=local/pusht_scripted", f"--dataset.root={dataset}",
        "--policy.push_to_hub=false", "--policy.device=cpu", "--policy.down_dims=[16,32]", "--policy.horizon=8",
        "--policy.n_action_steps=4", "--policy.diffusion_step_embed_dim=16", "--steps=3", "--batch_size=4",
        "--num_workers=0", "--save_freq=3", "--log_freq=1", "--wandb.enable=false", "--seed=3", f"--output_dir={out}",
    ]


def test_lerobots_diffusion_policy_trains_the_same_with_and_without_the_plugin(pusht_state_dataset, tmp_path):
    from safetensors.torch import load_file

    weights = {}
    for with_plugin in (True, False):
        out = tmp_path / f"plugin_{with_plugin}"
        result = _lerobot_train(with_plugin, *_diffusion_args(pusht_state_dataset, out))
        assert result.returncode == 0, result.stderr[-3000:]
        weights[with_plugin] = load_file(out / "checkpoints" / "last" / "pretrained_model" / "model.safetensors")
    assert weights[True].keys() == weights[False].keys()
    for key in weights[True]:
        assert (weights[True][key] == weights[False][key]).all(), key  # the same samples, the same updates


@pytest.mark.parametrize("bad_flag", ["--policy.horizon=7", "--policy.n_obs_steps=many"])
def test_lerobots_own_config_errors_are_lerobots_with_the_plugin(pusht_state_dataset, tmp_path, bad_flag):
    """A mistake in a LeRobot policy's flags: the same exit status and the same last line either way."""
    outcomes = []
    for with_plugin in (True, False):
        args = [a for a in _diffusion_args(pusht_state_dataset, tmp_path / f"out_{with_plugin}") if not a.startswith(bad_flag.split("=")[0])]
        result = _lerobot_train(with_plugin, *args, bad_flag)
        lines = [line for line in result.stderr.strip().splitlines() if "torchcodec" not in line]
        outcomes.append((result.returncode, lines[-1] if lines else ""))
    assert outcomes[0] == outcomes[1]
    assert outcomes[0][0] != 0


def test_the_dataset_layout_is_what_lerobot_writes_and_reads(tmp_path):
    """compat.dataset_layout, pinned to LeRobot's files: it finds the frame and episode files LeRobot's
    writer made, its frame columns are LeRobot's rows, and a column it adds to the episodes table is read
    back by LeRobot's metadata loader (as the return labeller's episode return is)."""
    import json

    import numpy as np
    from lerobot.datasets import LeRobotDataset, LeRobotDatasetMetadata

    from lerobot_diffuser.compat import dataset_layout

    root, camera = tmp_path / "layout", "observation.images.up"
    features = {
        "observation.state": {"dtype": "float32", "shape": (2,), "names": None},
        "action": {"dtype": "float32", "shape": (2,), "names": None},
        camera: {"dtype": "video", "shape": (64, 64, 3), "names": ["height", "width", "channels"]},
    }
    dataset = LeRobotDataset.create("local/layout", fps=10, features=features, root=root, use_videos=True)
    frame = 0
    for length in (3, 4):
        for _ in range(length):
            dataset.add_frame({"observation.state": np.zeros(2, np.float32), "action": np.full(2, frame, np.float32),
                               camera: np.zeros((64, 64, 3), np.uint8), "task": "reach"})
            frame += 1
        dataset.save_episode()
    dataset.finalize()

    meta = LeRobotDatasetMetadata("local/layout", root=root)
    info = json.loads((root / "meta" / "info.json").read_text())
    assert dataset_layout.data_files(root) == sorted({root / meta.get_data_file_path(ep) for ep in (0, 1)})
    assert dataset_layout.episode_files(root)
    referenced = set().union(*(dataset_layout.referenced_files(path, info) for path in dataset_layout.episode_files(root)))
    assert referenced == {str(meta.get_data_file_path(ep)) for ep in (0, 1)} | {
        str(meta.get_video_file_path(ep, camera)) for ep in (0, 1)}
    assert sum(dataset_layout.parquet_rows(path) for path in dataset_layout.data_files(root)) == meta.total_frames == 7

    table = dataset_layout.read_frame_columns(root, ["episode_index", "action"])
    rows = LeRobotDataset("local/layout", root=root, video_backend="pyav").hf_dataset.with_format(None)
    assert table["episode_index"].to_pylist() == rows["episode_index"] == [0, 0, 0, 1, 1, 1, 1]
    assert table["action"].to_pylist() == rows["action"]

    def add(table) -> None:
        table["returns/test"] = [float(ep) + 0.5 for ep in table["episode_index"]]

    dataset_layout.rewrite_episode_files(root, add)
    assert LeRobotDatasetMetadata("local/layout", root=root).episodes["returns/test"] == [0.5, 1.5]


# What importing the package still replaces outside it, each for a reason no public LeRobot or draccus hook serves
# (lerobot_diffuser/compat/__init__.py says which and why; each delegates to the original for what is not ours).
REPLACED_ON_IMPORT = {
    "sys.excepthook",  # an uncaught UserInputError in LeRobot's own commands: one line, exit 2
    "draccus.parsers.decoding.decode_dataclass",  # our configs' __post_init__ messages, which draccus drops
    "draccus.parsers.decoding.decode_choice_class",  # a missing or unknown --x.type of ours names the choices
    "draccus.argparsing.ArgumentParser.parse_known_args",  # those messages as one error line, exit 2
    "lerobot.datasets.factory.resolve_delta_timestamps",  # per-feature windows for our planners (LeRobot issue 2794)
    "lerobot.datasets.resolve_delta_timestamps",  # the same function under LeRobot's re-export
    "lerobot.datasets.dataset_reader.DatasetReader.__init__",  # one-column queries for our planners' datasets
}
ATTRIBUTES_CHANGED = textwrap.dedent("""
    import inspect, sys, types
    import draccus.argparsing, draccus.parsers.decoding, draccus.wrappers.docstring
    import lerobot.async_inference.policy_server, lerobot.datasets.dataset_reader, lerobot.datasets.factory
    import lerobot.scripts.lerobot_eval, lerobot.scripts.lerobot_record, lerobot.scripts.lerobot_rollout
    import lerobot.scripts.lerobot_train

    def snapshot():
        seen = {}
        for name, module in list(sys.modules.items()):
            if module is None or name.startswith(("lerobot_diffuser", "lerobot_policy_diffuser", "__main__", "__mp_main__")):
                continue
            for attr, value in list(getattr(module, "__dict__", {}).items()):
                seen[(name, attr)] = value
                if inspect.isclass(value) and value.__module__ == name:
                    for class_attr, class_value in list(vars(value).items()):
                        seen[(name, f"{attr}.{class_attr}")] = class_value
        return seen

    before = snapshot()
    import lerobot_diffuser
    after = snapshot()
    modules = {name for name, _ in before}
    for key, value in before.items():
        if key in after and after[key] is not value:
            print("changed", ".".join(key))
    for key, value in after.items():  # a new submodule of a package is the import system's, not ours
        if key not in before and key[0] in modules and not isinstance(value, types.ModuleType) and key[1] != "__warningregistry__":
            print("added", ".".join(key))
""")


def test_importing_the_package_changes_only_the_listed_attributes_outside_it():
    """In a fresh interpreter that has imported LeRobot's commands and draccus: every module attribute and
    class attribute (outside this package) that `import lerobot_diffuser` rebinds or adds."""
    result = subprocess.run([sys.executable, "-c", ATTRIBUTES_CHANGED], capture_output=True, text=True, timeout=300,
                            env={**os.environ, "HF_HUB_OFFLINE": "1"})
    assert result.returncode == 0, result.stderr[-3000:]
    lines = [line.split(" ", 1) for line in result.stdout.splitlines() if line.startswith(("changed ", "added "))]
    assert not [name for kind, name in lines if kind == "added"], result.stdout
    assert {name for kind, name in lines if kind == "changed"} == REPLACED_ON_IMPORT, result.stdout
