"""MDPs and solvers from Python: numpy round trips and the Bellman equations checked with numpy itself."""

from __future__ import annotations

import numpy as np
import pytest

import hscot


def chain_mdp(gamma: float = 0.9) -> hscot.Mdp:
    """Three states in a row, actions left/right, state 2 terminal; features one-hot."""
    T = np.zeros((3, 2, 3))
    T[0, 0, 0] = T[0, 1, 1] = 1.0
    T[1, 0, 0] = T[1, 1, 2] = 1.0
    T[2, :, 2] = 1.0
    return hscot.Mdp(T, np.eye(3), gamma=gamma, terminals=[2], name="chain", action_names=["left", "right"])


def test_arrays_round_trip_exactly():
    rng = np.random.default_rng(7)
    S, A, d = 6, 3, 4
    T = rng.random((S, A, S)) * (rng.random((S, A, S)) < 0.5)
    T[:, :, 0] += 1e-3  # every (s, a) has a successor
    T /= T.sum(axis=2, keepdims=True)
    T[5] = 0.0
    T[5, :, 5] = 1.0  # absorbing terminal
    phi = rng.normal(size=(S, d))
    mdp = hscot.Mdp(T, phi, gamma=0.95, terminals=[5])
    assert mdp.num_states == S and mdp.num_actions == A and mdp.feature_dim == d
    np.testing.assert_array_equal(mdp.transition_matrix(), T)
    np.testing.assert_array_equal(mdp.features, phi)
    assert mdp.terminals == [5]
    np.testing.assert_allclose(mdp.start_distribution, [0.2] * 5 + [0.0])
    again = hscot.Mdp(mdp.transition_matrix(), mdp.features, gamma=mdp.gamma, terminals=mdp.terminals)
    assert again == mdp


def test_json_round_trip(tmp_path):
    mdp = chain_mdp()
    assert hscot.Mdp.from_json(mdp.to_json()) == mdp
    path = tmp_path / "chain.json"
    hscot.write_mdp(path, mdp, true_reward=np.array([0.0, -1.0, 1.0]))
    document = hscot.read_mdp(path)
    assert document.mdp == mdp
    np.testing.assert_array_equal(document.true_reward, [0.0, -1.0, 1.0])


def test_family_members_round_trip(gridworld):
    for mdp in gridworld.mdps[:3]:
        rebuilt = hscot.Mdp(mdp.transition_matrix(), mdp.features, gamma=mdp.gamma, terminals=mdp.terminals,
                            start_distribution=mdp.start_distribution, name=mdp.name,
                            action_names=mdp.action_names, feature_names=mdp.feature_names)
        np.testing.assert_array_equal(rebuilt.transition_matrix(), mdp.transition_matrix())
        np.testing.assert_array_equal(rebuilt.features, mdp.features)
    assert len(gridworld.layouts) == len(gridworld) == 8
    assert gridworld[-1].name == gridworld.mdps[7].name


def bellman_q(mdp: hscot.Mdp, w: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Q(s,a) = sum_s' T(s'|s,a) (w . phi(s') + gamma V(s')), 0 at terminals."""
    T = mdp.transition_matrix()
    q = T @ (mdp.features @ w + mdp.gamma * values)
    q[mdp.terminals] = 0.0
    return q


def test_json_keeps_what_the_family_knows_of_a_member(gridworld):
    import json
    doc = json.loads(gridworld.member_json(3))
    np.testing.assert_array_equal(doc["true_reward"], gridworld.true_reward)
    assert doc["index"] == 3 and doc["seed"] == gridworld.seed and "layout" in doc
    mdp = gridworld[3]
    assert "true_reward" not in json.loads(mdp.to_json())
    np.testing.assert_array_equal(json.loads(mdp.to_json(gridworld.true_reward))["true_reward"], gridworld.true_reward)
    with pytest.raises(hscot.HscotError):
        mdp.to_json(np.ones(len(gridworld.true_reward) + 1))
    with pytest.raises(IndexError):
        gridworld.member_json(len(gridworld))


def test_value_iteration_satisfies_bellman_optimality(gridworld):
    w = gridworld.true_reward
    for mdp in gridworld.mdps[:3]:
        solution = hscot.value_iteration(mdp, w)
        assert solution.converged
        np.testing.assert_allclose(solution.q, bellman_q(mdp, w, solution.values), atol=1e-8)
        np.testing.assert_allclose(solution.values, solution.q.max(axis=1), atol=1e-8)


def test_policy_evaluation_matches_a_numpy_linear_solve():
    mdp = chain_mdp()
    w = np.array([-0.1, -0.2, 1.0])
    policy = hscot.uniform_policy(mdp)
    result = hscot.evaluate_policy(mdp, policy, w)
    T = mdp.transition_matrix()
    P = np.einsum("sa,sat->st", policy, T)
    r = np.einsum("sa,sat,t->s", policy, T, mdp.features @ w)
    P[2] = 0.0
    r[2] = 0.0
    expected = np.linalg.solve(np.eye(3) - mdp.gamma * P, r)
    np.testing.assert_allclose(result.values, expected, atol=1e-12)


def test_successor_features_give_values_for_every_reward(gridworld, gridworld_solved):
    mdp = gridworld[0]
    solved = gridworld_solved[0]
    psi = solved.successor_features
    assert psi.state.shape == (mdp.num_states, mdp.feature_dim)
    assert psi.action.shape == (mdp.num_states, mdp.num_actions, mdp.feature_dim)
    np.testing.assert_allclose(psi.action @ gridworld.true_reward, solved.optimal.q, atol=1e-7)
    policy = hscot.tie_averaged_policy(mdp, solved.optimal)
    rng = np.random.default_rng(3)
    for _ in range(3):
        w = rng.normal(size=mdp.feature_dim)
        np.testing.assert_allclose(hscot.evaluate_policy(mdp, policy, w).values, psi.state @ w, atol=1e-8)


def test_policies_are_row_stochastic(gridworld, gridworld_solved):
    mdp = gridworld[1]
    solution = gridworld_solved[1].optimal
    for policy in (hscot.greedy_policy(mdp, solution), hscot.tie_averaged_policy(mdp, solution),
                   hscot.uniform_policy(mdp), hscot.deterministic_policy(mdp, [0] * mdp.num_states)):
        assert policy.shape == (mdp.num_states, mdp.num_actions)
        live = [s for s in range(mdp.num_states) if not mdp.is_terminal(s)]
        np.testing.assert_allclose(policy[live].sum(axis=1), 1.0)


def test_arrays_are_copies():
    mdp = chain_mdp()
    phi = mdp.features
    phi[0, 0] = 42.0
    assert mdp.features[0, 0] == 1.0


def test_gil_is_released_in_long_calls():
    """While one thread solves a family in C++, another thread keeps running Python code."""
    import threading
    import time

    # A call as long as the test needs, whatever the build type: grow the family until one solve takes 50 ms.
    layouts = 50
    while True:
        family = hscot.lavaworld_family(seed=5, num_layouts=layouts)
        start = time.perf_counter()
        hscot.solve_family(family, threads=1)
        if time.perf_counter() - start >= 0.05 or layouts >= 50 * 2**10:
            break
        layouts *= 2
    window = {}

    def solve():
        window["start"] = time.perf_counter()
        hscot.solve_family(family, threads=1)
        window["end"] = time.perf_counter()

    worker = threading.Thread(target=solve)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    worker.join()
    duration = window["end"] - window["start"]
    inside = [t for t in ticks if window["start"] + 0.25 * duration < t < window["end"] - 0.25 * duration]
    assert duration > 0.02, f"the solve of {layouts} layouts is too short to tell"
    assert len(inside) >= 3, f"no Python ran during a {duration:.3f} s solve: the GIL was held"


@pytest.mark.parametrize("name", [name for name, _ in hscot.environment_names()])
def test_every_registry_family_builds(name):
    family = hscot.make_family(name, seed=1337)
    assert len(family) >= 1
    assert family.true_reward.shape == (family[0].feature_dim,)
