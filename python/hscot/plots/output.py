"""Figures written whole or not at all.

``save_figure`` writes a figure under a temporary name in its folder, then renames it into place, so a reader never
sees half a file. ``stop_on_signals`` makes SIGTERM and SIGHUP unwind like Ctrl-C: an interrupted hscot stops the
plotting process it runs with SIGTERM, and the unwinding removes the temporary file instead of leaving it behind.
"""

import os
import pathlib
import signal
from typing import Any, Union


def stop_on_signals() -> None:
    """SIGTERM and SIGHUP raise KeyboardInterrupt (for the scripts' main(), not for an interactive session)."""

    def interrupt(signum: int, _frame: Any) -> None:
        raise KeyboardInterrupt(signal.Signals(signum).name)

    for stop in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(stop, interrupt)


def save_figure(fig: Any, path: Union[str, "os.PathLike[str]"], **options: Any) -> str:
    """``fig.savefig(path, **options)`` through a temporary file in the same folder; returns the path."""
    path = pathlib.Path(path)
    temporary = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    options.setdefault("format", path.suffix.lstrip("."))
    try:
        fig.savefig(temporary, **options)
        os.replace(temporary, path)
    except BaseException:
        try:
            os.remove(temporary)
        except OSError:
            pass
        raise
    return str(path)
