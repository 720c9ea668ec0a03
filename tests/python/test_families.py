"""Your own environments from Python: parameterised families, families from files and from MDPs, layout texts,
Gymnasium-style tabular models (written out by hand, no Gymnasium needed), and cells on family objects that give the
CLI's result file byte for byte."""

from __future__ import annotations

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import hscot

TINY_FEEDBACK = {"modalities": ["demonstration", "comparison"], "trajs_per_state": 2, "max_horizon": 20,
                 "total_budget": 60}


def frozen_lake_4x4(slippery: bool = True) -> dict:
    """Gymnasium's FrozenLake-v1 "4x4" map as its P dict: P[s][a] = [(p, s', r, terminated), ...], actions
    0 left, 1 down, 2 right, 3 up; holes and the goal end the episode; reward 1 on entering the goal."""
    desc = ["SFFF", "FHFH", "FFFH", "HFFG"]
    moves = {0: (0, -1), 1: (1, 0), 2: (0, 1), 3: (-1, 0)}
    P = {}
    for s in range(16):
        row, col = divmod(s, 4)
        P[s] = {}
        for a in range(4):
            outcomes = []
            if desc[row][col] in "GH":
                outcomes.append((1.0, s, 0.0, True))
            else:
                for b in ([(a - 1) % 4, a, (a + 1) % 4] if slippery else [a]):
                    r2 = min(max(row + moves[b][0], 0), 3)
                    c2 = min(max(col + moves[b][1], 0), 3)
                    nxt = 4 * r2 + c2
                    letter = desc[r2][c2]
                    outcomes.append((1.0 / 3.0 if slippery else 1.0, nxt, float(letter == "G"), letter in "GH"))
            P[s][a] = outcomes
    return P


def frozen_lake_features() -> np.ndarray:
    """φ(s) = [is goal, is hole, 1]."""
    desc = "SFFFFHFHFFFHHFFG"
    return np.array([[c == "G", c == "H", 1.0] for c in desc], dtype=float)


def test_make_family_takes_the_kinds_parameters():
    family = hscot.make_family("gridworld", seed=3, size=10, colors=8, layouts=12)
    assert len(family) == 12 and family[0].num_states == 100 and family.true_reward.shape == (8,)
    assert family.kind == "gridworld" and family.parameters["colors"] == 8
    assert family.record()["parameters"]["size"] == 10
    assert {k["name"] for k in hscot.family_kinds()} >= {"gridworld", "lavaworld", "minigrid-lava", "files"}
    with pytest.raises(hscot.HscotError, match="sizes: unknown parameter"):
        hscot.make_family("gridworld", sizes=3)
    with pytest.raises(hscot.HscotError, match="size: 0 is out of range"):
        hscot.make_family("gridworld", size=0)
    with pytest.raises(hscot.HscotError, match="expected an integer, got a string"):
        hscot.make_family("gridworld", size="ten")


def test_from_mdps_and_its_errors():
    grid = hscot.make_family("gridworld", seed=2, layouts=4)
    family = hscot.EnvironmentFamily.from_mdps(list(grid.mdps), grid.true_reward, name="mine")
    assert family.kind == "mdps" and len(family) == 4 and family.name == "mine"
    lava = hscot.make_family("lavaworld", seed=1, layouts=1)
    three = hscot.make_family("gridworld", seed=2, layouts=1, colors=3)
    with pytest.raises(hscot.HscotError, match=r"mdps\[1\] has d = 3 features, expected 4"):
        hscot.EnvironmentFamily.from_mdps([grid[0], three[0]], grid.true_reward)
    with pytest.raises(hscot.HscotError, match="true_reward has 3 entries, expected d = 4"):
        hscot.EnvironmentFamily.from_mdps([grid[0], lava[0]], np.ones(3))
    with pytest.raises(hscot.HscotError, match="no MDPs"):
        hscot.EnvironmentFamily.from_mdps([], grid.true_reward)


def test_a_cell_on_in_memory_mdps_records_them():
    grid = hscot.make_family("gridworld", seed=2, layouts=8)
    family = hscot.EnvironmentFamily.from_mdps(list(grid.mdps), grid.true_reward, name="mine")
    result = hscot.run({"environment": family, "feedback": TINY_FEEDBACK, "teaching": {"uniform_trials": 2}})
    record = result["config"]["environment"]
    assert result["cell"] == "mine-demonstration+comparison" and record["kind"] == "mdps"
    members = [hscot.Mdp.from_json(json.dumps(m)) for m in record["members"]]
    assert members == list(grid.mdps)  # the result file alone holds the environments
    with pytest.raises(hscot.HscotError, match="only seed, count and heldout_fraction"):
        hscot.run({"environment": {"family": family, "size": 3}})


def test_parse_layout():
    mdp = hscot.parse_layout("WGWGWGWGWG\nWG>>VR  WG\nWG      WG\nWG  VRGGWG\nWGWGWGWGWG")
    assert mdp.num_states == 36 and mdp.num_actions == 3
    grid = hscot.parse_layout("0120\n01A1\n", colors=3)
    assert grid.feature_dim == 3 and grid.terminals == [6]
    with pytest.raises(hscot.HscotError, match="no goal cell"):
        hscot.parse_layout("#####\n#>..#\n#####\n")


def test_transition_dict_frozen_lake():
    P = frozen_lake_4x4()
    features = frozen_lake_features()
    w = np.array([1.0, 0.0, 0.0])  # FrozenLake's reward: 1 on entering the goal
    mdp = hscot.mdp_from_transition_dict(P, features, 0.95, true_reward=w, name="frozenlake")
    assert mdp.num_states == 16 and mdp.num_actions == 4
    assert mdp.terminals == [5, 7, 11, 12, 15]
    T = mdp.transition_matrix()
    assert np.allclose(T.sum(axis=2), 1.0)
    assert T[0, 0, 0] == pytest.approx(2.0 / 3.0)  # left and up both stay in the corner: merged
    solution = hscot.value_iteration(mdp, w)
    assert solution.values[14] > solution.values[0] > 0.0
    deterministic = hscot.mdp_from_transition_dict(frozen_lake_4x4(slippery=False), features, 0.95)
    assert deterministic.transition_matrix()[0, 2, 1] == 1.0
    # Lists instead of dicts are the same model.
    as_lists = [[P[s][a] for a in range(4)] for s in range(16)]
    assert hscot.mdp_from_transition_dict(as_lists, features, 0.95, name="frozenlake") == mdp


def test_transition_dict_errors_name_the_entry():
    features = frozen_lake_features()
    P = frozen_lake_4x4()
    P[6][2] = [(0.5, 7, 0.0, True), (0.3, 10, 0.0, False)]
    with pytest.raises(hscot.HscotError, match=r"P\[6\]\[2\]: probabilities sum to 0.8, expected 1"):
        hscot.mdp_from_transition_dict(P, features)
    P = frozen_lake_4x4()
    with pytest.raises(hscot.HscotError, match=r"differs from w·φ"):
        hscot.mdp_from_transition_dict(P, features, true_reward=np.array([0.0, 1.0, 0.0]))
    P = frozen_lake_4x4()
    del P[3]
    with pytest.raises(hscot.HscotError, match=r"P\[3\]: missing"):
        hscot.mdp_from_transition_dict(P, features[:15])
    P = frozen_lake_4x4()
    P[0][1] = [(1.0, 99, 0.0, False)]
    with pytest.raises(hscot.HscotError, match=r"P\[0\]\[1\]\[0\]: next state 99 is out of range"):
        hscot.mdp_from_transition_dict(P, features)
    with pytest.raises(hscot.HscotError, match="features: 3 rows, expected one per state"):
        hscot.mdp_from_transition_dict(frozen_lake_4x4(), features[:3])


def test_a_tabular_family_is_taught():
    features = frozen_lake_features()
    w = np.array([1.0, -1.0, -0.01])
    lakes = []
    for k in range(6):
        P = frozen_lake_4x4(slippery=k % 2 == 0)
        lakes.append(hscot.mdp_from_transition_dict(P, features, 0.95, name=f"lake{k}"))
    family = hscot.EnvironmentFamily.from_mdps(lakes, w, name="lakes")
    result = hscot.run({"environment": family, "feedback": TINY_FEEDBACK, "teaching": {"uniform_trials": 2}})
    assert result["methods"]["hscot"]["summary"]["mean_exact_coverage"] == 1.0


def test_a_cell_on_files_from_python_is_the_clis_file(cli, tmp_path, monkeypatch):
    subprocess.run([str(cli), "env", "export", "lavaworld", "--set", "layouts=10", "--all", "--out",
                    str(tmp_path / "envs")], check=True, stdout=subprocess.DEVNULL)
    cell = {"environment": {"family": "files", "name": "mine", "paths": ["envs"], "heldout_fraction": 0.3},
            "feedback": TINY_FEEDBACK, "teaching": {"uniform_trials": 2}}
    (tmp_path / "cell.toml").write_text(hscot.to_toml(cell))
    subprocess.run([str(cli), "run", str(tmp_path / "cell.toml"), "--out", str(tmp_path / "cli"), "--quiet"],
                   check=True, stdout=subprocess.DEVNULL)
    monkeypatch.chdir(tmp_path)
    family = hscot.EnvironmentFamily.from_files(["envs"], name="mine")
    hscot.run({"environment": {"family": family, "heldout_fraction": 0.3}, "feedback": TINY_FEEDBACK,
               "teaching": {"uniform_trials": 2}}, out=tmp_path / "py", threads=1)
    name = "mine-demonstration+comparison/seed_1337.json"
    assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    # The same from the config dict with paths (relative to the working directory).
    hscot.run(cell, out=tmp_path / "dict")
    assert (tmp_path / "dict" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    family.save(tmp_path / "mine.json")
    packed = hscot.EnvironmentFamily.from_files(pathlib.Path("mine.json"))
    assert list(packed.mdps) == list(family.mdps) and packed.layouts == family.layouts
    # The result holds its members: its questions are exported elsewhere, after its files moved, as in place.
    hscot.export_queries(tmp_path / "cli" / name, tmp_path / "q-here", pictures=False)
    (tmp_path / "envs").rename(tmp_path / "envs-moved")
    monkeypatch.chdir("/")
    hscot.export_queries(tmp_path / "cli" / name, tmp_path / "q-moved", pictures=False)
    assert (tmp_path / "q-moved" / "queries.json").read_bytes() == (tmp_path / "q-here" / "queries.json").read_bytes()


def test_from_files_errors(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "empty").mkdir()
    with pytest.raises(hscot.HscotError, match=r'paths\[0\] "empty": the folder holds no'):
        hscot.EnvironmentFamily.from_files(["empty"])
    with pytest.raises(hscot.HscotError, match="matches no file"):
        hscot.EnvironmentFamily.from_files(["nothing/*.json"])
    (tmp_path / "g").mkdir()
    (tmp_path / "g" / "a.txt").write_text("0120\n01A1\n")
    with pytest.raises(hscot.HscotError, match="g/a.txt: carries no true_reward"):
        hscot.EnvironmentFamily.from_files("g", colors=3)
    family = hscot.EnvironmentFamily.from_files("g", colors=3, true_reward=np.array([-1.0, 0.0, 1.0]))
    assert family.true_reward.tolist() == [-1.0, 0.0, 1.0]
