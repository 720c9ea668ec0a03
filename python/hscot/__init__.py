"""hscot: machine teaching of reward functions across many environments and feedback modalities.

The library as a Python module: environments and MDPs (numpy arrays in and out), value iteration, policy
evaluation and successor features, feedback generation, constraint sets and the constraint universe, redundancy
removal and G(D), the teachers (HSCOT and its baselines), the max-margin learner, regret, whole experiment cells
(``run``) and sweeps, and results folders read back. Bad input raises ``HscotError`` (a ``ValueError``) with the
library's message. A tour: docs/python.md and docs/examples/teaching_tour.py.

The figures (``hscot.plots``) read only result files, so they work without the compiled module.
"""

from __future__ import annotations

import os
from typing import Any, Mapping, Optional, Union

try:
    from ._hscot import *  # noqa: F401,F403  (the compiled library)
    from ._hscot import __version__, feedback_settings_from_toml, run_file, run_toml
    from ._hscot import FeedbackSettings
except ImportError as _error:  # e.g. the source tree's python/ folder, used by `hscot report` for figures
    _IMPORT_ERROR: Optional[ImportError] = _error
else:
    _IMPORT_ERROR = None

from .toml_text import to_toml

ConfigLike = Union[Mapping[str, Any], str, "os.PathLike[str]"]


def __getattr__(name: str) -> Any:
    # Only reached when the compiled module could not be imported: say so instead of a bare AttributeError.
    if _IMPORT_ERROR is not None and not name.startswith("__"):
        raise ImportError(
            f"hscot.{name} needs the compiled module hscot._hscot, which could not be imported "
            f"({_IMPORT_ERROR}); build it with the project (pybind11-dev) or install it with "
            "scripts/install-python.sh"
        )
    raise AttributeError(f"module 'hscot' has no attribute '{name}'")


def run(config: ConfigLike, *, seed: Optional[int] = None, threads: Optional[int] = None,
        timings: bool = False) -> Any:
    """Runs one experiment cell and returns its result dict (the JSON file `hscot run` writes).

    ``config`` is a dict of a config's tables (``{"environment": {"family": "gridworld"}, "feedback": {...}}``,
    keys as in docs/configs.md; missing keys take the paper's values), or the path of a TOML config file.
    ``seed`` and ``threads`` override the config's; the result does not depend on ``threads``. With
    ``timings=True`` it returns ``(result, timings)``.
    """
    if isinstance(config, Mapping):
        return run_toml(to_toml(config), "<dict>", seed, threads, timings)
    if isinstance(config, (str, os.PathLike)):
        return run_file(os.fspath(config), seed, threads, timings)
    raise TypeError(f"run: config must be a dict or a path, got {type(config).__name__}")


def feedback_settings(feedback: Optional[Mapping[str, Any]] = None) -> "FeedbackSettings":
    """FeedbackSettings from the keys of a config's [feedback] table (docs/configs.md); {} gives the paper's."""
    return feedback_settings_from_toml(to_toml({"feedback": dict(feedback or {})}), "<dict>")
