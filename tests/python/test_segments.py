"""Segments for people (docs/feedback.md "Segments"): Python passes feedback.segment_length under the same name and
the same rule as a config, and a segment's atoms are drawn from rollouts of at most L steps."""

from __future__ import annotations

import pytest

import hscot


def test_segment_length_is_a_feedback_setting():
    assert hscot.feedback_settings({"modalities": ["comparison"]}).segment_length == 0
    assert "segment_length" not in hscot.feedback_settings({"modalities": ["comparison"]}).to_dict()
    settings = hscot.feedback_settings({"modalities": ["comparison"], "segment_length": 15})
    assert settings.segment_length == 15
    assert settings.to_dict()["segment_length"] == 15


@pytest.mark.parametrize("value", [0, -3, 2.5, "15", 151, 99999999999])
def test_bad_segment_lengths_name_the_key(value):
    with pytest.raises(hscot.HscotError, match=r"<dict>: feedback\.segment_length: "):
        hscot.feedback_settings({"modalities": ["comparison"], "segment_length": value})


def test_segments_change_the_candidates_and_off_changes_nothing(gridworld, gridworld_solved):
    base = {"modalities": ["comparison", "estop", "correction"], "trajs_per_state": 6, "max_horizon": 40,
            "total_budget": 60}
    def rows(feedback):
        candidates = hscot.generate_candidates(gridworld, gridworld_solved, [0, 1, 2], hscot.feedback_settings(feedback),
                                               seed=7)
        return [a.rows.tolist() for e in candidates.environments for a in e.atoms]
    assert rows(base) == rows({**base, "segment_length": 40})
    assert rows(base) != rows({**base, "segment_length": 5})
