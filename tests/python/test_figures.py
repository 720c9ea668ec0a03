"""Every figure function passes the figure check (hscot.plots.check) on small fixed data drawn with Agg: no text over
another, no legend over data, every legend entry's handle like the data it names, no number with more significant
digits than the style's or below the display floor. The check is shown to fail on deliberately broken figures, and
each teacher of the registry has one colour, distinct from the others', in every figure."""

from __future__ import annotations

import json
import math
import os

import pytest

matplotlib = pytest.importorskip("matplotlib")

from hscot.plots import active, analysis, check, costs, queries, report, robustness, style  # noqa: E402
from test_query_pictures import queries_document  # noqa: E402

MODALITIES = [{"name": "demonstration", "label": "Demo", "always_listed": True},
              {"name": "comparison", "label": "Comparison", "always_listed": True},
              {"name": "estop", "label": "E-stop", "always_listed": True},
              {"name": "correction", "label": "Correction", "always_listed": True}]


@pytest.fixture(autouse=True)
def modality_table(monkeypatch):
    """The modality table as the commands pass it (hscot.plots.modalities)."""
    monkeypatch.setenv("HSCOT_MODALITIES", json.dumps(MODALITIES))


def drawn(make):
    """The figure(s) a figure function returns, drawn in the style."""
    with style.rc():
        out = make()
    return [fig for _, fig in out] if isinstance(out, list) else [out]


def assert_accepted(figures):
    for fig in figures:
        check.check_figure(fig)


# --- small fixed data ---------------------------------------------------------------------------------------------

def summary_table():
    """Fig. 5/6 rows: numerical zeros, tiny values, values spanning 0 to 60, one method without an error bar."""
    rows = {}
    values = {"hscot": [(1.27e-19, 1e-19), (3.58e-06, 2e-06), (0.0046, 0.0022)],
              "uniform": [(8.1459, 2.2356), (60.3, 12.1), (0.78, 0.58)],
              "scot-best": [(2.34, 0.43), (0.0, 0.0), (1.21, math.nan)]}
    for method, cells in values.items():
        for setting, (mean, se) in zip(["demonstration", "comparison", "demonstration+comparison"], cells):
            for domain in ("gridworld", "gridworld-sparse"):
                rows[(domain, setting, method, "heldout_regret")] = (mean, se, 10)
                rows[(domain, setting, method, "exact_coverage")] = (min(1.0, 0.5 + mean / 100), 0.01, 10)
    return rows


def result_file():
    """A teaching result with two 4×4 GridWorld members, read from files, and one question of each modality."""
    layouts = ["0123\n1230\n23G1\n3012\n", "0011\n2233\n00A1\n2233\n"]
    files = [{"source": "envs/room-a.json", "digest": "0"}, {"source": "envs/room-b.json", "digest": "1"}]
    trajectories = [{"environment": 0, "pool_index": 5, "states": [0, 1, 2, 6, 10]},
                    {"environment": 0, "pool_index": 9, "states": [0, 4, 8, 9, 10]},
                    {"environment": 1, "pool_index": 2, "states": [12, 13, 14, 10]},
                    {"environment": 1, "pool_index": 3, "states": [3, 7, 11, 10]}]
    atoms = [{"environment": 0, "modality": "comparison", "payload": {"preferred": 5, "other": 9},
              "trajectory_ids": [0, 1]},
             {"environment": 0, "modality": "demonstration", "payload": {"states": [15], "actions": [0]}},
             {"environment": 1, "modality": "estop", "payload": {"rollout": 2, "halt_time": 2},
              "trajectory_ids": [2]},
             {"environment": 1, "modality": "correction",
              "payload": {"rollout": 3, "corrected": {"states": [3, 2, 6, 10]}}, "trajectory_ids": [3]}]
    run = {"selected_environments": [0, 1], "atoms": atoms, "train": {"environments": [0, 1], "regret": [0.0, 2e-9]},
           "heldout": {"environments": [], "regret": [], "mean_regret": 1.27e-19}}
    return {"cell": "mine-comparison", "seed": 1337, "layouts": layouts, "trajectories": trajectories,
            "config": {"family": "mine", "environment": {"kind": "files", "files": files, "members": [{}, {}]}},
            "methods": {"hscot": {"result": run}}}


def robustness_summary():
    out = {}
    for modality in ("demonstration", "comparison"):
        for teacher, noise in [(f"boltzmann:{b}", 2 / b) for b in (0.5, 1, 2, 5, 10)] + [("rational", 0.0)] + \
                [(f"mistake:{p}", 10 * p) for p in (0.05, 0.1, 0.2)]:
            for learner, cure in (("max-margin", 1.0), ("soft-margin", 0.8), ("bayesian", 0.4)):
                for method, fragile in (("hscot", 30.0), ("hscot-kfold", 12.0), ("uniform", 6.0)):
                    mean = fragile * noise * cure if noise else 1e-12
                    epic = math.nan if teacher == "mistake:0.1" and method == "uniform" else 0.1 * noise
                    out[("gridworld", modality, teacher, learner, method)] = {
                        "heldout_regret": (mean, mean / 5, 10), "heldout_epic": (epic, 0.01, 10), "atoms": (5, 0, 10)}
    return out


def cost_points():
    def point(value, scale):
        return {"value": value, "candidates": 0.01 * value * scale, "universe": 0.002 * value, "teach_hscot":
                0.004 * value ** 1.5, "teach_uniform": 0.003 * value, "learn": 0.001 * value, "evaluate": 0.02,
                "total": 0.05 * value * scale, "peak_mib": 20 + value}
    return {("comparison", "layouts"): [point(v, 1.0) for v in (10, 20, 50, 100)],
            ("comparison", "side"): [point(v, 2.0) for v in (4, 6, 8, 12)]}


def analysis_data():
    grid = {"width": 3, "height": 2, "colors": [0, 1, 1, 0, 1, 0], "goal": [False] * 5 + [True],
            "states": [{"x": s % 3, "y": s // 3, "terminal": s == 5, "optimal_actions": [3] if s % 3 < 2 else [1]}
                       for s in range(6)]}
    rows = [[1.0, -0.2], [0.3, 1.0]]
    member = {"name": "two-mdp-1", "grid": grid, "kept_rows": rows, "volume": {"value": 0.1234}, "grid_area": 0.1211}
    estimate = {"value": 0.25, "lower": 0.2, "upper": 0.3, "status": "converged"}
    budgets = [1, 3, 5, 10]
    panels = [{"budget": b, "modality": m, "counts": [b * (i % 3) for i in range(16)], "mean_G": 0.5 / b}
              for b in budgets for m in ("demonstration", "comparison")]
    region = {"rows": rows, "G": {"value": 0.2}}
    layouts = [{"red": [s < k for s in range(6)], "terminal": 5, "optimal_actions": [[3], [3], [1], [3], [3], []],
                "kept_rows": rows, "k": k, "grid_area": 0.1 * k} for k in range(1, 6) for _ in range(5)]
    family = {"family": "gridworld-sparse", "d": 4, "trajectory_ranks": [2, 3, 2, 2, 3, 2],
              "demonstration_ranks": [2, 2, 1, 2, 3, 2], "trajectory_envs_to_full": 2,
              "demonstration_envs_to_full": None}
    return {
        "two-mdp": (analysis.draw_two_mdp, {"true_reward": [0.6, 0.8], "members": [member, dict(member, name="two-mdp-2")]}),
        "volume": (analysis.draw_volume, {"cases": [{"name": f"cone {k}", "d": 2 + k, "sampling": estimate,
                                                     "hit_and_run": dict(estimate, status="capped"),
                                                     "reference": 0.26} for k in range(3)]}),
        "budget-sweep": (analysis.draw_budget_sweep, {
            "budgets": budgets, "protocol": "paper", "repetitions": 100, "modalities": ["demonstration", "estop"],
            "cells": [{"modality": m, "mean": 0.5 / b + o, "std": 0.05} for m, o in (("demonstration", 0.0),
                                                                                      ("estop", 0.3)) for b in budgets]}),
        "heatmap": (analysis.draw_heatmap, {"resolution": 4, "repetitions": 10, "true_reward": [0.6, 0.8],
                                            "budgets": budgets, "modalities": ["demonstration", "comparison"],
                                            "panels": panels}),
        "unlimited": (analysis.draw_unlimited, {"horizon": 30, "mdps": [{"name": "two-mdp-1", "regions": {
            m: region for m in ("comparison", "correction", "demonstration", "estop")}}]}),
        "layout-sweep": (analysis.draw_layout_sweep, {"layouts": layouts, "true_reward": [0.6, 0.8],
                                                      "authors": {"grid_mean": [0.2, 0.14, 0.14, 0.15, 0.21]}}),
        "identifiability": (analysis.draw_identifiability, {"families": [family, dict(family, family="blocked")]}),
    }


def active_data():
    curves, hscot = {}, {}
    panels = [(r, m) for r in ("rational", "mistake:0.1") for m in ("demonstration", "comparison", "estop",
                                                                    "correction")]
    for panel in panels:
        for strategy, rate in (("random", 0.1), ("volume-removal", 0.5), ("max-min", 0.6), ("hscot-estimate", 0.7)):
            curves[panel + (strategy,)] = {q: [20 * math.exp(-rate * q)] for q in range(0, 31, 3)}
        hscot[panel] = {"c/1": (8.0, 0.0, 3.2)}
    return curves, hscot, ["random", "volume-removal", "max-min", "hscot-estimate"], panels


# --- every figure function passes -----------------------------------------------------------------------------

@pytest.mark.parametrize("metric", sorted(report.METRICS))
@pytest.mark.parametrize("domain", ["gridworld", "gridworld-sparse"])
def test_fig5_and_fig6_pass(domain, metric):
    assert_accepted(drawn(lambda: report.bar_figure(summary_table(), domain, metric, None)))


def test_teaching_map_passes_and_names_members_by_file():
    (fig,) = drawn(lambda: report.map_figure(result_file(), 1337, None))
    assert_accepted([fig])
    texts = [t.get_text() for t in fig.findobj(matplotlib.text.Text)]
    assert any(t.startswith("room-a\n") for t in texts) and any(t.startswith("room-b\n") for t in texts)
    entries = {t.get_text() for t in fig.legends[0].get_texts()}
    assert {"Comparison: preferred", "Comparison: rejected", "Demo: state and action", "E-stop halts here",
            "Correction: corrected"} <= entries


def test_robustness_figures_pass():
    summary = robustness_summary()
    figures = drawn(lambda: [("", robustness.draw_learners(summary, "gridworld")),
                             ("", robustness.draw_modalities(summary, "gridworld"))])
    assert_accepted(figures)
    assert "bayesian, for 3 of 3 teachers" in figures[0]._suptitle.get_text()


def test_cost_curves_pass():
    assert_accepted(drawn(lambda: costs.figure(cost_points(), "comparison")))


@pytest.mark.parametrize("name", sorted(analysis_data()))
def test_analysis_figures_pass(name):
    draw, data = analysis_data()[name]
    assert_accepted(drawn(lambda: draw(data)))


def test_identifiability_ranks_are_integers():
    draw, data = analysis_data()["identifiability"]
    (fig,) = drawn(lambda: draw(data))
    check.check_figure(fig)
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            assert all(float(v).is_integer() for v in axis.get_majorticklocs())


def test_active_queries_figure_passes():
    assert_accepted(drawn(lambda: active.figure(*active_data())))


def test_query_pictures_pass():
    document = queries_document()
    environments = {e["environment"]: queries._check_environment(e, "env", 3) for e in document["environments"]}
    for k, query in enumerate(document["queries"]):
        checked = queries._check_query(query, f"queries[{k}]", environments)
        with matplotlib.rc_context(queries.RC):
            check.check_figure(queries.draw_query(checked, document["feature_names"]))


# --- the check fails on broken figures ----------------------------------------------------------------------------

def fig5():
    (fig,) = drawn(lambda: report.bar_figure(summary_table(), "gridworld", "heldout_regret", None))
    check.check_figure(fig)
    return fig


def test_check_fails_on_a_legend_moved_onto_the_data():
    fig = fig5()
    fig.legends[0].set_bbox_to_anchor((0.3, 0.8), transform=fig.transFigure)
    with pytest.raises(check.FigureCheckError, match="legend over data"):
        check.check_figure(fig)


def test_check_fails_on_a_legend_entry_in_the_wrong_colour():
    fig = fig5()
    fig.legends[0].legendHandles[0].set_facecolor(style.GREEN) if hasattr(fig.legends[0], "legendHandles") else \
        fig.legends[0].legend_handles[0].set_facecolor(style.GREEN)
    with pytest.raises(check.FigureCheckError, match="looks like none of the data"):
        check.check_figure(fig)


def test_check_fails_on_a_numerical_zero_printed_as_a_measurement():
    fig = fig5()
    label = next(t for t in fig.axes[0].texts if getattr(t, "hscot_value", False) and t.get_text() == "< 0.001")
    label.set_text("1.27e-19")
    with pytest.raises(check.FigureCheckError, match="below the display floor"):
        check.check_figure(fig)


def test_check_fails_on_too_many_digits_and_on_overlapping_text():
    fig = fig5()
    label = next(t for t in fig.axes[0].texts if getattr(t, "hscot_value", False))
    label.set_text("8.14592")
    fig.axes[0].set_title(fig.axes[1].get_title(), x=1.3)  # onto the other panel's title
    with pytest.raises(check.FigureCheckError) as raised:
        check.check_figure(fig)
    assert "more than 3" in str(raised.value) and "text over text" in str(raised.value)


def test_the_old_fig5_fails_the_check():
    """Fig. 5 as it was drawn before hscot.plots.style: grey legend swatches, labels like '1.27e-19'."""
    from matplotlib.patches import Patch

    with style.rc():
        fig, ax = style.figure(style.DOUBLE_COLUMN, 2.5, nrows=1, ncols=1)
        style.set_display(fig, style.REGRET_FLOOR)
        for x, (mean, hatch) in enumerate(((1.27e-19, ""), (8.1459, "///"))):
            style.names(ax.bar(x, mean, color=style.BLUE, hatch=hatch).patches[0], ["HSCOT", "Uniform"][x])
            style.value_label(ax.annotate(f"{mean:.3g}", (x, mean), ha="center", va="bottom"))
        ax.legend(handles=[Patch(facecolor="0.45", label="HSCOT"), Patch(facecolor="0.85", hatch="///",
                                                                         label="Uniform")], loc="center right")
    found = "\n".join(check.problems(fig))
    assert "below the display floor" in found and "looks like none of the data" in found and "legend over" in found


# --- one colour per method ------------------------------------------------------------------------------------

def registry_teachers():
    hscot = pytest.importorskip("hscot")
    if not hasattr(hscot, "teachers"):
        pytest.skip("the compiled module is not built")
    return [t["name"] for t in hscot.teachers()]


def test_every_registered_teacher_has_its_own_colour():
    names = registry_teachers()
    assert set(names) <= set(style.METHODS), f"teachers without a style: {sorted(set(names) - set(style.METHODS))}"
    colours = [style.method_style(n).colour for n in names]
    assert len(set(colours)) == len(colours)
    assert len({style.method_style(n).hatch for n in names}) == len(names)
    assert len({style.method_style(n).marker for n in names}) == len(names)
    assert style.method_style("hscot").colour == style.BLUE


def colours_by_method(fig, labels):
    """{method: set of key colours} of the data artists named after each method's label."""
    found = {}
    for ax in fig.axes:
        for artist in check.data_artists(ax):
            for method, label in labels.items():
                if getattr(artist, "hscot_entry", None) == label:
                    found.setdefault(method, set()).add(check.key_colour(artist))
    return found


def test_a_method_has_the_same_colour_in_every_figure():
    report.METHOD_LABELS.update({"hscot": "HSCOT", "uniform": "Uniform", "scot-best": "Best single env."})
    expected = {m: {check.rgb(style.method_style(m).colour)} for m in ("hscot", "uniform", "scot-best",
                                                                       "hscot-kfold")}
    summary = summary_table()
    reordered = dict(sorted(summary.items(), key=lambda item: item[0][2], reverse=True))  # another registry order
    for table in (summary, reordered):
        (fig,) = drawn(lambda: report.bar_figure(table, "gridworld", "heldout_regret", None))
        found = colours_by_method(fig, report.METHOD_LABELS)
        assert found and all(found[m] == expected[m] for m in found)
    (fig,) = drawn(lambda: robustness.draw_learners(robustness_summary(), "gridworld"))
    found = colours_by_method(fig, robustness.METHOD_LABELS)
    assert set(found) == {"hscot", "hscot-kfold", "uniform"} and all(found[m] == expected[m] for m in found)
    (fig,) = drawn(lambda: costs.figure(cost_points(), "comparison"))
    found = colours_by_method(fig, {"hscot": "HSCOT teaching"})
    assert found == {"hscot": expected["hscot"]}


def test_figures_are_written_as_png_pdf_and_svg(tmp_path):
    written = report.bar_figure(summary_table(), "gridworld", "heldout_regret", str(tmp_path))
    assert [os.path.basename(p) for p in written] == [f"fig5_heldout_regret_gridworld.{k}" for k in ("png", "pdf",
                                                                                                     "svg")]
    again = tmp_path / "again"
    again.mkdir()
    report.bar_figure(summary_table(), "gridworld", "heldout_regret", str(again))
    for kind in ("png", "pdf", "svg"):  # the same data give the same bytes
        name = f"fig5_heldout_regret_gridworld.{kind}"
        assert (tmp_path / name).read_bytes() == (again / name).read_bytes()
