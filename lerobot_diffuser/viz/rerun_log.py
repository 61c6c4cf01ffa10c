"""Rerun logging of rollouts and plans: reads the `PlanRecord` as it is.

In your own rollout loop, one call logs a planning step:

    import rerun as rr
    from lerobot_diffuser.viz import log_plan_record
    rec = rr.RecordingStream("my_rollout"); rec.save("rollout.rrd")
    rec.set_time("step", sequence=t)
    log_plan_record(rec, "episode_0/plan", policy.last_plan)

Every candidate's planned end-effector path is a 3-D line strip coloured by its verdict (green:
feasible, red: rejected, grey: not checked) and labelled with the reason, the chosen plan is a
thicker gold strip, and the plan's latency and the candidates' disagreement are scalar timelines. `RolloutLogger` adds what the
evaluation harness logs per episode: camera frames, robot and environment state, executed
actions, the executed path and the static scene (target, obstacle) when the env has one.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import rerun as rr

from lerobot_diffuser.plan_record import CHOSEN_COLOUR as CHOSEN
from lerobot_diffuser.plan_record import PlanRecord

EXECUTED = (60, 120, 255)


def log_plan_record(
    rec: rr.RecordingStream, entity: str, record: PlanRecord, batch_index: int = 0, position_dims=(0, 1, 2)
) -> None:
    """Log one planning step's candidates (coloured by verdict), the chosen plan and its latency."""
    dims = [d for d in position_dims if d < record.candidate_states.shape[-1]]
    paths = np.asarray(record.candidate_states[batch_index][..., dims], dtype=np.float32)
    if paths.shape[-1] == 2:  # planar tasks (pusht): draw in the z = 0 plane
        paths = np.concatenate([paths, np.zeros(paths.shape[:-1] + (1,), dtype=np.float32)], axis=-1)
    verdicts = record.candidate_verdicts(batch_index)
    colors = record.candidate_colours(batch_index)
    labels = [f"#{n} {reason}" for n, (_, reason) in enumerate(verdicts)]
    rec.log(f"{entity}/candidates", rr.LineStrips3D(list(paths), colors=colors, labels=labels, radii=0.0015))
    chosen = int(record.chosen_index[batch_index])
    status = record.status[batch_index] if record.status else "no_filters"
    rec.log(
        f"{entity}/chosen",
        rr.LineStrips3D([paths[chosen]], colors=[CHOSEN], labels=[f"chosen #{chosen} ({status})"], radii=0.004),
    )
    if record.timings_ms.get("total") is not None:
        rec.log(f"{entity}/latency_ms", rr.Scalars(float(record.timings_ms["total"])))
    if record.path_disagreement is not None:  # the candidates' spread: a per-plan uncertainty
        rec.log(f"{entity}/disagreement_m", rr.Scalars(float(record.path_disagreement[batch_index])))
    if record.score_disagreement is not None:
        rec.log(f"{entity}/score_disagreement", rr.Scalars(float(record.score_disagreement[batch_index])))


class RolloutLogger:
    """Writes one .rrd of many episodes; each episode is its own entity subtree."""

    def __init__(self, path: Path, application_id: str = "lerobot_diffuser_eval"):
        self.path = Path(path)
        self.rec = rr.RecordingStream(application_id)
        self.rec.save(str(self.path))
        self._entity = ""
        self._path: list[np.ndarray] = []

    def start_episode(self, entity: str, scene: dict | None) -> None:
        self._entity, self._path = entity, []
        if not scene:
            return
        if "obstacle_pos" in scene:
            self.rec.log(
                f"{entity}/scene/obstacle",
                rr.Boxes3D(centers=[scene["obstacle_pos"]], half_sizes=[scene["obstacle_half_size"]], colors=[(90, 90, 190)]),
                static=True,
            )
        if "target_pos" in scene:
            self.rec.log(f"{entity}/scene/target", rr.Points3D([scene["target_pos"]], colors=[(30, 220, 30)], radii=0.02), static=True)

    def log_step(self, step: int, observation: dict, action: np.ndarray, record: PlanRecord | None, latency_ms: float | None) -> None:
        rec, entity = self.rec, self._entity
        rec.set_time("step", sequence=step)
        for camera, frame in (observation.get("pixels") or {}).items():
            rec.log(f"{entity}/camera/{camera}", rr.Image(frame))
        state = np.asarray(observation.get("agent_pos", []), dtype=np.float32)
        if state.size:
            rec.log(f"{entity}/state", rr.Scalars(state))
            position = state[:3] if state.size >= 3 else np.append(state[:2], 0.0)
            self._path.append(position)
            rec.log(f"{entity}/executed_path", rr.LineStrips3D([np.asarray(self._path)], colors=[EXECUTED], radii=0.003))
        if "environment_state" in observation:
            rec.log(f"{entity}/environment_state", rr.Scalars(np.asarray(observation["environment_state"], dtype=np.float32)))
        rec.log(f"{entity}/action", rr.Scalars(np.asarray(action, dtype=np.float32)))
        if record is not None:
            log_plan_record(rec, f"{entity}/plan", record)
        if latency_ms is not None:
            rec.log(f"{entity}/plan_latency_ms", rr.Scalars(float(latency_ms)))

    def close(self) -> None:
        self.rec.flush()
