"""Figures written whole or not at all.

``save_figure`` writes a figure under a temporary name in its folder, then renames it into place, so a reader never
sees half a file. ``stop_on_signals`` makes SIGTERM and SIGHUP remove the temporary file being written: an
interrupted hscot stops the plotting process it runs with SIGTERM. In the script's own process the signal then
unwinds like Ctrl-C; in a worker process forked from it (a figure pool) the signal keeps its default action once the
file is removed, since an exception raised inside a pool worker's machinery can leave it waiting forever.
"""

import os
import pathlib
import signal
from typing import Any, Optional, Union

_writing: Optional[pathlib.Path] = None  # the temporary file this process is writing, if any
_main_pid: Optional[int] = None


def _remove_writing() -> None:
    global _writing
    if _writing is not None:
        try:
            os.remove(_writing)
        except OSError:
            pass
        _writing = None


def stop_on_signals() -> None:
    """SIGTERM and SIGHUP: remove the picture being written, then stop (for the scripts' main(), not for an
    interactive session)."""
    global _main_pid
    _main_pid = os.getpid()

    def stop(signum: int, _frame: Any) -> None:
        _remove_writing()
        if os.getpid() == _main_pid:
            raise KeyboardInterrupt(signal.Signals(signum).name)
        signal.signal(signum, signal.SIG_DFL)  # a forked worker: end as the signal says
        os.kill(os.getpid(), signum)

    for name in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(name, stop)


def save_figure(fig: Any, path: Union[str, "os.PathLike[str]"], **options: Any) -> str:
    """``fig.savefig(path, **options)`` through a temporary file in the same folder; returns the path."""
    global _writing
    path = pathlib.Path(path)
    temporary = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    options.setdefault("format", path.suffix.lstrip("."))
    _writing = temporary
    try:
        fig.savefig(temporary, **options)
        os.replace(temporary, path)
        _writing = None
    except BaseException:
        _remove_writing()
        raise
    return str(path)
