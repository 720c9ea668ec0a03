"""Bad input raises hscot.HscotError (a ValueError) carrying the library's message, naming the problem."""

from __future__ import annotations

import re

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


def test_one_dimensional_arrays_are_not_taken_as_d_equal_1():
    rows = np.array([1.0, -0.5, 0.25])
    with pytest.raises(hscot.HscotError, match=r"learn_reward: rows: expected a 2-D array, got 1 dimension \(shape \(3,\)\)"):
        hscot.learn_reward(rows)
    for call, name in ((hscot.remove_redundant_rows, "remove_redundant_rows"),
                       (hscot.ConstraintSet.from_rows, "ConstraintSet.from_rows"),
                       (hscot.cone_volume, "cone_volume")):
        with pytest.raises(hscot.HscotError, match=f"{name}: rows: expected a 2-D array"):
            call(rows)
    with pytest.raises(hscot.HscotError, match="expected a 2-D array, got 3 dimensions"):
        hscot.learn_reward(np.zeros((2, 2, 2)))
    T = np.zeros((2, 1, 2))
    T[:, 0, 1] = 1.0
    with pytest.raises(hscot.HscotError, match="Mdp: features: expected a 2-D array"):
        hscot.Mdp(T, np.array([0.0, 1.0]), terminals=[1])
    mdp = hscot.Mdp(T, np.eye(2), terminals=[1])
    with pytest.raises(hscot.HscotError, match="evaluate_policy: policy: expected a 2-D array"):
        hscot.evaluate_policy(mdp, np.array([1.0, 1.0]), np.ones(2))
    # The 2-D forms work.
    assert hscot.learn_reward(rows.reshape(1, 3)).consistent


def test_rows_beyond_the_square_root_of_the_largest_double():
    rows = np.array([[1.0, -0.5], [0.3, 1.0]]) * 1e154
    learned = hscot.learn_reward(rows)
    assert learned.status == "separated" and learned.violated_rows == 0
    assert np.all(rows @ learned.weights > 0)


def test_json_errors_are_hscot_errors_naming_the_place(tmp_path):
    two = hscot.make_family("two-mdp")[0]
    good = two.to_json()
    with pytest.raises(hscot.HscotError, match=r"Mdp.from_json: invalid JSON in gamma: .*1e999"):
        hscot.Mdp.from_json(good.replace('"gamma": 0.99', '"gamma": 1e999'))
    with pytest.raises(hscot.HscotError, match='Mdp.from_json: document: duplicate key "gamma"'):
        hscot.Mdp.from_json(good[:-1].rstrip() + ', "gamma": 0.5}')
    with pytest.raises(hscot.HscotError, match='unknown key "terminal"'):
        hscot.Mdp.from_json(good.replace('"terminals"', '"terminal"'))
    with pytest.raises(hscot.HscotError, match="invalid JSON at line 1"):
        hscot.Mdp.from_json("{")
    path = tmp_path / "nul.json"
    path.write_text(good[:-1].rstrip() + ', "a\\u0000b": 1}')
    with pytest.raises(hscot.HscotError, match=r'unknown key "a\\x00b"'):
        hscot.read_mdp(path)


def test_write_mdp_writes_only_what_read_mdp_reads(tmp_path):
    two = hscot.make_family("two-mdp")[0]
    path = tmp_path / "m.json"
    with pytest.raises(hscot.HscotError, match="would not read back: true_reward: 3 entries"):
        hscot.write_mdp(path, two, np.ones(3))
    assert not path.exists() and list(tmp_path.iterdir()) == []
    hscot.write_mdp(path, two, np.array([-1.0, 0.5]))
    document = hscot.read_mdp(path)
    assert document.mdp == two and list(document.true_reward) == [-1.0, 0.5]


def test_overflowing_rewards_are_errors():
    T = np.zeros((2, 1, 2))
    T[:, 0, 1] = 1.0
    mdp = hscot.Mdp(T, np.array([[1.5e308], [1.0]]), terminals=[1])
    with pytest.raises(hscot.HscotError, match="the reward .* of state 0 is inf"):
        hscot.value_iteration(mdp, np.array([10.0]))
    with pytest.raises(hscot.HscotError, match=r"β must be in \(0, 1e\+09\]"):
        hscot.feedback_settings({"modalities": ["comparison"], "beta": {"comparison": 1e308}})


def test_noise_learners_from_python():
    rows = np.array([[1.0, 0.3], [1.0, -0.3], [1.0, 0.1], [-0.2, 1.0]])
    hard = hscot.learn_reward(rows)
    assert hard.centred and hard.posterior is None
    soft = hscot.learn_reward(rows, objective="soft-margin", penalty=2.0)
    assert soft.status == "soft-margin"
    a = hscot.learn_reward(rows, objective="bayesian", samples=200, burn_in=100, seed=3, threads=1)
    b = hscot.learn_reward(rows, objective="bayesian", samples=200, burn_in=100, seed=3, threads=2)
    assert a.status == "posterior" and a.posterior["samples"] == 800
    assert list(a.weights) == list(b.weights) and a.posterior["seed"] == 3
    with pytest.raises(hscot.HscotError, match=r"learn_reward: penalty: 0.5 is not in \[1, 1e\+12\]"):
        hscot.learn_reward(rows, objective="soft-margin", penalty=0.5)
    with pytest.raises(hscot.HscotError, match=r"learn_reward: chains: 0 is out of range \[1, 64\]"):
        hscot.learn_reward(rows, objective="bayesian", chains=0)


@pytest.mark.parametrize("name", ["a\0b", "two\nlines", "..", ".", "x" * 201, "a/b", ""])
def test_family_names_from_python_follow_the_config_rule(gridworld, tmp_path, name):
    # The rule of environment.name in configs: one path component of at most 200 printable characters.
    with pytest.raises(hscot.HscotError, match="is not a valid family name"):
        hscot.EnvironmentFamily.from_mdps(list(gridworld)[:2], gridworld.true_reward, name=name)
    layout = tmp_path / "one.txt"
    layout.write_text("S.\n.G\n")
    with pytest.raises(hscot.HscotError, match="is not a valid family name"):
        hscot.EnvironmentFamily.from_files([str(layout)], name=name)


def test_a_non_finite_reward_is_not_written_as_null(gridworld, tmp_path):
    mdp = gridworld[0]
    bad = np.array(gridworld.true_reward, dtype=float)
    bad[1] = np.nan
    with pytest.raises(hscot.HscotError, match=r"true_reward: reward weight 1 is nan"):
        mdp.to_json(true_reward=bad)
    bad[1] = np.inf
    with pytest.raises(hscot.HscotError, match=r"true_reward\[1\] is inf, not a finite number"):
        hscot.write_mdp(tmp_path / "m.json", mdp, true_reward=bad)
    assert not (tmp_path / "m.json").exists()


@pytest.mark.parametrize("threads, problem", [(5000, "5000 is out of range [0, 4096]"),
                                              (-1, "-1 is out of range [0, 4096]"),
                                              ("2", "expected an integer, got str"),
                                              (True, "expected an integer, got bool")])
def test_threads_follow_the_clis_rule(gridworld, threads, problem):
    rows = np.array([[1.0, 0.0], [0.5, 0.5]])
    with pytest.raises(hscot.HscotError, match=re.escape(f"threads: {problem}")):
        hscot.learn_reward(rows, threads=threads)
    with pytest.raises(hscot.HscotError, match=re.escape(f"threads: {problem}")):
        hscot.solve_family(gridworld, threads=threads)
    with pytest.raises(hscot.HscotError, match=re.escape(f"threads: {problem}")):
        hscot.run({"environment": {"count": 4}}, threads=threads)


def test_values_follow_one_rule_however_they_arrive(tmp_path, monkeypatch):
    # γ and slip of layout texts: [0, 1) and [0, 0.5), in the words of a config's error.
    with pytest.raises(hscot.HscotError, match=re.escape("parse_layout: gamma: 1 is out of range [0, 1)")):
        hscot.parse_layout("0120\n01A1\n", gamma=1.0)
    with pytest.raises(hscot.HscotError, match=re.escape("parse_layout: slip: 0.5 is out of range [0, 0.5)")):
        hscot.parse_layout("0120\n01A1\n", slip=0.5)
    with pytest.raises(hscot.HscotError, match=re.escape("slip: 0.5 is out of range [0, 0.5)")):
        hscot.make_family("gridworld", slip=0.5)
    with pytest.raises(hscot.HscotError, match=re.escape("true_reward: is all zeros: no reward direction")):
        hscot.run({"environment": {"true_reward": [0.0, 0.0, 0.0, 0.0]}})
    # An error raised while the cell runs names the config and the cell.
    with pytest.raises(hscot.HscotError,
                       match=re.escape("<dict>: cell gridworld-demonstration seed 1337: environment.heldout_fraction")):
        hscot.run({"environment": {"count": 2, "heldout_fraction": 0.9}})
