"""An ablation: one Decision Diffuser checkpoint's planner with another's inverse-dynamics head.

Two trainings of Decision Diffuser differ in their U-Net (another random stream) as well as in the
head whose recipe changed. On a state-only checkpoint the observation encoder has no weights, so the
head is a module of its own: writing checkpoint A with the head of checkpoint B (its weights and their
weight average) separates the head's part of a closed-loop difference from the planner's.

    python experiments/2026-12-18-head-for-noisy-sensors/swap_inverse_dynamics.py --planner A --head B --output DIR

A and B: pretrained_model folders or lerobot-train output_dirs (their checkpoints/last). They must
have the same architecture and the same normalisation statistics (trained on the same data), and
neither may hold camera encoders (whose weights the head's embedding depends on). DIR is a new
pretrained_model folder: A's files, A's config, B's head, and `composed_from.json` naming both.
"""

import argparse
import json
import shutil
import sys
from pathlib import Path

from safetensors.torch import load_file, save_file

from lerobot_diffuser.cli import exit_on_user_error
from lerobot_diffuser.errors import UserInputError
from lerobot_diffuser.evaluation.agents import resolve_checkpoint

HEAD = ".inverse_dynamics."
WEIGHTS = "model.safetensors"


def compose(planner: Path, head: Path, output: Path) -> dict:
    planner, head = resolve_checkpoint("--planner", str(planner)), resolve_checkpoint("--head", str(head))
    if output.exists():
        raise UserInputError(f"--output {output} exists; name a new folder (nothing is overwritten).")
    configs = [json.loads((folder / "config.json").read_text()) for folder in (planner, head)]
    for folder, config in zip((planner, head), configs, strict=True):
        if config.get("type") != "decision_diffuser":
            raise UserInputError(f"{folder} is a {config.get('type')!r} checkpoint; both must be decision_diffuser.")
        if any(feature.get("type") == "VISUAL" for feature in config.get("input_features", {}).values()):
            raise UserInputError(f"{folder} reads cameras, whose encoder the head's embedding depends on; state-only checkpoints only.")
    # Same data: the head's inputs and outputs are normalised with these statistics.
    stats = sorted(p.name for p in planner.glob("*.safetensors") if p.name != WEIGHTS)
    for name in stats:
        a, b = load_file(planner / name), load_file(head / name) if (head / name).is_file() else {}
        if a.keys() != b.keys() or any(not a[k].equal(b[k]) for k in a):
            raise UserInputError(f"{name} differs between {planner} and {head}: they were not trained on the same data.")
    weights, donor = load_file(planner / WEIGHTS), load_file(head / WEIGHTS)
    swapped = sorted(k for k in weights if HEAD in k)
    if not swapped or sorted(k for k in donor if HEAD in k) != swapped:
        raise UserInputError(f"the inverse-dynamics weights of {planner} and {head} do not match by name.")
    for key in swapped:
        if weights[key].shape != donor[key].shape:
            raise UserInputError(f"{key} is {tuple(weights[key].shape)} in {planner} and {tuple(donor[key].shape)} in {head}.")
        weights[key] = donor[key]
    shutil.copytree(planner, output)
    save_file(weights, output / WEIGHTS, metadata={"format": "pt"})
    record = {"planner": str(planner), "head": str(head), "swapped": swapped}
    (output / "composed_from.json").write_text(json.dumps(record, indent=2) + "\n")
    return record


@exit_on_user_error  # a refusal: one `error:` line, exit status 2
def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--planner", type=Path, required=True, help="checkpoint whose U-Net, conditions and config are kept")
    parser.add_argument("--head", type=Path, required=True, help="checkpoint whose inverse-dynamics head is taken")
    parser.add_argument("--output", type=Path, required=True, help="new pretrained_model folder to write")
    args = parser.parse_args(argv)
    record = compose(args.planner, args.head, args.output)
    print(f"wrote {args.output}: planner {record['planner']}, head {record['head']} ({len(record['swapped'])} tensors)", file=sys.stderr)


if __name__ == "__main__":
    main()
