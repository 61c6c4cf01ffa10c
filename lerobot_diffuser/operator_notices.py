"""What a robot operator must hear while a planner drives an arm, said on the console, rate-limited.

The plan record (`plan_record.py`) keeps every detail of every plan; an operator watching an arm
needs the few events that change what the arm does, said when they happen, without a line per
control tick:

- an observed state outside the training range, clamped before the network saw it, or a dimension
  that was constant in the training data held at its training value (`input_guard.py`);
- no candidate passing the feasibility filters, so the fallback ran (`least_violating` or `hold`);
- a plan that ran out of its latency budget;
- (the simulated robot) control ticks the arm held because no command had come.

Each kind is said at its first occurrence in an episode and then at most once per `interval_s`
seconds, with the count since it was last said; `reset()` (a new episode) says what is still
uncounted. Messages go to the `lerobot_diffuser.operator` logger at WARNING, which LeRobot's
commands print on the console and write to their log.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable

logger = logging.getLogger("lerobot_diffuser.operator")

NOTICE_INTERVAL_S = 10.0


class OperatorNotices:
    def __init__(self, source: str, interval_s: float = NOTICE_INTERVAL_S, clock: Callable[[], float] = time.monotonic):
        self.source, self.interval_s, self._clock = source, interval_s, clock
        self._pending: dict[str, tuple[int, str]] = {}  # kind -> (occurrences not yet said, latest detail)
        self._last_said: dict[str, float] = {}
        self.said: list[str] = []  # every message, in order (for tests and reports)

    def note(self, kind: str, detail: str, count: int = 1) -> None:
        """`count` occurrences of `kind`; `detail` says the latest one."""
        pending = self._pending.get(kind, (0, ""))[0] + count
        now = self._clock()
        last = self._last_said.get(kind)
        if last is None or now - last >= self.interval_s:
            since = "" if last is None else f" ({pending} since the last notice, {now - last:.0f} s ago)"
            self._say(f"{self.source}: {detail}{since}")
            self._last_said[kind] = now
            self._pending.pop(kind, None)
        else:
            self._pending[kind] = (pending, detail)

    def reset(self) -> None:
        """A new episode: say what was counted but not yet said, and say each kind's next occurrence at once."""
        for kind, (count, detail) in self._pending.items():
            self._say(f"{self.source}: {detail} ({count} more before this episode ended)")
        self._pending.clear()
        self._last_said.clear()

    def _say(self, message: str) -> None:
        self.said.append(message)
        logger.warning(message)


def note_plan(notices: OperatorNotices, record, constant_dims: Callable[[str], list[int]], latency_budget_ms: float | None) -> None:
    """The events of one plan record (`PlanRecord`) an operator must hear."""
    for key, dims in sorted(record.input_corrections.items()):
        constant = set(constant_dims(key))
        held = [d for d in dims if d in constant]
        clamped = [d for d in dims if d not in held]
        if clamped:
            notices.note(
                f"clamped:{key}",
                f"{key} dims {clamped} observed outside the training range; clamped to it (widened by "
                "--policy.state_clamp_margin) before planning",
            )
        if held:
            notices.note(
                f"held:{key}",
                f"{key} dims {held} were constant in the training data and are observed elsewhere; the planner "
                "sees their training value",
            )
    fallbacks = [status for status in record.status if status.startswith("fallback:")]
    if fallbacks:
        notices.note(
            "fallback",
            f"no candidate plan passed the feasibility filters; ran the {fallbacks[-1].split(':', 1)[1].replace('_', '-')} "
            "fallback (--policy.feasibility.fallback)",
            count=len(fallbacks),
        )
    if record.over_budget:
        notices.note(
            "over_budget",
            f"a plan ran out of its latency budget of {latency_budget_ms:g} ms (took {record.timings_ms.get('total', float('nan')):.0f} ms); "
            "candidates left unchecked were not chosen",
        )
