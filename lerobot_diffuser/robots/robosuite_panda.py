"""A simulated follower arm for LeRobot's robot stack: rehearse a deployment before touching hardware.

`RobosuitePanda` is a LeRobot `Robot` backed by one of our robosuite scenes. It behaves as a real
follower arm does towards `lerobot-rollout` and `lerobot-record`:

- `get_observation()` returns motor-named state (`eef_x.pos`, ..., `gripper_opening.pos`: the eight
  values of `observation.state` of `--env.type=robosuite`, in that order) and one uint8 (H, W, 3)
  frame per camera. Nothing of the scene's privileged state (`observation.environment_state`)
  reaches the caller: a robot has no such sensor.
- `send_action()` takes `dx.vel, dy.vel, dz.vel, gripper.pos` (robosuite's delta OSC command in
  [-1, 1]; 1 unit moves the controller's goal 5 cm) and the arm executes it at its next control tick.
  A command runs one control tick (1 / `control_freq` s of physics) when it arrives. Time is the wall
  clock's: every whole control period that passes with no command is a held tick (no motion, the
  gripper as it was), counted as held; a plan that takes longer than a control period therefore
  costs what it costs on hardware. A controller sending faster than `control_freq` is slowed to it.
  A dict of `.pos` state targets (what `lerobot-rollout` sends to return to the initial position)
  moves the grip site towards the target position.
- Scenes reset on a schedule, as a person resetting the table would (`episode_time_s`,
  `reset_time_s`), matched to `lerobot-record`'s episode and reset phases: an episode's clock starts
  at the observation its first command answers; the first observation at or after `episode_time_s` starts the reset
  phase (the arm keeps its scene); the first at or after `reset_time_s` of reset shows a new scene.
  `lerobot-record` observes once per loop and ends a phase at the first loop at or past its length,
  so each recorded episode begins with a fresh scene.

Every physics call (stepping, rendering) runs in the caller's thread: MuJoCo's EGL context belongs
to the thread that made it, and LeRobot's `ThreadSafeRobot` serialises the calls.
"""

from __future__ import annotations

import json
import logging
import math
import time
from pathlib import Path

import numpy as np
from lerobot.robots.robot import Robot

from lerobot_diffuser.operator_notices import OperatorNotices
from lerobot_diffuser.robots.config_robosuite_panda import ACTION_KEYS, STATE_KEYS, RobosuitePandaConfig

logger = logging.getLogger(__name__)

# Connected simulated robots of this process, by --robot.id: the scripted teleoperator finds its robot here.
CONNECTED: dict[str | None, RobosuitePanda] = {}

_OSC_UNIT = 0.05  # metres of OSC goal offset per unit of action (robosuite_env.controller_config)


class RobosuitePanda(Robot):
    config_class = RobosuitePandaConfig
    name = "robosuite_panda"

    def __init__(self, config: RobosuitePandaConfig):
        super().__init__(config)
        self.config = config
        # lerobot-record sizes its image writers by len(robot.cameras).
        self.cameras = {name: (config.camera_height, config.camera_width, 3) for name in config.cameras_list}
        self._env = None
        self._period = 1.0 / config.control_freq
        self.scene_index = -1
        self.scene_results: list[dict] = []
        self.notices = OperatorNotices(self.name)

    def __str__(self) -> str:
        return f"robosuite_panda {self.id}" if self.id else "robosuite_panda"

    # ---- features ----------------------------------------------------------------------------

    @property
    def observation_features(self) -> dict:
        return {**dict.fromkeys(STATE_KEYS, float), **self.cameras}

    @property
    def action_features(self) -> dict:
        return dict.fromkeys(ACTION_KEYS, float)

    @property
    def is_connected(self) -> bool:
        return self._env is not None

    @property
    def is_calibrated(self) -> bool:
        return True

    def calibrate(self) -> None:
        """Nothing to calibrate: the simulator's joints are exact."""

    def configure(self) -> None:
        """Nothing to configure beyond the config."""

    # ---- connection --------------------------------------------------------------------------

    def connect(self, calibrate: bool = True) -> None:
        if self.is_connected:
            raise RuntimeError(f"{self} is already connected; disconnect() it first.")
        if self.config.id in CONNECTED:
            raise RuntimeError(f"a robosuite_panda with --robot.id={self.config.id!r} is already connected in this process.")
        from lerobot_diffuser.envs.robosuite_env import RobosuiteGymEnv  # robosuite loads here, not at discovery

        cameras = self.config.cameras_list
        self._env = RobosuiteGymEnv(
            task=self.config.task,
            obs_type="pixels_agent_pos" if cameras else "state",
            camera_name=",".join(cameras) or "agentview",
            observation_height=self.config.camera_height,
            observation_width=self.config.camera_width,
            render_quality=self.config.render_quality,
            control_freq=self.config.control_freq,
            terminate_on_success=False,
        )
        self._env.render_frames = False  # a frame per observation, not per tick (get_observation renders)
        if cameras:
            self._env.frames()  # the renderer starts here, as a camera does on connect, not in the first control period
        CONNECTED[self.config.id] = self
        self.commands_received = 0
        self.position_targets_received = 0
        self.held_ticks_total = 0
        self.ticks_total = 0
        self._command_times: list[float] = []
        self._new_scene()
        logger.info(
            "%s connected: %s, cameras %s at %dx%d, %d Hz, scene seed %d",
            self, self.config.task, cameras or "none", self.config.camera_height, self.config.camera_width,
            self.config.control_freq, self.config.seed,
        )

    def disconnect(self) -> None:
        if not self.is_connected:
            return
        self._end_scene()
        rate = _rate(self._command_times)
        summary = {
            "summary": True, "task": self.config.task, "scenes": len(self.scene_results),
            "successes": sum(r["success"] for r in self.scene_results), "commands": self.commands_received,
            "position_targets": self.position_targets_received,
            "ticks": self.ticks_total, "held_ticks": self.held_ticks_total,
            "command_rate_hz": rate, "control_freq": self.config.control_freq,
        }
        self._write_log(summary)
        logger.info(
            "%s: %d scene(s), %d successful; %d commands at %.1f Hz for a %d Hz arm; %d of %d ticks held for want of a command",
            self, summary["scenes"], summary["successes"], self.commands_received, rate or 0.0,
            self.config.control_freq, self.held_ticks_total, self.ticks_total,
        )
        CONNECTED.pop(self.config.id, None)
        self._env.close()
        self._env = None

    # ---- the scene ---------------------------------------------------------------------------

    def _new_scene(self) -> None:
        self.scene_index += 1
        self._obs, _ = self._env.reset(seed=self.config.seed + self.scene_index)
        self._gripper = -1.0
        self._physics_time: float | None = None  # the wall-clock time the physics has reached
        self._phase, self._phase_start = "episode", None
        self._controlled = False  # a command has come in this scene
        self._scene_start = None
        self._scene = {"scene": self.scene_index, "seed": self.config.seed + self.scene_index, "success": False,
                       "first_success_s": None, "collision_ticks": 0, "ticks": 0, "held_ticks": 0, "commands": 0}

    def _end_scene(self) -> None:
        if self._scene["ticks"] == 0:  # a scene nobody acted in (disconnected as it appeared)
            return
        record = dict(self._scene)
        self.scene_results.append(record)
        self._write_log(record)
        logger.info(
            "%s scene %d (seed %d): %s, %d collision tick(s), %d of %d ticks held",
            self, record["scene"], record["seed"],
            f"success at {record['first_success_s']:.2f} s" if record["success"] else "no success",
            record["collision_ticks"], record["held_ticks"], record["ticks"],
        )

    def scene_info(self) -> dict[str, np.ndarray]:
        """The scene's privileged geometry (for the scripted teleoperator; never observed by a policy)."""
        self._require_connected()
        return self._env.scene_info()

    def expert_observation(self) -> dict:
        """The last observation with the scene's state, as the scripted experts read it."""
        self._require_connected()
        return self._env.with_environment_state(self._obs)

    @property
    def scene_succeeded(self) -> bool:
        return bool(self._scene["success"])

    # ---- time --------------------------------------------------------------------------------

    def _hold_until(self, now: float) -> None:
        """Run a held tick for every whole control period that has passed with no command."""
        if self._physics_time is None:  # the scene's clock starts with its first observation
            self._physics_time = now
        held = 0
        while now - self._physics_time >= self._period:
            self._tick(None)
            held += 1
        if held:
            self.notices.note(
                "held", f"the arm held still for {held} control tick(s) with no command (a command is due every "
                f"{1e3 * self._period:.0f} ms at --robot.control_freq={self.config.control_freq})", count=held,
            )

    def _tick(self, command: np.ndarray | None) -> None:
        self._physics_time += self._period
        if command is None:
            command = np.array([0.0, 0.0, 0.0, self._gripper], dtype=np.float32)
            self._scene["held_ticks"] += 1
            self.held_ticks_total += 1
        self._obs, _, _, _, info = self._env.step(command)
        self._gripper = float(command[-1])
        self._scene["ticks"] += 1
        self.ticks_total += 1
        self._scene["collision_ticks"] += int(info["collision"])
        if info["is_success"] and not self._scene["success"]:
            self._scene["success"] = True
            self._scene["first_success_s"] = self._scene["ticks"] * self._period

    def _follow_schedule(self, now: float) -> None:
        if self._phase_start is None:
            self._phase_start = now
            return
        elapsed = now - self._phase_start
        if self._phase == "episode" and self.config.episode_time_s > 0 and elapsed >= self.config.episode_time_s:
            if self.config.reset_time_s > 0:
                self._phase, self._phase_start = "reset", now
            else:
                self._end_scene()
                self._new_scene()
                self._phase_start = now
        elif self._phase == "reset" and elapsed >= self.config.reset_time_s:
            self._end_scene()
            self._new_scene()
            self._phase_start = now

    # ---- the robot API -----------------------------------------------------------------------

    def get_observation(self) -> dict:
        self._require_connected()
        now = time.perf_counter()
        if not self._controlled:
            # No command yet in this scene: the arm's clocks start with the observation the first command
            # answers (lerobot-rollout observes once while it sets up, seconds before its loop starts).
            self._physics_time = self._phase_start = now
        else:
            self._hold_until(now)
            self._follow_schedule(now)
            self._hold_until(now)
        state = np.asarray(self._obs["agent_pos"], dtype=np.float32)
        observation = {key: float(value) for key, value in zip(STATE_KEYS, state, strict=True)}
        if self.cameras:
            observation.update(self._env.frames())
        return observation

    def send_action(self, action: dict) -> dict:
        self._require_connected()
        keys = set(action)
        if keys == set(ACTION_KEYS):
            command = np.array([float(action[key]) for key in ACTION_KEYS], dtype=np.float32)
        elif {"eef_x.pos", "eef_y.pos", "eef_z.pos"} <= keys <= set(STATE_KEYS):
            # A position target (lerobot-rollout's return to the initial position): one bounded step towards it.
            target = np.array([float(action[f"eef_{axis}.pos"]) for axis in "xyz"])
            delta = (target - np.asarray(self._obs["agent_pos"][:3], dtype=np.float64)) / _OSC_UNIT
            command = np.array([*np.clip(delta, -1.0, 1.0), self._gripper], dtype=np.float32)
        else:
            raise ValueError(
                f"robosuite_panda got action keys {sorted(keys)}; expected {ACTION_KEYS} (an OSC command) "
                f"or the position keys eef_x.pos, eef_y.pos, eef_z.pos (a target for the grip site)."
            )
        if not np.isfinite(command).all():
            raise ValueError(f"robosuite_panda got a non-finite action {dict(zip(ACTION_KEYS, command.tolist()))}.")
        command = np.clip(command, -1.0, 1.0)
        now = time.perf_counter()
        self._hold_until(now)
        if self._physics_time - now > self._period:
            # A controller faster than the arm: the arm takes one command per control period, as hardware does.
            time.sleep(self._physics_time - now - self._period)
        self._tick(command)
        self._controlled = True
        if keys == set(ACTION_KEYS):  # the control rate is the policy's; position targets are LeRobot's return to start
            self.commands_received += 1
            self._scene["commands"] += 1
            self._command_times.append(now)
            if self.config.log_commands:
                self._scene_start = now if self._scene_start is None else self._scene_start
                self._scene.setdefault("command_log", []).append([round(now - self._scene_start, 4), *command.tolist()])
        else:
            self.position_targets_received += 1
        return dict(zip(ACTION_KEYS, command.tolist(), strict=True))

    # ---- helpers -----------------------------------------------------------------------------

    def _require_connected(self) -> None:
        if not self.is_connected:
            raise RuntimeError(f"{self} is not connected; call connect() first.")

    def _write_log(self, record: dict) -> None:
        if self.config.log_path:
            path = Path(self.config.log_path)
            path.parent.mkdir(parents=True, exist_ok=True)
            with path.open("a") as f:
                f.write(json.dumps(record) + "\n")


def _rate(times: list[float]) -> float | None:
    """Commands per second over the run (None for fewer than two)."""
    if len(times) < 2 or times[-1] <= times[0]:
        return None
    return (len(times) - 1) / (times[-1] - times[0])
