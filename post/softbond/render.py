"""softbond render RUN_DIR OUT.png [options]: the crack pattern of a run as a PNG, by ParaView.

Runs softbond/paraview/render_cracks.py with pvbatch (its options: `softbond render --help`).
Default state: 80 % post-peak (the state `softbond analyze` counts), cracks from cracks.csv up
to that step (post/softbond/paraview/README.md).  Rendering is headless:
  * xvfb-run available (default): a private X server, the same picture everywhere;
  * RENDER_CRACKS_USE_DISPLAY=1 with $DISPLAY set, or no xvfb-run: pvbatch
    --force-offscreen-rendering on $DISPLAY (or, for ParaView builds with EGL/OSMesa,
    without any display).
Environment: PVBATCH (pvbatch executable, default: pvbatch on PATH).
"""

import os
import shutil
import subprocess
import sys
from typing import List

from softbond import interrupts, repo

SCRIPT = os.path.join(repo.PARAVIEW, "render_cracks.py")
PVBATCH_ABORTED = 134   # SIGABRT: pvbatch lost its X server connection
XVFB_SCREEN = "-screen 0 1280x1024x24 -noreset"


def fail(msg: str) -> int:
    sys.stderr.write("softbond render: %s\n" % msg)
    return 2


def environment() -> dict:
    """The pvbatch environment: this package importable by the ParaView scripts."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (repo.POST, env.get("PYTHONPATH")) if p)
    return env


def run(cmd: List[str]) -> int:
    proc = interrupts.start(cmd, env=environment())
    try:
        return proc.wait()
    finally:
        interrupts.done(proc)


def with_xvfb(pvbatch: str, argv: List[str]) -> int:
    """pvbatch under xvfb-run.  The 24-bit screen gives true colours; -noreset keeps the X
    server up between clients (concurrent renders aborted without it); the display number
    starts at a per-process value, with one retry, so concurrent renders do not clash."""
    num = 100 + os.getpid() % 800
    for attempt in (1, 2):
        status = run(["xvfb-run", "-a", "-n", str(num), "-s", XVFB_SCREEN, pvbatch, SCRIPT]
                     + argv)
        if status != PVBATCH_ABORTED or attempt == 2:
            return status
        sys.stderr.write("softbond render: pvbatch aborted, retrying once\n")
        num = 100 + (num + 397) % 800
    return status


def main(argv: List[str]) -> int:
    pvbatch = os.environ.get("PVBATCH", "pvbatch")
    if shutil.which(pvbatch) is None:
        return fail("'%s' not found (install paraview, or set PVBATCH)" % pvbatch)
    use_display = os.environ.get("DISPLAY") and os.environ.get("RENDER_CRACKS_USE_DISPLAY") == "1"
    if not use_display and shutil.which("xvfb-run"):
        return with_xvfb(pvbatch, argv)
    if not os.environ.get("DISPLAY"):
        sys.stderr.write("softbond render: no xvfb-run and no DISPLAY; trying offscreen "
                         "rendering (needs an EGL/OSMesa ParaView build, else install xvfb)\n")
    return run([pvbatch, "--force-offscreen-rendering", SCRIPT] + argv)
