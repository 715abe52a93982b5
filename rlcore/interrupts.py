"""Ctrl-C and SIGTERM held back while a block runs that must not be cut in two."""

from __future__ import annotations

import contextlib
import signal
import threading


@contextlib.contextmanager
def interrupts_held():
    """Ctrl-C and SIGTERM (which rlcore turns into a Ctrl-C) take effect once the block has run.

    Two blocks need it. Starting a rollout worker (rlcore/rollout.py): an interrupt between the
    spawn and the hand-over of the child's start-up data left the child to die on an
    ``EOFError: Ran out of input`` traceback, printed after the run's one-line message. And
    TensorBoard's writer hands each event to a thread through a queue. A KeyboardInterrupt raised
    inside that queue's ``put`` can lose the wake-up of the waiting thread, and the run's closing
    writer then hung for up to the writer's flush period of 120 s (3 in 130 interrupts seen here).
    """
    if threading.current_thread() is not threading.main_thread():  # handlers belong to the main thread
        yield
        return
    received = []
    held = (signal.SIGINT, signal.SIGTERM)
    previous = {signum: signal.signal(signum, lambda signum, frame: received.append(signum)) for signum in held}
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
        for signum in received:  # delivered again, now to the handler it was meant for
            signal.raise_signal(signum)
