"""Figures of the experiment report (reads only the files `hscot run` and `hscot report` write).

Usage: python3 -m hscot.plots.report RESULTS_DIR [--out FIGURES_DIR] [--seed S] [--jobs N]

From RESULTS_DIR/summary.csv (columns domain,setting,method,metric,mean,std,se,n) it draws, per domain,
  fig5_heldout_regret_<domain>.png/.pdf/.svg  held-out regret, mean and standard error over seeds (paper Fig. 5),
                                              symmetric-log axis with the display floor;
  fig6_coverage_<domain>.png/.pdf/.svg        exact coverage of the constraint universe U (paper Fig. 6);
each with a single-modality panel and a mixed panel (demonstration + another modality), one bar per teacher in its
colour and hatch (hscot.plots.style). From RESULTS_DIR/<cell>/seed_<S>.json (the smallest seed present, or --seed)
it draws the teaching map of every cell with grid layouts whose family matches --maps (default lava*, as the paper's
appendix) or is the user's own (read from files or built in Python):
  maps_<cell>_seed<S>.png/.pdf/.svg           the environments HSCOT chose, each with the questions it asks there
                                              (paths and cells, coloured by modality) and its regret, members of a
                                              family read from files named by their file.
The figures are drawn --jobs at a time (default: one per core). Written files are listed on stdout, one per line; every skipped item gets one line on stderr. Exit status 0,
2 when RESULTS_DIR is not a directory, 3 when matplotlib cannot be imported.
"""

from __future__ import annotations

import argparse
import fnmatch
import csv
import json
import math
import os
import re
import sys
from typing import Any, Dict, List, Optional, Sequence, Tuple

from hscot.plots import modalities as modality_table
from hscot.plots import style

try:
    import matplotlib

    matplotlib.use("Agg")
    import numpy as np
    from matplotlib import patheffects
    from matplotlib.lines import Line2D
    from matplotlib.collections import LineCollection
    from matplotlib.patches import Patch, Rectangle

    MPL_ERROR: Optional[str] = None
except Exception as error:  # pragma: no cover - depends on the machine
    MPL_ERROR = f"{type(error).__name__}: {error}"

# The teachers come from the results: their order is summary.csv's (the C++ report writes it in the teacher
# registry's order), their labels are passed by `hscot report` (--method-labels, from the registry); a teacher
# without a label is shown by its name.
METHOD_LABELS: Dict[str, str] = {}
# The modalities' labels: the modality table's (hscot/plots/modalities.py), or passed by --modality-labels; a
# modality without one is shown by its name.
MODALITY_LABELS: Dict[str, str] = {}
DOMAIN_LABELS = {"gridworld": "GridWorld", "lavaworld": "LavaWorld (LavaMiniGrid)",
                 "lavaworld-open": "LavaWorld (open)"}
METRICS = {"heldout_regret": ("fig5_heldout_regret", "Held-out regret", "held-out regret (lower is better)"),
           "exact_coverage": ("fig6_coverage", "Constraint coverage", "coverage of U (higher is better)")}
FLOORED = {"heldout_regret"}  # metrics shown on a symmetric-log axis with the display floor
CELL_COLOURS = {"#": "#4D4D4D", ".": "#FFFFFF", "L": "#F4A582", "G": "#FFFFFF"}
# GridWorld's cell colours 0-9 (and its terminals A-J): light tints of distinct hues, so that the questions drawn on
# them in the modalities' full colours stay visible; the first four (the paper's) differ in hue and lightness.
CELL_PALETTE = ["#F5C46E", "#A6D3F2", "#B5E3C8", "#D9B3D6", "#D0D0D0", "#F2EB9A", "#8FB8DA", "#EFB08F", "#EBEBEB",
                "#C9C38E"]
UNKNOWN_CELL = "#FF00FF"
START_MARKERS = {">": ">", "v": "v", "<": "<", "^": "^"}
ACTION_DELTAS = [(0, -1), (0, 1), (-1, 0), (1, 0)]  # the grid actions up, down, left, right (rows grow downwards)

Summary = Dict[Tuple[str, str, str, str], Tuple[float, float, int]]


def warn(message: str) -> None:
    """Print one 'skipped' line to stderr."""
    print(f"skipped: {message}", file=sys.stderr)


def to_float(text: Any) -> float:
    """A number from a CSV/JSON field; empty, null, 'nan' or garbage give NaN."""
    try:
        return float(text) if text not in (None, "") else math.nan
    except (TypeError, ValueError):
        return math.nan


def read_summary(path: str) -> Summary:
    """summary.csv as {(domain, setting, method, metric): (mean, se, n)}; {} (with a line) when unreadable."""
    if not os.path.isfile(path):
        warn(f"figures 5 and 6: {path} not found")
        return {}
    table: Summary = {}
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        need = {"domain", "setting", "method", "metric", "mean", "se", "n"}
        if not need.issubset(reader.fieldnames or []):
            warn(f"figures 5 and 6: {path} lacks columns {sorted(need - set(reader.fieldnames or []))}")
            return {}
        for row in reader:
            n = to_float(row["n"])
            key = (row["domain"], row["setting"], row["method"], row["metric"])
            table[key] = (to_float(row["mean"]), to_float(row["se"]), 0 if math.isnan(n) else int(n))
    return table


def ordered(items: Sequence[str], preferred: Sequence[str]) -> List[str]:
    """The distinct items, those of `preferred` first in its order, then the others sorted."""
    present = set(items)
    return [p for p in preferred if p in present] + sorted(present - set(preferred))


def setting_label(setting: str) -> str:
    """'demonstration+estop' -> 'Demo+E-stop'."""
    return "+".join(MODALITY_LABELS.get(part, modality_table.label(part)) for part in setting.split("+"))


def methods_in_order(table: Summary) -> List[str]:
    """The teachers of summary.csv, in its order (the teacher registry's)."""
    return list(dict.fromkeys(k[2] for k in table))


def parse_labels(text: str) -> Dict[str, str]:
    """'hscot=HSCOT;uniform=Uniform' -> {'hscot': 'HSCOT', 'uniform': 'Uniform'} (malformed items are skipped)."""
    labels = {}
    for item in text.split(";"):
        name, sep, label = item.partition("=")
        if sep and name:
            labels[name] = label
    return labels


def expected_settings() -> Tuple[List[str], List[str]]:
    """The paper's settings: each of its modalities alone, and the first (demonstrations) with each other one."""
    paper = modality_table.paper_names()
    return paper, [paper[0] + "+" + m for m in paper[1:]]


def setting_key(setting: str) -> Tuple[int, ...]:
    """Settings in the modality table's order of their parts."""
    return tuple(modality_table.order_key(part) for part in setting.split("+"))


def panel_settings(table: Summary, domain: str, metric: str) -> Tuple[List[str], List[str]]:
    """The single-modality and mixed settings of a domain that have rows for `metric`; absent paper ones warned."""
    have = {s for (d, s, _, m) in table if d == domain and m == metric}
    single_expected, mixed_expected = expected_settings()
    for setting in single_expected + mixed_expected:
        if setting not in have:
            warn(f"{metric} {domain}/{setting}: no rows in summary.csv")
    single = sorted([s for s in have if "+" not in s], key=lambda s: (setting_key(s), s))
    mixed = sorted([s for s in have if "+" in s], key=lambda s: (setting_key(s), s))
    return single, mixed


def draw_panel(ax: Any, table: Summary, domain: str, metric: str, settings: List[str],
               methods: List[str]) -> Tuple[List[int], List[float], List[Any]]:
    """Grouped bars (settings on x, one bar per method in its colour and hatch) with standard-error bars and value
    labels; returns the seed counts, the bar tops (mean + SE) and the labels."""
    slot = 0.84 / max(1, len(methods))
    floor = style.REGRET_FLOOR if metric in FLOORED else None
    counts: List[int] = []
    tops: List[float] = []
    labels: List[Any] = []
    for i, setting in enumerate(settings):
        for j, method in enumerate(methods):
            value = table.get((domain, setting, method, metric))
            if value is None or math.isnan(value[0]):
                warn(f"{metric} {domain}/{setting}/{method}: " + ("absent" if value is None else "NaN mean"))
                continue
            mean, se, n = value
            look = style.method_style(method)
            x = i + (j - (len(methods) - 1) / 2) * slot
            bar = ax.bar(x, max(mean, 0.0), slot * 0.9, color=look.colour, hatch=look.hatch, edgecolor="black",
                         linewidth=0.5, zorder=2)
            style.names(bar.patches[0], method_label(method))
            top = mean
            if not math.isnan(se) and se > 0:
                ax.errorbar(x, mean, yerr=se, color="black", capsize=1.5, linewidth=0.7, capthick=0.7, zorder=3)
                top = mean + se
            label = ax.annotate(style.format_value(mean, se, floor), (x, max(top, 0.0)), xytext=(0, 1.5),
                                textcoords="offset points", ha="center", va="bottom", rotation=90,
                                fontsize=5.5, zorder=4)
            labels.append(style.value_label(label))
            counts.append(n)
            tops.append(top)
    ax.set_xticks(range(len(settings)))
    ax.set_xticklabels([setting_label(s).replace("+", "\n+") for s in settings])
    ax.set_xlim(-0.55, len(settings) - 0.45)
    ax.grid(axis="y", zorder=0)
    ax.tick_params(axis="x", length=0)
    return counts, tops, labels


def method_label(method: str) -> str:
    return METHOD_LABELS.get(method, method)


def method_handles(methods: List[str]) -> List[Any]:
    """Legend patches: each method's colour and hatch, as its bars."""
    return [Patch(facecolor=style.method_style(m).colour, hatch=style.method_style(m).hatch, edgecolor="black",
                  linewidth=0.5, label=method_label(m)) for m in methods]


def bar_figure(table: Summary, domain: str, metric: str, out_dir: Optional[str]) -> Any:
    """Fig. 5 or Fig. 6 of one domain (single and mixed panels, methods as colours); written to OUT_DIR (returns
    the paths) or, with out_dir None, returned as the figure."""
    stem, title, ylabel = METRICS[metric]
    single, mixed = panel_settings(table, domain, metric)
    panels = [(name, s) for name, s in (("Single modality", single), ("Demonstration + another", mixed)) if s]
    if not panels:
        warn(f"{stem}_{domain}: no {metric} rows")
        return [] if out_dir is not None else None
    in_domain = {k[2] for k in table if k[0] == domain and k[3] == metric}
    for method in methods_in_order(table):
        if method not in in_domain:
            warn(f"{metric} {domain}: method {method} absent")
    methods = [m for m in methods_in_order(table) if m in in_domain]
    floor = style.REGRET_FLOOR if metric in FLOORED else None
    with style.rc():
        fig, axes = style.figure(style.DOUBLE_COLUMN, 2.5, nrows=1, ncols=len(panels), squeeze=False,
                                 gridspec_kw={"width_ratios": [max(2, len(s)) for _, s in panels], "wspace": 0.12})
        style.set_display(fig, floor)
        counts: List[int] = []
        drawn = []
        tops = [t for _, settings in panels for t in
                [v[0] + (v[1] if not math.isnan(v[1]) else 0) for (d, s, m, k), v in table.items()
                 if d == domain and k == metric and s in settings and not math.isnan(v[0])]]
        for column, (name, settings) in enumerate(panels):
            ax = axes[0][column]
            seeds, _, labels = draw_panel(ax, table, domain, metric, settings, methods)
            counts += seeds
            drawn.append((ax, labels))
            ax.set_title(name)
            if floor is not None:
                style.symlog_axis(ax, max(tops, default=1.0), floor)
            else:
                ax.set_ylim(0.0, 1.0)
            if column == 0:
                ax.set_ylabel(ylabel)
            else:
                ax.sharey(axes[0][0])
                ax.tick_params(labelleft=False)
        fig.canvas.draw()
        for ax, labels in drawn:
            style.lift_labels(ax, labels)
        for ax, _ in drawn[1:]:
            ax.set_ylim(drawn[0][0].get_ylim())
        seeds = sorted(set(counts))
        seed_text = (f"{seeds[0]}" if len(seeds) == 1 else f"{seeds[0]}–{seeds[-1]}") if seeds else "0"
        fig.suptitle(f"{DOMAIN_LABELS.get(domain, domain)}: {title.lower()}, mean ± SE over {seed_text} "
                     f"seed{'' if seed_text == '1' else 's'}", y=1.02)
        style.legend_below(fig, method_handles(methods))
        if out_dir is None:
            return fig
        return style.save(fig, out_dir, f"{stem}_{safe(domain)}")


def safe(name: str) -> str:
    """A file-name-safe version of a domain or cell name."""
    return re.sub(r"[^A-Za-z0-9._+-]", "_", name)


def seed_files(cell_dir: str) -> Dict[int, str]:
    """{seed: path} of the seed_<S>.json files in a cell folder (timings files excluded)."""
    found = {}
    for name in os.listdir(cell_dir):
        match = re.fullmatch(r"seed_(\d+)\.json", name)
        if match:
            found[int(match.group(1))] = os.path.join(cell_dir, name)
    return found


def is_coloured(layout: str) -> bool:
    """Whether a layout uses colour digits (GridWorld), so that 'A'-'J' (even 'G') are coloured terminals."""
    return any(ch.isdigit() for ch in layout)


def layout_rows(layout: str) -> List[str]:
    rows = [r.rstrip(" ") for r in layout.rstrip("\n ").split("\n")]
    width = max((len(r) for r in rows), default=0)
    return [r.ljust(width, ".") for r in rows]


def layout_image(layout: str) -> Tuple[Any, List[Tuple[int, int, str]]]:
    """An RGB array of an ASCII layout and the (x, y, marker) list of goals, terminals and starts to overdraw."""
    rows = layout_rows(layout)
    image = np.ones((len(rows), len(rows[0]) if rows else 0, 3))
    marks: List[Tuple[int, int, str]] = []
    coloured = is_coloured(layout)
    for y, row in enumerate(rows):
        for x, ch in enumerate(row):
            if "A" <= ch <= "J" and (coloured or ch != "G"):
                colour: Any = CELL_PALETTE[ord(ch) - ord("A")]
                marks.append((x, y, "*"))
            elif ch in CELL_COLOURS:
                colour = CELL_COLOURS[ch]
                if ch == "G":
                    marks.append((x, y, "*"))
            elif ch.isdigit():
                colour = CELL_PALETTE[int(ch)]
            elif ch in START_MARKERS:
                colour = CELL_COLOURS["."]
                marks.append((x, y, START_MARKERS[ch]))
            else:
                colour = UNKNOWN_CELL  # an unknown character shows
            image[y, x] = matplotlib.colors.to_rgb(colour)
    return image, marks


def state_cells(layout: str, member: Optional[Dict[str, Any]]) -> List[Tuple[int, int]]:
    """The (x, y) cell of every state: the member's labels when its MDP JSON has them, else the layout's non-wall
    cells in row-major order (the built-in grid families' numbering, docs/environments/)."""
    labels = (member or {}).get("labels")
    if isinstance(labels, list) and labels:
        return [(int(l[0]), int(l[1])) for l in labels]
    return [(x, y) for y, row in enumerate(layout_rows(layout)) for x, ch in enumerate(row) if ch != "#"]


def member_names(data: Dict[str, Any]) -> Dict[int, str]:
    """{index: name} of the members of a family read from files (each file's name, without its folder and .json),
    or built in Python (the MDP's name); {} for a built-in family (its members are numbered)."""
    environment = (data.get("config") or {}).get("environment") or {}
    files = environment.get("files") or []
    members = environment.get("members") or []
    if environment.get("kind") == "files" and files and len(files) == len(members):
        names = [os.path.basename(str(f.get("source", ""))) for f in files]
        return {k: re.sub(r"\.json$", "", n) for k, n in enumerate(names) if n}
    return {k: str(m["name"]) for k, m in enumerate(members) if isinstance(m, dict) and m.get("name")}


def regret_by_environment(run: Dict[str, Any]) -> Dict[int, float]:
    """{family index: HSCOT regret} from a run's train and held-out parts."""
    out: Dict[int, float] = {}
    for part in ("train", "heldout"):
        block = run.get(part) or {}
        for env, regret in zip(block.get("environments") or [], block.get("regret") or []):
            out[int(env)] = to_float(regret)
    return out


def question_paths(atom: Dict[str, Any], trajectories: List[Dict[str, Any]]) -> List[Tuple[str, List[int], Any]]:
    """What a teaching map draws of one chosen question: (part, states, extra) with part "path" (its trajectory, or
    the preferred or corrected one), "other" (the rejected or the robot's own trajectory) or "action" (a
    demonstration: states with their actions as extra); an E-stop's path ends where it halts."""
    payload = atom.get("payload") or {}
    stored = [trajectories[i] for i in atom.get("trajectory_ids") or [] if 0 <= i < len(trajectories)]
    by_pool = {t.get("pool_index"): t.get("states") or [] for t in stored}
    modality = atom.get("modality")
    if modality == "demonstration":
        return [("action", list(payload.get("states") or []), list(payload.get("actions") or []))]
    if modality == "comparison" and "preferred" in payload:
        return [("path", by_pool.get(payload["preferred"], []), None), ("other", by_pool.get(payload["other"], []), None)]
    if modality == "estop":
        states = by_pool.get(payload.get("rollout"), [])
        halt = payload.get("halt_time")
        return [("path", states[:halt + 1] if isinstance(halt, int) else states, "stop")]
    if modality == "correction":
        corrected = (payload.get("corrected") or {}).get("states") or []
        return [("path", corrected, None), ("other", by_pool.get(payload.get("rollout"), []), None)]
    return [("path", t.get("states") or [], None) for t in stored]


PART_NAMES = {("comparison", "path"): "preferred", ("comparison", "other"): "rejected",
              ("correction", "path"): "corrected", ("correction", "other"): "the robot's rollout",
              ("estop", "path"): "rollout until the stop (×)", ("demonstration", "action"): "state and action"}


def entry_name(modality: str, part: str) -> str:
    label = MODALITY_LABELS.get(modality, modality_table.label(modality))
    return f"{label}: {PART_NAMES.get((modality, part), 'trajectory')}"


def draw_questions(ax: Any, atoms: List[Dict[str, Any]], trajectories: List[Dict[str, Any]],
                   cells: List[Tuple[int, int]], origin: Tuple[float, float]) -> List[Tuple[str, str, Any]]:
    """The chosen questions of one environment on its panel; returns the (entry, colour, line style) drawn."""
    x0, y0 = origin
    drawn = []
    halo = [patheffects.Stroke(linewidth=2.2, foreground="white"), patheffects.Normal()]
    for k, atom in enumerate(atoms):
        modality = str(atom.get("modality", ""))
        colour = modality_table.colour(modality)
        shift = ((k % 5) - 2) * 0.09  # paths of one panel side by side
        for part, states, extra in question_paths(atom, trajectories):
            if not states or max(states) >= len(cells):
                continue
            name = entry_name(modality, part)
            xs = [x0 + cells[s][0] + shift for s in states]
            ys = [y0 + cells[s][1] + shift for s in states]
            if part == "action":
                for x, y, action in zip(xs, ys, extra):
                    dx, dy = ACTION_DELTAS[action] if 0 <= action < len(ACTION_DELTAS) else (0, 0)
                    style.names(ax.plot([x, x + 0.42 * dx], [y, y + 0.42 * dy], color=colour, linewidth=1.4,
                                        marker="o", markevery=[0], markersize=2.6, path_effects=halo,
                                        solid_capstyle="round", zorder=5)[0], name)
                drawn.append((name, colour, "solid", "o"))
                continue
            line = "solid" if part == "path" else (0, (2, 1.2))
            style.names(ax.plot(xs, ys, color=colour, linewidth=0.9, linestyle=line, marker="o", markevery=[0],
                                markersize=2.4, path_effects=halo, zorder=4 if part == "other" else 5)[0], name)
            drawn.append((name, colour, line, "o"))
            if extra == "stop":
                style.names(ax.plot(xs[-1], ys[-1], marker="X", color=colour, markersize=4.5, markeredgecolor="white",
                                    markeredgewidth=0.5, linestyle="none", zorder=6)[0], "E-stop halts here")
                drawn.append(("E-stop halts here", colour, "None", "X"))
    return drawn


def draw_map_panel(ax: Any, title: str, layout: str, origin: Tuple[float, float]) -> Tuple[int, int]:
    """One environment of a teaching map at `origin` (its top-left cell) on the shared axes: the cells, their grid,
    the goal and start marks and the title; returns its (height, width) in cells."""
    image, marks = layout_image(layout)
    h, w = image.shape[:2]
    x0, y0 = origin
    ax.imshow(image, interpolation="nearest", extent=(x0 - 0.5, x0 + w - 0.5, y0 + h - 0.5, y0 - 0.5), zorder=1)
    for x, y, marker in marks:
        style.names(ax.plot(x0 + x, y0 + y, marker=marker, color="black", markersize=3.5, linestyle="none",
                            zorder=3)[0], "goal" if marker == "*" else "start")
    grid = [[(x0 - 0.5 + i, y0 - 0.5), (x0 - 0.5 + i, y0 + h - 0.5)] for i in range(1, w)]
    grid += [[(x0 - 0.5, y0 - 0.5 + j), (x0 + w - 0.5, y0 - 0.5 + j)] for j in range(1, h)]
    ax.add_collection(LineCollection(grid, colors="0.75", linewidths=0.3, zorder=2))
    ax.add_patch(Rectangle((x0 - 0.5, y0 - 0.5), w, h, fill=False, edgecolor="0.3", linewidth=0.6, zorder=2))
    ax.text(x0 + (w - 1) / 2, y0 - 0.75, title, fontsize=6, ha="center", va="bottom", parse_math=False)
    return h, w


def cell_entries(layouts: List[str]) -> List[Any]:
    """Legend entries of the cell kinds and colours that occur in the layouts."""
    chars = set("".join(layouts))
    coloured = any(is_coloured(layout) for layout in layouts)
    handles = [Patch(facecolor=CELL_COLOURS[ch], edgecolor="0.6", linewidth=0.5, label=label)
               for ch, label in (("L", "lava"), ("#", "wall")) if ch in chars]
    for k in range(10):
        if str(k) in chars or (coloured and chr(ord("A") + k) in chars):
            handles.append(Patch(facecolor=CELL_PALETTE[k], edgecolor="0.6", linewidth=0.5, label=f"colour {k}"))
    handles.append(Line2D([], [], marker="*", color="black", linestyle="none", markersize=3.5, label="goal"))
    starts = [ch for layout in layouts for ch in layout if ch in START_MARKERS]
    if starts:
        handles.append(Line2D([], [], marker=START_MARKERS[starts[0]], color="black", linestyle="none",
                              markersize=3.5, label="start"))
    return handles


def map_figure(data: Dict[str, Any], seed: int, out_dir: Optional[str]) -> Any:
    """The teaching map of one cell and seed: every environment HSCOT chose, with the questions it asks there
    (paths and marked cells, coloured by modality), named by file for a family read from files. Written to OUT_DIR
    (returns the paths) or, with out_dir None, returned as the figure."""
    cell = str(data.get("cell", "?"))
    layouts = data.get("layouts") or []
    nothing = [] if out_dir is not None else None
    if not layouts or not any(layouts):
        warn(f"maps {cell} seed {seed}: no grid layouts")
        return nothing
    run = ((data.get("methods") or {}).get("hscot") or {}).get("result")
    if not isinstance(run, dict):
        warn(f"maps {cell} seed {seed}: no hscot result")
        return nothing
    atoms = [a for a in run.get("atoms") or [] if isinstance(a, dict)]
    chosen = [int(e) for e in run.get("selected_environments") or run.get("environments_used") or []]
    chosen = [k for k in dict.fromkeys(chosen) if 0 <= k < len(layouts) and layouts[k]]
    if not chosen:
        warn(f"maps {cell} seed {seed}: HSCOT chose no environment with a layout")
        return nothing
    regrets = regret_by_environment(run)
    names = member_names(data)
    members = ((data.get("config") or {}).get("environment") or {}).get("members") or []
    trajectories = data.get("trajectories") or []
    shapes = [layout_image(layouts[k])[0].shape[:2] for k in chosen]
    ncols = min(5, len(chosen))
    nrows = math.ceil(len(chosen) / ncols)
    cell_h = max(h for h, _ in shapes) + 2.0  # room for the title
    cell_w = max(w for _, w in shapes) + 1.0
    width = style.DOUBLE_COLUMN if ncols > 2 else style.SINGLE_COLUMN
    with style.rc():
        fig, ax = style.figure(width, width / (ncols * cell_w) * nrows * cell_h + 0.5, nrows=1, ncols=1)
        style.set_display(fig, style.REGRET_FLOOR)
        drawn: Dict[str, Tuple[str, Any, str]] = {}
        for position, k in enumerate(chosen):
            origin = ((position % ncols) * cell_w, (position // ncols) * cell_h + 1.4)
            regret = style.format_value(regrets.get(k, math.nan))
            draw_map_panel(ax, f"{names.get(k, f'member {k}')}\nregret {regret}", layouts[k], origin)
            member = members[k] if k < len(members) and isinstance(members[k], dict) else None
            here = [a for a in atoms if a.get("environment") == k]
            for name, colour, line, marker in draw_questions(ax, here, trajectories, state_cells(layouts[k], member),
                                                              origin):
                drawn.setdefault(name, (colour, line, marker))
        ax.set_xlim(-1.0, ncols * cell_w - 0.5)
        ax.set_ylim(nrows * cell_h + 0.3, -0.2)
        ax.set_aspect("equal")
        ax.axis("off")
        heldout = (run.get("heldout") or {}).get("mean_regret")
        family = (data.get("config") or {}).get("family", "")
        fig.subplots_adjust(left=0.0, right=1.0, bottom=0.0, top=1.0 - 0.3 / fig.get_figheight())
        fig.suptitle(f"HSCOT's questions: {cell} ({family}), seed {seed}; {len(atoms)} questions in {len(chosen)} of "
                     f"{len(layouts)} environments, mean held-out regret {style.format_value(to_float(heldout))}",
                     fontsize=7.5)
        handles = [Line2D([], [], color=c, linestyle=line, marker=m, markersize=3 if m == "o" else 4.5,
                          linewidth=1.1, label=name) for name, (c, line, m) in sorted(drawn.items())]
        fig.canvas.draw()
        style.legend_below(fig, handles + cell_entries([layouts[k] for k in chosen]), columns=4)
        if out_dir is None:
            return fig
        return style.save(fig, out_dir, f"maps_{safe(cell)}_seed{seed}")


def load_json(path: str) -> Optional[Dict[str, Any]]:
    """A result file as a dict, or None (with a line) when it cannot be read."""
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
        return data if isinstance(data, dict) else None
    except (OSError, ValueError) as error:
        warn(f"{path}: {error}")
        return None


def noisy_teacher(config: Dict[str, Any]) -> bool:
    """A cell whose teacher is not rational for some requested modality (a robustness sweep's noisy cell)."""
    feedback = (config.get("settings") or {}).get("feedback") or {}
    teachers = feedback.get("teacher") or {}
    return any(teachers.get(m, "rational") != "rational" for m in feedback.get("modalities") or [])


def teaching_maps(results: str, out_dir: str, seed: Optional[int], families: str) -> List[Tuple[str, int]]:
    """The (result file, seed) of every teaching map to draw: every cell folder of RESULTS_DIR whose family matches
    the glob `families`, and every cell on the user's own environments (families read from files or built in
    Python)."""
    maps: List[Tuple[str, int]] = []
    for name in sorted(os.listdir(results)):
        cell_dir = os.path.join(results, name)
        if not os.path.isdir(cell_dir) or os.path.abspath(cell_dir) == os.path.abspath(out_dir):
            continue
        files = seed_files(cell_dir)
        if not files:
            continue
        chosen = min(files) if seed is None else seed
        if chosen not in files:
            warn(f"maps {name}: no seed_{chosen}.json")
            continue
        data = load_json(files[chosen])
        if data is None:
            continue
        config = data.get("config") or {}
        if noisy_teacher(config):
            continue  # a noisy cell of a robustness sweep: its family's maps are those of its rational cells
        own = (config.get("environment") or {}).get("kind") in ("files", "mdps")  # the user's own environments
        if own or fnmatch.fnmatch(str(config.get("family", "")), families):
            maps.append((files[chosen], chosen))
    return maps


def draw_map(path: str, seed: int, out_dir: str) -> List[str]:
    """One teaching map from its result file (a figure job)."""
    data = load_json(path)
    return map_figure(data, seed, out_dir) if data is not None else []


def run_jobs(jobs: List[Tuple[Any, tuple]], workers: int) -> List[str]:
    """Every figure job (function, arguments), on `workers` processes; the written files in job order, so the
    listing is the same whatever the number of workers. Each figure is drawn by one process from the same inputs,
    so its bytes do not depend on the number either."""
    if workers <= 1 or len(jobs) <= 1:
        return [path for function, args in jobs for path in function(*args)]
    import multiprocessing  # pylint: disable=import-outside-toplevel

    # fork: the workers inherit the labels and rcParams set in main().
    with multiprocessing.get_context("fork").Pool(min(workers, len(jobs))) as pool:
        pending = [pool.apply_async(function, args) for function, args in jobs]
        return [path for result in pending for path in result.get()]


def parse_args(argv: Optional[Sequence[str]]) -> argparse.Namespace:
    """The command line."""
    parser = argparse.ArgumentParser(prog="python3 -m hscot.plots.report", description=__doc__.split("\n")[0])
    parser.add_argument("results", help="the results folder (summary.csv and <cell>/seed_<S>.json)")
    parser.add_argument("--out", help="where the figures go (default RESULTS_DIR/figures)")
    parser.add_argument("--maps", default="lava*",
                        help="teaching maps for the families matching this glob (default lava*, the paper's; * = all)")
    parser.add_argument("--seed", type=int, help="the seed of the teaching maps (default: the smallest present)")
    parser.add_argument("--method-labels", default="",
                        help="display names of the teachers, 'name=Label;...' (hscot report passes the registry's)")
    parser.add_argument("--modality-labels", default="",
                        help="display names of the modalities, 'name=Label;...' (hscot report passes the table's)")
    parser.add_argument("--jobs", type=int, default=len(os.sched_getaffinity(0)),
                        help="figures drawn at once, one process each (default: the cores this process may use)")
    return parser.parse_args(argv)


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Draw every figure; 0 on success, 2 for a missing results folder, 3 without matplotlib."""
    # No stop_on_signals() here: the figure pool's workers must keep SIGTERM's default action (Pool.terminate() stops
    # them with it, and a worker blocked in the pool's machinery never runs a Python-level handler).
    args = parse_args(argv)
    if MPL_ERROR is not None:
        print(f"figures skipped: matplotlib is not available ({MPL_ERROR})", file=sys.stderr)
        return 3
    if not os.path.isdir(args.results):
        print(f"report: {args.results} is not a directory", file=sys.stderr)
        return 2
    METHOD_LABELS.update(parse_labels(args.method_labels))
    MODALITY_LABELS.update(parse_labels(args.modality_labels))
    out_dir = args.out or os.path.join(args.results, "figures")
    os.makedirs(out_dir, exist_ok=True)
    table = read_summary(os.path.join(args.results, "summary.csv"))
    jobs: List[Tuple[Any, tuple]] = []
    for domain in sorted({k[0] for k in table}):
        for metric in METRICS:
            jobs.append((bar_figure, (table, domain, metric, out_dir)))
    for path, seed in teaching_maps(args.results, out_dir, args.seed, args.maps):
        jobs.append((draw_map, (path, seed, out_dir)))
    written = run_jobs(jobs, args.jobs)
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
