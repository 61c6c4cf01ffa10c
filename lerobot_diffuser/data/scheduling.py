"""Keep the collector's CPU scheduling what it was when LeRobot encodes video.

LeRobot encodes a camera as AV1 with libsvtav1 (through PyAV). Run as root, as on many robot computers and
containers, libsvtav1 switches the thread that opens the encoder to the real-time policy SCHED_FIFO at priority
99 and leaves it there (even when it also prints "Failed to set thread priority"). The collector would then
step the simulator at real-time priority, and every process started from it afterwards (a `lerobot-train` and
its data workers, when a script collects and then trains) would take the CPU from everything else on the
machine. No LeRobot or PyAV setting turns this off, so the collectors put the thread's scheduling back after
each call that may encode.
"""

from __future__ import annotations

import os
from contextlib import contextmanager


@contextmanager
def keep_scheduling():
    """Run the block, then restore the calling thread's scheduling policy and priority if the block changed them."""
    if not hasattr(os, "sched_getscheduler"):  # not Linux: nothing to keep
        yield
        return
    policy, param = os.sched_getscheduler(0), os.sched_getparam(0)
    try:
        yield
    finally:
        if (os.sched_getscheduler(0), os.sched_getparam(0)) != (policy, param):
            # Lowering one's own priority back to where it was needs no privilege.
            os.sched_setscheduler(0, policy, param)
