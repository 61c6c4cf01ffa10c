"""What every command gets once this package is imported: a bad input ends it with one `error:`
line and exit status 2, and the start-up logs say each thing once.

LeRobot imports this package for every command (`register_third_party_plugins` imports the
discovery module `lerobot_policy_diffuser`) and our own commands import it first, so `install()`
runs before any command line is parsed: `lerobot-train`, `lerobot-eval`, `lerobot-diffuser-collect`
and `lerobot-diffuser-label-returns` all report a rejected flag the same way.

Why draccus loses our validation messages. draccus decodes each field of a config, then calls the
class; `decode_dataclass` catches the `ValueError` raised by `__post_init__` and raises
`ParsingError("Couldn't instantiate class X using the given arguments.")` instead, keeping our
message only as `__cause__`. What happens next depends on where the class sits:

- `lerobot-train --policy.type=diffuser`: `--policy` is `PreTrainedConfig | None`, so
  `decode_union` catches that error and reports `str()` of it, the generic sentence, and LeRobot's
  `parser.wrap` prints that `DecodingError`: "Couldn't instantiate class DiffuserConfig ...".
- our CLIs' configs, nested configs (`--expert.*`, `--env.*`) and `lerobot-eval --policy.path=...`
  (whose overrides are parsed inside `EvalPipelineConfig.__post_init__`): the `ParsingError` is not
  a `DecodingError`, nothing catches it, and the user gets a traceback with our sentence in the
  middle.

So the fix sits where the message is dropped: `decode_dataclass` re-raises a config's own
`ValueError` as a `ConfigValidationError` (a `DecodingError` that carries the message and passes
unchanged through draccus's nested decoding), and the parser itself turns any draccus error into
one line and exit status 2, as argparse does for a bad flag (only when the parser exits on errors,
draccus's and argparse's default; `exit_on_error=False` still raises). While at it, a missing
required flag or a missing / unknown `--x.type` is reported with the choices.

`--help` takes a field's text from the comment above it (or inline, or a string below it). draccus
finds a field by matching source lines against `name: type = default`, class docstring included,
so a docstring entry such as "condition_dropout: probability of dropping the ..." was taken for the
field and its (empty) comment shown; the docstring is blanked before that search.
"""

import ast
import dataclasses
import functools
import json
import logging
import os
import sys
import textwrap
import typing
from pathlib import Path

from draccus import argparsing
from draccus.choice_types import CHOICE_TYPE_KEY
from draccus.parsers import decoding
from draccus.utils import DecodingError, ParsingError, is_choice_type
from draccus.wrappers import docstring


class UserInputError(Exception):
    """An input the user can fix (a flag, a path, a dataset); the message names it, what was expected
    and what to do. Our commands print it as one `error:` line and exit with status 2."""


class PolicyFeatureError(UserInputError, ValueError):
    """A policy config that parsed but does not fit its dataset or env (raised while the policy is
    built, inside LeRobot's commands, after parsing): reported as one line by `_excepthook`."""


class ConfigValidationError(DecodingError):
    """A config rejected the values it was given, or a required flag or `--x.type` is missing or
    unknown. `message` is the sentence for the user, as it stands."""


def exit_on_user_error(main: typing.Callable) -> typing.Callable:
    """Decorate a command's `main`: a `UserInputError` becomes `error: <message>` and exit status 2;
    an interrupt (Ctrl-C, or SIGTERM under `interrupt_on_sigterm`) that the command did not handle
    itself, i.e. before it wrote anything, one line and status 130."""

    @functools.wraps(main)
    def command(*args, **kwargs):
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
    expected = "a YAML or JSON file of flags, e.g. configs/eval/obstacle_reach.yaml"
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


def interrupt_on_sigterm() -> None:
    """Our long commands handle SIGTERM (what `timeout`, `kill`, batch schedulers and container
    stops send) as they handle Ctrl-C: the KeyboardInterrupt path that leaves a valid, resumable
    result. Installed by our commands' `main` only, never on import."""
    import signal

    signal.signal(signal.SIGTERM, signal.default_int_handler)


def fail(message: str) -> typing.NoReturn:
    sys.stdout.flush()
    print(f"error: {message}", file=sys.stderr)
    sys.exit(2)


def user_message(error: BaseException) -> str:
    """The one-line sentence for a draccus error: a config's own message where there is one."""
    seen = error
    while seen is not None:
        if isinstance(seen, ConfigValidationError):
            return seen.message
        seen = seen.__cause__ or seen.__context__
    message = str(error)
    cause = error.__cause__
    if cause is not None and not isinstance(cause, ParsingError):
        message = f"{message} ({type(cause).__name__}: {cause})"
    return " ".join(message.split())


def _flag(path: typing.Sequence[str], *names: str) -> str:
    return "--" + ".".join((*path, *names))


def _choices(registry) -> str:
    return ", ".join(registry.get_known_choices())


def _required_flags(path: tuple[str, ...], field_type) -> list[str]:
    """The flags a user must pass to fill a required field: its `.type` for a choice, its required
    sub-fields for a dataclass, the field itself otherwise."""
    if isinstance(field_type, type) and is_choice_type(field_type):
        return [f"{_flag(path, CHOICE_TYPE_KEY)} is required: one of {_choices(field_type)}"]
    if isinstance(field_type, type) and dataclasses.is_dataclass(field_type):
        nested = [
            flag
            for sub in dataclasses.fields(field_type)
            if sub.init and sub.default is dataclasses.MISSING and sub.default_factory is dataclasses.MISSING
            for flag in _required_flags((*path, sub.name), _field_types(field_type).get(sub.name, sub.type))
        ]
        if nested:
            return nested
    return [f"{_flag(path)} is required"]


def _field_types(cls) -> dict:
    try:
        return typing.get_type_hints(cls)
    except Exception:  # unresolvable annotations: draccus reports those itself
        return {}


def _check_required_fields(cls, values: dict, path: tuple[str, ...]) -> None:
    origin = typing.get_origin(cls) or cls
    types = _field_types(origin)
    missing = [
        flag
        for f in dataclasses.fields(origin)
        if f.init and f.name not in values and f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
        for flag in _required_flags((*path, f.name), types.get(f.name, f.type))
    ]
    if missing:
        raise ConfigValidationError(path, "; ".join(missing) + ".")


def _decode_dataclass(cls, values, path=()):
    path = tuple(path)
    if isinstance(values, dict):
        _check_required_fields(cls, values, path)
    try:
        return _draccus_decode_dataclass(cls, values, path)
    except ParsingError as error:
        # Only the bare ParsingError of a failed instantiation; DecodingErrors are draccus's own.
        if type(error) is ParsingError and isinstance(error.__cause__, ValueError):
            raise ConfigValidationError(path, str(error.__cause__)) from error.__cause__
        raise


def _decode_choice_class(cls, raw_value, path=()):
    path = tuple(path)
    try:
        cls.get_choice_name(cls)
    except ValueError:  # a registry base (EnvConfig, PreTrainedConfig, RewardSpec): `type` picks the class
        if isinstance(raw_value, dict):
            choice = raw_value.get(CHOICE_TYPE_KEY, cls.default_choice_name())
            if choice is None:
                raise ConfigValidationError(path, f"{_flag(path, CHOICE_TYPE_KEY)} is required: one of {_choices(cls)}.") from None
            try:
                cls.get_choice_class(choice)
            except (KeyError, TypeError):
                raise ConfigValidationError(
                    path, f"{_flag(path, CHOICE_TYPE_KEY)}={choice} is not known here; expected one of {_choices(cls)}."
                ) from None
    return _draccus_decode_choice_class(cls, raw_value, path)


def _parse_known_args(self, args=None, namespace=None, *, is_parse_args=False):
    if not getattr(self.parser, "exit_on_error", True):
        return _draccus_parse_known_args(self, args, namespace, is_parse_args=is_parse_args)
    # argparse's own errors (an unknown flag, a value outside --x.type's choices) print the whole
    # usage first, hundreds of lines for lerobot-train; the sentence is enough.
    self.parser.error = fail
    try:
        return _draccus_parse_known_args(self, args, namespace, is_parse_args=is_parse_args)
    except ParsingError as error:
        fail(user_message(error))


@functools.lru_cache(maxsize=256)
def _class_source(cls) -> list[str] | None:
    lines = _draccus_class_source(cls)
    if lines is None:
        return None
    try:
        body = ast.parse(textwrap.dedent("\n".join(lines))).body[0].body
    except (SyntaxError, IndexError, AttributeError):
        return lines
    first = body[0]
    if not (isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant) and isinstance(first.value.value, str)):
        return lines
    # Keep the lines that open and close the docstring: draccus stops its upward search for a comment there.
    start, end = first.lineno - 1, first.end_lineno - 1
    return [("" if start < i < end else line) for i, line in enumerate(lines)]


class _TorchcodecFallback(logging.Filter):
    """LeRobot picks a video decoder each time it builds a dataset config or a dataset, and where
    torchcodec is installed but FFmpeg's shared libraries are not, it logs torchcodec's whole loading
    traceback (~100 lines) each time before falling back to pyav. Say it once, in one line."""

    def __init__(self):
        super().__init__()
        self.reported = False

    def filter(self, record: logging.LogRecord) -> bool:
        message = record.getMessage()
        if "'torchcodec' is installed but cannot be loaded" not in message:
            return True
        if self.reported:
            return False
        self.reported = True
        if "libavutil" in message and "cannot open shared object file" in message:
            reason = "FFmpeg's shared libraries (versions 4-8) are not installed"
            fix = "install FFmpeg (`apt-get install ffmpeg`) to decode with torchcodec"
        else:
            reason = "cannot be loaded"
            fix = "`python -c 'import torchcodec'` says why"
        record.msg = f"torchcodec is installed but {reason}: videos are decoded with pyav instead; {fix}."
        record.args = ()
        return True


# robosuite's import-time notices about optional parts that our tasks do not use.
_ROBOSUITE_NOTICES = (
    "No private macro file found",
    "It is recommended to use a private macro file",
    "To setup, run: python",
    "Could not import robosuite_models",
    "Could not load the mink-based whole-body IK",
)


class _RobosuiteNotices(logging.Filter):
    def filter(self, record: logging.LogRecord) -> bool:
        return not (record.levelno <= logging.WARNING and record.getMessage().startswith(_ROBOSUITE_NOTICES))


def _quiet_logs() -> None:
    logging.getLogger("lerobot.utils.import_utils").addFilter(_TorchcodecFallback())
    robosuite = logging.getLogger("robosuite_logs")
    # robosuite gives its logger a console handler of its own and leaves propagation on, so every
    # warning printed twice once LeRobot configures the root logger.
    robosuite.propagate = False
    robosuite.addFilter(_RobosuiteNotices())


_draccus_decode_dataclass = decoding.decode_dataclass
_draccus_decode_choice_class = decoding.decode_choice_class
_draccus_parse_known_args = argparsing.ArgumentParser.parse_known_args
_draccus_class_source = docstring._get_class_source


_previous_excepthook = sys.excepthook


def _excepthook(exc_type, exc, tb) -> None:
    """An uncaught `UserInputError` (e.g. `lerobot-train` building a planner whose features do not
    fit the dataset) ends the process like a bad flag: one `error:` line, exit status 2. Anything
    else keeps Python's traceback."""
    if issubclass(exc_type, UserInputError):
        sys.stdout.flush()
        print(f"error: {exc}", file=sys.stderr, flush=True)
        os._exit(2)  # an excepthook cannot choose the exit status otherwise
    _previous_excepthook(exc_type, exc, tb)


def install() -> None:
    """Idempotent; run on import of `lerobot_diffuser`."""
    if getattr(decoding, "_lerobot_diffuser_cli", False):
        return
    decoding._lerobot_diffuser_cli = True
    sys.excepthook = _excepthook
    decoding.decode_dataclass = _decode_dataclass
    decoding.decode_choice_class = _decode_choice_class
    decoding.get_decoding_fn.cache_clear()  # it caches partials of the functions replaced above
    argparsing.ArgumentParser.parse_known_args = _parse_known_args
    docstring._get_class_source = _class_source
    _quiet_logs()
