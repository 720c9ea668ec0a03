"""Shared fixtures of the Python tests: the module under test, the CLI binary, a small cell config.

Run by ctest (tests/python/CMakeLists.txt) with PYTHONPATH at the build tree's copy of the package and HSCOT_CLI
at the `hscot` binary of the same build.
"""

from __future__ import annotations

import os
import pathlib

import pytest

import hscot

# A cell small enough for a debug build: 10 GridWorld layouts, short rollouts, two modalities, three teachers.
SMALL_CELL = {
    "cell": {"name": "small"},
    "environment": {"family": "gridworld", "count": 10, "heldout_fraction": 0.3, "seed": 1340},
    "feedback": {
        "modalities": ["demonstration", "comparison"],
        "trajs_per_state": 8,
        "max_horizon": 40,
        "total_budget": 100,
    },
    "teaching": {"methods": ["hscot", "uniform", "scot-largest"], "uniform_trials": 3},
}


@pytest.fixture(scope="session")
def cli() -> pathlib.Path:
    path = os.environ.get("HSCOT_CLI")
    if not path:
        pytest.fail("HSCOT_CLI is not set: run these tests through ctest (it points HSCOT_CLI at the hscot binary)")
    return pathlib.Path(path)


@pytest.fixture(scope="session")
def small_cell() -> dict:
    return SMALL_CELL


@pytest.fixture(scope="session")
def gridworld() -> "hscot.EnvironmentFamily":
    return hscot.gridworld_family(seed=1337, num_layouts=8)


@pytest.fixture(scope="session")
def gridworld_solved(gridworld):
    return hscot.solve_family(gridworld)
