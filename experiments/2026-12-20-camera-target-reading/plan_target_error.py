"""Does the plan end on the target? A diagnostic over an evaluation artifact's plans.

From the cameras the target is never given to the planner: it must be read from the images. This
reads, for every episode of an artifact, the plans made on the approach (the gripper within
`--radius` of the target, before success), takes the last planned position of each, and averages
them: where the planner believed the approach ends. Over the episodes of a row it fits, per axis,
that end on the true target: a slope of 1 means the plan follows the target along that axis, 0
that it ends at the same place whatever the target (the data's mean, say), with the closed loop and
the success radius left to make up the difference.

    python experiments/2026-12-20-camera-target-reading/plan_target_error.py --artifact outputs/eval/NAME [--perturbation none]

A second table asks whether the executed steps follow those plans: for each plan on the approach, the
robot's displacement over the steps executed before the next plan against the displacement the plan
put there, fitted per axis through the origin (a gain of 1: the actions realise the plan's motion
along that axis; 0: they move along it regardless of the plan), with the distance between where the
chunk ended and where the plan said it would (centimetres).

It reads `episodes.parquet` (columns: lerobot_diffuser/evaluation/trace.py) and the scene's
`--target_key` (ObstacleReach's and EdgeGrasp's `target_pos`); it writes nothing.
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow.parquet as pq

from lerobot_diffuser.cli import exit_on_user_error
from lerobot_diffuser.errors import UserInputError

AXES = ("x", "y", "z")
COLUMNS = ("policy", "perturbation", "seed", "step", "state", "scene", "planned", "plan_positions", "success")


def approach_ends(steps: pd.DataFrame, target_key: str, radius: float) -> pd.DataFrame:
    """One row per episode: the target, the mean end of the plans made on the approach, and success."""
    rows = []
    for (policy, perturbation, seed), episode in steps.sort_values("step").groupby(["policy", "perturbation", "seed"]):
        scene = json.loads(episode["scene"].iloc[0])
        if target_key not in scene:
            raise UserInputError(f"--target_key {target_key!r} is not in the scene of {policy} seed {seed} (keys: {sorted(scene)}).")
        target = np.asarray(scene[target_key], dtype=float)
        ends = []
        for row in episode.itertuples():
            if row.success:
                break
            if row.planned and isinstance(row.plan_positions, str) and row.plan_positions:
                if np.linalg.norm(np.asarray(row.state[:3], dtype=float) - target) < radius:
                    ends.append(json.loads(row.plan_positions)[-1])
        if ends:
            rows.append({"policy": policy, "perturbation": perturbation, "seed": int(seed), "target": target,
                         "end": np.mean(np.asarray(ends, dtype=float), axis=0), "success": bool(episode["success"].any())})
    return pd.DataFrame(rows)


def approach_chunks(steps: pd.DataFrame, target_key: str, radius: float) -> pd.DataFrame:
    """One row per plan on the approach: its planned and the executed displacement until the next plan.

    The executed chunk ends at the next plan, or at the episode's last recorded state (the state after
    the last action is not in the trace); a plan whose chunk has no step after it does not count.
    """
    rows = []
    for (policy, perturbation, seed), episode in steps.sort_values("step").groupby(["policy", "perturbation", "seed"]):
        target = np.asarray(json.loads(episode["scene"].iloc[0])[target_key], dtype=float)
        positions = np.stack([np.asarray(s[:3], dtype=float) for s in episode["state"]])
        planned, success = episode["planned"].to_numpy(), episode["success"].to_numpy()
        plans = np.flatnonzero(planned)
        succeeded = bool(success.any())
        for start, next_plan in zip(plans, [*plans[1:], len(episode) - 1], strict=True):
            if success[start]:
                break
            plan = episode["plan_positions"].iloc[start]
            if not (isinstance(plan, str) and plan) or np.linalg.norm(positions[start] - target) >= radius:
                continue
            plan = np.asarray(json.loads(plan), dtype=float)
            k = min(int(next_plan - start), len(plan) - 1)
            if k < 1:
                continue
            rows.append({"policy": policy, "perturbation": perturbation, "seed": int(seed), "success": succeeded, "steps": k,
                         "planned": plan[k] - plan[0], "executed": positions[start + k] - positions[start],
                         "miss": float(np.linalg.norm(positions[start + k] - plan[k]))})
    return pd.DataFrame(rows)


def summarise_following(chunks: pd.DataFrame) -> list[dict]:
    """Per policy row: the gain of the executed displacement on the planned one per axis, and the chunk's miss."""
    out = []
    if chunks.empty:  # every plan on the approach was the episode's last step: nothing executed to compare
        return out
    for (policy, perturbation), group in chunks.groupby(["policy", "perturbation"]):
        planned, executed = np.stack(group["planned"].to_list()), np.stack(group["executed"].to_list())
        record = {"policy": policy, "perturbation": perturbation, "plans": len(group), "steps_per_plan": float(group["steps"].mean())}
        for axis, name in enumerate(AXES):
            energy = float(planned[:, axis] @ planned[:, axis])
            record[f"gain_{name}"] = float(planned[:, axis] @ executed[:, axis]) / energy if energy > 0 else float("nan")
        steps = group["steps"].to_numpy()
        record["planned_step_cm"] = float(100 * np.mean(np.linalg.norm(planned, axis=1) / steps))
        record["executed_step_cm"] = float(100 * np.mean(np.linalg.norm(executed, axis=1) / steps))
        record["miss_cm"] = float(100 * group["miss"].mean())
        failed = group[~group["success"]]
        record["miss_cm_failed"] = float(100 * failed["miss"].mean()) if len(failed) else float("nan")
        out.append(record)
    return out


def summarise(ends: pd.DataFrame) -> list[dict]:
    """Per policy row: the slope of the plan's end on the target and the mean absolute error, per axis."""
    out = []
    for (policy, perturbation), group in ends.groupby(["policy", "perturbation"]):
        target, end = np.stack(group["target"].to_list()), np.stack(group["end"].to_list())
        record = {"policy": policy, "perturbation": perturbation, "episodes": len(group)}
        for axis, name in enumerate(AXES):
            spread = np.ptp(target[:, axis])
            record[f"slope_{name}"] = float(np.polyfit(target[:, axis], end[:, axis], 1)[0]) if spread > 0 else float("nan")
            record[f"mae_{name}_cm"] = float(100 * np.mean(np.abs(end[:, axis] - target[:, axis])))
        failed = group[~group["success"]]
        record["failed"] = {int(r.seed): [round(100 * float(v), 1) for v in r.end - r.target] for r in failed.itertuples()}
        out.append(record)
    return out


def markdown(records: list[dict]) -> str:
    head = "| row | perturbation | episodes | slope x / y / z | mean abs error x / y / z (cm) | failed episodes: end - target (cm) |"
    lines = [head, "|" + "---|" * 6]
    for r in records:
        slopes = " / ".join(f"{r[f'slope_{a}']:.2f}" for a in AXES)
        errors = " / ".join(f"{r[f'mae_{a}_cm']:.1f}" for a in AXES)
        failed = ", ".join(f"{seed}: {tuple(v)}" for seed, v in r["failed"].items()) or "none"
        lines.append(f"| {r['policy']} | `{r['perturbation']}` | {r['episodes']} | {slopes} | {errors} | {failed} |")
    return "\n".join(lines)


def markdown_following(records: list[dict]) -> str:
    head = ("| row | perturbation | plans on the approach | steps per plan | gain x / y / z | planned / executed step (cm) "
            "| miss at the chunk's end (cm): all / failed episodes |")
    lines = [head, "|" + "---|" * 7]
    for r in records:
        gains = " / ".join(f"{r[f'gain_{a}']:.2f}" for a in AXES)
        failed = "no failed episode" if np.isnan(r["miss_cm_failed"]) else f"{r['miss_cm_failed']:.1f}"
        lines.append(f"| {r['policy']} | `{r['perturbation']}` | {r['plans']} | {r['steps_per_plan']:.1f} | {gains} "
                     f"| {r['planned_step_cm']:.2f} / {r['executed_step_cm']:.2f} | {r['miss_cm']:.1f} / {failed} |")
    return "\n".join(lines)


@exit_on_user_error  # a refusal: one `error:` line, exit status 2
def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--artifact", type=Path, required=True, help="evaluation artifact folder (holds episodes.parquet)")
    parser.add_argument("--perturbation", default="none", help="perturbation rows to read, as in the artifact; 'all' for every one (default: none)")
    parser.add_argument("--radius", type=float, default=0.08, help="plans count while the gripper is this close to the target, metres (default: 0.08)")
    parser.add_argument("--target_key", default="target_pos", help="the scene's key of the target position (default: target_pos)")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a markdown table (default: off)")
    args = parser.parse_args(argv)
    trace = args.artifact / "episodes.parquet"
    if not trace.is_file():
        raise UserInputError(f"--artifact {args.artifact} has no episodes.parquet; name a finished lerobot-diffuser-eval output_dir.")
    if args.radius <= 0:
        raise UserInputError(f"--radius {args.radius} must be positive (metres), e.g. 0.08.")
    missing = sorted(set(COLUMNS) - set(pq.read_schema(trace).names))
    if missing:
        raise UserInputError(f"{trace} has no column {', '.join(missing)}: it is not a lerobot-diffuser-eval trace of this version; rerun the evaluation.")
    steps = pd.read_parquet(trace, columns=list(COLUMNS))
    if args.perturbation != "all":
        present = sorted(steps["perturbation"].unique())
        if args.perturbation not in present:
            raise UserInputError(f"--perturbation {args.perturbation!r} is not in {args.artifact} (it has {present}, or 'all').")
        steps = steps[steps["perturbation"] == args.perturbation]
    ends = approach_ends(steps, args.target_key, args.radius)
    if ends.empty:
        raise UserInputError(f"no plan in {args.artifact} was made within --radius {args.radius} m of the target; try a larger radius.")
    records = summarise(ends)
    following = summarise_following(approach_chunks(steps, args.target_key, args.radius))
    if args.json:
        print(json.dumps({"plan_ends": records, "following": following}, indent=2))
    else:
        print(markdown(records) + "\n\n" + markdown_following(following))
    print(f"read {trace}: {len(ends)} episodes with plans on the approach", file=sys.stderr)


if __name__ == "__main__":
    main()
