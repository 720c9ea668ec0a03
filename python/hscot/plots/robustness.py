"""Figures and findings of the robustness experiment (reads only the summary.csv that `hscot report` writes).

Usage: python3 -m hscot.plots.robustness RESULTS_DIR [--out FIGURES_DIR] [--report FILE]

A robustness sweep (configs/robustness/) varies the teacher model and the learner of every cell; the report names
such a cell's setting "<modalities> @<teacher> / <learner>" (no "@" for the rational teacher; no "/" when the folder
uses one learner, read as max-margin). From RESULTS_DIR/summary.csv this draws, per domain,
  robustness_<domain>.png/.svg   held-out regret (top) and held-out EPIC (bottom) against the noise level, one
                                 column per modality; colour = learner, line style = teacher (HSCOT solid, k-fold
                                 HSCOT dashed, uniform dotted); bands are ± one standard error over seeds.
The noise axis runs from the noisiest Boltzmann teacher (β = 0.5) through β = ∞ (the rational teacher, also p = 0)
to the noisiest mistake teacher (p = 0.2). It also writes the findings as markdown (--report, default
RESULTS_DIR/robustness.md): which modality degrades first, which learner recovers, what k costs in atoms, and the
table of every noise level. Written files are listed on stdout, one per line. Exit status 0; 2 when RESULTS_DIR has no
summary.csv; 3 when matplotlib cannot be imported; 4 when the summary holds no robustness cell.
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import re
import sys
from typing import Any, Dict, List, Optional, Tuple

from hscot.plots import modalities as modality_table
from hscot.plots import style
from hscot.plots.output import stop_on_signals

try:
    from matplotlib.lines import Line2D

    MPL_ERROR: Optional[str] = None
except Exception as error:  # pragma: no cover - depends on the machine
    MPL_ERROR = f"{type(error).__name__}: {error}"

SETTING = re.compile(r"^(?P<modalities>[a-z+]+)(?: @(?P<teacher>\S+))?(?: / (?P<learner>\S+))?$")
METHOD_ORDER = ["hscot", "hscot-kfold", "uniform", "uniform-kfold"]
LEARNER_ORDER = ["max-margin", "soft-margin", "bayesian"]
METHOD_LABELS = {"hscot": "HSCOT", "hscot-kfold": "HSCOT k-fold", "uniform": "Uniform", "uniform-kfold": "Uniform (k-fold size)"}

Key = Tuple[str, str, str, str, str]  # domain, modality, teacher, learner, method


def noise_order(teacher: str) -> Optional[float]:
    """The place of a teacher on the noise axis: Boltzmann β from the left, rational at 0, mistake p to the right."""
    if teacher == "rational":
        return 0.0
    kind, _, value = teacher.partition(":")
    try:
        number = float(value)
    except ValueError:
        return None
    if kind == "boltzmann" and number > 0:
        return -1.0 / number  # β = 0.5 → −2, β = 10 → −0.1, β = ∞ → 0
    if kind == "mistake":
        return 10.0 * number  # p = 0.05 → 0.5, p = 0.2 → 2
    return None


def noise_label(teacher: str) -> str:
    if teacher == "rational":
        return "rational"
    kind, _, value = teacher.partition(":")
    return f"β = {value}" if kind == "boltzmann" else f"p = {value}"


def read_summary(folder: str) -> Dict[Key, Dict[str, Tuple[float, float, int]]]:
    """(domain, modality, teacher, learner, method) → metric → (mean, se, n), for single-modality robustness cells."""
    out: Dict[Key, Dict[str, Tuple[float, float, int]]] = {}
    with open(os.path.join(folder, "summary.csv"), newline="", encoding="utf-8") as handle:
        for row in csv.DictReader(handle):
            match = SETTING.match(row["setting"])
            if match is None or "+" in match.group("modalities"):
                continue
            teacher = match.group("teacher") or "rational"
            learner = match.group("learner") or "max-margin"
            if noise_order(teacher) is None:
                continue
            key = (row["domain"], match.group("modalities"), teacher, learner, row["method"])
            number = lambda text: float(text) if text not in ("", "nan") else math.nan
            out.setdefault(key, {})[row["metric"]] = (number(row["mean"]), number(row["se"]), int(row["n"] or 0))
    return out


def is_robustness(summary: Dict[Key, Dict[str, Tuple[float, float, int]]]) -> bool:
    teachers = {key[2] for key in summary}
    learners = {key[3] for key in summary}
    return len(teachers) > 1 or len(learners) > 1


def axes_values(summary, domain: str) -> Tuple[List[str], List[str], List[str], List[str]]:
    keys = [key for key in summary if key[0] == domain]
    teachers = sorted({key[2] for key in keys}, key=noise_order)
    modalities = modality_table.names(sorted({key[1] for key in keys}))
    modalities = [m for m in modalities if any(key[1] == m for key in keys)]
    learners = [l for l in LEARNER_ORDER if any(key[3] == l for key in keys)]
    learners += sorted({key[3] for key in keys} - set(learners))
    methods = [m for m in METHOD_ORDER if any(key[4] == m for key in keys)]
    methods += sorted({key[4] for key in keys} - set(methods))
    return teachers, modalities, learners, methods


def noisy_mean(summary, domain: str, modalities: List[str], teacher: str, learner: str,
               method: str) -> Tuple[float, float]:
    """The held-out regret at one noise level averaged over the modalities, and its standard error (the modalities'
    errors combined); NaN when a modality lacks the cell."""
    points = [summary.get((domain, m, teacher, learner, method), {}).get("heldout_regret") for m in modalities]
    if not points or any(p is None or math.isnan(p[0]) for p in points):
        return math.nan, math.nan
    se = [p[1] if not math.isnan(p[1]) else 0.0 for p in points]
    return sum(p[0] for p in points) / len(points), math.sqrt(sum(e * e for e in se)) / len(points)


def curve(ax, xs: List[int], means: List[float], errors: List[float], look: style.Style, label: str) -> None:
    """One series: its finite points joined (a missing level leaves no gap in the line), a ± SE band."""
    kept = [(x, m, e) for x, m, e in zip(xs, means, errors) if not math.isnan(m)]
    if not kept:
        return
    x, m, e = zip(*kept)
    line, = ax.plot(x, m, color=look.colour, linestyle=look.linestyle, marker=look.marker, markersize=3.2,
                    linewidth=1.3, label=label, zorder=3)
    style.names(line, label)
    ax.fill_between(x, [max(0.0, a - b) for a, b in zip(m, e)], [a + b for a, b in zip(m, e)], color=look.colour,
                    alpha=0.15, linewidth=0, zorder=2)


def noise_axis(ax, teachers: List[str], label: bool) -> None:
    ax.set_xticks(range(len(teachers)))
    ax.set_xticklabels([noise_label(t) for t in teachers], rotation=90)
    if label:
        ax.set_xlabel("teacher (Boltzmann β, mistake rate p)")
    if "rational" in teachers:
        ax.axvline(teachers.index("rational"), color="0.75", linewidth=0.6, zorder=1)
    ax.grid(axis="y")


def recovery_finding(summary, domain: str, teachers: List[str], modalities: List[str], learners: List[str],
                     methods: List[str]) -> str:
    """The learner with the lowest regret averaged over the noisy levels, for how many of the teachers."""
    noisy = [t for t in teachers if t != "rational"]
    best: Dict[str, int] = {}
    for method in methods:
        scores = {}
        for learner in learners:
            values = [noisy_mean(summary, domain, modalities, t, learner, method)[0] for t in noisy]
            values = [v for v in values if not math.isnan(v)]
            if values:
                scores[learner] = sum(values) / len(values)
        if scores:
            winner = min(scores, key=scores.get)
            best[winner] = best.get(winner, 0) + 1
    if not best:
        return "no noisy level"
    winner = max(best, key=best.get)
    return f"lowest regret under noise: {winner}, for {best[winner]} of {sum(best.values())} teachers"


def draw_learners(summary, domain: str) -> Any:
    """Which learner recovers: one panel per learner (a shared axis), one line per teacher in its method's colour,
    held-out regret (mean over the modalities) against the noise level."""
    teachers, modalities, learners, methods = axes_values(summary, domain)
    means = [noisy_mean(summary, domain, modalities, t, l, m)[0] for t in teachers for l in learners for m in methods]
    top = max([v for v in means if not math.isnan(v)] + [1.0])
    with style.rc():
        fig, axes = style.figure(style.DOUBLE_COLUMN, 2.3, nrows=1, ncols=len(learners), squeeze=False,
                                 sharey=True)
        style.set_display(fig, style.REGRET_FLOOR)
        xs = list(range(len(teachers)))
        for column, learner in enumerate(learners):
            ax = axes[0][column]
            for method in methods:
                points = [noisy_mean(summary, domain, modalities, t, learner, method) for t in teachers]
                curve(ax, xs, [p[0] for p in points], [p[1] for p in points], style.method_style(method),
                      METHOD_LABELS.get(method, method))
            noise_axis(ax, teachers, column == len(learners) // 2)
            ax.set_title(f"{learner} learner")
            if column == 0:
                ax.set_ylabel("held-out regret\n(mean of the modalities)")
                style.symlog_axis(ax, top)
        fig.suptitle(f"{domain}: teachers under noise, by learner "
                     f"({recovery_finding(summary, domain, teachers, modalities, learners, methods)})", y=1.03)
        handles = [Line2D([], [], color=style.method_style(m).colour, linestyle=style.method_style(m).linestyle,
                          marker=style.method_style(m).marker, markersize=3.2, linewidth=1.3,
                          label=METHOD_LABELS.get(m, m)) for m in methods]
        fig.canvas.draw()
        style.legend_below(fig, handles)
    return fig


def draw_modalities(summary, domain: str) -> Any:
    """Which modality degrades first: HSCOT with the max-margin learner, one line per modality."""
    teachers, modalities, _, _ = axes_values(summary, domain)
    with style.rc():
        fig, ax = style.figure(style.SINGLE_COLUMN, 2.3, nrows=1, ncols=1)
        style.set_display(fig, style.REGRET_FLOOR)
        xs = list(range(len(teachers)))
        top = 1.0
        for position, modality in enumerate(modalities):
            points = [summary.get((domain, modality, t, "max-margin", "hscot"), {}).get("heldout_regret")
                      for t in teachers]
            means = [p[0] if p else math.nan for p in points]
            top = max([top] + [m for m in means if not math.isnan(m)])
            look = modality_table.look(modality)
            curve(ax, xs, means, [p[1] if p and not math.isnan(p[1]) else 0.0 for p in points],
                  style.Style(look.colour, look.marker, "solid", ""), modality_table.label(modality))
        noise_axis(ax, teachers, True)
        style.symlog_axis(ax, top)
        ax.set_ylabel("held-out regret")
        ax.set_title(f"{domain}: HSCOT, max-margin learner")
        fig.canvas.draw()
        handles = [Line2D([], [], color=line.get_color(), marker=line.get_marker(), markersize=3.2,
                          label=line.get_label()) for line in ax.lines if hasattr(line, "hscot_entry")]
        style.legend_below(fig, handles, columns=4)
    return fig


def draw(summary, domain: str, out: str) -> List[str]:
    """robustness_<domain> (which learner recovers) and robustness_<domain>-modalities (which modality degrades
    first)."""
    written = style.save(draw_learners(summary, domain), out, f"robustness_{domain}")
    return written + style.save(draw_modalities(summary, domain), out, f"robustness_{domain}-modalities")


def value(summary, key: Key, metric: str) -> float:
    return summary.get(key, {}).get(metric, (math.nan, math.nan, 0))[0]


def markdown_text(text: str) -> str:
    """A name from the results (a family's) as literal Markdown, as the C++ report writes it (core/MarkdownText.hpp):
    & < > as entities, | and inline markup backslash-escaped, control characters as escapes."""
    out = []
    for c in text:
        if ord(c) < 0x20 or ord(c) == 0x7F:
            c = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}.get(c, f"\\x{ord(c):02x}")
            out.append(c.replace("\\", "\\\\"))
        elif c in "&<>":
            out.append({"&": "&amp;", "<": "&lt;", ">": "&gt;"}[c])
        elif c in "|\\`*_[]~$":
            out.append("\\" + c)
        else:
            out.append(c)
    return "".join(out)


def findings(summary) -> str:
    """The markdown findings: degradation by modality, the recovering learner, the cost of k, the full table."""
    lines = ["# Robustness: what noisy teachers do to teaching and learning", ""]
    for domain in sorted({key[0] for key in summary}):
        teachers, modalities, learners, methods = axes_values(summary, domain)
        lines += [f"## {markdown_text(domain)}", ""]
        noisy = [t for t in teachers if t != "rational"]
        # Degradation: held-out regret of HSCOT with the max-margin learner at the mildest level of each noise family
        # (the largest β, the smallest p), against the rational teacher's; the modality worst there degrades first.
        boltzmann = [t for t in noisy if t.startswith("boltzmann:")]
        mistakes = [t for t in noisy if t.startswith("mistake:")]
        mild = [t for t in (max(boltzmann, key=noise_order, default=None), min(mistakes, key=noise_order, default=None))
                if t is not None]
        lines.append("**Which modality degrades first** (HSCOT with the max-margin learner: mean held-out regret with "
                     "the rational teacher and at the mildest noise of each kind)")
        lines.append("")
        lines.append("| modality | rational | " + " | ".join(mild) + " |")
        lines.append("|---|---|" + "---|" * len(mild))
        worst: Dict[str, Tuple[str, float]] = {}
        for modality in modalities:
            base = value(summary, (domain, modality, "rational", "max-margin", "hscot"), "heldout_regret")
            cells = []
            for t in mild:
                v = value(summary, (domain, modality, t, "max-margin", "hscot"), "heldout_regret")
                cells.append(f"{v:.3f}")
                if not math.isnan(v) and (t not in worst or v > worst[t][1]):
                    worst[t] = (modality, v)
            lines.append(f"| {modality} | {base:.3f} | " + " | ".join(cells) + " |")
        lines.append("")
        lines.append("Degrades first: " + "; ".join(f"at {t}, {m} ({v:.3f})" for t, (m, v) in worst.items()) + ".")
        lines.append("")
        lines.append("**Which learner recovers** (mean held-out regret over the noisy levels, per teacher)")
        lines.append("")
        lines.append("| teacher | " + " | ".join(learners) + " |")
        lines.append("|---|" + "---|" * len(learners))
        for method in methods:
            cells = []
            for learner in learners:
                values = [value(summary, (domain, m, t, learner, method), "heldout_regret") for m in modalities
                          for t in noisy]
                values = [v for v in values if not math.isnan(v)]
                cells.append(f"{sum(values) / len(values):.3f}" if values else "–")
            lines.append(f"| {METHOD_LABELS.get(method, method)} | " + " | ".join(cells) + " |")
        lines.append("")
        if "hscot-kfold" in methods and "hscot" in methods:
            lines.append("**What k costs in atoms** (mean |D| of k-fold HSCOT against HSCOT's, max-margin)")
            lines.append("")
            for modality in modalities:
                a = [value(summary, (domain, modality, t, "max-margin", "hscot"), "atoms") for t in teachers]
                b = [value(summary, (domain, modality, t, "max-margin", "hscot-kfold"), "atoms") for t in teachers]
                a = [x for x in a if not math.isnan(x)]
                b = [x for x in b if not math.isnan(x)]
                if a and b:
                    lines.append(f"- {modality}: {sum(b) / len(b):.1f} atoms against {sum(a) / len(a):.1f} "
                                 f"(× {sum(b) / sum(a):.2f})")
            lines.append("")
        lines.append("**Held-out regret, mean ± se over seeds** (rows: modality, teacher; columns: method / learner)")
        lines.append("")
        columns = [(m, l) for m in methods for l in learners]
        lines.append("| modality | teacher | " + " | ".join(f"{METHOD_LABELS.get(m, m)} / {l}" for m, l in columns)
                     + " |")
        lines.append("|---|---|" + "---|" * len(columns))
        for modality in modalities:
            for teacher in teachers:
                row = []
                for m, l in columns:
                    entry = summary.get((domain, modality, teacher, l, m), {}).get("heldout_regret")
                    row.append(f"{entry[0]:.3f} ± {entry[1]:.3f}" if entry and not math.isnan(entry[0]) else "–")
                lines.append(f"| {modality} | {teacher} | " + " | ".join(row) + " |")
        lines.append("")
    return "\n".join(lines)


def main(argv: Optional[List[str]] = None) -> int:
    stop_on_signals()
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("--out", default=None, help="figures folder (default RESULTS/figures)")
    parser.add_argument("--report", default=None, help="findings file (default RESULTS/robustness.md)")
    args = parser.parse_args(argv)
    if not os.path.isfile(os.path.join(args.results, "summary.csv")):
        print(f"robustness: {args.results} has no summary.csv (run hscot report first)", file=sys.stderr)
        return 2
    summary = read_summary(args.results)
    if not is_robustness(summary):
        print(f"robustness: {args.results} holds no cell with another teacher or learner", file=sys.stderr)
        return 4
    report = args.report or os.path.join(args.results, "robustness.md")
    with open(report + ".tmp", "w", encoding="utf-8") as handle:
        handle.write(findings(summary))
    os.replace(report + ".tmp", report)
    print(report)
    if MPL_ERROR is not None:
        print(f"robustness: figures skipped, matplotlib cannot be imported ({MPL_ERROR})", file=sys.stderr)
        return 3
    out = args.out or os.path.join(args.results, "figures")
    os.makedirs(out, exist_ok=True)
    for domain in sorted({key[0] for key in summary}):
        for path in draw(summary, domain, out):
            print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
