"""Bad input raises hscot.HscotError (a ValueError) carrying the library's message, naming the problem."""

from __future__ import annotations

import numpy as np
import pytest

import hscot


def test_error_type():
    assert issubclass(hscot.HscotError, ValueError)


def test_unknown_family_lists_the_names():
    with pytest.raises(hscot.HscotError, match="unknown environment 'nope'.*gridworld"):
        hscot.make_family("nope")


def test_transitions_that_do_not_sum_to_one():
    T = np.zeros((2, 1, 2))
    T[0, 0, 1] = 0.5
    T[1, 0, 1] = 1.0
    with pytest.raises(hscot.HscotError, match="sum"):
        hscot.Mdp(T, np.eye(2), terminals=[1])


def test_wrong_shapes():
    with pytest.raises(hscot.HscotError, match="3-D"):
        hscot.Mdp(np.eye(2), np.eye(2))
    with pytest.raises(hscot.HscotError, match="features"):
        T = np.zeros((2, 1, 2))
        T[:, 0, 1] = 1.0
        hscot.Mdp(T, np.eye(3), terminals=[1])


def test_state_and_action_indices_are_checked():
    T = np.zeros((2, 1, 2))
    T[:, 0, 1] = 1.0
    mdp = hscot.Mdp(T, np.eye(2), terminals=[1])
    assert mdp.is_terminal(1) and not mdp.is_terminal(0)
    for state in (-1, 2, 10**9):  # an index equal to the state count is outside too
        with pytest.raises(hscot.HscotError, match=f"Mdp.is_terminal: state {state} is outside"):
            mdp.is_terminal(state)
    with pytest.raises(hscot.HscotError, match="outside"):
        mdp.successors(0, 1)


def test_nan_rows():
    with pytest.raises(hscot.HscotError):
        hscot.learn_reward(np.array([[1.0, np.nan]]))
    with pytest.raises(hscot.HscotError):
        hscot.remove_redundant_rows(np.array([[np.inf, 0.0]]))
    with pytest.raises(hscot.HscotError):
        hscot.ConstraintSet(2).add(np.array([np.nan, 1.0]))


def test_names_of_options():
    with pytest.raises(hscot.HscotError, match="unknown modality 'smell'"):
        hscot.RowProvenance(modality="smell")
    with pytest.raises(hscot.HscotError, match="objective"):
        hscot.learn_reward(np.eye(2), objective="min-margin")
    with pytest.raises(hscot.HscotError, match="method"):
        hscot.cone_volume(np.eye(2), method="guess")


def test_config_errors_name_the_key():
    with pytest.raises(hscot.HscotError, match="budget_total"):
        hscot.run({"feedback": {"budget_total": 5}})
    with pytest.raises(hscot.HscotError, match="modalities"):
        hscot.feedback_settings({"modalities": ["smell"]})
    with pytest.raises(TypeError, match="feedback.total_budget"):
        hscot.to_toml({"feedback": {"total_budget": object()}})
    with pytest.raises(TypeError):
        hscot.run(42)


def test_missing_files(tmp_path):
    with pytest.raises(hscot.HscotError, match="missing.toml"):
        hscot.run(tmp_path / "missing.toml")
    with pytest.raises(hscot.HscotError, match="missing.json"):
        hscot.read_mdp(tmp_path / "missing.json")
    with pytest.raises(hscot.HscotError):
        hscot.read_results(tmp_path)  # no result file


def test_index_errors(gridworld):
    with pytest.raises(IndexError):
        gridworld[100]
    with pytest.raises(hscot.HscotError):
        gridworld[0].successors(-1, 0)


def test_universe_of_no_atoms(gridworld, gridworld_solved):
    settings = hscot.feedback_settings({"modalities": ["comparison"], "total_budget": 0})
    candidates = hscot.generate_candidates(gridworld, gridworld_solved, [0, 1], settings, 1337)
    assert candidates.total_atoms() == 0
    with pytest.raises(hscot.HscotError, match="no atom"):
        hscot.build_universe(candidates)
