"""hscot: machine teaching of reward functions across many environments and feedback modalities.

The library as a Python module: environments and MDPs (numpy arrays in and out), value iteration, policy
evaluation and successor features, feedback generation, constraint sets and the constraint universe, redundancy
removal and G(D), the teachers (HSCOT and its baselines), the max-margin learner, regret, whole experiment cells
(``run``) and sweeps, results folders read back, and queries for people (``export_queries``, ``import_answers``,
``simulate_answers``, ``next_queries``). Bad input raises ``HscotError`` (a ``ValueError``) with the library's
message. A tour: docs/python.md and docs/examples/teaching_tour.py.

The figures (``hscot.plots``) read only result files, so they work without the compiled module.
"""

from __future__ import annotations

import os
from typing import Any, List, Mapping, Optional, Tuple, Union

try:
    from ._hscot import *  # noqa: F401,F403  (the compiled library)
    from ._hscot import __version__, feedback_settings_from_toml, run_file, run_toml, run_toml_family
    from ._hscot import export_queries_file, export_queries_toml
    from ._hscot import EnvironmentFamily, FeedbackSettings, HscotError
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


def _cell_toml(config: Mapping[str, Any]) -> Tuple[str, Optional["EnvironmentFamily"]]:
    """A config dict as TOML text, and the family object given in place of its environments (None when none is)."""
    tables = dict(config)
    environment = tables.get("environment")
    if isinstance(environment, EnvironmentFamily):
        family, rest = environment, {}
    elif isinstance(environment, Mapping) and isinstance(environment.get("family"), EnvironmentFamily):
        family = environment["family"]
        rest = {key: value for key, value in environment.items() if key != "family"}
    else:
        return to_toml(config), None
    extra = sorted(set(rest) - {"seed", "count", "heldout_fraction"})
    if extra:
        raise HscotError(f"environment.{extra[0]}: the family object fixes the environments; beside it only "
                         "seed, count and heldout_fraction may be set")
    tables["environment"] = rest
    return to_toml(tables), family


def run(config: ConfigLike, *, seed: Optional[int] = None, threads: Optional[int] = None,
        timings: bool = False, out: Optional[Union[str, "os.PathLike[str]"]] = None,
        trajectories: str = "once", max_memory: Optional[float] = None, max_work: Optional[float] = None) -> Any:
    """Runs one experiment cell and returns its result dict (the JSON file `hscot run` writes).

    ``config`` is a dict of a config's tables (``{"environment": {"family": "gridworld"}, "feedback": {...}}``,
    keys as in docs/configs.md; missing keys take the paper's values), or the path of a TOML config file.
    The environment may be a family object (``{"environment": family}`` or ``{"environment": {"family": family,
    "seed": 3}}``, from ``EnvironmentFamily.from_mdps``, ``from_files``, ``make_family``...): it is used as it is,
    and beside it only ``seed``, ``count`` and ``heldout_fraction`` may be set. Relative ``environment.paths`` are
    resolved against the working directory. ``seed`` and ``threads`` override the config's; the result does not
    depend on ``threads``. With ``timings=True`` it returns ``(result, timings)``. With ``out`` it also writes
    the result file as ``hscot run --out OUT`` does (``OUT/<cell>/seed_<S>.json``, the same bytes).
    ``trajectories`` is ``"once"`` (each trajectory an atom uses, with its states and actions) or ``"seeds"``
    (rollout seeds only), as ``hscot run --trajectories`` (docs/run.md "Trajectories"). Before anything is
    allocated the cell's memory and work are estimated from the config; beyond 2 GiB or 10^11 steps it is refused
    (``HscotError``) unless ``max_memory`` (GiB) or ``max_work`` (steps) raise the limit, as ``hscot run
    --max-memory --max-work`` (docs/configs.md "Cost limits").
    """
    out_path = None if out is None else os.fspath(out)
    if isinstance(config, Mapping):
        text, family = _cell_toml(config)
        if family is not None:
            return run_toml_family(text, "<dict>", family, seed, threads, timings, out_path, trajectories,
                                   max_memory, max_work)
        return run_toml(text, "<dict>", seed, threads, timings, out_path, trajectories, max_memory, max_work)
    if isinstance(config, (str, os.PathLike)):
        return run_file(os.fspath(config), seed, threads, timings, out_path, trajectories, max_memory, max_work)
    raise TypeError(f"run: config must be a dict or a path, got {type(config).__name__}")


def feedback_settings(feedback: Optional[Mapping[str, Any]] = None) -> "FeedbackSettings":
    """FeedbackSettings from the keys of a config's [feedback] table (docs/configs.md); {} gives the paper's."""
    return feedback_settings_from_toml(to_toml({"feedback": dict(feedback or {})}), "<dict>")


def export_queries(source: ConfigLike, out: Union[str, "os.PathLike[str]"], *, method: str = "hscot", run: int = 0,
                   cell: Optional[str] = None, seed: Optional[int] = None, threads: int = 0,
                   pictures: bool = True, max_memory: Optional[float] = None,
                   max_work: Optional[float] = None) -> List[str]:
    """Writes ``method``'s teaching set as questions for people into the folder ``out``, as ``hscot queries export``.

    ``source`` is a result file (``<cell>/seed_<S>.json``: its cell is run again and checked against the file), a
    config file (``.toml``; ``cell`` and ``seed`` choose among its cells) or a config dict as ``run`` takes (``seed``
    overrides its seed). The folder gets queries.json, design.json, index.html and, unless ``pictures=False``,
    pictures/ (docs/queries.md). ``method="candidates"`` exports every candidate instead: the question pool of
    ``next_queries``. ``run`` is the trial of a repeated teacher. ``max_memory`` and ``max_work`` raise the limits of
    the cell's run, as ``run``'s. Returns the lines the CLI prints.
    """
    if isinstance(source, Mapping):
        if cell is not None:
            raise HscotError("export_queries: cell chooses among the cells of a config file; a config dict is one cell")
        text, family = _cell_toml(source)
        return export_queries_toml(text, "<dict>", out, family=family, method=method, run=run, seed=seed,
                                   threads=threads, pictures=pictures, max_memory=max_memory, max_work=max_work)
    if isinstance(source, (str, os.PathLike)):
        return export_queries_file(source, out, method=method, run=run, cell=cell, seed=seed, threads=threads,
                                   pictures=pictures, max_memory=max_memory, max_work=max_work)
    raise HscotError(f"export_queries: source: expected a config dict or a path, got {type(source).__name__}")
