"""`--robot.type=robosuite_panda` and `--teleop.type=robosuite_expert`: a simulated follower arm and
its scripted operator for LeRobot's robot commands (`lerobot-rollout`, `lerobot-record`,
`lerobot-teleoperate`). Importing this module imports neither robosuite nor MuJoCo (LeRobot's plugin
discovery imports it in every command); the robot builds its scene on `connect()`."""

from __future__ import annotations

from dataclasses import dataclass, field

from lerobot.robots.config import RobotConfig
from lerobot.teleoperators.config import TeleoperatorConfig

from lerobot_diffuser.config_checks import check_finite
from lerobot_diffuser.data.experts import ExpertConfig
from lerobot_diffuser.envs.spec import ACTION_NAMES, RENDER_QUALITIES, STATE_NAMES
from lerobot_diffuser.envs.tasks import TASKS

# A robot's feature names end in ".pos" / ".vel": LeRobot's rollout routes only those to a policy.
STATE_KEYS = [f"{name}.pos" for name in STATE_NAMES]
ACTION_KEYS = ["dx.vel", "dy.vel", "dz.vel", "gripper.pos"]
assert len(ACTION_KEYS) == len(ACTION_NAMES["OSC_POSITION"])


@RobotConfig.register_subclass("robosuite_panda")
@dataclass(kw_only=True)
class RobosuitePandaConfig(RobotConfig):
    """A robosuite Panda driven as a LeRobot follower arm: motor-named state, camera frames, and one
    OSC command applied per control tick in wall-clock time (a late command leaves the arm holding)."""

    # The robosuite scene: ObstacleReach, EdgeGrasp or Lift (default ObstacleReach).
    task: str = "ObstacleReach"
    # Comma-separated robosuite cameras, each observed as observation.images.<name>; "" for state only (default agentview).
    camera_names: str = "agentview"
    # Camera frame height in pixels (default 84).
    camera_height: int = 84
    # Camera frame width in pixels (default 84).
    camera_width: int = 84
    # Rendering: fast (collision meshes) or full (robosuite's visual meshes) (default fast).
    render_quality: str = "fast"
    # The arm's control rate in Hz: one command per tick; pass the same to --fps / --dataset.fps (default 20).
    control_freq: int = 20
    # Seed of the first scene's layout; scene k uses seed + k (default 0).
    seed: int = 0
    # Seconds of an episode before the scene is reset, as a person resetting the table would; set it to --dataset.episode_time_s for lerobot-record; 0 = the scene is never reset (default 0).
    episode_time_s: float = 0.0
    # Seconds of the reset phase after each episode (the arm keeps its scene, the new one appears at its end); set it to --dataset.reset_time_s (default 0).
    reset_time_s: float = 0.0
    # A JSON-lines file that gets one line per scene (success, collisions, ticks the arm held for want of a command) and a summary at disconnect; None = the log only (default None).
    log_path: str | None = None
    # Also write every command the arm executed, with its time in the scene (s), to log_path (benchmarks/bench_chunk_boundaries.py reads it) (default false).
    log_commands: bool = False

    def __post_init__(self):
        super().__post_init__()
        check_finite(self, "--robot.")
        if self.task not in TASKS:
            raise ValueError(f"--robot.task={self.task!r} is not a robosuite task; expected one of {', '.join(sorted(TASKS))}.")
        if self.render_quality not in RENDER_QUALITIES:
            raise ValueError(f"--robot.render_quality={self.render_quality!r}; expected one of {', '.join(RENDER_QUALITIES)}.")
        if self.control_freq <= 0:
            raise ValueError(f"--robot.control_freq={self.control_freq} must be a positive rate in Hz (default 20).")
        if self.episode_time_s < 0 or self.reset_time_s < 0:
            raise ValueError(
                f"--robot.episode_time_s={self.episode_time_s} / --robot.reset_time_s={self.reset_time_s} must be >= 0 "
                "(seconds; 0 = no scheduled scene reset)."
            )
        if min(self.camera_height, self.camera_width) < 8:
            raise ValueError(f"--robot.camera_height/width={self.camera_height}x{self.camera_width}: use at least 8x8 (default 84x84).")

    @property
    def cameras_list(self) -> list[str]:
        return [name.strip() for name in self.camera_names.split(",") if name.strip()]


@TeleoperatorConfig.register_subclass("robosuite_expert")
@dataclass(kw_only=True)
class RobosuiteExpertConfig(TeleoperatorConfig):
    """The task's scripted expert (the one lerobot-diffuser-collect records) as a teleoperator of a
    `robosuite_panda` in the same process: it reads the simulated scene, which no policy sees."""

    # --robot.id of the robosuite_panda to operate; None = the only one connected in this process (default None).
    robot_id: str | None = None
    # The expert's noise and modes (as lerobot-diffuser-collect --expert.*).
    expert: ExpertConfig = field(default_factory=ExpertConfig)
    # Seed of the expert's choices (mode, speed, noise) in each scene (default 0).
    seed: int = 0
