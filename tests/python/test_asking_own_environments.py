"""Environments built in Python can be asked: labels and cell kinds on Mdp and P-dict models, a family of them run,
its result exported from the result file (Python and CLI alike), and bad labels or kinds named in the error."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import hscot

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "queries"))
import make_lake  # noqa: E402  (tests/queries/make_lake.py: FrozenLake-style lakes from P dicts)


def test_lake_states_carry_labels_and_kinds():
    mdp = make_lake.lake_mdp(make_lake.LAKES[0], "lake")
    assert mdp.labels[5] == (1, 1, -1) and mdp.kinds[5] == "failure" and mdp.kinds[15] == "goal"
    assert hscot.Mdp.from_json(mdp.to_json()) == mdp  # kinds travel in MDP JSON ("state_kinds")
    assert json.loads(mdp.to_json())["state_kinds"][5] == "failure"


def test_bad_labels_and_kinds_name_the_entry():
    P = {0: {0: [(1.0, 1, 0.0, True)]}, 1: {0: [(1.0, 1, 0.0, True)]}}
    features = np.eye(2)
    with pytest.raises(hscot.HscotError, match=r"kinds\[0\] is 'lava'"):
        hscot.mdp_from_transition_dict(P, features, kinds=["lava", "goal"])
    with pytest.raises(hscot.HscotError, match=r"labels\[1\] has 1 entries"):
        hscot.mdp_from_transition_dict(P, features, labels=[(0, 0), (1,)])
    with pytest.raises(hscot.HscotError, match="state 0 is a goal but not terminal"):
        hscot.mdp_from_transition_dict(P, features, kinds=["goal", "goal"])
    T = np.zeros((2, 1, 2))
    T[:, 0, 1] = 1.0
    with pytest.raises(hscot.HscotError, match=r"labels\[0\]\[0\] is -1"):
        hscot.Mdp(T, features, terminals=[1], labels=[(-1, 0), (1, 0)])


def test_a_result_of_an_in_memory_family_exports_from_python_and_the_cli(tmp_path):
    subprocess.run([sys.executable, make_lake.__file__, str(tmp_path / "results")], check=True)
    result = tmp_path / "results" / "lake-people" / "seed_1.json"
    lines = hscot.export_queries(result, tmp_path / "py")
    assert any("queries.json" in line for line in lines)
    assert any(line.startswith("drew") for line in lines), lines  # matplotlib is a dependency: pictures are drawn
    svg = (tmp_path / "py" / "pictures" / "q1.svg").read_text()  # with the holes as failures
    assert "failure: ends badly (lava, a hole)" in svg and ">X<" in svg.replace(" ", "")
    queries = json.loads((tmp_path / "py" / "queries.json").read_text())
    kinds = {state[5] for env in queries["environments"] for state in env["states"]}
    assert {"failure", "goal", "floor"} <= kinds
    assert all(len(t["actions"]) <= 15 for q in queries["queries"] for t in q["trajectories"])
    subprocess.run([os.environ["HSCOT_CLI"], "queries", "export", str(result), "--out", str(tmp_path / "cli"),
                    "--no-pictures"], check=True, stdout=subprocess.DEVNULL)
    assert (tmp_path / "cli" / "queries.json").read_text() == (tmp_path / "py" / "queries.json").read_text()


def test_layout_texts_name_their_features_and_kinds():
    grid = hscot.parse_layout("0011\n01A1\n", colors=2, feature_names=["grass", "mud"])
    assert grid.feature_names == ["grass", "mud"] and grid.kinds.count("goal") == 1
    room = hscot.parse_layout("#####\n#>LG#\n#####\n", rules="minigrid-lava")
    assert set(room.kinds) == {"floor", "failure", "goal"}
    with pytest.raises(hscot.HscotError, match="feature_names: 1 names, expected d = 2"):
        hscot.parse_layout("0011\n01A1\n", colors=2, feature_names=["grass"])
