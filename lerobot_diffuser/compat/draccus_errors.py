"""draccus, the parser behind LeRobot's commands, made to say a config's own message in one line:
for our configs and our commands only (every private draccus name this package touches is here).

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

So the fix sits where the message is dropped, scoped to what is ours:
- `decode_dataclass`, for a class of this package, re-raises its own `ValueError` as a
  `ConfigValidationError` (a `DecodingError` that carries the message and passes unchanged through
  draccus's nested decoding), names missing required flags, and turns a field value that does not
  parse (`--policy.train_value=maybe`; in `lerobot-train` draccus's union around `--policy`
  printed it as a block under "Could not decode the value into any of the given types" and exited
  1) into a sentence naming the flag, the type expected and the default; any other class is
  decoded by draccus as it was;
- `decode_choice_class`, for a registry of ours (`--reward.type`, the collector's `--env.type`) or in
  one of our commands, names a missing or unknown `--x.type` with the choices;
- the parser turns a `ConfigValidationError` (so: a config of ours rejected its values) into one
  `error:` line and exit status 2, as argparse does for a bad flag, in any command; in our own
  commands, and in LeRobot commands whose command line picks one of our policy or env types,
  argparse's other errors say their sentence without the whole usage first. Everything else is
  draccus's and LeRobot's own behaviour. Only when the parser exits on errors (draccus's and
  argparse's default); `exit_on_error=False` still raises.
- an uncaught `UserInputError` (e.g. `lerobot-train` building a planner whose features do not fit
  the dataset) prints one `error:` line and ends the process with status 2 by raising `SystemExit`
  from the excepthook: a normal interpreter exit, so `atexit` handlers (a logger's flush, a robot's
  disconnect) run. Any other exception keeps Python's traceback.

`--help` takes a field's text from the comment above it (or inline, or a string below it): draccus
finds the field at the first line of the class's source that reads `name: type = default`, docstrings
and methods included. So no docstring line of ours starts with a field's name and a colon
(tests/test_cli_errors.py checks every dataclass of the package), and draccus's lookup is left as it is.
"""

import dataclasses
import functools
import json
import logging
import sys
import typing
from pathlib import Path

import yaml
from draccus import argparsing
from draccus.choice_types import CHOICE_TYPE_KEY
from draccus.parsers import decoding
from draccus.utils import DecodingError, ParsingError, is_choice_type

from lerobot_diffuser.errors import UserInputError

PACKAGE = "lerobot_diffuser"
OUR_POLICY_TYPES = ("diffuser", "decision_diffuser")
OUR_ENV_TYPES = ("robosuite",)
# Set by our own commands (cli.exit_on_user_error): their parsers and logs are ours to shape.
_OWN_COMMAND = [False]


class ConfigValidationError(DecodingError):
    """A config of ours rejected the values it was given, or a required flag or `--x.type` of ours
    is missing or unknown. `message` is the sentence for the user, as it stands."""


def fail(message: str) -> typing.NoReturn:
    """One `error:` line and exit status 2 (argparse's convention for bad arguments)."""
    sys.stdout.flush()
    print(f"error: {message}", file=sys.stderr)
    sys.exit(2)


def is_ours(cls) -> bool:
    return getattr(cls, "__module__", "").startswith(PACKAGE)


def _config_type(path: str) -> str | None:
    """The `type` of a policy config file or checkpoint folder (config.json / train_config.json)."""
    candidate = Path(path).expanduser()
    for file in (candidate, candidate / "config.json", candidate / "pretrained_model" / "config.json"):
        if file.is_file() and file.suffix == ".json":
            try:
                loaded = json.loads(file.read_text())
            except (OSError, ValueError):
                return None
            policy = loaded.get("policy", loaded) if isinstance(loaded, dict) else {}
            return policy.get("type") if isinstance(policy, dict) else None
    return None


def command_line_uses_ours(argv: typing.Sequence[str]) -> bool:
    """Whether a LeRobot command line picks one of our policy or env types (a `--policy.type`,
    `--env.type`, or a `--policy.path` / `--config_path` whose config names our policy type)."""
    for arg in argv:
        flag, _, value = arg.partition("=")
        if flag == "--policy.type" and value in OUR_POLICY_TYPES:
            return True
        if flag == "--env.type" and value in OUR_ENV_TYPES:
            return True
        if flag in ("--policy.path", "--config_path") and _config_type(value) in OUR_POLICY_TYPES:
            return True
    return False


def _shaped_here() -> bool:
    return _OWN_COMMAND[0] or command_line_uses_ours(sys.argv[1:])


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


def _from_our_config(error: BaseException) -> bool:
    seen = error
    while seen is not None:
        if isinstance(seen, ConfigValidationError):
            return True
        seen = seen.__cause__ or seen.__context__
    return False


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
    if not is_ours(typing.get_origin(cls) or cls):
        return _draccus_decode_dataclass(cls, values, path)
    path = tuple(path)
    if isinstance(values, dict):
        values = _without_removed_fields(typing.get_origin(cls) or cls, values, path)
        _check_required_fields(cls, values, path)
    try:
        return _draccus_decode_dataclass(cls, values, path)
    except ConfigValidationError:
        raise
    except DecodingError as error:
        # A field's value that does not parse ("Couldn't parse 'maybe' into a bool"): draccus names the
        # field without its flag, and in LeRobot's commands the union around `--policy` buries it in a
        # block of lines that exits 1. Name the flag, its type and its default.
        if len(error.key_path) > len(path):
            raise ConfigValidationError(error.key_path, _unparsed_field_message(cls, path, values, error)) from error
        raise
    except ParsingError as error:
        # Only the bare ParsingError of a failed instantiation; other DecodingErrors are draccus's own.
        if type(error) is ParsingError and isinstance(error.__cause__, ValueError):
            raise ConfigValidationError(path, str(error.__cause__)) from error.__cause__
        raise


def _without_removed_fields(cls, values: dict, path: tuple[str, ...]) -> dict:
    """A config of an earlier release (a checkpoint's config.json) may hold fields this release
    removed (`cls.removed_fields`: name -> the default they had, up to commit `cls.removed_fields_commit`). At that default the field changed
    nothing and is dropped; any other value asked for behaviour that is gone: one line, with the
    commit that still has it."""
    removed = getattr(cls, "removed_fields", None)
    if not removed or not any(name in values for name in removed):
        return values
    commit = getattr(cls, "removed_fields_commit", "an earlier commit")
    kept = dict(values)
    for name, default in removed.items():
        if name not in kept:
            continue
        value = kept.pop(name)
        if value != default and not (isinstance(value, str) and value.lower() == str(default).lower()):
            raise ConfigValidationError(
                path, f"{_flag((*path, name))}={_shown(value)}: this setting was removed from {cls.__name__} after commit "
                f"{commit} (its experiment was not adopted); drop it, or check out {commit} to run a config or "
                "checkpoint that sets it."
            )
    return kept


def _unparsed_field_message(cls, path: tuple[str, ...], values, error: DecodingError) -> str:
    origin = typing.get_origin(cls) or cls
    name = error.key_path[len(path)]
    field = next((f for f in dataclasses.fields(origin) if f.name == name), None)
    if field is None or not isinstance(values, dict) or name not in values:
        return f"{_flag(error.key_path)}: {' '.join(error.message.split())}"
    flag, raw = _flag((*path, name)), values[name]
    hint = _field_types(origin).get(name, field.type)
    if field.default is not dataclasses.MISSING:
        default = field.default
    elif field.default_factory is not dataclasses.MISSING:
        default = field.default_factory()
    else:
        return f"{flag}: {_quoted(raw)} is not {_type_name(hint)}; pass one."
    return f"{flag}: {_quoted(raw)} is not {_type_name(hint)}; pass one, e.g. {flag}={_shown(default)} (the default)."


def _quoted(value) -> str:
    return f"'{value}'" if isinstance(value, str) else _shown(value)


def _shown(value) -> str:
    if isinstance(value, str):
        return value
    if isinstance(value, tuple):
        value = list(value)
    try:
        return json.dumps(value, separators=(",", ":"))
    except TypeError:
        return str(value)


_TYPE_NAMES = {bool: ("true or false", "booleans"), int: ("an integer", "integers"), float: ("a number", "numbers"),
               str: ("a string", "strings")}


def _type_name(hint, plural: bool = False) -> str:
    if hint in _TYPE_NAMES:
        return _TYPE_NAMES[hint][plural]
    args = [a for a in typing.get_args(hint) if a is not type(None) and a is not Ellipsis]
    origin = typing.get_origin(hint)
    if origin in (list, tuple, typing.Sequence) and len(set(args)) == 1:
        return f"a list of {_type_name(args[0], plural=True)}"
    if len(args) < len(typing.get_args(hint)) and origin not in (list, tuple) and len(args) == 1:  # X | None
        return f"{_type_name(args[0], plural)} or null"
    return str(hint).replace("typing.", "")


def _decode_choice_class(cls, raw_value, path=()):
    path = tuple(path)
    try:
        cls.get_choice_name(cls)
    except ValueError:  # a registry base (EnvConfig, PreTrainedConfig, RewardSpec): `type` picks the class
        if isinstance(raw_value, dict) and (is_ours(cls) or _OWN_COMMAND[0]):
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
    if is_ours(self.config_class) or _shaped_here():
        # argparse's own errors (an unknown flag, a value outside --x.type's choices) print the whole
        # usage first, hundreds of lines for lerobot-train; the sentence is enough.
        self.parser.error = fail
    try:
        return _draccus_parse_known_args(self, args, namespace, is_parse_args=is_parse_args)
    except ParsingError as error:
        if is_ours(self.config_class) or _from_our_config(error) or _OWN_COMMAND[0]:
            fail(user_message(error))
        raise
    except yaml.YAMLError as error:  # draccus reads each value as YAML; its error names no flag
        if is_ours(self.config_class) or _OWN_COMMAND[0]:
            fail(_yaml_message(sys.argv[1:] if args is None else args, error))
        raise


def _yaml_message(args, error) -> str:
    problem = getattr(error, "problem", None) or str(error).splitlines()[0]
    for arg in args:
        flag, equals, value = str(arg).partition("=")
        if flag.startswith("--") and equals:
            try:
                yaml.safe_load(value)
            except yaml.YAMLError:
                return (f"{flag}={value}: not a value YAML can read ({problem}); quote each list item that holds "
                        "brackets or commas, e.g. '[\"--policy.down_dims=[16,32]\"]'.")
    return f"a flag's value is not YAML ({problem}); quote list items that hold brackets or commas."


@functools.lru_cache(maxsize=256)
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


def quiet_logs() -> None:
    """Idempotent. Installed by our commands, and by LeRobot commands that use our policy or env
    types (`install`); every other LeRobot command keeps LeRobot's logs."""
    if getattr(quiet_logs, "installed", False):
        return
    quiet_logs.installed = True
    logging.getLogger("lerobot.utils.import_utils").addFilter(_TorchcodecFallback())
    robosuite = logging.getLogger("robosuite_logs")
    # robosuite gives its logger a console handler of its own and leaves propagation on, so every
    # warning printed twice once LeRobot configures the root logger.
    robosuite.propagate = False
    robosuite.addFilter(_RobosuiteNotices())


_draccus_decode_dataclass = decoding.decode_dataclass
_draccus_decode_choice_class = decoding.decode_choice_class
_draccus_parse_known_args = argparsing.ArgumentParser.parse_known_args
_previous_excepthook = sys.excepthook


def _excepthook(exc_type, exc, tb) -> None:
    """An uncaught `UserInputError` ends the process like a bad flag: one `error:` line, exit
    status 2, through `SystemExit` (raised here, CPython exits with its code and finalises
    normally: atexit handlers run). Anything else keeps the previous hook (Python's traceback)."""
    if issubclass(exc_type, UserInputError):
        sys.stdout.flush()
        print(f"error: {exc}", file=sys.stderr, flush=True)
        raise SystemExit(2)
    _previous_excepthook(exc_type, exc, tb)


def install() -> None:
    """Idempotent; run on import of `lerobot_diffuser` (through `compat.install`)."""
    if decoding.decode_dataclass is _decode_dataclass:  # installed already (marked here, not on draccus)
        return
    sys.excepthook = _excepthook
    decoding.decode_dataclass = _decode_dataclass
    decoding.decode_choice_class = _decode_choice_class
    decoding.get_decoding_fn.cache_clear()  # it caches partials of the functions replaced above
    argparsing.ArgumentParser.parse_known_args = _parse_known_args
    if command_line_uses_ours(sys.argv[1:]):
        quiet_logs()
