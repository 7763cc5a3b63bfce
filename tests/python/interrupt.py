"""Ctrl-C for the tests that check how long an interrupted run takes to stop."""

import contextlib
import os
import signal
import threading
import time


@contextlib.contextmanager
def ctrl_c_after(seconds: float):
    """Sends this process SIGINT after ``seconds``; yields a dict whose "elapsed" is set to the
    time from entry to exit. A shell that starts a job in the background makes it ignore SIGINT,
    so Python's own handler is restored for the block, as an interactive session has it."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    clock = {"elapsed": None}
    start = time.monotonic()
    timer.start()
    try:
        yield clock
    finally:
        clock["elapsed"] = time.monotonic() - start
        timer.join()
        signal.signal(signal.SIGINT, previous)
