"""Figures of the experiment report (reads only the files `hscot run` and `hscot report` write).

Usage: python3 -m hscot.plots.report RESULTS_DIR [--out FIGURES_DIR] [--seed S] [--high-regret R] [--jobs N]

From RESULTS_DIR/summary.csv (columns domain,setting,method,metric,mean,std,se,n) it draws, per domain,
  fig5_heldout_regret_<domain>.png/.svg  held-out regret, mean and standard error over seeds (paper Fig. 5);
  fig6_coverage_<domain>.png/.svg        exact coverage of the constraint universe U (paper Fig. 6);
each with a single-modality panel and a mixed panel (demonstration + another modality); HSCOT solid bars,
uniform dashed and hatched, other teachers further hatches. From RESULTS_DIR/<cell>/seed_<S>.json (the smallest
seed present, or --seed) it draws the teaching map of every cell with grid layouts whose family matches --maps
(default lava*, as the paper's appendix) or is the user's own (read from files or built in Python):
  maps_<cell>_seed<S>.png/.svg           every family member, HSCOT's environments outlined in orange, held-out
                                         ones in dashed cyan with an 'H', high-regret training ones in yellow,
                                         the per-environment HSCOT regret in each panel title.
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
from hscot.plots.output import save_figure

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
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
# (hatch, edge line style) per method; HSCOT is the solid bar, uniform the dashed one as in the paper.
METHOD_STYLES = {"hscot": ("", "solid"), "uniform": ("///", "dashed"), "hscot-implication": ("...", "solid"),
                 "scot-largest": ("xx", "dotted"), "scot-random": ("\\\\\\", "dashdot")}
EXTRA_HATCHES = ["++", "oo", "--", "||", "**"]
# The modalities' labels: the modality table's (hscot/plots/modalities.py), or passed by --modality-labels; a
# modality without one is shown by its name.
MODALITY_LABELS: Dict[str, str] = {}
DOMAIN_LABELS = {"gridworld": "GridWorld", "lavaworld": "LavaWorld (LavaMiniGrid)",
                 "lavaworld-open": "LavaWorld (open)"}
METRICS = {"heldout_regret": ("fig5_heldout_regret", "Held-out regret", "Held-out regret (lower is better)"),
           "exact_coverage": ("fig6_coverage", "Constraint coverage", "Coverage of U (higher is better)")}
CELL_COLOURS = {"#": (0.25, 0.25, 0.25), ".": (1.0, 1.0, 1.0), "L": (0.86, 0.16, 0.12), "G": (0.15, 0.68, 0.25)}
COLOUR_PALETTE = ["#c6dbef", "#fdd0a2", "#c7e9c0", "#dadaeb", "#fcbba1", "#d9d9d9", "#f2e394", "#b3e2cd",
                  "#fbb4c4", "#cccc99"]
START_MARKERS = {">": ">", "v": "v", "<": "<", "^": "^"}
SELECTED_COLOUR, HELDOUT_COLOUR, HIGH_COLOUR = "#ff7f0e", "#17becf", "#ffd700"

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


def setting_colour(setting: str) -> str:
    """The colour of a setting's bars: its last modality's colour (demo+X takes X's)."""
    return modality_table.colour(setting.split("+")[-1])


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


def method_style(method: str) -> Tuple[str, str]:
    """(hatch, edge line style) of a teacher's bars."""
    if method in METHOD_STYLES:
        return METHOD_STYLES[method]
    return EXTRA_HATCHES[sum(map(ord, method)) % len(EXTRA_HATCHES)], "solid"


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
               methods: List[str]) -> Tuple[List[int], List[float]]:
    """Grouped bars (settings on x, one bar per method) with SE error bars; returns seed counts and bar tops."""
    width = 0.8 / max(1, len(methods))
    counts: List[int] = []
    tops: List[float] = []
    for i, setting in enumerate(settings):
        for j, method in enumerate(methods):
            value = table.get((domain, setting, method, metric))
            if value is None or math.isnan(value[0]):
                warn(f"{metric} {domain}/{setting}/{method}: " + ("absent" if value is None else "NaN mean"))
                continue
            mean, se, n = value
            hatch, line = method_style(method)
            solid = method == "hscot"
            x = i + (j - (len(methods) - 1) / 2) * width
            ax.bar(x, mean, width * 0.92, color=setting_colour(setting), alpha=1.0 if solid else 0.45,
                   edgecolor="black", linewidth=1.0, linestyle=line, hatch=hatch, zorder=2)
            top = mean
            if not math.isnan(se) and se > 0:
                ax.errorbar(x, mean, yerr=se, color="black", capsize=3, linewidth=1.0, zorder=3)
                top = mean + se
            ax.annotate(f"{mean:.3g}", (x, top), xytext=(0, 2), textcoords="offset points", ha="center",
                        va="bottom", fontsize=7, rotation=90 if len(methods) > 2 else 0)
            counts.append(n)
            tops.append(top)
    ax.set_xticks(range(len(settings)))
    ax.set_xticklabels([setting_label(s) for s in settings])
    ax.set_xlim(-0.6, len(settings) - 0.4)
    ax.grid(axis="y", linestyle=":", alpha=0.6, zorder=0)
    return counts, tops


def method_handles(methods: List[str]) -> List[Any]:
    """Legend patches showing each method's bar style (in grey: colour encodes the setting)."""
    handles = []
    for method in methods:
        hatch, line = method_style(method)
        handles.append(Patch(facecolor="0.45" if method == "hscot" else "0.85", edgecolor="black",
                             linestyle=line, hatch=hatch, label=METHOD_LABELS.get(method, method)))
    return handles


def bar_figure(table: Summary, domain: str, metric: str, out_dir: str) -> List[str]:
    """Fig. 5 or Fig. 6 of one domain (single and mixed panels); returns the written files."""
    stem, title, ylabel = METRICS[metric]
    single, mixed = panel_settings(table, domain, metric)
    panels = [(name, s) for name, s in (("Single modality", single), ("Demonstration + another modality", mixed)) if s]
    if not panels:
        warn(f"{stem}_{domain}: no {metric} rows")
        return []
    in_domain = {k[2] for k in table if k[0] == domain and k[3] == metric}
    for method in methods_in_order(table):
        if method not in in_domain:
            warn(f"{metric} {domain}: method {method} absent")
    methods = [m for m in methods_in_order(table) if m in in_domain]
    widths = [max(3, len(s)) for _, s in panels]
    fig, axes = plt.subplots(1, len(panels), figsize=(1.6 + 1.35 * sum(widths), 4.0), squeeze=False,
                             gridspec_kw={"width_ratios": widths})
    counts: List[int] = []
    for ax, (name, settings) in zip(axes[0], panels):
        drawn, tops = draw_panel(ax, table, domain, metric, settings, methods)
        counts += drawn
        ax.set_title(name, fontsize=11)
        ax.set_ylabel(ylabel)
        ax.set_xlabel("feedback setting")
        top = max(tops, default=0.0)
        ax.set_ylim(0.0, max(1.0, top) * 1.15 if metric == "exact_coverage" else max(top, 1e-3) * 1.18)
    seeds = sorted(set(counts))
    seed_text = (f"{seeds[0]}" if len(seeds) == 1 else f"{seeds[0]}–{seeds[-1]}") if seeds else "0"
    plural = "" if seed_text == "1" else "s"
    fig.suptitle(f"{title}: {DOMAIN_LABELS.get(domain, domain)} (mean ± SE over {seed_text} seed{plural})",
                 fontsize=12)
    fig.legend(handles=method_handles(methods), loc="lower center", ncol=min(5, len(methods)), frameon=False,
               bbox_to_anchor=(0.5, -0.01))
    fig.tight_layout(rect=(0, 0.08, 1, 0.95))
    return save(fig, out_dir, f"{stem}_{safe(domain)}")


def safe(name: str) -> str:
    """A file-name-safe version of a domain or cell name."""
    return re.sub(r"[^A-Za-z0-9._+-]", "_", name)


def save(fig: Any, out_dir: str, stem: str) -> List[str]:
    """Write the figure as PNG and deterministic SVG; returns both paths."""
    paths = [os.path.join(out_dir, stem + ".png"), os.path.join(out_dir, stem + ".svg")]
    save_figure(fig, paths[0], dpi=150, bbox_inches="tight", metadata={"Software": None})
    save_figure(fig, paths[1], bbox_inches="tight", metadata={"Date": None, "Creator": None})
    plt.close(fig)
    return paths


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


def layout_image(layout: str) -> Tuple[Any, List[Tuple[int, int, str]]]:
    """An RGB array of an ASCII layout and the (x, y, marker) list of goals, terminals and starts to overdraw."""
    rows = [r.rstrip(" ") for r in layout.rstrip("\n ").split("\n")]
    width = max((len(r) for r in rows), default=0)
    image = np.ones((len(rows), width, 3))
    marks: List[Tuple[int, int, str]] = []
    coloured = is_coloured(layout)
    for y, row in enumerate(rows):
        for x, ch in enumerate(row.ljust(width, ".")):
            if coloured and "A" <= ch <= "J":
                colour: Any = matplotlib.colors.to_rgb(COLOUR_PALETTE[ord(ch) - ord("A")])
                marks.append((x, y, "*"))
            elif ch in CELL_COLOURS:
                colour = CELL_COLOURS[ch]
            elif ch.isdigit():
                colour = matplotlib.colors.to_rgb(COLOUR_PALETTE[int(ch)])
            elif "A" <= ch <= "J":
                colour = matplotlib.colors.to_rgb(COLOUR_PALETTE[ord(ch) - ord("A")])
                marks.append((x, y, "*"))
            elif ch in START_MARKERS:
                colour = CELL_COLOURS["."]
                marks.append((x, y, START_MARKERS[ch]))
            else:
                colour = (0.8, 0.0, 0.8)  # unknown character: magenta, so that it shows
            image[y, x] = colour
    return image, marks


def regret_by_environment(run: Dict[str, Any]) -> Dict[int, float]:
    """{family index: HSCOT regret} from a run's train and held-out parts."""
    out: Dict[int, float] = {}
    for part in ("train", "heldout"):
        block = run.get(part) or {}
        for env, regret in zip(block.get("environments") or [], block.get("regret") or []):
            out[int(env)] = to_float(regret)
    return out


def draw_map_panel(ax: Any, index: int, layout: str, regret: float, selected: bool, heldout: bool,
                   high: bool, origin: Tuple[float, float]) -> None:
    """One environment of a teaching map, drawn at `origin` (x, y of its top-left cell) on the shared axes: the
    layout, its cell grid, its border and its title."""
    image, marks = layout_image(layout)
    h, w = image.shape[:2]
    x0, y0 = origin
    ax.imshow(image, interpolation="nearest", extent=(x0 - 0.5, x0 + w - 0.5, y0 + h - 0.5, y0 - 0.5))
    for x, y, marker in marks:
        ax.plot(x0 + x, y0 + y, marker=marker, color="black", markersize=4, linestyle="none")
    grid = [[(x0 - 0.5 + i, y0 - 0.5), (x0 - 0.5 + i, y0 + h - 0.5)] for i in range(1, w)]
    grid += [[(x0 - 0.5, y0 - 0.5 + j), (x0 + w - 0.5, y0 - 0.5 + j)] for j in range(1, h)]
    ax.add_collection(LineCollection(grid, colors="0.7", linewidths=0.3))
    colour, style = ("0.5", "solid")
    if selected:
        colour = SELECTED_COLOUR
    elif heldout:
        colour, style = HELDOUT_COLOUR, "dashed"
    elif high:
        colour = HIGH_COLOUR
    ax.add_patch(Rectangle((x0 - 0.5, y0 - 0.5), w, h, fill=False, edgecolor=colour, linestyle=style,
                           linewidth=3.0 if colour != "0.5" else 0.8))
    text = "n/a" if math.isnan(regret) else f"{regret:.3f}"
    ax.text(x0 + (w - 1) / 2, y0 - 0.9, f"{index}{' H' if heldout else ''}  r={text}", fontsize=7, ha="center",
            va="bottom", color="black" if not heldout else "#0b7c8a")


def map_legend(layouts: List[str], high_regret: float) -> List[Any]:
    """Legend entries: the three border kinds, then the cell kinds that occur in the layouts."""
    chars = set("".join(layouts))
    plain = set("".join(layout for layout in layouts if not is_coloured(layout)))
    terminals = {ch for layout in layouts if is_coloured(layout) for ch in layout if "A" <= ch <= "J"}
    handles = [Patch(facecolor="white", edgecolor=SELECTED_COLOUR, linewidth=2.5, label="selected by HSCOT"),
               Patch(facecolor="white", edgecolor=HELDOUT_COLOUR, linewidth=2.5, linestyle="dashed",
                     label="held out (H)"),
               Patch(facecolor="white", edgecolor=HIGH_COLOUR, linewidth=2.5,
                     label=f"training, regret > {high_regret:g}")]
    for ch, label in (("L", "lava"), ("G", "goal"), ("#", "wall")):
        if ch in (plain if ch == "G" else chars):
            handles.append(Patch(facecolor=CELL_COLOURS[ch], edgecolor="0.6", label=label))
    for k in range(10):
        if str(k) in chars or chr(ord("A") + k) in terminals:
            handles.append(Patch(facecolor=COLOUR_PALETTE[k], edgecolor="0.6", label=f"colour {k}"))
    if terminals:
        handles.append(Line2D([], [], marker="*", color="black", linestyle="none", label="terminal"))
    if chars & set(START_MARKERS):
        handles.append(Line2D([], [], marker=">", color="black", linestyle="none", label="start"))
    return handles


def map_figure(data: Dict[str, Any], seed: int, out_dir: str, high_regret: float) -> List[str]:
    """The teaching map of one cell and seed; returns the written files."""
    cell = str(data.get("cell", "?"))
    layouts = data.get("layouts") or []
    if not layouts or not any(layouts):
        warn(f"maps {cell} seed {seed}: no grid layouts")
        return []
    run = ((data.get("methods") or {}).get("hscot") or {}).get("result")
    if not isinstance(run, dict):
        warn(f"maps {cell} seed {seed}: no hscot result")
        return []
    regrets = regret_by_environment(run)
    used = {int(e) for e in run.get("environments_used") or []}
    heldout = {int(e) for e in data.get("heldout_environments") or []}
    # All panels on one axes (one image per layout at its own offset): 50 separate axes cost ten times more to draw.
    count = len(layouts)
    ncols = min(10, count)
    nrows = math.ceil(count / ncols)
    shapes = [layout_image(layout)[0].shape[:2] if layout else (0, 0) for layout in layouts]
    cell_h = max(hh for hh, _ in shapes) + 2.2  # room for the title
    cell_w = max(ww for _, ww in shapes) + 1.0
    fig, ax = plt.subplots(figsize=(1.45 * ncols, 1.6 * nrows + 0.9))
    for k in range(count):
        if not layouts[k]:
            continue
        r = regrets.get(k, math.nan)
        high = k not in heldout and not math.isnan(r) and r > high_regret
        draw_map_panel(ax, k, layouts[k], r, k in used, k in heldout, high,
                       ((k % ncols) * cell_w, (k // ncols) * cell_h + 1.5))
    ax.set_xlim(-1.0, ncols * cell_w - 0.5)
    ax.set_ylim(nrows * cell_h + 0.5, -0.5)
    ax.set_aspect("equal")
    ax.axis("off")
    values = [v for v in regrets.values() if not math.isnan(v)]
    mean = f"{sum(values) / len(values):.3f}" if values else "n/a"
    family = (data.get("config") or {}).get("family", "")
    fig.suptitle(f"HSCOT teaching map: {cell} ({family}), seed {seed}: {len(used)} environments used, "
                 f"mean regret over all environments = {mean}", fontsize=11)
    handles = map_legend(layouts, high_regret)
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 9), frameon=False, fontsize=9)
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.07, top=0.93)
    return save(fig, out_dir, f"maps_{safe(cell)}_seed{seed}")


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


def draw_map(path: str, seed: int, out_dir: str, high_regret: float) -> List[str]:
    """One teaching map from its result file (a figure job)."""
    data = load_json(path)
    return map_figure(data, seed, out_dir, high_regret) if data is not None else []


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
    parser.add_argument("--high-regret", type=float, default=0.1,
                        help="training environments above this HSCOT regret get a yellow border (default 0.1)")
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
    plt.rcParams.update({"svg.hashsalt": "hscot-report", "font.size": 10})
    table = read_summary(os.path.join(args.results, "summary.csv"))
    jobs: List[Tuple[Any, tuple]] = []
    for domain in sorted({k[0] for k in table}):
        for metric in METRICS:
            jobs.append((bar_figure, (table, domain, metric, out_dir)))
    for path, seed in teaching_maps(args.results, out_dir, args.seed, args.maps):
        jobs.append((draw_map, (path, seed, out_dir, args.high_regret)))
    written = run_jobs(jobs, args.jobs)
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
