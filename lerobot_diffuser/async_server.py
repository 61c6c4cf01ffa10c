"""`lerobot-diffuser-policy-server`: LeRobot's async-inference policy server, serving our planners.

LeRobot's server (`python -m lerobot.async_inference.policy_server`) runs a policy for a robot
client (`python -m lerobot.async_inference.robot_client`) over gRPC, but it never registers plugins
and refuses every `policy_type` missing from its hard-coded `SUPPORTED_POLICIES`. This command is
that server, with its flags (--host, --port, --fps, --inference_latency, --obs_queue_timeout), after
registering the plugins and accepting `diffuser` and `decision_diffuser`. One change, for our
planners only: the `n_obs_steps` frames a plan reads are frames the client sent for consecutive
steps, not the current frame copied into every slot (`PlannerPolicyServer`). Every other policy
type is served exactly as LeRobot serves it. How to run both sides: docs/guide-async.md.
"""

import contextlib
import sys
import threading
from collections import deque
from unittest import mock

from lerobot.async_inference import policy_server
from lerobot.async_inference.helpers import TimedObservation, raw_observation_to_observation
from lerobot.async_inference.policy_server import PolicyServer, PolicyServerConfig, serve
from lerobot.configs.policies import PreTrainedConfig
from lerobot.policies.utils import populate_queues
from lerobot.utils.constants import ACTION
from lerobot.utils.import_utils import register_third_party_plugins

from lerobot_diffuser.cli import exit_on_user_error
from lerobot_diffuser.policies.common.configuration_planner import PlannerConfig
from lerobot_diffuser.policies.common.policy import PlannerPolicy

# Frames kept for steps not yet planned on, should the client stream frames that are never planned on.
_MAX_KEPT_FRAMES = 256


def planner_types() -> list[str]:
    """The registered policy types that are our planners (`diffuser`, `decision_diffuser`)."""
    return sorted(
        name for name, cls in PreTrainedConfig.get_known_choices().items()
        if isinstance(cls, type) and issubclass(cls, PlannerConfig)
    )


class PlannerPolicyServer(PolicyServer):
    """LeRobot's `PolicyServer`, keeping a planner's observation history.

    LeRobot's server gives `predict_action_chunk` the one frame it plans on; with its observation
    queues empty, a planner reads one frame as `n_obs_steps` copies of it (a robot at rest,
    `PlannerPolicy._raw_history`), and LeRobot's server keeps no history of its own. Yet the client
    sends a frame every control step once its action queue is below `chunk_size_threshold`, and
    the server drops all but the newest (a one-slot queue, then a similarity filter). Here the last
    frame received for each client timestep (the index of the last action the robot executed) is
    kept, and before each plan the frames of the steps before the planned one, then the planned
    one, go through the policy's observation queues in order, as `select_action` feeds them: the
    history holds frames of consecutive executed steps, as in training. Only the first plan after
    a client connects copies its frame, having no earlier one (as `select_action` does at an
    episode's start). Any other policy type runs as in LeRobot's server.
    """

    def __init__(self, config: PolicyServerConfig):
        super().__init__(config)
        self._frames_lock = threading.Lock()
        self._frames: dict[int, TimedObservation] = {}  # client timestep -> the last frame received for it
        self._history_of = None  # the policy whose queues `_history_steps` describes
        self._history_steps: deque[int] = deque()  # the client step of each frame in the policy's queues
        self._planned_timestep: int | None = None
        self._gap_noted = False

    def _reset_server(self) -> None:
        super()._reset_server()
        with self._frames_lock:
            self._frames = {}
        self._history_of = None

    def _keeps_history(self) -> bool:
        return isinstance(self.policy, PlannerPolicy)

    def _enqueue_observation(self, obs: TimedObservation) -> bool:
        # Every frame received, before LeRobot's filter drops the ones it does not plan on.
        if self._keeps_history():
            with self._frames_lock:
                self._frames[obs.get_timestep()] = obs
                while len(self._frames) > _MAX_KEPT_FRAMES:
                    del self._frames[min(self._frames)]
        return super()._enqueue_observation(obs)

    def _predict_action_chunk(self, observation_t: TimedObservation):
        if self._keeps_history():
            if self._history_of is not self.policy:  # a policy just loaded, or a client (re)connected: a new episode
                self.policy.reset()
                self._history_of, self._history_steps = self.policy, deque(maxlen=self.policy.config.n_obs_steps)
            self._planned_timestep = observation_t.get_timestep()
            self._feed_steps_before(self._planned_timestep)
        return super()._predict_action_chunk(observation_t)

    def _get_action_chunk(self, observation):
        if self._keeps_history():  # `observation`: the planned frame, as LeRobot's preprocessor made it
            self._feed(observation, self._planned_timestep)
            self.logger.info(
                f"Planner history for observation #{self._planned_timestep}: frames of steps {list(self._history_steps)}"
            )
        return super()._get_action_chunk(observation)

    def _feed_steps_before(self, timestep: int) -> None:
        """The kept frames of the last `n_obs_steps - 1` steps before `timestep` that are newer than
        the policy's queued frames, oldest first."""
        wanted = self.policy.config.n_obs_steps - 1
        newest = self._history_steps[-1] if self._history_steps else None
        with self._frames_lock:
            steps = sorted(s for s in self._frames if (newest is None or s > newest) and s < timestep)
            frames = [self._frames[s] for s in steps[len(steps) - wanted :]] if wanted > 0 else []
            for s in [s for s in self._frames if s < timestep]:
                del self._frames[s]
        previous = frames[-1].get_timestep() if frames else newest
        if wanted > 0 and previous is not None and previous < timestep - 1 and not self._gap_noted:
            self._gap_noted = True
            self.logger.warning(
                f"The planner's history for step #{timestep} has step #{previous} before it: the client sent no "
                f"frame in between (a higher --chunk_size_threshold makes it stream one every step)."
            )
        for frame in frames:
            batch = raw_observation_to_observation(frame.get_observation(), self.lerobot_features, self.policy_image_features)
            self._feed(self.preprocessor(batch), frame.get_timestep())

    def _feed(self, batch: dict, timestep: int) -> None:
        """One step's frame into the policy's observation queues, as `select_action` does (the first
        fills every slot); a second frame of the newest queued frame's step (the client re-sends
        while it waits) takes that frame's place."""
        queues = {key: queue for key, queue in self.policy._queues.items() if key != ACTION}
        if self._history_steps and timestep == self._history_steps[-1]:
            for key, queue in queues.items():
                if key in batch and queue:
                    queue[-1] = batch[key]
            return
        populate_queues(queues, batch)
        while len(self._history_steps) < self._history_steps.maxlen - 1:
            self._history_steps.append(timestep)  # populate_queues copies a first frame into every slot
        self._history_steps.append(timestep)


@contextlib.contextmanager
def accepting_planners():
    """For the block: LeRobot's `serve` builds a `PlannerPolicyServer`, and its type check accepts
    our planners too. LeRobot's server offers no hook for either: the check is a few lines inside
    `SendPolicyInstructions` (which also unpickles the client's request and loads the policy), and
    it reads the module global `policy_server.SUPPORTED_POLICIES`, as `serve` reads
    `policy_server.PolicyServer`. So both names of that module are rebound for the block, never
    mutated: `lerobot.async_inference.constants.SUPPORTED_POLICIES` stays LeRobot's list, and
    everything is put back when the block ends. Only `main()` (a process of its own, serving) and
    tests enter it; importing this module changes nothing of LeRobot's."""
    accepted = [*policy_server.SUPPORTED_POLICIES, *(t for t in planner_types() if t not in policy_server.SUPPORTED_POLICIES)]
    with (
        mock.patch.object(policy_server, "SUPPORTED_POLICIES", accepted),
        mock.patch.object(policy_server, "PolicyServer", PlannerPolicyServer),
    ):
        yield


@exit_on_user_error  # a bad flag: one `error:` line and exit status 2, as our other commands
def main() -> None:
    register_third_party_plugins()  # our types (and any other installed plugin's), as LeRobot's robot client does
    with accepting_planners():
        try:
            serve()  # LeRobot's own: its flags, parsed by draccus from sys.argv
        except KeyboardInterrupt:
            print("lerobot-diffuser-policy-server: interrupted.", file=sys.stderr)
            sys.exit(130)


if __name__ == "__main__":
    main()
