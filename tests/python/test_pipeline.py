"""The teaching pipeline step by step from Python: feedback, universe, teachers, learner, regret."""

from __future__ import annotations

import numpy as np
import pytest

import hscot


@pytest.fixture(scope="module")
def pipeline(gridworld, gridworld_solved):
    split = hscot.split_environments(len(gridworld), 0.25, 1337)
    settings = hscot.feedback_settings({"modalities": ["demonstration", "comparison"], "trajs_per_state": 8,
                                        "max_horizon": 40, "total_budget": 100})
    candidates = hscot.generate_candidates(gridworld, gridworld_solved, split.training, settings, 1337)
    universe = hscot.build_universe(candidates)
    return split, settings, candidates, universe


def test_settings_from_dict(pipeline):
    _, settings, _, _ = pipeline
    assert settings.modalities == ["demonstration", "comparison"]
    assert settings.to_dict()["total_budget"] == 100
    assert hscot.FeedbackSettings().to_dict()["trajs_per_state"] == 500  # the paper's default
    # to_dict() is the config's [feedback] table: it reads back to the same settings.
    tuned = hscot.feedback_settings({"modalities": ["estop"], "estop": {"halt": "truncate", "reference_beta": 3.0},
                                     "demonstration": {"candidates": "sampled-states", "count": 7},
                                     "beta": {"estop": 2.5}})
    assert tuned.to_dict()["estop"] == {"halt": "truncate", "rule": "best-halted-return", "reference_beta": 3.0}
    assert tuned.to_dict()["beta"]["demonstration"] is None  # the rational teacher
    assert hscot.feedback_settings(tuned.to_dict()).to_dict() == tuned.to_dict()


def test_candidates_and_universe_agree(pipeline, gridworld):
    split, _, candidates, universe = pipeline
    assert [e.family_index for e in candidates.environments] == split.training
    assert sum(len(e.atoms) for e in candidates.environments) == candidates.total_atoms()
    assert candidates.atom_counts["estop"] == 0
    d = gridworld[0].feature_dim
    for environment in candidates.environments:
        for atom in environment.atoms:
            assert atom.rows.shape[1] == d
            # the rational teacher's rows hold for w*
            assert (atom.rows @ gridworld.true_reward >= -1e-9 * np.linalg.norm(atom.rows, axis=1)).all()
    assert universe.element_rows.shape == (len(universe), d)
    assert set().union(*map(set, universe.environment_elements)) == set(range(len(universe)))
    assert universe.counts["total"]["universe_elements"] == len(universe)


def test_teachers_cover_and_learn(pipeline, gridworld, gridworld_solved):
    split, _, candidates, universe = pipeline
    for teaching in (hscot.teach_hscot(candidates, universe), hscot.teach_hscot_implication(candidates, universe)):
        assert teaching.complete
        coverage = hscot.measure_coverage(teaching, candidates, universe)
        assert coverage.exact_fraction == 1.0 and coverage.implied_fraction == 1.0
        rows = hscot.teaching_rows(teaching, candidates)
        learned = hscot.learn_reward(rows)
        assert learned.consistent, learned.status
        assert (rows @ learned.weights >= -1e-9).all()
        assert np.abs(learned.weights).sum() == pytest.approx(1.0)
        summary = hscot.evaluate_regrets(gridworld, gridworld_solved, split.training, learned.weights)
        assert all(r >= 0 for r in summary.regrets)
        assert summary.mean_regret == pytest.approx(np.mean(summary.regrets))


def test_baselines(pipeline):
    _, _, candidates, universe = pipeline
    hscot_set = hscot.teach_hscot(candidates, universe)
    uniform = hscot.teach_uniform(candidates, len(hscot_set), seed=1337, trial=0)
    assert len(uniform) == len(hscot_set)
    assert uniform.atoms == hscot.teach_uniform(candidates, len(hscot_set), seed=1337, trial=0).atoms
    k = hscot.largest_universe_environment(universe)
    scot = hscot.teach_scot(candidates, k)
    assert scot.selected_environments == [k]
    assert {e for e, _ in scot.atoms} == {k}


def test_registries(pipeline):
    _, _, candidates, universe = pipeline
    names = [t["name"] for t in hscot.teachers()]
    assert names[:7] == ["hscot", "hscot-implication", "uniform", "hscot-kfold", "uniform-kfold", "scot-largest",
                         "scot-random"]
    assert "largest-first" in names
    assert {t["name"]: t["sized_by"] for t in hscot.teachers()}["uniform"] == "hscot"
    assert [l["name"] for l in hscot.learners()][0] == "max-margin"
    # The registry's teachers are the functions' teachers.
    hscot_set, facts = hscot.teach("hscot", candidates, universe)
    assert hscot_set.atoms == hscot.teach_hscot(candidates, universe).atoms and facts == {}
    uniform, _ = hscot.teach("uniform", candidates, universe, seed=1337, trial=0, atom_count=len(hscot_set))
    assert uniform.atoms == hscot.teach_uniform(candidates, len(hscot_set), seed=1337, trial=0).atoms
    scot, facts = hscot.teach("scot-largest", candidates, universe)
    assert set(facts) == {"scot_environment", "scot_universe_size"}
    kfold, facts = hscot.teach("hscot-kfold", candidates, universe, cover_multiplicity=2)
    assert facts["cover_multiplicity"] == 2 and len(kfold) >= len(hscot_set)
    assert hscot.teach("hscot-kfold", candidates, universe, cover_multiplicity=1)[0].atoms == hscot_set.atoms
    with pytest.raises(hscot.HscotError, match=r"teach: cover_multiplicity: 0 is out of range \[1, 99\]"):
        hscot.teach("hscot-kfold", candidates, universe, cover_multiplicity=0)
    largest_first, facts = hscot.teach("largest-first", candidates, universe)
    assert largest_first.complete and facts["largest_first_environments"] >= 1
    with pytest.raises(hscot.HscotError, match="pass atom_count"):
        hscot.teach("uniform", candidates, universe)
    with pytest.raises(hscot.HscotError, match="unknown teacher \"hscott\""):
        hscot.teach("hscott", candidates, universe)


def test_true_reward_regret_is_zero(gridworld, gridworld_solved):
    for k in range(3):
        result = hscot.evaluate_regret(gridworld[k], gridworld_solved[k], gridworld.true_reward,
                                       gridworld.true_reward)
        assert result.regret == pytest.approx(0.0, abs=1e-6)
        assert result.worst_tie_regret >= result.regret


def test_learner_statuses():
    assert hscot.learn_reward(np.zeros((0, 3))).status == "empty-input"
    # ±e1 alone: the cone is the line w1 = 0, which no row sees: not identified, never a consistent fit.
    line = hscot.learn_reward(np.array([[1.0, 0.0], [-1.0, 0.0]]))
    assert line.status == "not-identified" and line.degenerate and not line.consistent
    pinned = hscot.learn_reward(np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0]]))
    assert pinned.status == "zero-margin-only" and not pinned.degenerate and pinned.consistent
    separated = hscot.learn_reward(np.array([[1.0, 0.2], [0.3, 1.0]]))
    assert separated.status == "separated" and separated.margin > 0


def test_boltzmann_teacher(gridworld, gridworld_solved):
    """A finite beta is a noisy teacher: every atom records it, and some contradict w*."""
    settings = hscot.feedback_settings({"modalities": ["comparison"], "beta": {"comparison": 2.0},
                                        "trajs_per_state": 8, "max_horizon": 40, "total_budget": 300})
    assert settings.to_dict()["beta"] == {"demonstration": None, "comparison": 2.0, "estop": None,
                                          "correction": None}
    candidates = hscot.generate_candidates(gridworld, gridworld_solved, [0, 1, 2, 3], settings, 1337)
    atoms = [a for e in candidates.environments for a in e.atoms]
    assert atoms and all(a.beta == 2.0 and a.modality == "comparison" for a in atoms)
    wrong = [a for a in atoms if not a.consistent_with_truth]
    assert len(wrong) == candidates.inconsistent_atoms["comparison"] > 0
    for atom in wrong:
        assert (atom.rows @ gridworld.true_reward < 0).any()
        assert atom.teacher == "boltzmann:2" and atom.answer == "changed"


def test_teacher_models(gridworld, gridworld_solved):
    """Any teacher model by name, per modality; every atom says who answered and how."""
    settings = hscot.feedback_settings({"modalities": ["comparison"], "teacher": {"comparison": "equal:0.5"},
                                        "equal_answers": "pair", "trajs_per_state": 8, "max_horizon": 40,
                                        "total_budget": 300})
    assert settings.to_dict()["teacher"]["comparison"] == "equal:0.5"
    candidates = hscot.generate_candidates(gridworld, gridworld_solved, [0, 1], settings, 1337)
    atoms = [a for e in candidates.environments for a in e.atoms]
    equal = [a for a in atoms if a.answer == "equal"]
    assert equal and all(a.teacher == "equal:0.5" and len(a.rows) == 2 for a in equal)
    assert all(np.allclose(a.rows[0], -a.rows[1]) for a in equal)
    with pytest.raises(hscot.HscotError, match="feedback.teacher.comparison: mistake: p must be in"):
        hscot.feedback_settings({"teacher": {"comparison": "mistake:3"}})


def test_reward_distances():
    family = hscot.make_family("gridworld", seed=1339)
    w = np.array(family.true_reward)
    mdp = family.mdps[0]
    assert hscot.epic_distance(mdp, w, 2.0 * w) < 1e-7
    assert abs(hscot.epic_distance(mdp, w, -w) - 1.0) < 1e-12
    assert hscot.epic_distance(mdp, w, w + 0.5) < 1e-7  # a constant shift is potential shaping
    assert np.isnan(hscot.epic_distance(mdp, np.zeros(4), w))
    assert abs(hscot.cosine_similarity(w, 3.0 * w) - 1.0) < 1e-12
    with pytest.raises(hscot.HscotError):
        hscot.epic_distance(mdp, np.ones(3), w)
