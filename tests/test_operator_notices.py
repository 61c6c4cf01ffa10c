"""What an operator hears: each kind of event at once the first time in an episode, then at most once
per interval with the count since, and what is still uncounted when the episode ends."""

import logging

from lerobot_diffuser.operator_notices import OperatorNotices


def test_notices_are_rate_limited_with_counts_and_flushed_at_reset(caplog):
    now = [0.0]
    notices = OperatorNotices("decision_diffuser", interval_s=10.0, clock=lambda: now[0])
    with caplog.at_level(logging.WARNING, logger="lerobot_diffuser.operator"):
        for t in (0.0, 1.0, 2.0, 11.0, 12.0):  # five plans over a fallback, in 12 s
            now[0] = t
            notices.note("fallback", "ran the least-violating fallback")
        notices.note("over_budget", "a plan ran out of its latency budget")
        notices.reset()  # the episode ends with one fallback unsaid
        notices.note("fallback", "ran the least-violating fallback")  # a new episode: said at once
    assert notices.said == [
        "decision_diffuser: ran the least-violating fallback",
        "decision_diffuser: ran the least-violating fallback (3 since the last notice, 11 s ago)",
        "decision_diffuser: a plan ran out of its latency budget",
        "decision_diffuser: ran the least-violating fallback (1 more before this episode ended)",
        "decision_diffuser: ran the least-violating fallback",
    ]
    assert [r.getMessage() for r in caplog.records] == notices.said
