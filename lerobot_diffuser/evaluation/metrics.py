"""One set of metric definitions for every row of a comparison, each with a 95% interval.

Per episode (from the step trace):
    success         the env's `is_success` held at some step
    collided        the env reported a collision at some step (None where the env has no such signal)
    collisions      steps with a collision
    return          sum of the env's rewards (the env's own reward: ObstacleReach's
                    success - time - collision penalty)
    path_length     sum of the distances between consecutive observed positions (the first
                    min(3, dim) dims of observation.state: metres for robosuite's grip site)
    time_to_success steps until the first success, successful episodes only
Per policy x perturbation:
    success_rate, collision_rate        Wilson score interval over episodes
    collisions_per_episode, return, path_length, time_to_success
                                        mean, percentile bootstrap over episodes (2000 resamples)
    plan_latency_p50 / _p95 (ms)        over all planning steps, percentile bootstrap over plans
    no_feasible_share, fallback_share   share of planning steps where no candidate passed the
                                        filters on the first draw / where a fallback ran; Wilson
                                        over planning steps (steps of one episode are not
                                        independent: read the interval as optimistic)
    disagreement                        rows that draw several candidates: how well the episode's
                                        largest plan disagreement (PlanRecord.path_disagreement,
                                        .score_disagreement) predicts failure, as AUROC (0.5 =
                                        chance, 1 = every failed or colliding episode disagreed
                                        more than every clean success), against "failed or
                                        collided" and per failure label; stratified bootstrap
    value_head                          rows whose plans carry scores (Diffuser's value head): how
                                        well the score of the first plan that ran predicts a clean
                                        success (succeeded, no collision), as AUROC over episodes
                                        (0.5 = the value head ranks no better than chance on these
                                        held-out episodes), with the mean score of each side
"""

from __future__ import annotations

import math

import numpy as np

Z95 = 1.959963984540054
BOOTSTRAP_RESAMPLES = 2000


def wilson(successes: int, n: int) -> dict:
    if n == 0:
        return {"value": None, "low": None, "high": None, "n": 0}
    p = successes / n
    denominator = 1 + Z95**2 / n
    centre = (p + Z95**2 / (2 * n)) / denominator
    half = Z95 * math.sqrt(p * (1 - p) / n + Z95**2 / (4 * n * n)) / denominator
    return {"value": p, "low": max(0.0, centre - half), "high": min(1.0, centre + half), "n": n}


def bootstrap(values, statistic=np.mean, seed: int = 0) -> dict:
    values = np.asarray([v for v in values if v is not None and not np.isnan(v)], dtype=float)
    if len(values) == 0:
        return {"value": None, "low": None, "high": None, "n": 0}
    rng = np.random.default_rng(seed)
    draws = values[rng.integers(0, len(values), size=(BOOTSTRAP_RESAMPLES, len(values)))]
    stats = statistic(draws, axis=1)
    low, high = np.percentile(stats, [2.5, 97.5])
    return {"value": float(statistic(values)), "low": float(low), "high": float(high), "n": int(len(values))}


def _p95(values, axis=None):
    return np.percentile(values, 95, axis=axis)


def _p50(values, axis=None):
    return np.percentile(values, 50, axis=axis)


def summarise_group(episodes: list[dict], plans: list[dict]) -> dict:
    """Metrics of one policy x perturbation from its episode summaries and planning-step records."""
    n = len(episodes)
    collided = [e["collided"] for e in episodes if e["collided"] is not None]
    metrics = {
        "n_episodes": n,
        "success_rate": wilson(sum(e["success"] for e in episodes), n),
        "collision_rate": wilson(sum(collided), len(collided)) if len(collided) == n else wilson(0, 0),
        "collisions_per_episode": bootstrap([e["collisions"] for e in episodes if e["collided"] is not None]),
        "return": bootstrap([e["return"] for e in episodes]),
        "path_length": bootstrap([e["path_length"] for e in episodes]),
        "time_to_success": bootstrap([e["time_to_success"] for e in episodes if e["success"]]),
        "errors": sum(bool(e["error"]) for e in episodes),
    }
    latencies = [p["latency_ms"] for p in plans]
    metrics["plan_latency_p50_ms"] = bootstrap(latencies, _p50)
    metrics["plan_latency_p95_ms"] = bootstrap(latencies, _p95)
    filtered = [p for p in plans if p["filtered"]]
    metrics["no_feasible_share"] = wilson(sum(p["no_feasible"] for p in filtered), len(filtered))
    metrics["fallback_share"] = wilson(sum(p["fallback"] for p in filtered), len(filtered))
    metrics["planning_steps"] = len(plans)
    return metrics


def fmt(metric: dict, percent: bool = False, digits: int = 2) -> str:
    """'0.84 [0.71, 0.92]' (or percentages); 'n/a' when there is nothing to measure."""
    if metric is None or metric.get("value") is None:
        return "n/a"
    scale, suffix = (100.0, "%") if percent else (1.0, "")
    d = 0 if percent else digits
    return (
        f"{metric['value'] * scale:.{d}f}{suffix} [{metric['low'] * scale:.{d}f}, {metric['high'] * scale:.{d}f}]"
    )


def auroc(positives, negatives, seed: int = 0) -> dict:
    """P(score of a positive > score of a negative) + half the ties (the Mann-Whitney AUC), with a
    95% stratified percentile-bootstrap interval; None where either side is empty."""
    pos = np.asarray([v for v in positives if v is not None and np.isfinite(v)], dtype=float)
    neg = np.asarray([v for v in negatives if v is not None and np.isfinite(v)], dtype=float)
    result = {"value": None, "low": None, "high": None, "n_positive": int(len(pos)), "n_negative": int(len(neg))}
    if len(pos) == 0 or len(neg) == 0:
        return result

    def auc(a: np.ndarray, b: np.ndarray) -> np.ndarray:  # a (R, P), b (R, N) -> (R,)
        greater = (a[:, :, None] > b[:, None, :]).mean(axis=(1, 2))
        ties = (a[:, :, None] == b[:, None, :]).mean(axis=(1, 2))
        return greater + 0.5 * ties

    rng = np.random.default_rng(seed)
    draws = auc(pos[rng.integers(0, len(pos), (BOOTSTRAP_RESAMPLES, len(pos)))],
                neg[rng.integers(0, len(neg), (BOOTSTRAP_RESAMPLES, len(neg)))])
    low, high = np.percentile(draws, [2.5, 97.5])
    return {**result, "value": float(auc(pos[None], neg[None])[0]), "low": float(low), "high": float(high)}


def _clean_success(episode: dict) -> bool:
    return bool(episode["success"] and not episode["collided"])


def value_metrics(episodes: list[dict]) -> dict | None:
    """AUROC of the first executed plan's score for a clean success; None where no plan had a score."""
    scored = [e for e in episodes if e.get("first_plan_score") is not None]
    if not scored:
        return None
    clean = [e["first_plan_score"] for e in scored if _clean_success(e)]
    other = [e["first_plan_score"] for e in scored if not _clean_success(e)]
    return {
        "clean_success": auroc(clean, other),
        "mean_score_clean": float(np.mean(clean)) if clean else None,
        "mean_score_other": float(np.mean(other)) if other else None,
    }


def disagreement_metrics(episodes: list[dict], labels: dict[int, str]) -> dict | None:
    """AUROC of each episode's largest plan disagreement for failure; `labels`: seed -> failure label."""
    out = {}
    for kind in ("path", "score"):
        key = f"max_{kind}_disagreement"
        if not any(e.get(key) is not None and np.isfinite(e[key]) for e in episodes):
            continue
        bad = [e for e in episodes if not _clean_success(e)]
        good = [e for e in episodes if _clean_success(e)]
        by_label = {
            label: auroc([e[key] for e in bad if labels.get(e["seed"]) == label], [e[key] for e in good])
            for label in sorted(set(labels.values()))
        }
        out[kind] = {"failed_or_collided": auroc([e[key] for e in bad], [e[key] for e in good]), "by_label": by_label}
    return out or None
