"""The modality table from Python and in the figures: hscot.modalities() lists every modality in the table's order,
the figures read the same listing from HSCOT_MODALITIES (as every drawing command passes it), and rankings are set up
with their own [feedback.ranking] table."""

from __future__ import annotations

import json

import pytest

import hscot
from hscot.plots import modalities as modality_table
from hscot.plots import style


def test_the_listing_is_the_tables():
    listing = hscot.modalities()
    names = [m["name"] for m in listing]
    assert names[:4] == ["demonstration", "comparison", "estop", "correction"]
    assert "ranking" in names
    by_name = {m["name"]: m for m in listing}
    assert by_name["ranking"]["likelihood"] == "plackett-luce"
    assert by_name["demonstration"]["likelihood"] == "softmax"
    assert [m["always_listed"] for m in listing[:4]] == [True] * 4 and not by_name["ranking"]["always_listed"]


def test_figures_read_the_listing_from_the_environment(monkeypatch):
    monkeypatch.delenv(modality_table.ENVIRONMENT_VARIABLE, raising=False)
    assert modality_table.names(["b", "a"]) == ["b", "a"]  # by hand: the names met, in order
    assert modality_table.label("estop") == "estop"
    monkeypatch.setenv(modality_table.ENVIRONMENT_VARIABLE, json.dumps(hscot.modalities()))
    assert modality_table.names(["extra"]) == [m["name"] for m in hscot.modalities()] + ["extra"]
    assert modality_table.label("estop") == "E-stop"
    assert modality_table.paper_names() == ["demonstration", "comparison", "estop", "correction"]
    assert modality_table.colour("demonstration") == style.BLUE and modality_table.colour("nothing") == style.GREY
    monkeypatch.setenv(modality_table.ENVIRONMENT_VARIABLE, "{not json")
    assert modality_table.listing() == []


def test_rankings_have_their_own_settings():
    settings = hscot.feedback_settings({"modalities": ["ranking"], "ranking": {"size": 4}})
    table = settings.to_dict()
    assert table["ranking"] == {"size": 4}
    assert table["teacher"]["ranking"] == "rational"
    plain = hscot.feedback_settings({"modalities": ["comparison"]}).to_dict()
    assert "ranking" not in plain and "ranking" not in plain["teacher"]
    with pytest.raises(hscot.HscotError, match=r"feedback\.ranking\.size: 9 is out of range \[2, 8\]"):
        hscot.feedback_settings({"modalities": ["ranking"], "ranking": {"size": 9}})
