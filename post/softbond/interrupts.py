"""Ctrl-C (SIGINT) and SIGTERM for the Python drivers: one line, exit code 130,
every child process terminated, no traceback.

A driver runs its main through run_main(); every child it starts goes through
start() and done(), so that an interrupt can terminate it.  After an interrupt,
`interrupted` is set: the study engine then records no result and prints no
FAILED line for the runs it cut short, and starts no new ones."""

import signal
import subprocess
import sys
import threading
from typing import Any, Callable, List, Optional, Sequence

EXIT_INTERRUPTED = 130  # 128 + SIGINT, the shell's convention
interrupted = threading.Event()
_lock = threading.Lock()
_children = set()


def start(cmd: Sequence[str], **kwargs: Any) -> subprocess.Popen:
    """subprocess.Popen(cmd, **kwargs), terminated on an interrupt; call done() after its wait."""
    proc = subprocess.Popen(cmd, **kwargs)
    with _lock:
        _children.add(proc)
    if interrupted.is_set():
        terminate_children()
    return proc


def done(proc: subprocess.Popen) -> None:
    """Forget a child of start() once it has been waited for."""
    with _lock:
        _children.discard(proc)


def terminate_children() -> None:
    """Terminate every child of start() not yet done()."""
    with _lock:
        procs = list(_children)
    for proc in procs:
        try:
            proc.terminate()
        except OSError:
            pass


def _on_signal(signum, frame):
    first = not interrupted.is_set()
    interrupted.set()
    terminate_children()
    if first:  # a second Ctrl-C while the workers wind down only terminates again
        raise KeyboardInterrupt


def run_main(main: Callable[[List[str]], Optional[int]], argv: List[str],
             resumes: bool = True) -> Optional[int]:
    """main(argv)'s exit code; on SIGINT or SIGTERM 130 and the line "interrupted"
    ("interrupted; run the same command to resume" for a driver that resumes)."""
    signal.signal(signal.SIGINT, _on_signal)
    signal.signal(signal.SIGTERM, _on_signal)
    try:
        return main(argv)
    except KeyboardInterrupt:
        interrupted.set()
        terminate_children()
        sys.stdout.flush()
        sys.stderr.write("interrupted; run the same command to resume\n" if resumes
                         else "interrupted\n")
        sys.stderr.flush()
        return EXIT_INTERRUPTED
