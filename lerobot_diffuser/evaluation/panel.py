"""Seed panels: the one list of env seeds every row of a comparison is evaluated on.

Collections seed episode i with `seed + i` from a small `--seed` (0 by default), so the named
panels start far above any collection: `test` (1000000-1000049) is the panel the README reports,
`validation` (2000000-2000049) the one to tune on. The harness also refuses a panel that overlaps
the seeds of a checkpoint's training collection when it can find that collection's record.
"""

from __future__ import annotations

import json
from pathlib import Path

from lerobot_diffuser.evaluation.config import EvaluationError

NAMED_PANELS = {"test": (1_000_000, 1_000_050), "validation": (2_000_000, 2_000_050)}


def parse_seed_panel(spec: str) -> list[int]:
    """"test" | "validation" | "A:B" (A inclusive, B exclusive) | "[s1, s2, ...]" -> list of seeds."""
    text = str(spec).strip()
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


def collection_seeds(dataset_root: Path) -> set[int] | None:
    """Env seeds used by a lerobot-diffuser-collect dataset (meta/collection.json), None if unknown."""
    path = Path(dataset_root) / "meta" / "collection.json"
    if not path.exists():
        return None
    info = json.loads(path.read_text())
    total = json.loads((Path(dataset_root) / "meta" / "info.json").read_text()).get("total_episodes", 0)
    return set(range(int(info["seed"]), int(info["seed"]) + int(total)))


def check_disjoint(panel: list[int], name: str, dataset_root: Path | None) -> str | None:
    """Refuse a panel that shares seeds with the collection a policy was trained on.

    Returns a note when the training collection could not be found (the check could not be made)."""
    if dataset_root is None:
        return f"{name}: training dataset unknown; panel disjointness not checked"
    seeds = collection_seeds(dataset_root)
    if seeds is None:
        # A labelled copy points at its source through meta/returns.json.
        returns = Path(dataset_root) / "meta" / "returns.json"
        if returns.exists():
            source = json.loads(returns.read_text()).get("source_root")
            if source:
                seeds = collection_seeds(Path(source))
    if seeds is None:
        return f"{name}: no collection record under {dataset_root}; panel disjointness not checked"
    overlap = sorted(seeds.intersection(panel))
    if overlap:
        raise EvaluationError(
            f"--seeds: {len(overlap)} panel seeds (e.g. {overlap[:3]}) were used to collect the training data of "
            f"{name} ({dataset_root}); evaluate on held-out seeds, e.g. --seeds=test."
        )
    return None
