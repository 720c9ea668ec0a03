"""Constraint sets, redundancy removal and G(D) from Python, checked against geometry done in numpy."""

from __future__ import annotations

import math

import numpy as np
import pytest

import hscot


def test_constraint_set_stores_unit_rows_with_provenance():
    rows = np.array([[3.0, 4.0], [0.0, 0.0], [-1.0, 1.0]])
    cset = hscot.ConstraintSet(2)
    for i, row in enumerate(rows):
        cset.add(row, hscot.RowProvenance(environment=i, modality="comparison", atom=10 + i, atom_row=0))
    assert len(cset) == 2 and cset.dropped_zero_rows == 1
    np.testing.assert_allclose(cset.rows, [[0.6, 0.8], [-1 / math.sqrt(2), 1 / math.sqrt(2)]])
    assert [p.environment for p in cset.provenance] == [0, 2]
    assert cset.provenance[1] == hscot.RowProvenance(2, "comparison", 12, 0)
    assert len(cset.subset([1])) == 1
    np.testing.assert_allclose(hscot.ConstraintSet.from_rows(rows).rows, cset.rows)


def random_rows(seed: int, n: int, d: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    # rows around a common direction, so that the cone has an interior and many rows are redundant
    center = rng.normal(size=d)
    return center + 0.3 * np.linalg.norm(center) * rng.normal(size=(n, d))


@pytest.mark.parametrize("seed", range(5))
def test_redundancy_removal_keeps_the_cone(seed):
    """The kept rows describe the same cone: every removed row holds at random points of the kept cone."""
    rows = random_rows(seed, 60, 3)
    result = hscot.remove_redundant_rows(rows)
    assert result.complete, f"seed {seed}: an LP failed"
    kept = rows[result.kept]
    assert 0 < len(kept) < len(rows), f"seed {seed}"
    rng = np.random.default_rng(100 + seed)
    points = rng.normal(size=(20000, 3))
    inside = points[(points @ kept.T >= 0).all(axis=1)]
    assert len(inside) > 0, f"seed {seed}: the kept cone is empty"
    unit = rows / np.linalg.norm(rows, axis=1, keepdims=True)
    assert (inside @ unit.T >= -1e-9 * np.linalg.norm(inside, axis=1, keepdims=True)).all(), f"seed {seed}"
    # and the volumes agree exactly (d = 3: Girard's theorem)
    assert hscot.cone_volume(kept, method="exact").value == pytest.approx(
        hscot.cone_volume(rows, method="exact").value, abs=1e-12)


def test_cone_volume_known_values():
    assert hscot.cone_volume(np.zeros((0, 2))).value == 1.0
    assert hscot.cone_volume(np.array([[1.0, 0.0]])).value == pytest.approx(0.5)
    assert hscot.cone_volume(np.eye(2)).value == pytest.approx(0.25)
    assert hscot.cone_volume(np.eye(3)).value == pytest.approx(0.125)
    empty = hscot.cone_volume(np.array([[1.0, 0.0], [-1.0, 0.0]]))
    assert empty.value == 0.0 and empty.status == "empty"
    arcs = hscot.feasible_arcs_2d(np.eye(2))
    assert len(arcs) == 1 and arcs[0][1] - arcs[0][0] == pytest.approx(math.pi / 2)


def near(estimate, exact: float) -> bool:
    """Within three half-widths of the 95% interval (a 95% interval alone misses one case in twenty)."""
    return abs(estimate.value - exact) <= 3 * (estimate.upper - estimate.lower) / 2


def test_estimators_agree_with_the_exact_value():
    rows = random_rows(11, 8, 3)
    exact = hscot.cone_volume(rows, method="exact").value
    for method in ("sampling", "hit-and-run"):
        estimate = hscot.cone_volume(rows, method=method, seed=1337)
        assert estimate.status == "converged" and near(estimate, exact), f"{method}: {estimate} vs {exact} (seed 1337)"
        again = hscot.cone_volume(rows, method=method, seed=1337)
        assert again.value == estimate.value  # the seed alone decides


def test_orthant_in_four_dimensions():
    estimate = hscot.cone_volume(np.eye(4), seed=1337)
    assert near(estimate, 1 / 16), f"{estimate} (seed 1337)"


def test_gbec_contains_the_true_reward(gridworld, gridworld_solved):
    gbec = hscot.optimal_demonstration_gbec(gridworld[0], gridworld_solved[0], gridworld.true_reward)
    assert gbec.true_reward_feasible
    assert len(gbec.kept) == gbec.kept_rows.shape[0] > 0
    assert min(gbec.margins) >= -1e-9
    assert len(gbec.sources) == gbec.rows.shape[0]


def test_blind_spots_name_the_null_space_and_the_ambiguity():
    # Two rows in R^3 with 1 in their null space: the constant shift is invisible.
    rows = np.array([[1.0, -1.0, 0.0], [0.0, 1.0, -1.0]])
    truth = np.array([0.5, 0.3, 0.1])
    spots = hscot.blind_spots(rows, true_reward=truth)
    assert spots["blind_directions"] == 1 and spots["cone_dimension"] == 3
    assert spots["constant_shift_invisible"] and spots["true_reward_consistent"] and not spots["pinned"]
    basis = np.array(spots["lineality_basis"])
    np.testing.assert_allclose(np.abs(basis[0]), np.ones(3) / math.sqrt(3), atol=1e-12)
    unit = truth / np.linalg.norm(truth)
    for extreme in spots["extremes"]:
        w = np.array(extreme["weights"])
        assert np.all(rows @ w >= -1e-9)  # a consistent reward
        assert abs(unit @ w - 1.0) < 1e-9  # on the slice through w*
    # Equalities pin w*: +-e1, +-e2 and e3 >= 0 leave the ray of e3.
    pinned = hscot.blind_spots(np.array([[1.0, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1]]),
                               true_reward=np.array([0.0, 0.0, 2.0]))
    assert pinned["pinned"] and pinned["blind_directions"] == 0 and pinned["extremes"] == []
    # Without w*: no ambiguity, and consistency is unknown.
    assert hscot.blind_spots(rows)["true_reward_consistent"] is None
    with pytest.raises(hscot.HscotError, match="w\\* needs 3 finite entries"):
        hscot.blind_spots(rows, true_reward=np.array([1.0, 2.0]))
    with pytest.raises(hscot.HscotError, match="2-D"):
        hscot.blind_spots(np.array([1.0, 2.0]))


def test_blind_spot_analysis_of_a_config(tmp_path):
    config = tmp_path / "estop.toml"
    config.write_text(
        '[environment]\nfamily = "gridworld"\ncount = 6\nheldout_fraction = 0.34\nseed = 4\n'
        '[feedback]\nmodalities = ["estop"]\ntrajs_per_state = 5\nmax_horizon = 25\ntotal_budget = 40\n'
        '[teaching]\nmethods = ["hscot"]\n')
    analyses = hscot.blind_spot_analysis(str(config), threads=1)
    assert len(analyses) == 1 and analyses[0]["cell"] == "gridworld-estop"
    sets = analyses[0]["sets"]
    taught = [s for s in sets if s["set"] == "teaching"]
    assert [s["method"] for s in taught] == ["hscot"]
    assert all(s["constant_shift_invisible"] for s in sets if s["set"] == "candidates")
    assert analyses == hscot.blind_spot_analysis(str(config), threads=2)  # the thread count changes nothing
    with pytest.raises(hscot.HscotError, match="has no cell"):
        hscot.blind_spot_analysis(str(config), cell="nope")


def test_blind_spot_analysis_of_a_family_built_in_memory(tmp_path, monkeypatch, gridworld):
    # The result file holds the family's members, so the cell is made again wherever the analysis runs.
    family = hscot.EnvironmentFamily.from_mdps([gridworld[k] for k in range(6)], gridworld.true_reward, name="mine")
    hscot.run({"environment": {"family": family, "heldout_fraction": 0.34},
               "feedback": {"modalities": ["estop"], "trajs_per_state": 5, "max_horizon": 25, "total_budget": 40},
               "teaching": {"methods": ["hscot"]}}, out=tmp_path / "results")
    result = tmp_path / "results" / "mine-estop" / "seed_1337.json"
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    [analysis] = hscot.blind_spot_analysis(str(result), threads=1)
    assert analysis["cell"] == "mine-estop"
    assert [s["method"] for s in analysis["sets"] if s["set"] == "teaching"] == ["hscot"]
