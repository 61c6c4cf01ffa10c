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
