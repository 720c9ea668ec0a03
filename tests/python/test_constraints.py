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
