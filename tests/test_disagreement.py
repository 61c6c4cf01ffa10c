"""Plan disagreement: the spread of the candidates, as a per-plan uncertainty, and how well it predicts failure."""

import numpy as np
import pytest

from lerobot_diffuser.evaluation.metrics import auroc, disagreement_metrics, value_metrics
from lerobot_diffuser.evaluation.report import _chosen_score
from lerobot_diffuser.plan_record import path_disagreement, score_disagreement


def test_path_disagreement_is_the_mean_pairwise_distance_of_the_planned_paths():
    states = np.zeros((2, 3, 4, 5))  # B=2, N=3, H=4, S=5
    states[0, 1, :, 0] = 0.3  # candidate 1 runs 0.3 m beside the other two at every step
    states[1, :, :, 3] = np.arange(3)[:, None]  # differs only in a dim that is not a position
    np.testing.assert_allclose(path_disagreement(states, 3), [(0.3 + 0.3 + 0.0) / 3, 0.0])
    assert path_disagreement(states[:, :1], 3) is None  # one candidate: nothing to disagree
    np.testing.assert_allclose(score_disagreement(np.array([[1.0, 3.0]])), [1.0])
    assert score_disagreement(None) is None and score_disagreement(np.ones((1, 1))) is None


def test_auroc_of_known_orderings():
    assert auroc([3, 4, 5], [0, 1, 2])["value"] == 1.0
    assert auroc([0, 1], [2, 3])["value"] == 0.0
    assert auroc([1, 1], [1, 1])["value"] == 0.5  # ties count half
    assert auroc([2, 0], [1])["value"] == 0.5
    mixed = auroc(list(range(10, 30)), list(range(0, 20)))
    assert mixed["low"] <= mixed["value"] <= mixed["high"] and mixed["n_positive"] == 20
    assert auroc([], [1.0])["value"] is None


def test_disagreement_metrics_per_failure_label():
    episodes = [
        {"seed": 0, "success": True, "collided": False, "max_path_disagreement": 0.01, "max_score_disagreement": None},
        {"seed": 1, "success": True, "collided": False, "max_path_disagreement": 0.02, "max_score_disagreement": None},
        {"seed": 2, "success": False, "collided": True, "max_path_disagreement": 0.10, "max_score_disagreement": None},
        {"seed": 3, "success": True, "collided": True, "max_path_disagreement": 0.015, "max_score_disagreement": None},
    ]
    metrics = disagreement_metrics(episodes, {2: "planning", 3: "control"})
    assert set(metrics) == {"path"}  # no scores: no score AUROC
    assert metrics["path"]["failed_or_collided"]["value"] == pytest.approx(0.75)
    assert metrics["path"]["by_label"]["planning"]["value"] == 1.0
    assert metrics["path"]["by_label"]["control"]["value"] == 0.5
    assert disagreement_metrics([{**e, "max_path_disagreement": None} for e in episodes], {}) is None


def test_value_head_metric_is_the_auroc_of_the_first_executed_plans_score_for_a_clean_success():
    # The score of the candidate that ran, not the best or the first candidate's.
    assert _chosen_score({"scores": [0.1, 0.9, 0.5], "chosen_index": 2}) == 0.5
    assert _chosen_score({"scores": [], "chosen_index": -1}) is None  # a planner without scores
    assert _chosen_score(None) is None
    episodes = [
        {"success": True, "collided": False, "first_plan_score": 0.9},
        {"success": True, "collided": False, "first_plan_score": 0.7},
        {"success": True, "collided": True, "first_plan_score": 0.8},  # a colliding success is not clean
        {"success": False, "collided": False, "first_plan_score": 0.2},
    ]
    metrics = value_metrics(episodes)
    assert metrics["clean_success"]["value"] == pytest.approx(0.75)  # 0.7 < 0.8: one of four pairs misordered
    assert metrics["clean_success"]["n_positive"] == 2 and metrics["clean_success"]["n_negative"] == 2
    assert metrics["mean_score_clean"] == pytest.approx(0.8) and metrics["mean_score_other"] == pytest.approx(0.5)
    assert value_metrics([{**e, "first_plan_score": None} for e in episodes]) is None
