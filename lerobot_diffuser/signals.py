"""SIGTERM and Ctrl-C as a KeyboardInterrupt that never lands inside the simulator.

Our long commands (collect, evaluate) turn an interrupt into a valid, resumable result. Python
raises KeyboardInterrupt wherever its signal handler happens to run, and inside a robosuite step
that can be in the middle of a numba-compiled controller call: numba's dispatcher then reports
`SystemError: CPUDispatcher(...) returned a result with an exception set` and the interrupt is
lost as a crash (seen in CI on the collector). So a step of the simulator is a section in which an
interrupt is held (`interrupts_held`) and raised as soon as the step returns; a second interrupt
while one is held is raised at once, so a hung step can still be stopped.
"""

from __future__ import annotations

import contextlib
import signal

_state = {"depth": 0, "pending": False}


def _interrupt(signum, frame):
    if _state["depth"] and not _state["pending"]:
        _state["pending"] = True  # raised when the held section ends
        return
    _state["pending"] = False
    raise KeyboardInterrupt


def interrupt_on_sigterm() -> None:
    """Handle SIGTERM (what `timeout`, `kill`, batch schedulers and container stops send) as Ctrl-C,
    both through `_interrupt`. Installed by our commands' `main` only, never on import; a SIGINT
    that the process ignores (an evaluation worker) stays ignored."""
    signal.signal(signal.SIGTERM, _interrupt)
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        signal.signal(signal.SIGINT, _interrupt)


@contextlib.contextmanager
def interrupts_held():
    """Hold an interrupt that arrives inside the block until the block ends (then raise it)."""
    _state["depth"] += 1
    try:
        yield
    finally:
        _state["depth"] -= 1
    if not _state["depth"] and _state["pending"]:
        _state["pending"] = False
        raise KeyboardInterrupt
