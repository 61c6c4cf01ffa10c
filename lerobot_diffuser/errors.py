"""The errors this package raises for a user to fix. No imports, so any module can raise them.

Each message names the input that was wrong, what was expected and what to do instead. Our
commands print a `UserInputError` as one `error:` line and exit with status 2 (`cli.py`); raised
inside a LeRobot command (e.g. `lerobot-train` building a planner that does not fit its dataset),
`compat.draccus_errors` ends that command the same way, through normal interpreter exit.
"""


class UserInputError(Exception):
    """An input the user can fix (a flag, a path, a dataset)."""


class PolicyFeatureError(UserInputError, ValueError):
    """A policy config that parsed but does not fit its dataset or env (raised while the policy is
    built, inside LeRobot's commands, after parsing)."""


class EvaluationError(UserInputError, ValueError):
    """A mistake in an evaluation's inputs (flags, panels, checkpoints, artifacts)."""
