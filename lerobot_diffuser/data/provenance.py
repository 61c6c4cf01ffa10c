"""Where a dataset's episodes came from: the env seeds a collection used, followed through copies.

`lerobot-diffuser-collect` writes `meta/collection.json` (its settings, first seed) and
`meta/collection_episodes.jsonl` (one record per episode, with its env seed). A labelled copy
(`lerobot-diffuser-label-returns`) carries that provenance in `meta/returns.json` under `source`
(`collection_provenance` of its source), so the seeds of a planner trained on the copy are known
even when the raw collection has moved or been deleted; a synthetic dataset (`lerobot-diffuser-synthesize`)
records the seeds of the dataset its start states came from in `meta/synthesis.json`. The evaluation refuses a panel that
shares seeds with them (`evaluation/panel.py`).
"""

from __future__ import annotations

import json
from pathlib import Path

from lerobot_diffuser.returns import RETURNS_METADATA_PATH as RETURNS_FILE

COLLECTION_FILE = "meta/collection.json"
EPISODES_FILE = "meta/collection_episodes.jsonl"
SYNTHESIS_FILE = "meta/synthesis.json"  # lerobot-diffuser-synthesize's provenance (data/synthesize.py)


def _read_json(path: Path) -> dict | None:
    try:
        value = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return value if isinstance(value, dict) else None


def collection_provenance(root: str | Path) -> dict | None:
    """The collection record of a `lerobot-diffuser-collect` dataset and its episodes' env seeds
    (in episode order), or None where `root` holds no collection record."""
    root = Path(root)
    record = _read_json(root / COLLECTION_FILE)
    if record is None or "seed" not in record:
        return None
    info = _read_json(root / "meta" / "info.json") or {}
    total = int(info.get("total_episodes", 0))
    seeds = None
    episodes = root / EPISODES_FILE
    if episodes.is_file():
        by_index = {}
        for line in episodes.read_text().splitlines():
            if line.strip():
                entry = json.loads(line)
                by_index[int(entry["episode_index"])] = int(entry["seed"])
        if set(by_index) >= set(range(total)):
            seeds = [by_index[i] for i in range(total)]
    if seeds is None:  # episode i resets with seed + i (collect.py)
        seeds = list(range(int(record["seed"]), int(record["seed"]) + total))
    return {"root": str(root.resolve()), "record": record, "episode_seeds": seeds}


def training_seeds(dataset_root: str | Path) -> tuple[set[int] | None, str]:
    """The env seeds of the episodes in a dataset, and how they were found (or why they were not).

    Looks for a collection record in the dataset itself, then for the provenance that the
    labeller wrote into `meta/returns.json` (and, for labelled copies made before it did, the
    collection at the source root it names)."""
    root = Path(dataset_root)
    own = collection_provenance(root)
    if own is not None:
        return set(own["episode_seeds"]), f"{COLLECTION_FILE} of {root}"
    synthesis = _read_json(root / SYNTHESIS_FILE)
    if synthesis is not None:  # start states drawn from a dataset whose seeds it recorded
        seeds = (synthesis.get("source") or {}).get("episode_seeds")
        if seeds is not None:
            return set(int(s) for s in seeds), f"the start-state dataset's seeds recorded in {root / SYNTHESIS_FILE}"
        return None, f"{root / SYNTHESIS_FILE} records no seeds for its start-state dataset"
    returns = _read_json(root / RETURNS_FILE)
    if returns is None:
        return None, f"{root} has neither {COLLECTION_FILE} nor {RETURNS_FILE}"
    source = returns.get("source") or {}
    collection = source.get("collection")
    if isinstance(collection, dict) and collection.get("episode_seeds") is not None:
        return set(int(s) for s in collection["episode_seeds"]), f"the collection record in {root / RETURNS_FILE}"
    source_root = source.get("root") or returns.get("source_root")
    if source_root:
        found = collection_provenance(source_root)
        if found is not None:
            return set(found["episode_seeds"]), f"{COLLECTION_FILE} of {source_root}, the source named in {root / RETURNS_FILE}"
        return None, f"{root / RETURNS_FILE} names the source {source_root}, which has no {COLLECTION_FILE}"
    return None, f"{root / RETURNS_FILE} does not say which collection it was labelled from"
