"""From the artifact's files alone: episode summaries, metrics.json, failures.json, report.md, plots.

`finalize(out)` is what a run ends with and what `lerobot-diffuser-eval --replay=OUT` runs: it reads
config.json and episodes.parquet (merging parts/ first after a run) and writes everything else.
"""

from __future__ import annotations

import dataclasses
import json
from collections import Counter
from pathlib import Path

import numpy as np

from lerobot_diffuser.evaluation.config import FailureRulesConfig
from lerobot_diffuser.evaluation.failures import EpisodeContext, failed, label_episode
from lerobot_diffuser.evaluation.metrics import disagreement_metrics, fmt, summarise_group, value_metrics
from lerobot_diffuser.evaluation.perturbations import parse_perturbation
from lerobot_diffuser.evaluation.trace import JSON_COLUMNS, glossary



def load_trace(out: Path, merge_parts: bool):
    import pandas as pd

    episodes = out / "episodes.parquet"
    if merge_parts:
        parts = sorted((out / "parts").glob("*.parquet"))
        frames = [pd.read_parquet(p) for p in parts]
        trace = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()
        trace.to_parquet(episodes)
    return pd.read_parquet(episodes)


def _decode(row: dict) -> dict:
    for key in JSON_COLUMNS:
        value = row.get(key)
        if isinstance(value, str):
            row[key] = json.loads(value) if value else None
    for key in ("state", "env_state", "action", "scores", "candidate_feasible", "candidate_reasons"):
        if key in row and row[key] is not None and not isinstance(row[key], list):
            row[key] = list(row[key])
    return row


def episode_summary(rows: list[dict]) -> dict:
    states = [np.asarray(r["state"], dtype=float) for r in rows if len(r["state"])]
    dims = min(3, len(states[0])) if states else 0
    positions = np.array([s[:dims] for s in states]) if states else np.zeros((0, 0))
    collisions = [r["collision"] for r in rows]
    has_collision_signal = all(c is not None for c in collisions) and not rows[-1]["error"]
    success_steps = [r["step"] for r in rows if r["success"]]
    collision_steps = [r["step"] for r in rows if r["collision"]]
    return {
        "policy": rows[0]["policy"],
        "perturbation": rows[0]["perturbation"],
        "seed": int(rows[0]["seed"]),
        "length": len(rows),
        "success": bool(success_steps),
        "collided": (bool(collision_steps) if has_collision_signal else (True if collision_steps else None)),
        "collisions": len(collision_steps),
        "first_collision_step": collision_steps[0] if collision_steps else None,
        "return": float(sum(r["reward"] for r in rows)),
        "path_length": float(np.linalg.norm(np.diff(positions, axis=0), axis=1).sum()) if len(positions) > 1 else 0.0,
        "time_to_success": (success_steps[0] + 1) if success_steps else None,
        "error": rows[-1]["error"],
        "max_path_disagreement": _max_finite(r.get("path_disagreement") for r in rows if r["planned"]),
        "max_score_disagreement": _max_finite(r.get("score_disagreement") for r in rows if r["planned"]),
        "first_plan_score": _chosen_score(next((r for r in rows if r["planned"]), None)),
    }


def _chosen_score(row: dict | None) -> float | None:
    """The score (Diffuser: the value head's predicted return) of the candidate that ran at a plan."""
    if row is None:
        return None
    scores, index = row.get("scores"), row.get("chosen_index")
    if scores is None or len(scores) == 0 or index is None or not 0 <= int(index) < len(scores):
        return None
    value = float(scores[int(index)])
    return value if np.isfinite(value) else None


def _max_finite(values) -> float | None:
    finite = [float(v) for v in values if v is not None and np.isfinite(v)]
    return max(finite) if finite else None


def _plans(rows: list[dict]) -> list[dict]:
    return [
        {
            "latency_ms": float(r["plan_latency_ms"]),
            "filtered": bool(r["filtered"]),
            "no_feasible": bool(r["resamples"] > 0 or str(r["status"]).startswith("fallback")),
            "fallback": str(r["status"]).startswith("fallback"),
        }
        for r in rows
        if r["planned"] and not np.isnan(r["plan_latency_ms"])
    ]


def finalize(out: Path, merge_parts: bool = True) -> Path:
    out = Path(out)
    config = json.loads((out / "config.json").read_text())
    trace = load_trace(out, merge_parts)
    by_episode: dict[tuple, list[dict]] = {}
    for row in trace.sort_values(["policy", "perturbation", "seed", "step"]).to_dict("records") if len(trace) else []:
        by_episode.setdefault((row["policy"], row["perturbation"], int(row["seed"])), []).append(_decode(row))
    summaries = {key: episode_summary(rows) for key, rows in by_episode.items()}

    # The run's thresholds; an artifact written before a threshold existed gets its default.
    known = {f.name for f in dataclasses.fields(FailureRulesConfig)}
    rules = FailureRulesConfig(**{k: v for k, v in config["config"].get("failure", {}).items() if k in known})
    failures = []
    for key, summary in summaries.items():
        if not failed(summary):
            continue
        policy, perturbation, seed = key
        twin = summaries.get((policy, "none", seed))
        info = config.get("policy_info", {}).get(policy, {})
        ctx = EpisodeContext(
            perturbation_observation_only=parse_perturbation(perturbation).observation_only,
            clean_twin_succeeded=bool(twin and not failed(twin)),
            state_range=info.get("state_range"),
            policy_latency_budget_ms=info.get("latency_budget_ms"),
            rules=rules,
        )
        label, evidence = label_episode(summary, by_episode[key], ctx)
        failures.append({"policy": policy, "perturbation": perturbation, "seed": seed, "label": label,
                         "evidence": evidence, "success": summary["success"], "collided": summary["collided"],
                         **({"traceback": summary["error"]} if summary["error"] else {})})

    metrics = {"rows": {}, "not_applicable": config.get("not_applicable", {})}
    for policy in config["config"]["policies"]:
        for perturbation in config["perturbations"]:
            keys = [k for k in summaries if k[0] == policy and k[1] == perturbation]
            if not keys:
                continue
            group = summarise_group([summaries[k] for k in keys], [p for k in keys for p in _plans(by_episode[k])])
            group["failure_labels"] = dict(Counter(
                f["label"] for f in failures if f["policy"] == policy and f["perturbation"] == perturbation
            ))
            labels = {f["seed"]: f["label"] for f in failures if f["policy"] == policy and f["perturbation"] == perturbation}
            group["disagreement"] = disagreement_metrics([summaries[k] for k in keys], labels)
            group["value_head"] = value_metrics([summaries[k] for k in keys])
            settings = (config.get("row_info", {}).get(f"{policy}|{perturbation}") or {}).get("sampling")
            if settings:  # runs before rows recorded their settings have none
                group["settings"] = settings
            metrics["rows"][f"{policy}|{perturbation}"] = {"policy": policy, "perturbation": perturbation, **group}
    (out / "metrics.json").write_text(json.dumps(metrics, indent=1))
    (out / "failures.json").write_text(json.dumps(failures, indent=1))
    (out / "report.md").write_text(render_report(config, metrics, failures))
    plot(out, config, metrics, by_episode)
    return out


# ---- report ----------------------------------------------------------------------------------

HEADER = ("policy", "n", "success", "collision rate", "collisions/ep", "return", "path (m)", "steps to success",
          "plan p50 ms", "plan p95 ms", "no feasible", "fallback")


def _row_cells(name: str, m: dict) -> list[str]:
    return [
        name, str(m["n_episodes"]), fmt(m["success_rate"], True), fmt(m["collision_rate"], True),
        fmt(m["collisions_per_episode"]), fmt(m["return"]), fmt(m["path_length"]), fmt(m["time_to_success"], digits=1),
        fmt(m["plan_latency_p50_ms"], digits=1), fmt(m["plan_latency_p95_ms"], digits=1),
        fmt(m["no_feasible_share"], True), fmt(m["fallback_share"], True),
    ]


def _table(lines: list[list[str]]) -> str:
    head = "| " + " | ".join(HEADER) + " |\n|" + "---|" * len(HEADER) + "\n"
    return head + "".join("| " + " | ".join(cells) + " |\n" for cells in lines)


def _delta(row: dict, base: dict, metric: str) -> str:
    a, b = row[metric]["value"], base[metric]["value"]
    return "n/a" if a is None or b is None else f"{100 * (a - b):+.0f}"


def render_report(config: dict, metrics: dict, failures: list[dict]) -> str:
    rows, na = metrics["rows"], metrics["not_applicable"]
    seeds = config["seeds"]
    lines = [
        "# lerobot-diffuser-eval report\n",
        f"- env: `{config['env']['type']}` task `{config['env']['task']}`",
        f"- seed panel `{config['config']['seeds']}`: {len(seeds)} seeds ({seeds[0]} ... {seeds[-1]})",
        f"- command: `{config['command']}`",
        f"- git commit: `{config.get('git_commit')}`; versions: "
        + ", ".join(f"{k} {v}" for k, v in config.get("versions", {}).items()),
        "- intervals: 95%, Wilson for rates, percentile bootstrap for means and latency percentiles",
        "- `mpc`: CEM over piecewise-constant action sequences on the task's kinematic model (gripper as a "
        "first-order lag of the OSC command, hand and obstacle as boxes), not a simulator copy",
        "- `expert`: the scripted expert with privileged scene geometry, collision-free modes only",
    ]
    for name, checkpoint in config["checkpoints"].items():
        if "path" in checkpoint:
            lines.append(f"- `{name}`: `{checkpoint['path']}` (sha256 {checkpoint['sha256'][:12]})")
    lines += [f"- note: {n}" for n in config.get("notes", [])]
    for perturbation in config["perturbations"]:
        table = [_row_cells(r["policy"], r) for r in rows.values() if r["perturbation"] == perturbation]
        table += [[k.split("|")[0], "n/a"] + ["n/a"] * (len(HEADER) - 2) for k in na if k.split("|")[1] == perturbation]
        if table:
            lines += [f"\n## perturbation `{perturbation}`\n", _table(table)]
    lines += _settings_section(rows)
    if na:
        lines.append("\n## Not applicable\n")
        lines += [f"- `{k.split('|')[0]}` under `{k.split('|')[1]}`: {reason}" for k, reason in na.items()]
    against = [(row, rows[f"{row['policy']}|none"]) for row in rows.values()
               if row["perturbation"] != "none" and f"{row['policy']}|none" in rows]
    if against:  # a run without perturbations (or without their clean twins) has nothing to compare
        lines.append("\n## Against `none`\n")
        lines.append("| policy | perturbation | success change (points) | collision-rate change (points) |\n|---|---|---|---|")
        lines += [f"| {row['policy']} | {row['perturbation']} | {_delta(row, base, 'success_rate')} | "
                  f"{_delta(row, base, 'collision_rate')} |" for row, base in against]
    lines += _disagreement_section(rows)
    lines += _value_section(rows)
    lines.append("\n## Postmortem: failed episodes by label\n")
    if not failures:
        lines.append("No episode failed.")
    for (policy, perturbation) in sorted({(f["policy"], f["perturbation"]) for f in failures}):
        group = [f for f in failures if f["policy"] == policy and f["perturbation"] == perturbation]
        counts = Counter(f["label"] for f in group)
        lines.append(f"- **{policy}** / `{perturbation}`: {len(group)} failed: "
                     + ", ".join(f"{label} {count}" for label, count in counts.most_common()))
        for label in counts:
            example = next(f for f in group if f["label"] == label)
            lines.append(f"  - {label}, e.g. seed {example['seed']}: {example['evidence']}")
    lines.append("\nPlots: `success_collision.png`, `paths.png`.\n")
    lines += ["\n## Trace columns (`episodes.parquet`)\n", *glossary()]
    return "\n".join(lines) + "\n"


def _settings_section(rows: dict) -> list[str]:
    """What each row sampled with, as its policy was built (a default resolved from the data included)."""
    with_settings = [r for r in rows.values() if r.get("settings")]
    if not with_settings:
        return []
    lines = [
        "\n## Settings that ran\n",
        "Per row, read from the policy as built: the checkpoint's config with the row's flags, the perturbation's "
        "overrides and any value the policy chose when made (Decision Diffuser's unset n_action_steps and guidance_weight).\n",
        "| policy | perturbation | settings |\n|---|---|---|",
    ]
    for r in with_settings:
        cells = ", ".join(f"{name} {_setting(value)}" for name, value in r["settings"].items())
        lines.append(f"| {r['policy']} | {r['perturbation']} | {cells} |")
    return lines


def _setting(value) -> str:
    if isinstance(value, list):
        return "[" + ", ".join(_setting(v) for v in value) + "]"
    return str(value).lower() if isinstance(value, bool) else str(value)


def _auc(metric: dict | None) -> str:
    if not metric or metric.get("value") is None:
        return "n/a"
    return f"{metric['value']:.2f} [{metric['low']:.2f}, {metric['high']:.2f}] ({metric['n_positive']} vs {metric['n_negative']})"


def _disagreement_section(rows: dict) -> list[str]:
    """Does the candidates' spread predict failure? One line per row that drew several candidates."""
    with_spread = [r for r in rows.values() if r.get("disagreement")]
    if not with_spread:
        return []
    lines = [
        "\n## Plan disagreement as a failure predictor\n",
        "Per episode, the largest disagreement of its plans (path: mean pairwise distance of the candidates' planned "
        "end-effector paths; score: std of their value scores); AUROC for 'failed or collided' against clean "
        "successes (0.5 = chance), 95% stratified bootstrap, (failed vs clean episodes).\n",
        "| policy | perturbation | path AUROC | score AUROC | path AUROC by failure label |\n|---|---|---|---|---|",
    ]
    for r in with_spread:
        path, score = r["disagreement"].get("path") or {}, r["disagreement"].get("score") or {}
        by_label = "; ".join(f"{label} {_auc(m)}" for label, m in (path.get("by_label") or {}).items()) or "n/a"
        lines.append(f"| {r['policy']} | {r['perturbation']} | {_auc(path.get('failed_or_collided'))} | "
                     f"{_auc(score.get('failed_or_collided'))} | {by_label} |")
    return lines


def _value_section(rows: dict) -> list[str]:
    """Does the value head know a good plan from a bad one on these held-out episodes?"""
    scored = [r for r in rows.values() if (r.get("value_head") or {}).get("clean_success")]
    if not scored:
        return []
    lines = [
        "\n## The value head on held-out episodes\n",
        "Per episode, the score of the first plan that ran (Diffuser: the value head's predicted return); AUROC for a "
        "clean success (succeeded without a collision) against the other episodes (0.5 = chance: ranking candidates by "
        "this score cannot help), 95% stratified bootstrap, (clean vs other episodes), and the mean score of each side.\n",
        "| policy | perturbation | AUROC | mean score, clean | mean score, other |\n|---|---|---|---|---|",
    ]
    for r in scored:
        value = r["value_head"]
        means = [("n/a" if m is None else f"{m:.3f}") for m in (value["mean_score_clean"], value["mean_score_other"])]
        lines.append(f"| {r['policy']} | {r['perturbation']} | {_auc(value['clean_success'])} | {means[0]} | {means[1]} |")
    return lines


def summary_table(out: Path) -> str:
    metrics = json.loads((Path(out) / "metrics.json").read_text())
    lines = [f"{'policy':<16} {'perturbation':<20} {'n':>3} {'success':>22} {'collided':>22} {'plan p50 ms':>12}"]
    for r in metrics["rows"].values():
        lines.append(
            f"{r['policy']:<16} {r['perturbation']:<20} {r['n_episodes']:>3} {fmt(r['success_rate'], True):>22} "
            f"{fmt(r['collision_rate'], True):>22} {fmt(r['plan_latency_p50_ms'], digits=1).split(' ')[0]:>12}"
        )
    for key, reason in metrics["not_applicable"].items():
        lines.append(f"{key.split('|')[0]:<16} {key.split('|')[1]:<20}   n/a: {reason}")
    return "\n".join(lines)


# ---- plots -----------------------------------------------------------------------------------


def plot(out: Path, config: dict, metrics: dict, by_episode: dict) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    perturbations = config["perturbations"]
    policies = list(config["config"]["policies"])
    fig, axes = plt.subplots(1, 2, figsize=(max(8, 1.6 * len(policies) * len(perturbations)), 4))
    width = 0.8 / max(1, len(perturbations))
    for ax, metric, title in ((axes[0], "success_rate", "success rate"), (axes[1], "collision_rate", "collision rate")):
        for j, perturbation in enumerate(perturbations):
            xs, ys, lo, hi = [], [], [], []
            for i, policy in enumerate(policies):
                row = metrics["rows"].get(f"{policy}|{perturbation}")
                if row is None or row[metric]["value"] is None:
                    continue
                m = row[metric]
                xs.append(i + j * width)
                ys.append(m["value"])
                lo.append(max(0.0, m["value"] - m["low"]))  # rounding can put the value a hair outside
                hi.append(max(0.0, m["high"] - m["value"]))
            ax.bar(xs, ys, width, yerr=[lo, hi], capsize=3, label=perturbation)
        ax.set_xticks([i + width * (len(perturbations) - 1) / 2 for i in range(len(policies))], policies, rotation=20)
        ax.set_ylim(0, 1.05)
        ax.set_title(f"{title} (95% interval)")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "success_collision.png", dpi=100)
    plt.close(fig)

    n_plot = int(config["config"].get("plot_episodes", 2))
    chosen = []
    for policy in policies:
        keys = sorted(k for k in by_episode if k[0] == policy and k[1] == perturbations[0])[:n_plot]
        chosen += keys
    if not chosen:
        return
    columns = min(4, len(chosen))
    rows = -(-len(chosen) // columns)
    fig, axes = plt.subplots(rows, columns, figsize=(3.2 * columns, 3.4 * rows), squeeze=False)
    for ax in axes.flat[len(chosen):]:
        ax.axis("off")
    for ax, key in zip(axes.flat, chosen, strict=False):
        _draw_episode(ax, key, by_episode[key])
    fig.tight_layout()
    fig.savefig(out / "paths.png", dpi=100)
    plt.close(fig)


def _draw_episode(ax, key, rows: list[dict]) -> None:
    from matplotlib.patches import Circle, Rectangle

    scene = rows[0].get("scene") or {}
    if "obstacle_pos" in scene:
        c, h = scene["obstacle_pos"], scene["obstacle_half_size"]
        ax.add_patch(Rectangle((c[0] - h[0], c[1] - h[1]), 2 * h[0], 2 * h[1], color=(0.35, 0.35, 0.75), alpha=0.6))
    if "target_pos" in scene:
        ax.add_patch(Circle(scene["target_pos"][:2], 0.03, color=(0.1, 0.8, 0.1), alpha=0.5))
    for row in rows:
        if not row["planned"] or not row.get("candidate_positions"):
            continue
        for n, path in enumerate(row["candidate_positions"]):
            path = np.asarray(path)
            if path.ndim != 2 or path.shape[1] < 2:
                continue
            ok = row["candidate_feasible"][n] if n < len(row["candidate_feasible"]) else None
            color = (0.6, 0.6, 0.6) if ok is None else (0.1, 0.7, 0.1) if ok else (0.85, 0.1, 0.1)
            ax.plot(path[:, 0], path[:, 1], color=color, lw=0.5, alpha=0.5)
        chosen = np.asarray(row["plan_positions"] or [])
        if chosen.ndim == 2 and chosen.shape[1] >= 2:
            ax.plot(chosen[:, 0], chosen[:, 1], color=(1.0, 0.75, 0.0), lw=1.2)
    states = np.array([r["state"][:2] for r in rows if len(r["state"]) >= 2])
    if len(states):
        ax.plot(states[:, 0], states[:, 1], color=(0.1, 0.3, 1.0), lw=1.5)
        ax.plot(*states[0], "ko", ms=3)
    success = any(r["success"] for r in rows)
    collided = any(bool(r["collision"]) for r in rows)
    ax.set_title(f"{key[0]} seed {key[2]}\n{'success' if success else 'no success'}{', collided' if collided else ''}",
                 fontsize=8)
    ax.set_aspect("equal", adjustable="datalim")
    ax.tick_params(labelsize=6)
