"""`--policy.feasibility.*`: the feasibility settings of both planners, saved with the checkpoint.

Kept free of MuJoCo imports: LeRobot imports the policy configs for every command.
"""

from dataclasses import dataclass, field

FALLBACKS = ("least_violating", "hold", "resample")


@dataclass
class FeasibilityConfig:
    """Which explicit checks decide what may run (all off by default: plain planner behaviour).

    action_bounds: reject candidates with an action outside [action_low, action_high].
    action_low / action_high: per-dim bounds in the dataset's units; None = the dataset's min / max
        (from the stats saved in the checkpoint), widened by action_bounds_margin x range.
    max_action_delta: largest per-step change of any action dim (scalar), None = unchecked.
    max_state_velocity / max_state_acceleration: largest per-step change (first / second
        difference, Euclidean norm) of the planned states `rate_state_dims`, None = unchecked.
    workspace_low / workspace_high: box for the planned states `workspace_dims` (the end-effector
        position in our robosuite tasks), None = unchecked.
    collision: check the planned end-effector path (`collision_position_dims`) against a MuJoCo
        scene: one attached with `policy.set_collision_scene(...)` (our evaluation does, from a copy
        of the env's state) or the MJCF `collision_mjcf` (robot + static scene, for a real robot;
        with `collision_moving_body`, `collision_obstacle_bodies`, `collision_eef_site`).
    collision_margin: clearance in metres that counts as a collision.
    latency_budget_ms: deadline per plan, from the start of planning (encode + denoise + filter);
        candidates are checked in groups of `check_group_size` and, once it passes, the choice is
        made among those checked so far and the step is marked over budget. None = no deadline.
    fallback: when no candidate is feasible: "least_violating" (fewest failed filters, then the
        smallest violation), "hold" (execute `hold_action` for the chunk) or "resample" (draw a new
        batch of candidates up to `max_resamples` times, then least-violating).
    """

    action_bounds: bool = False
    action_low: list[float] | None = None
    action_high: list[float] | None = None
    action_bounds_margin: float = 0.0
    max_action_delta: float | None = None
    max_state_velocity: float | None = None
    max_state_acceleration: float | None = None
    rate_state_dims: list[int] = field(default_factory=lambda: [0, 1, 2])
    workspace_low: list[float] | None = None
    workspace_high: list[float] | None = None
    workspace_dims: list[int] = field(default_factory=lambda: [0, 1, 2])
    collision: bool = False
    collision_mjcf: str | None = None
    collision_moving_body: str | None = None
    collision_obstacle_bodies: list[str] | None = None
    collision_eef_site: str | None = None
    collision_position_dims: list[int] = field(default_factory=lambda: [0, 1, 2])
    collision_margin: float = 0.0
    latency_budget_ms: float | None = None
    check_group_size: int = 4
    fallback: str = "least_violating"
    hold_action: list[float] | None = None
    max_resamples: int = 2

    def __post_init__(self):
        if self.fallback not in FALLBACKS:
            raise ValueError(f"--policy.feasibility.fallback={self.fallback!r}: expected one of {FALLBACKS}.")
        if self.fallback == "hold" and self.hold_action is None:
            raise ValueError(
                "--policy.feasibility.fallback=hold needs --policy.feasibility.hold_action=[...] (the action that "
                "holds position for your controller, e.g. zeros for a delta controller)."
            )
        if (self.workspace_low is None) != (self.workspace_high is None):
            raise ValueError("Set both --policy.feasibility.workspace_low and workspace_high, or neither.")
        if self.collision and self.collision_mjcf and not (self.collision_moving_body and self.collision_obstacle_bodies and self.collision_eef_site):
            raise ValueError(
                "--policy.feasibility.collision_mjcf needs collision_moving_body, collision_obstacle_bodies and "
                "collision_eef_site (which bodies move with the planned end effector, which they must not touch)."
            )
        if self.check_group_size < 1 or self.max_resamples < 0:
            raise ValueError("check_group_size must be >= 1 and max_resamples >= 0.")

    @property
    def any_filter(self) -> bool:
        return bool(
            self.action_bounds
            or self.max_action_delta is not None
            or self.max_state_velocity is not None
            or self.max_state_acceleration is not None
            or self.workspace_low is not None
            or self.collision
        )
