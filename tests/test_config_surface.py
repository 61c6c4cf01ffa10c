"""The settings a user meets: each planner's own `--help` sections stay short, and the inherited
Diffusion Policy fields the planners do not read are refused in one line, not accepted silently."""

import io
import re
from contextlib import redirect_stdout

import draccus
import pytest

from lerobot_diffuser.compat.draccus_errors import ConfigValidationError
from lerobot_diffuser.policies.decision_diffuser.configuration_decision_diffuser import DecisionDiffuserConfig
from lerobot_diffuser.policies.diffuser.configuration_diffuser import DiffuserConfig

CONFIGS = {"diffuser": DiffuserConfig, "decision_diffuser": DecisionDiffuserConfig}
# Lines of `lerobot-train --policy.type=X --help` (80 columns) in this package's sections: the policy
# config and its `--policy.feasibility.*`. The rest of the help (about 480 lines) is LeRobot's own.
MAX_OUR_HELP_LINES = {"diffuser": 310, "decision_diffuser": 335}  # at most 350 each
OUR_SECTIONS = ("DiffuserConfig ['policy']:", "DecisionDiffuserConfig ['policy']:", "FeasibilityConfig ['policy.feasibility']:")
# Inherited from LeRobot's DiffusionConfig, read by nothing our planners run, with a value to try.
REFUSED = {"compile_model": True, "compile_mode": "max-autotune"}


def _help_sections(policy_type: str, monkeypatch) -> dict[str, int]:
    """Lines per section of `lerobot-train --policy.type=X --help`, printed in-process as LeRobot does."""
    from lerobot.configs.parser import print_scoped_help
    from lerobot.configs.train import TrainPipelineConfig

    monkeypatch.setenv("COLUMNS", "80")  # argparse wraps at the terminal's width
    out = io.StringIO()
    with redirect_stdout(out):
        print_scoped_help(TrainPipelineConfig, [f"--policy.type={policy_type}"])
    lines = out.getvalue().splitlines()
    heads = [i for i, line in enumerate(lines) if re.match(r"^\S.*:$", line)]
    return {lines[a]: b - a for a, b in zip(heads, [*heads[1:], len(lines)], strict=True)}


@pytest.mark.parametrize("policy_type", sorted(CONFIGS))
def test_our_help_sections_stay_short(policy_type, monkeypatch):
    sections = _help_sections(policy_type, monkeypatch)
    ours = {name: count for name, count in sections.items() if name in OUR_SECTIONS}
    assert len(ours) == 2, sorted(sections)
    assert sum(ours.values()) <= MAX_OUR_HELP_LINES[policy_type], ours


@pytest.mark.parametrize("policy_type", sorted(CONFIGS))
@pytest.mark.parametrize("name", sorted(REFUSED))
def test_inherited_fields_we_do_not_read_are_refused_in_one_line(policy_type, name):
    config_class = CONFIGS[policy_type]
    config_class(**{name: getattr(config_class, name)})  # the default is accepted
    with pytest.raises(ValueError, match=rf"^--policy\.{name}=\S+ is not (supported|used) by {policy_type}") as error:
        config_class(**{name: REFUSED[name]})
    assert "\n" not in str(error.value)
    # As draccus parses a flag: one ConfigValidationError carrying that sentence (an `error:` line in a command).
    flag = str(REFUSED[name]).lower()
    with pytest.raises(ConfigValidationError, match=rf"--policy\.{name}=") as parsed:
        draccus.parse(config_class, args=[f"--{name}={flag}"], exit_on_error=False)
    assert "\n" not in str(parsed.value)


@pytest.mark.parametrize("policy_type", sorted(CONFIGS))
def test_a_checkpoint_of_an_earlier_release_loads_where_its_removed_fields_kept_their_default(policy_type, tmp_path, capsys):
    """config.json of a release that still had the removed fields, at their defaults: it loads as the
    same config; one of them at another value asked for behaviour that is gone: one line, the commit."""
    import json

    from lerobot.configs.policies import PreTrainedConfig

    from lerobot_diffuser.policies.common.configuration_planner import LAST_COMMIT_WITH_REMOVED_FIELDS, REMOVED_FIELDS

    current = CONFIGS[policy_type](device="cpu")
    saved = draccus.encode(current)
    saved["type"] = policy_type
    (tmp_path / "old").mkdir()
    (tmp_path / "old" / "config.json").write_text(json.dumps({**saved, **REMOVED_FIELDS}))
    loaded = PreTrainedConfig.from_pretrained(tmp_path / "old")
    assert type(loaded) is CONFIGS[policy_type] and loaded.horizon == current.horizon

    (tmp_path / "changed").mkdir()
    (tmp_path / "changed" / "config.json").write_text(json.dumps({**saved, **REMOVED_FIELDS, "open_loop_actions": True}))
    with pytest.raises(SystemExit) as exit_:
        PreTrainedConfig.from_pretrained(tmp_path / "changed")
    last = capsys.readouterr().err.strip().splitlines()[-1]
    assert exit_.value.code == 2 and last.startswith("error: --open_loop_actions=true: this setting was removed")
    assert LAST_COMMIT_WITH_REMOVED_FIELDS in last
