"""robosuite tasks for LeRobot: `--env.type=robosuite --env.task=Lift|ObstacleReach|EdgeGrasp`, and
`--env.type=metaworld_eval` (LeRobot's Meta-World env with episode records and camera noise).

Importing this package registers the `robosuite` EnvConfig into LeRobot and the gymnasium ids
`lerobot_diffuser/<task>-v0` of every registered task. robosuite and MuJoCo are
imported only when an env is built (the gym entry point is a string), so LeRobot's plugin
discovery stays cheap for commands that never touch these tasks.
"""

import gymnasium as gym

from lerobot_diffuser.envs.configs import METAWORLD_GYM_ID, MetaworldEvalConfig, RobosuiteEnvConfig, gym_id
from lerobot_diffuser.envs.spec import TASKS

for _task in TASKS:
    if gym_id(_task) not in gym.registry:
        gym.register(
            id=gym_id(_task),
            entry_point="lerobot_diffuser.envs.robosuite_env:RobosuiteGymEnv",
            kwargs={"task": _task},
        )
if METAWORLD_GYM_ID not in gym.registry:
    gym.register(id=METAWORLD_GYM_ID, entry_point="lerobot_diffuser.envs.metaworld_env:MetaworldEvalEnv")


def make_robosuite_env(config: RobosuiteEnvConfig) -> gym.Env:
    """One (non-vectorised) env exactly as `lerobot-eval` builds each of its sub-envs."""
    return gym.make(config.gym_id, disable_env_checker=config.disable_env_checker, **config.gym_kwargs)


__all__ = ["MetaworldEvalConfig", "RobosuiteEnvConfig", "make_robosuite_env", "TASKS"]
