"""The collision filter on the ObstacleReach scene: through the obstacle is rejected, over it is accepted."""

import numpy as np
import pytest

from lerobot_diffuser.feasibility.collision import Collision, MujocoScene
from lerobot_diffuser.feasibility.filters import CandidateBatch

H = 16


@pytest.fixture(scope="module")
def obstacle_reach():
    from lerobot_diffuser.envs.robosuite_env import RobosuiteGymEnv

    env = RobosuiteGymEnv(task="ObstacleReach", obs_type="state")
    observation, _ = env.reset(seed=3)
    yield env, observation
    env.close()


def _paths(observation, scene_info):
    start = observation["agent_pos"][:3].astype(np.float64)
    target = scene_info["target_pos"]
    clear = float(scene_info["obstacle_top"]) + 0.08
    through = np.linspace(start, target, H)
    up, across, down = [start[0], start[1], clear], [target[0], target[1], clear], target
    over = np.concatenate([np.linspace(start, up, 6), np.linspace(up, across, 5), np.linspace(across, down, 5)])
    states = np.zeros((1, 2, H, 8))
    states[0, 0, :, :3], states[0, 1, :, :3] = through, over
    return CandidateBatch(np.zeros((1, 2, H, 4)), states, [("observation.state", 8)])


def test_through_the_obstacle_is_rejected_and_over_it_is_accepted(obstacle_reach):
    env, observation = obstacle_reach
    scene = MujocoScene.from_robosuite_env(env)
    np.testing.assert_allclose(scene.eef_position, observation["agent_pos"][:3], atol=1e-4)
    result = Collision(scene).check(_paths(observation, env.scene_info()))
    assert result.feasible.tolist() == [[False, True]]
    assert "of an obstacle" in result.reasons[0, 0] and result.reasons[0, 1] == ""
    # A margin larger than the over-path's clearance (8 cm above the top) rejects it too.
    assert Collision(scene, margin=0.2).check(_paths(observation, env.scene_info())).feasible.tolist() == [[False, False]]


def test_checking_never_disturbs_the_live_simulation(obstacle_reach):
    env, observation = obstacle_reach
    live = env.robosuite_env.sim.data
    before = {name: getattr(live, name).copy() for name in ("qpos", "qvel", "geom_xpos", "site_xpos", "mocap_pos")}
    Collision(MujocoScene.from_robosuite_env(env)).check(_paths(observation, env.scene_info()))
    for name, value in before.items():
        assert np.array_equal(getattr(live, name), value), name


def test_scene_without_collidable_geoms_is_a_clear_error(obstacle_reach):
    env, _ = obstacle_reach
    model, data = env.robosuite_env.sim.model._model, env.robosuite_env.sim.data._data
    visual_only = [g for g in range(model.ngeom) if model.geom_contype[g] == 0 and model.geom_conaffinity[g] == 0][:1]
    with pytest.raises(ValueError, match="visual only"):
        MujocoScene(model, data, visual_only, visual_only, np.zeros(3))


def test_closed_loop_planning_with_the_collision_filter_on_the_live_scene(tmp_path):
    """A planner in the ObstacleReach loop: before each plan the filter gets a copy of the env's
    scene; every candidate gets a collision verdict and the loop keeps running whatever they say."""
    from lerobot.datasets import LeRobotDatasetMetadata
    from lerobot.envs.utils import preprocess_observation
    from lerobot.policies.factory import make_policy, make_pre_post_processors

    from lerobot_diffuser.data.collect import CollectConfig, collect
    from lerobot_diffuser.envs import RobosuiteEnvConfig, make_robosuite_env
    from lerobot_diffuser.feasibility.config import FeasibilityConfig
    from lerobot_diffuser.policies.diffuser.configuration_diffuser import DiffuserConfig

    env_config = RobosuiteEnvConfig(task="ObstacleReach", obs_type="state", episode_length=20)
    collect(CollectConfig(env=env_config, episodes=2, repo_id="local/reach_state", root=tmp_path / "data"))
    meta = LeRobotDatasetMetadata("local/reach_state", root=tmp_path / "data")
    config = DiffuserConfig(
        device="cpu", down_dims=(16, 32), horizon=8, n_action_steps=4, num_candidates=6,
        feasibility=FeasibilityConfig(collision=True, fallback="least_violating"),
    )
    policy = make_policy(config, ds_meta=meta).eval()
    preprocessor, postprocessor = make_pre_post_processors(config, dataset_stats=meta.stats)

    env = make_robosuite_env(env_config)
    observation, _ = env.reset(seed=5)
    records = []
    for _ in range(8):
        policy.set_collision_scene(MujocoScene.from_robosuite_env(env.unwrapped))
        qpos_before = env.unwrapped.robosuite_env.sim.data.qpos.copy()
        batch = preprocessor({**preprocess_observation(observation), "task": ["reach"]})
        action = postprocessor(policy.select_action(batch))
        assert np.array_equal(env.unwrapped.robosuite_env.sim.data.qpos, qpos_before)  # planning moved nothing
        if not records or policy.last_plan is not records[-1]:
            records.append(policy.last_plan)
        observation, *_ = env.step(action[0].numpy())
    env.close()
    assert len(records) == 2
    for record in records:
        assert all(verdicts[0].filter_name == "collision" for verdicts in record.verdicts[0])
        assert record.status[0] in ("feasible", "fallback:least_violating")
        assert record.timings_ms["filter"] > 0


def test_without_a_scene_the_collision_filter_says_it_checked_nothing(obstacle_reach):
    env, observation = obstacle_reach
    result = Collision(None).check(_paths(observation, env.scene_info()))
    assert result.feasible.all()
    assert all(reason.startswith("unchecked: no collision scene") for reason in result.reasons.ravel())
