"""What our own commands share: a bad input ends them with one `error:` line and exit status 2, a
config file is checked before draccus reads it, and SIGTERM is an interrupt.

How draccus is made to report a config's own message, in our commands and in LeRobot's for our
configs, is `compat/draccus_errors.py`.
"""

import functools
import json
import sys
import typing
from pathlib import Path

from lerobot_diffuser.compat import draccus_errors
from lerobot_diffuser.compat.draccus_errors import fail
from lerobot_diffuser.errors import UserInputError


def exit_on_user_error(main: typing.Callable) -> typing.Callable:
    """Decorate a command's `main`: a `UserInputError` becomes `error: <message>` and exit status 2;
    an interrupt (Ctrl-C, or SIGTERM under `signals.interrupt_on_sigterm`) that the command did not handle
    itself, i.e. before it wrote anything, one line and status 130."""

    @functools.wraps(main)
    def command(*args, **kwargs):
        draccus_errors._OWN_COMMAND[0] = True  # our parsers and logs: one-line errors, quiet start-up
        draccus_errors.quiet_logs()
        try:
            return main(*args, **kwargs)
        except UserInputError as error:
            fail(str(error))
        except KeyboardInterrupt:
            sys.stdout.flush()
            print(f"{Path(sys.argv[0]).name}: interrupted before anything was written.", file=sys.stderr)
            sys.exit(130)

    return command


def check_config_file(argv: typing.Sequence[str]) -> None:
    """Refuse a `--config_path` that names no file, an empty one, or one that does not hold a mapping
    of flags in YAML or JSON, before draccus reads it (draccus's own failures there are tracebacks)."""
    from lerobot.configs.parser import parse_arg

    value = parse_arg("config_path", list(argv))
    if value is None:
        return
    path = Path(value).expanduser()
    expected = "a YAML or JSON file of flags, e.g. configs/eval/obstacle_reach_4000_hold_headline.yaml"
    if not path.is_file():
        raise UserInputError(f"--config_path={value} is not a file; expected {expected}.")
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as error:
        raise UserInputError(f"--config_path={value} cannot be read as text ({error}); expected {expected}.") from None
    if not text.strip():
        raise UserInputError(f"--config_path={value} is empty; expected {expected}.")
    import yaml

    try:  # JSON is YAML 1.2 and near enough to 1.1 for a mapping check
        loaded = json.loads(text) if path.suffix == ".json" else yaml.safe_load(text)
    except (ValueError, yaml.YAMLError) as error:
        reason = " ".join(str(error).split())
        raise UserInputError(f"--config_path={value} is not valid {'JSON' if path.suffix == '.json' else 'YAML'} ({reason}); expected {expected}.") from None
    if not isinstance(loaded, dict):
        raise UserInputError(
            f"--config_path={value} holds a {type(loaded).__name__}, not a mapping of flags; expected {expected} "
            "(one `field: value` per line)."
        )


