"""Tabular features from Python (features="state", as a config's environment.features): one indicator per state
in every family builder, w* in the family's own reward order, a cell that gives the CLI's result file byte for byte,
and HscotError for a feature kind that does not exist or members that share no states."""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pytest

import hscot

TINY = {"modalities": ["comparison"], "trajs_per_state": 4, "max_horizon": 20, "total_budget": 80}


def one_hot_positions(family):
    for mdp in family.mdps:
        phi = mdp.features
        assert phi.shape[1] == len(family.true_reward)
        assert np.all(phi.sum(axis=1) == 1.0) and np.all((phi == 0.0) | (phi == 1.0))
        assert len(set(np.argmax(phi, axis=1))) == mdp.num_states


def test_every_builder_takes_features():
    own = hscot.make_family("gridworld", size=5, layouts=4)
    grid = hscot.make_family("gridworld", size=5, layouts=4, features="state")
    assert grid.features == "state" and own.features == "family"
    assert len(grid.true_reward) == 25
    one_hot_positions(grid)
    # w* orders the first layout's cells as its colour reward does, with the same length.
    r = own[0].state_rewards(own.true_reward)
    t = grid[0].state_rewards(grid.true_reward)
    assert np.array_equal(np.argsort(r, kind="stable"), np.argsort(t, kind="stable"))
    assert np.isclose(np.linalg.norm(grid.true_reward), 1.0)
    assert grid.record()["features"] == "state" and "features" not in own.record()
    assert len(hscot.gridworld_family(size=4, num_layouts=3, features="state").true_reward) == 16
    assert len(hscot.lavaworld_family(num_layouts=3, features="state").true_reward) == 36
    mine = hscot.EnvironmentFamily.from_mdps(list(own.mdps), own.true_reward, name="mine", features="state")
    assert mine.features == "state" and np.allclose(mine.true_reward, grid.true_reward)


def test_files_family_and_cli_agree(cli, tmp_path, monkeypatch):
    subprocess.run([str(cli), "env", "export", "gridworld", "--set", "size=4", "--set", "layouts=6", "--all",
                    "--out", str(tmp_path / "envs")], check=True, stdout=subprocess.DEVNULL)
    monkeypatch.chdir(tmp_path)
    family = hscot.EnvironmentFamily.from_files(["envs"], name="mine", features="state")
    one_hot_positions(family)
    assert len(family.true_reward) == 16
    cell = {"environment": {"family": "gridworld", "size": 4, "count": 6, "features": "state"}, "feedback": TINY,
            "teaching": {"methods": ["hscot", "uniform"], "uniform_trials": 2}}
    (tmp_path / "cell.toml").write_text(hscot.to_toml(cell))
    subprocess.run([str(cli), "run", str(tmp_path / "cell.toml"), "--out", str(tmp_path / "cli"), "--quiet"],
                   check=True, stdout=subprocess.DEVNULL)
    hscot.run(cell, out=tmp_path / "py", threads=2)
    name = "gridworld-comparison/seed_1337.json"
    assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    result = json.loads((tmp_path / "cli" / name).read_text())
    assert result["config"]["environment"]["features"] == "state" and len(result["true_reward"]) == 16


def test_bad_features_are_errors():
    with pytest.raises(hscot.HscotError, match=r"features: unknown feature kind 'cells' \(known: family, state\)"):
        hscot.make_family("gridworld", features="cells")
    with pytest.raises(hscot.HscotError, match="features: expected a string"):
        hscot.gridworld_family(features=1)
    with pytest.raises(hscot.HscotError, match="environment.features: unknown feature kind"):
        hscot.run({"environment": {"family": "gridworld", "features": "tabular"}})
    small = hscot.Mdp(np.ones((2, 1, 2)) / 2, np.eye(2))
    large = hscot.Mdp(np.ones((3, 1, 3)) / 3, np.eye(3)[:, :2])
    with pytest.raises(hscot.HscotError, match="member 1 has 3 states and member 0 has 2"):
        hscot.EnvironmentFamily.from_mdps([small, large], np.ones(2), features="state")
