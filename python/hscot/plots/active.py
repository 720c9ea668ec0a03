"""The figure of the active-query benchmark (reads the active-queries.csv that `hscot queries benchmark` writes).

Usage: python3 -m hscot.plots.active FOLDER

Draws FOLDER/figures/active-queries.png, .pdf and .svg: one panel per (respondent, modality), held-out regret of ŵ (mean
over seeds, symlog axis) against the number of questions answered, one line per strategy of `hscot queries next`;
the dashed vertical line is HSCOT's teaching-set size |D| with the true w* (mean over seeds) and the star its
held-out regret there, the cross uniform teaching's regret with |D| atoms. Written files are listed on stdout. Exit
status 0; 2 when FOLDER has no active-queries.csv; 3 when matplotlib cannot be imported.
"""

from __future__ import annotations

import csv
import math
import os
import sys
from collections import defaultdict
from typing import Any, Dict, List, Optional, Tuple

from hscot.plots import style
from hscot.plots.output import stop_on_signals

try:
    from matplotlib.lines import Line2D

    MPL_ERROR: Optional[str] = None
except Exception as error:  # pragma: no cover - depends on the machine
    MPL_ERROR = f"{type(error).__name__}: {error}"



def mean(values: List[float]) -> float:
    finite = [v for v in values if not math.isnan(v)]
    return sum(finite) / len(finite) if finite else float("nan")


def figure(curves, hscot, strategies: List[str], panels: List[Tuple[str, str]]) -> Any:
    """One panel per (respondent, modality): held-out regret against questions answered, a line per strategy; HSCOT
    with w* and uniform teaching at |D| as marks in their methods' colours."""
    respondents = sorted({p[0] for p in panels}, key=[p[0] for p in panels].index)
    modalities = sorted({p[1] for p in panels}, key=[p[1] for p in panels].index)
    with style.rc():
        fig, axes = style.figure(min(style.DOUBLE_COLUMN, 1.9 * len(modalities) + 0.5), 1.8 * len(respondents) + 0.4,
                                 nrows=len(respondents), ncols=len(modalities), squeeze=False, sharex=True,
                                 sharey=True)
        style.set_display(fig, style.REGRET_FLOOR)
        entries: Dict[str, Any] = {}
        top = 1.0
        for i, respondent in enumerate(respondents):
            for j, modality in enumerate(modalities):
                ax = axes[i][j]
                for strategy in strategies:
                    points = curves.get((respondent, modality, strategy))
                    if not points:
                        continue
                    xs = sorted(points)
                    look = style.strategy_style(strategy)
                    ys = [mean(points[x]) for x in xs]
                    top = max([top] + [y for y in ys if not math.isnan(y)])
                    style.names(ax.plot(xs, ys, color=look.colour, linestyle=look.linestyle, linewidth=1.2)[0],
                                strategy)
                    entries[strategy] = (look, False)
                cells = hscot.get((respondent, modality), {})
                if cells:
                    atoms = mean([c[0] for c in cells.values()])
                    ax.axvline(atoms, color=style.GREY, linestyle="--", linewidth=0.6)
                    for value, method, label in ((mean([c[1] for c in cells.values()]), "hscot", "HSCOT with w*"),
                                                 (mean([c[2] for c in cells.values()]), "uniform", "uniform at |D|")):
                        look = style.method_style(method)
                        style.names(ax.plot([atoms], [value], marker=look.marker, color=look.colour, markersize=4,
                                            linestyle="none")[0], label)
                        entries[label] = (look, True)
                ax.set_title(f"{modality}\n{respondent}")
                if i == len(respondents) - 1:
                    ax.set_xlabel("questions answered")
                if j == 0:
                    ax.set_ylabel("held-out regret")
                ax.grid(True)
        style.symlog_axis(axes[0][0], top)
        handles = [Line2D([], [], color=look.colour, linestyle="none" if mark else look.linestyle,
                          marker=look.marker if mark else "None", markersize=4, linewidth=1.2, label=label)
                   for label, (look, mark) in entries.items()]
        fig.canvas.draw()
        style.legend_below(fig, handles)
    return fig


def main(argv: List[str]) -> int:
    stop_on_signals()
    if len(argv) != 1:
        print("usage: python3 -m hscot.plots.active FOLDER", file=sys.stderr)
        return 2
    folder = argv[0]
    path = os.path.join(folder, "active-queries.csv")
    if not os.path.isfile(path):
        print(f"active: {path} does not exist", file=sys.stderr)
        return 2
    if MPL_ERROR:
        print(f"active: matplotlib is not available ({MPL_ERROR})", file=sys.stderr)
        return 3
    curves: Dict[Tuple[str, str, str], Dict[int, List[float]]] = defaultdict(lambda: defaultdict(list))
    hscot: Dict[Tuple[str, str], Dict[str, Tuple[float, float, float]]] = defaultdict(dict)
    strategies: List[str] = []
    panels: List[Tuple[str, str]] = []
    with open(path, newline="") as handle:
        for row in csv.DictReader(handle):
            panel = (row["respondent"], row["modality"])
            if panel not in panels:
                panels.append(panel)
            if row["strategy"] not in strategies:
                strategies.append(row["strategy"])
            curves[(panel[0], panel[1], row["strategy"])][int(row["questions"])].append(float(row["heldout_regret"]))
            hscot[panel][row["cell"] + "/" + row["seed"]] = (float(row["hscot_atoms"]),
                                                             float(row["hscot_heldout_regret"]),
                                                             float(row["uniform_heldout_regret"]))
    fig = figure(curves, hscot, strategies, panels)
    out = os.path.join(folder, "figures")
    os.makedirs(out, exist_ok=True)
    for target in style.save(fig, out, "active-queries"):
        print(target)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
