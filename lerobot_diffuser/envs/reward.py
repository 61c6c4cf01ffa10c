"""The per-step reward both robosuite tasks use, with its weights kept as data (so it can be recorded)."""

from __future__ import annotations

from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class TaskReward:
    """reward_t = success_reward * success_t - time_penalty - collision_penalty * collision_t.

    success_t: the task's success check holds after step t (with `terminate_on_success` the
        episode ends there, so the bonus is paid once).
    collision_t: the task's contact pair touched on any physics sub-step of step t
        (ObstacleReach: robot-obstacle; Lift: robot-table).
    """

    success_reward: float = 1.0
    time_penalty: float = 0.01
    collision_penalty: float = 0.1

    def __call__(self, success: bool, collision: bool) -> float:
        return (
            self.success_reward * float(success)
            - self.time_penalty
            - self.collision_penalty * float(collision)
        )

    def as_dict(self) -> dict[str, float]:
        return asdict(self)
