"""The robosuite tasks as LeRobot sees them: registration, stepping, upright frames, determinism,
fast resets, success and per-step collision flags."""

import json
import subprocess
import sys

import numpy as np
import pytest
import torch

from lerobot_diffuser.data.experts import ExpertConfig, make_expert
from lerobot_diffuser.envs import RobosuiteEnvConfig, make_robosuite_env

TASKS = ["ObstacleReach", "Lift", "EdgeGrasp"]
DATASET_KEYS = {
    "ObstacleReach": {"observation.images.agentview": (3, 84, 84), "observation.state": (8,),
                      "observation.environment_state": (6,)},
    "Lift": {"observation.images.agentview": (3, 84, 84), "observation.state": (8,),
             "observation.environment_state": (7,)},
    "EdgeGrasp": {"observation.images.agentview": (3, 84, 84), "observation.state": (8,),
                  "observation.environment_state": (6,)},
}


@pytest.fixture(scope="module")
def envs():
    made = {task: make_robosuite_env(RobosuiteEnvConfig(task=task)) for task in TASKS}
    yield made
    for env in made.values():
        env.close()


def test_registered_through_lerobot_plugin_discovery():
    from lerobot.envs.configs import EnvConfig
    from lerobot.utils.import_utils import register_third_party_plugins

    register_third_party_plugins()
    assert EnvConfig.get_choice_class("robosuite") is RobosuiteEnvConfig


@pytest.mark.parametrize("task", TASKS)
def test_lerobot_sees_exactly_the_dataset_keys(task):
    """make_env + preprocess_observation (what lerobot-eval runs) yield the collector's dataset keys."""
    from lerobot.envs.factory import make_env
    from lerobot.envs.utils import env_to_policy_features, preprocess_observation

    cfg = RobosuiteEnvConfig(task=task, episode_length=5)
    features = env_to_policy_features(cfg)
    assert {k: tuple(f.shape) for k, f in features.items() if k != "action"} == DATASET_KEYS[task]
    assert tuple(features["action"].shape) == (4,)

    vec = make_env(cfg, n_envs=1)["robosuite"][0]
    try:
        obs, _ = vec.reset(seed=[3])
        batch = preprocess_observation(obs)
        assert {k: tuple(v.shape[1:]) for k, v in batch.items()} == DATASET_KEYS[task]
        assert batch["observation.images.agentview"].dtype == torch.float32
        assert vec.call("_max_episode_steps")[0] == 5
        assert any(word in vec.call("task_description")[0] for word in ("obstacle", "cube"))
    finally:
        vec.close()


def test_bad_config_names_the_flag():
    with pytest.raises(ValueError, match=r"--env.task='Stack'.*ObstacleReach"):
        RobosuiteEnvConfig(task="Stack")
    with pytest.raises(ValueError, match="--env.controller"):
        RobosuiteEnvConfig(controller="JOINT_VELOCITY")


def test_unknown_camera_lists_the_available_ones():
    with pytest.raises(ValueError, match=r"camera 'wristcam' does not exist.*agentview"):
        make_robosuite_env(RobosuiteEnvConfig(camera_name="wristcam"))


def test_wrong_action_shape_names_the_controller(envs):
    env = envs["ObstacleReach"]
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"OSC_POSITION controller expects \(4,\)"):
        env.step(np.zeros(7))


@pytest.mark.parametrize("task", TASKS)
def test_steps_within_spaces(envs, task):
    env = envs[task]
    obs, info = env.reset(seed=0)
    assert env.observation_space.contains(obs)
    assert info == {"is_success": False, "collision": False, "n_collisions": 0}
    for _ in range(3):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample() * 0.2)
    assert env.observation_space.contains(obs)
    assert np.isfinite(reward) and not truncated
    assert set(info) == {"is_success", "collision", "n_collisions"}
    quat = obs["agent_pos"][3:7]
    assert abs(np.linalg.norm(quat) - 1.0) < 1e-3
    assert env.render().shape == (84, 84, 3)


_NATIVE_COMPARISON = """
import json, numpy as np
from robosuite.utils.binding_utils import MjRenderContextOffscreen
from lerobot_diffuser.envs import RobosuiteEnvConfig, make_robosuite_env
env = make_robosuite_env(RobosuiteEnvConfig(task="ObstacleReach", render_quality="full"))
obs, _ = env.reset(seed=1)
ours = obs["pixels"]["agentview"].astype(np.float32)
sim = env.unwrapped.robosuite_env.sim
context = MjRenderContextOffscreen(sim, device_id=-1)  # what robosuite's camera observables use
context.vopt.geomgroup[0] = 0  # robosuite's render_collision_mesh=False
native = sim.render(camera_name="agentview", width=84, height=84).astype(np.float32)
print(json.dumps([float(np.abs(ours - native[::-1]).mean()), float(np.abs(ours - native).mean())]))
"""


def test_frames_are_robosuites_own_frames_flipped_upright():
    """Ours equal robosuite's own camera frame (documented upside down) flipped, not unflipped.

    In a subprocess: robosuite's render context and ours do not share one process's EGL state well.
    """
    result = subprocess.run([sys.executable, "-c", _NATIVE_COMPARISON], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    flipped_error, unflipped_error = json.loads(result.stdout.strip().splitlines()[-1])
    assert flipped_error < 2.0 and unflipped_error > 20.0, (flipped_error, unflipped_error)


@pytest.mark.parametrize("task", TASKS)
def test_frames_show_the_table_at_the_bottom(envs, task):
    obs, _ = envs[task].reset(seed=1)
    brightness = obs["pixels"]["agentview"].astype(float).mean(axis=(1, 2))
    assert brightness[-10:].mean() > 200  # the white table top, nearest the camera
    assert brightness[:10].mean() < brightness[-10:].mean() - 40  # robot, floor and walls beyond


def test_obstacle_reach_scene_reads_upright(envs):
    """Seen from agentview (beyond the table, looking back), the target lies below the obstacle."""
    obs, _ = envs["ObstacleReach"].reset(seed=2)
    img = obs["pixels"]["agentview"].astype(int)
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    green_rows = np.nonzero((g > 120) & (r < 100) & (b < 100))[0]
    blue_rows = np.nonzero((b > r + 40) & (b > g + 40))[0]
    assert len(green_rows) and len(blue_rows)
    assert green_rows.mean() > blue_rows.mean()


def _rollout(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    trace = [np.concatenate([obs["agent_pos"], obs["environment_state"]])]
    for action in actions:
        obs, reward, *_ = env.step(action)
        trace.append(np.concatenate([obs["agent_pos"], obs["environment_state"], [reward]]))
    return trace, obs


@pytest.mark.parametrize("task", TASKS)
def test_deterministic_for_a_seed_and_resets_without_rebuilding(envs, task):
    env = envs[task]
    actions = np.random.default_rng(0).uniform(-1, 1, size=(6, 4)).astype(np.float32)
    sim_before = env.unwrapped.robosuite_env.sim
    first, first_obs = _rollout(env, 7, actions)
    _rollout(env, 8, actions)  # something else in between
    again, again_obs = _rollout(env, 7, actions)
    for a, b in zip(first, again, strict=True):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(first_obs["pixels"]["agentview"], again_obs["pixels"]["agentview"])
    other, _ = _rollout(env, 8, actions)
    assert not np.array_equal(first[0], other[0]), "different seeds should give different layouts"
    assert env.unwrapped.robosuite_env.sim is sim_before, "reset rebuilt the simulation (hard reset)"

    # A second env (another process, in practice) replays the same episode: nothing in the scene
    # may come from an unseeded RNG at construction (robosuite draws Lift's cube size there).
    fresh = make_robosuite_env(RobosuiteEnvConfig(task=task, obs_type="state"))
    try:
        replay, _ = _rollout(fresh, 7, actions)
    finally:
        fresh.close()
    for a, b in zip(first, replay, strict=True):
        np.testing.assert_array_equal(a, b)


def test_obstacle_reach_layout_within_documented_ranges(envs):
    env = envs["ObstacleReach"]
    layout = env.unwrapped.robosuite_env.layout
    for seed in range(5):
        obs, _ = env.reset(seed=seed)
        scene = env.unwrapped.scene_info()
        gripper = obs["agent_pos"][:3]
        for axis, (low, high) in enumerate((layout.start_x, layout.start_y, layout.start_z)):
            assert low - 2e-3 <= gripper[axis] <= high + 2e-3  # IK reaches the sampled start
        for axis, (low, high) in enumerate((layout.target_x, layout.target_y, layout.target_z)):
            assert low <= scene["target_pos"][axis] <= high
        np.testing.assert_allclose(obs["environment_state"][:3], scene["target_pos"], atol=1e-6)


def _run_mode(env, seed, mode):
    expert = make_expert("ObstacleReach", ExpertConfig(noise_std=0.0))
    obs, _ = env.reset(seed=seed)
    expert.reset(env.unwrapped.scene_info(), np.random.default_rng(seed), mode=mode)
    steps = []
    for _ in range(150):
        obs, reward, terminated, truncated, info = env.step(expert.act(obs))
        steps.append((reward, info, terminated))
        if terminated:
            break
    return steps


def test_straight_push_collides_and_clear_path_does_not():
    env = make_robosuite_env(RobosuiteEnvConfig(task="ObstacleReach", obs_type="state"))
    try:
        weights = env.unwrapped.task_reward
        hit = _run_mode(env, 0, "direct")
        flags = [info["collision"] for _, info, _ in hit]
        assert any(flags), "pushing straight through the obstacle reported no contact"
        assert hit[-1][1]["n_collisions"] == sum(flags)
        for reward, info, _ in hit:
            expected = weights.success_reward * info["is_success"] - weights.time_penalty
            expected -= weights.collision_penalty * info["collision"]
            assert reward == pytest.approx(expected)

        clear = _run_mode(env, 0, "over")
        assert not any(info["collision"] for _, info, _ in clear)
        reward, info, terminated = clear[-1]
        assert info["is_success"] and terminated and info["n_collisions"] == 0
        assert reward == pytest.approx(weights.success_reward - weights.time_penalty)
    finally:
        env.close()


def test_edge_grasp_layout_within_documented_ranges_and_the_platform_height_varies(envs):
    env = envs["EdgeGrasp"]
    layout = env.unwrapped.robosuite_env.layout
    tops = []
    for seed in range(6):
        obs, _ = env.reset(seed=seed)
        scene = env.unwrapped.scene_info()
        top = float(scene["obstacle_top"])
        tops.append(top)
        assert layout.table_height + layout.platform_height[0] <= top <= layout.table_height + layout.platform_height[1]
        gripper = obs["agent_pos"][:3]
        assert layout.start_x[0] - 2e-3 <= gripper[0] <= layout.start_x[1] + 2e-3
        assert layout.start_z_low - 2e-3 <= gripper[2] <= top - layout.start_below_top + 2e-3  # below the edge
        cube = scene["cube_pos"]
        near_edge = scene["obstacle_pos"][0] - scene["obstacle_half_size"][0]
        assert layout.cube_inset[0] - 1e-3 <= cube[0] - near_edge <= layout.cube_inset[1] + 1e-3
        assert cube[2] == pytest.approx(top + layout.cube_half_size, abs=2e-3)  # resting on the top
        np.testing.assert_allclose(obs["environment_state"][:3], cube, atol=1e-6)
        np.testing.assert_allclose(obs["environment_state"][3:], [near_edge, scene["obstacle_pos"][1], top], atol=1e-6)
    assert max(tops) - min(tops) > 0.03, "one memorised height would do"


def test_edge_grasp_straight_line_to_the_grasp_passes_under_the_edge_on_every_seed(envs):
    """The geometry the task is for: from every start, the fingertips on the straight segment to the
    grasp (grip site at the cube's centre) are below the platform's top where they cross its near edge."""
    from lerobot_diffuser.data.experts import _FINGERTIP_DEPTH

    env = envs["EdgeGrasp"]
    for seed in range(10):
        obs, _ = env.reset(seed=seed)
        scene = env.unwrapped.scene_info()
        start, grasp = obs["agent_pos"][:3].astype(float), scene["cube_pos"]
        near_edge = scene["obstacle_pos"][0] - scene["obstacle_half_size"][0]
        along = (near_edge - start[0]) / (grasp[0] - start[0])
        assert 0.0 < along < 1.0
        z_at_edge = start[2] + along * (grasp[2] - start[2])
        assert z_at_edge - _FINGERTIP_DEPTH < float(scene["obstacle_top"]), seed


def test_edge_grasp_success_needs_a_grasp_and_collision_is_any_robot_contact(envs):
    env = envs["EdgeGrasp"]
    env.reset(seed=0)
    task = env.unwrapped.robosuite_env
    # The cube lifted 6 cm with nothing holding it: not a success.
    cube = task.scene_info()["cube_pos"]
    task.sim.data.set_joint_qpos(task.cube.joints[0], np.concatenate([cube + [0, 0, 0.06], [1, 0, 0, 0]]))
    task.sim.forward()
    _, _, terminated, _, info = env.step(np.zeros(4, dtype=np.float32))
    assert not info["is_success"] and not terminated
    # The hand driven down into the platform's top: a collision on that step.
    env.reset(seed=0)
    scene = env.unwrapped.scene_info()
    hits = []
    for _ in range(40):
        pos = env.unwrapped.robosuite_env.gripper_pos()
        goal = np.array([scene["obstacle_pos"][0] - 0.02, scene["obstacle_pos"][1] + 0.08, float(scene["obstacle_top"]) - 0.02])
        _, _, _, _, info = env.step(np.append(np.clip((goal - pos) / 0.05, -1, 1), -1.0).astype(np.float32))
        hits.append(info["collision"])
    assert any(hits), "pushing the hand into the platform reported no contact"


def _run_edge_grasp(env, seed, mode, steps=150):
    expert = make_expert("EdgeGrasp", ExpertConfig(noise_std=0.0))
    obs, _ = env.reset(seed=seed)
    expert.reset(env.unwrapped.scene_info(), np.random.default_rng(seed), mode=mode)
    infos = []
    for _ in range(steps):
        obs, _, terminated, _, info = env.step(expert.act(obs))
        infos.append(info)
        if terminated:
            break
    return infos, obs


def test_edge_grasp_shortest_path_clips_the_edge_and_rising_first_does_not():
    env = make_robosuite_env(RobosuiteEnvConfig(task="EdgeGrasp", obs_type="state"))
    try:
        clipped = [_run_edge_grasp(env, seed, "clip")[0] for seed in range(4)]
        assert any(info["collision"] for infos in clipped for info in infos), "the straight line never touched the platform"
        assert all(infos[-1]["is_success"] for infos in clipped), "clipping demonstrations should still succeed"
        above = [_run_edge_grasp(env, seed, "above")[0] for seed in range(4)]
        assert not any(info["collision"] for infos in above for info in infos)
        assert all(infos[-1]["is_success"] for infos in above)

        # Success is a held lift: the grasp that never lifts (first steps of the above mode) is not one.
        infos, obs = _run_edge_grasp(env, 0, "above", steps=30)
        assert not any(info["is_success"] for info in infos)
    finally:
        env.close()


def test_edge_grasp_platform_raise_lifts_the_top_and_the_cube_and_the_camera_sees_it(envs):
    """The contact change of EdgeGrasp: the platform 3 cm taller, the cube resting on its new top."""
    env = envs["EdgeGrasp"]
    obs, _ = env.reset(seed=3)
    before = env.unwrapped.scene_info()
    raised = env.unwrapped.change_platform(raise_z=0.03)
    after = env.unwrapped.scene_info()
    assert float(after["obstacle_top"]) == pytest.approx(float(before["obstacle_top"]) + 0.03)
    assert after["cube_pos"][2] == pytest.approx(before["cube_pos"][2] + 0.03, abs=1e-6)
    assert after["obstacle_pos"][2] - after["obstacle_half_size"][2] == pytest.approx(0.80)  # still stands on the table
    assert raised["environment_state"][5] == pytest.approx(float(after["obstacle_top"]))
    assert not np.array_equal(raised["pixels"]["agentview"], obs["pixels"]["agentview"])
    # The cube stays on the new top (no fall, no penetration) over a few idle steps.
    for _ in range(5):
        env.step(np.zeros(4, dtype=np.float32))
    assert env.unwrapped.scene_info()["cube_pos"][2] == pytest.approx(after["cube_pos"][2], abs=2e-3)
    with pytest.raises(ValueError, match="platform_raise"):
        env.unwrapped.change_obstacle(shift_y=0.03)
