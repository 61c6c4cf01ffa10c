"""Checks every config of this package runs in `__post_init__`, whatever its fields are."""

import dataclasses
import math
from numbers import Real


def _non_finite(value) -> bool:
    if isinstance(value, bool) or not isinstance(value, Real):
        return False
    return not math.isfinite(float(value))


def _default(field: dataclasses.Field):
    if field.default is not dataclasses.MISSING:
        return field.default
    if field.default_factory is not dataclasses.MISSING:
        return field.default_factory()
    return None


def check_finite(config, flag_prefix: str = "--") -> None:
    """Refuse NaN and infinities in any numeric field of `config` (in lists, tuples and dict values
    too, and in nested configs, reported under their own flag): YAML and draccus read `nan` and
    `inf` as floats, a NaN passes every `<`/`>` check, trains silently and is written to
    `config.json` as a literal that is not JSON.

    flag_prefix: how the user spells the config's fields, e.g. "--policy." for a policy config.
    """
    for field in dataclasses.fields(config):
        value = getattr(config, field.name, None)
        flag = f"{flag_prefix}{field.name}"
        if dataclasses.is_dataclass(value) and not isinstance(value, type):
            check_finite(value, f"{flag}.")
            continue
        items = value.values() if isinstance(value, dict) else value if isinstance(value, (list, tuple)) else [value]
        if any(_non_finite(item) for item in items):
            raise ValueError(
                f"{flag}={value} is not a finite number: NaN and infinity are refused. Pass a finite value "
                f"(default {_default(field)})."
            )
