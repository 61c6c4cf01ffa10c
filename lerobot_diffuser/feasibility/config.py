"""`--policy.feasibility.*`: the feasibility settings of both planners, saved with the checkpoint.

Kept free of MuJoCo imports: LeRobot imports the policy configs for every command.
"""

from dataclasses import dataclass, field

from lerobot_diffuser.config_checks import check_finite

FALLBACKS = ("least_violating", "hold", "resample")


@dataclass
class FeasibilityConfig:
    """Which explicit checks decide what may run (all off by default: plain planner behaviour), and
    what runs when no candidate passes. Every verdict lands in the plan record.

    The collision check tests the planned end-effector path against a MuJoCo scene: one attached
    with `policy.set_collision_scene(...)` (our evaluation does, from a copy of the env's state), or
    the MJCF `collision_mjcf` (robot + static scene, e.g. for a real robot).
    """

    # Reject candidates with an action outside [action_low, action_high].
    action_bounds: bool = False
    # Per-dim lower action bounds in the dataset's units; None = the dataset's min (from the checkpoint's stats).
    action_low: list[float] | None = None
    # Per-dim upper action bounds in the dataset's units; None = the dataset's max.
    action_high: list[float] | None = None
    # Widening of the dataset's min / max bounds, as a fraction of their range.
    action_bounds_margin: float = 0.0
    # Largest per-step change of any action dim; None = unchecked.
    max_action_delta: float | None = None
    # Largest per-step change (Euclidean norm) of the planned states rate_state_dims; None = unchecked.
    max_state_velocity: float | None = None
    # Largest second difference (Euclidean norm) of the planned states rate_state_dims; None = unchecked.
    max_state_acceleration: float | None = None
    # Planned-state indices that the velocity / acceleration limits apply to.
    rate_state_dims: list[int] = field(default_factory=lambda: [0, 1, 2])
    # Lower corner of the box for the planned states workspace_dims (the end-effector position in our robosuite tasks); None = unchecked.
    workspace_low: list[float] | None = None
    # Upper corner of that box; set with workspace_low.
    workspace_high: list[float] | None = None
    # Planned-state indices that the workspace box applies to.
    workspace_dims: list[int] = field(default_factory=lambda: [0, 1, 2])
    # Check the planned end-effector path (collision_position_dims) against a MuJoCo scene.
    collision: bool = False
    # MJCF file of robot + static scene for the collision check; None = the scene attached with policy.set_collision_scene.
    collision_mjcf: str | None = None
    # With collision_mjcf: the body that moves with the planned end effector.
    collision_moving_body: str | None = None
    # With collision_mjcf: the bodies it must not touch.
    collision_obstacle_bodies: list[str] | None = None
    # With collision_mjcf: the site whose position the planned states give.
    collision_eef_site: str | None = None
    # Planned-state indices of the end-effector position for the collision check.
    collision_position_dims: list[int] = field(default_factory=lambda: [0, 1, 2])
    # Clearance in metres that still counts as a collision.
    collision_margin: float = 0.0
    # Deadline per plan in ms from the start of planning (encode + denoise + filter); past it the choice is made among the candidates checked so far. None = no deadline.
    latency_budget_ms: float | None = None
    # Candidates checked per group under a latency budget.
    check_group_size: int = 4
    # When no candidate is feasible: "least_violating" (fewest failed filters, then smallest violation), "hold" (run hold_action) or "resample".
    fallback: str = "least_violating"
    # The action that holds position for your controller (e.g. zeros for a delta controller); needed by fallback=hold.
    hold_action: list[float] | None = None
    # With fallback=resample: new batches of candidates drawn before falling back to least_violating.
    max_resamples: int = 2

    def __post_init__(self):
        check_finite(self, "--policy.feasibility.")
        if self.fallback not in FALLBACKS:
            raise ValueError(f"--policy.feasibility.fallback={self.fallback!r}: expected one of {FALLBACKS}.")
        if self.fallback == "hold" and self.hold_action is None:
            raise ValueError(
                "--policy.feasibility.fallback=hold needs --policy.feasibility.hold_action=[...] (the action that "
                "holds position for your controller, e.g. zeros for a delta controller)."
            )
        if not self.action_bounds and (self.action_low is not None or self.action_high is not None):
            # Bounds given and not applied would be a run that checks less than was asked.
            raise ValueError(
                "--policy.feasibility.action_low / action_high apply only with --policy.feasibility.action_bounds=true; "
                "pass it, or leave the bounds out."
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
