"""Seed panels: the one list of env seeds every row of a comparison is evaluated on.

Collections seed episode i with `seed + i` from a small `--seed` (0 by default), so the named
panels start far above any collection: `test` (1000000-1000049) is the panel the README reports,
`validation` (2000000-2000049) the one to tune on. The harness also refuses a panel that overlaps
the seeds of a checkpoint's training collection when it can find that collection's record.
"""

from __future__ import annotations

import json
from pathlib import Path

from lerobot_diffuser.errors import EvaluationError

SEEDS_FLAG = "seeds"
NAMED_PANELS = {"test": (1_000_000, 1_000_050), "validation": (2_000_000, 2_000_050)}


def parse_seed_panel(spec: str) -> list[int]:
    """"test" | "validation" | "A:B" (A inclusive, B exclusive) | "[s1, s2, ...]" | "S" -> list of seeds.

    `spec` must be the text the user wrote (see `raw_seed_spec`): a YAML parser has already turned
    `2:5` into the base-60 integer 125 by the time draccus hands the field over."""
    if not isinstance(spec, str):
        raise EvaluationError(
            f"--seeds={spec!r} reached the panel parser as a {type(spec).__name__}, not as the text that was "
            "written; quote it, e.g. --seeds='2:5' or seeds: '2:5' in a config file."
        )
    text = spec.strip()
    if text in NAMED_PANELS:
        start, stop = NAMED_PANELS[text]
        return list(range(start, stop))
    try:
        if text.startswith("["):
            seeds = [int(s) for s in json.loads(text)]
        elif ":" in text:
            start, stop = (int(part) for part in text.split(":"))
            seeds = list(range(start, stop))
        else:
            seeds = [int(text)]
    except (ValueError, TypeError):
        seeds = None
    if not seeds or any(s < 0 for s in seeds) or len(set(seeds)) != len(seeds):
        raise EvaluationError(
            f"--seeds={spec!r} is not a seed panel; expected 'test', 'validation', 'A:B' with 0 <= A < B, "
            "or a list of distinct non-negative seeds like '[3,7,11]'."
        )
    return seeds


def describe_panel(spec: str, seeds: list[int]) -> str:
    """The resolved panel in one line, printed at the start of every run."""
    return f"--seeds={spec}: {len(seeds)} seed{'s' if len(seeds) != 1 else ''}, first {seeds[0]}, last {seeds[-1]}"


def raw_seed_spec(argv: list[str], config_path: str | None) -> str | None:
    """The `seeds` value as the user wrote it: the last `--seeds=X` / `--seeds X` of the command
    line, else the `seeds:` scalar of the config file as it stands in the file (read with
    `yaml.compose`, which keeps a scalar's text, before any YAML 1.1 resolution). None if neither
    sets it."""
    from lerobot.configs.parser import parse_arg

    found = None
    for index, arg in enumerate(argv):  # parse_arg returns the first occurrence; argparse keeps the last
        if arg.startswith(f"--{SEEDS_FLAG}=") or arg == f"--{SEEDS_FLAG}":
            found = parse_arg(SEEDS_FLAG, argv[index:])
    if found is not None or config_path is None:
        return found
    import yaml

    try:
        node = yaml.compose(Path(config_path).read_text())
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return None  # the config file's own check reports it
    if not isinstance(node, yaml.MappingNode):
        return None
    for key, value in node.value:
        if isinstance(key, yaml.ScalarNode) and key.value == SEEDS_FLAG:
            if isinstance(value, yaml.ScalarNode):
                return value.value
            if isinstance(value, yaml.SequenceNode):
                return "[" + ",".join(item.value for item in value.value if isinstance(item, yaml.ScalarNode)) + "]"
    return None


def check_disjoint(panel: list[int], name: str, dataset_root: Path | None, allow_training_seeds: bool = False) -> str | None:
    """Refuse a panel that shares seeds with the collection a policy was trained on (followed
    through labelled copies, `data/provenance.py`); with `allow_training_seeds` (a diagnostic on the
    training data) say so in a note instead.

    Returns a note when the training seeds could not be established (the check could not be made)."""
    from lerobot_diffuser.data.provenance import training_seeds

    if dataset_root is None:
        return f"{name}: the checkpoint names no training dataset (no dataset.root in train_config.json); panel disjointness not checked"
    seeds, found_in = training_seeds(dataset_root)
    if seeds is None:
        return f"{name}: training seeds unknown ({found_in}); panel disjointness not checked"
    overlap = sorted(seeds.intersection(panel))
    if overlap:
        shown = ", ".join(map(str, overlap[:5])) + (", ..." if len(overlap) > 5 else "")
        used = (f"{len(overlap)} panel seeds ({shown}) were used to collect the training data of "
                f"{name} ({dataset_root}, seeds from {found_in})")
        if allow_training_seeds:
            return f"{used}: --allow_training_seeds=true, a diagnostic on the training data, not a held-out result"
        raise EvaluationError(f"--seeds: {used}; evaluate on held-out seeds, e.g. --seeds=test "
                              "(or --allow_training_seeds=true for a diagnostic on the training data).")
    return None
