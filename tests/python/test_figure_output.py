"""Figures are written whole or not at all (hscot.plots.output): a SIGTERM while a picture is written removes its
temporary file, in the plotting script's own process and in a worker forked from it (a figure pool), and a worker
ends by the signal instead of hanging. Pure Python: no matplotlib, no compiled module."""

from __future__ import annotations

import os
import pathlib
import signal
import subprocess
import sys

# The figure's savefig writes part of the file, says so, and waits to be stopped.
WRITER = """
import os, pathlib, sys, time
from hscot.plots import output

class Slow:
    def savefig(self, path, **options):
        pathlib.Path(path).write_text("half a picture")
        print(os.getpid(), flush=True)
        time.sleep(60)

output.stop_on_signals()
if sys.argv[2] == "worker" and os.fork() != 0:
    _, status = os.wait()
    sys.exit(100 + os.WTERMSIG(status) if os.WIFSIGNALED(status) else 99)
output.save_figure(Slow(), sys.argv[1])
"""


def plots_path() -> str:
    source = pathlib.Path(__file__).resolve().parents[2] / "python"
    return os.pathsep.join(filter(None, [os.environ.get("PYTHONPATH", ""), str(source)]))


def stop_while_writing(tmp_path: pathlib.Path, where: str) -> int:
    target = tmp_path / "figure.png"
    process = subprocess.Popen([sys.executable, "-c", WRITER, str(target), where], stdout=subprocess.PIPE,
                               env={**os.environ, "PYTHONPATH": plots_path()})
    writer = int(process.stdout.readline())  # the process writing the picture
    os.kill(writer, signal.SIGTERM)
    status = process.wait(timeout=20)
    assert list(tmp_path.iterdir()) == [], f"left behind: {list(tmp_path.iterdir())}"
    return status


def test_sigterm_in_the_script_unwinds_and_removes_the_picture(tmp_path):
    # KeyboardInterrupt, uncaught: Python ends as SIGINT would end it.
    assert stop_while_writing(tmp_path, "main") == -signal.SIGINT


def test_sigterm_in_a_forked_worker_removes_the_picture_and_ends_the_worker(tmp_path):
    assert stop_while_writing(tmp_path, "worker") == 100 + signal.SIGTERM
