"""The figure of the active-query benchmark (reads the active-queries.csv that `hscot queries benchmark` writes).

Usage: python3 -m hscot.plots.active FOLDER

Draws FOLDER/figures/active-queries.png and .svg: one panel per (respondent, modality), held-out regret of ŵ (mean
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
from typing import Dict, List, Optional, Tuple

from hscot.plots.output import save_figure, stop_on_signals

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    MPL_ERROR: Optional[str] = None
except Exception as error:  # pragma: no cover - depends on the machine
    MPL_ERROR = f"{type(error).__name__}: {error}"

STRATEGY_COLOURS = {"random": "tab:gray", "volume-removal": "tab:blue", "max-min": "tab:orange",
                    "hscot-estimate": "tab:green"}


def mean(values: List[float]) -> float:
    finite = [v for v in values if not math.isnan(v)]
    return sum(finite) / len(finite) if finite else float("nan")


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
    respondents = sorted({p[0] for p in panels}, key=[p[0] for p in panels].index)
    modalities = sorted({p[1] for p in panels}, key=[p[1] for p in panels].index)
    figure, axes = plt.subplots(len(respondents), len(modalities), squeeze=False, sharey=True,
                                figsize=(3.4 * len(modalities), 2.9 * len(respondents)))
    for i, respondent in enumerate(respondents):
        for j, modality in enumerate(modalities):
            ax = axes[i][j]
            for strategy in strategies:
                points = curves.get((respondent, modality, strategy))
                if not points:
                    continue
                xs = sorted(points)
                ax.plot(xs, [mean(points[x]) for x in xs], label=strategy,
                        color=STRATEGY_COLOURS.get(strategy, None), linewidth=1.5)
            cells = hscot.get((respondent, modality), {})
            if cells:
                atoms = mean([c[0] for c in cells.values()])
                ax.axvline(atoms, color="black", linestyle="--", linewidth=0.8)
                ax.plot([atoms], [mean([c[1] for c in cells.values()])], marker="*", color="black", markersize=9,
                        linestyle="none", label="HSCOT with w*")
                ax.plot([atoms], [mean([c[2] for c in cells.values()])], marker="x", color="tab:red", markersize=7,
                        linestyle="none", label="uniform at |D|")
            ax.set_yscale("symlog", linthresh=0.01)
            ax.set_title(f"{modality}, {respondent}", fontsize=9)
            if i == len(respondents) - 1:
                ax.set_xlabel("questions answered")
            if j == 0:
                ax.set_ylabel("held-out regret")
            ax.grid(True, linewidth=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    figure.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=8, frameon=False)
    figure.tight_layout(rect=(0, 0.06, 1, 1))
    out = os.path.join(folder, "figures")
    os.makedirs(out, exist_ok=True)
    for extension, metadata in (("png", {"Software": None}), ("svg", {"Date": None})):
        target = os.path.join(out, f"active-queries.{extension}")
        matplotlib.rcParams["svg.hashsalt"] = "hscot"
        save_figure(figure, target, dpi=130, metadata=metadata)
        print(target)
    plt.close(figure)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
