"""Cost curves of one cell (bench/CostCurveBench.cpp): time per stage and peak memory against each grown parameter.

Usage: python3 -m hscot.plots.costs BENCHMARK_JSON --out DIR

BENCHMARK_JSON is what `hscot_bench --benchmark_filter=CostCurve --benchmark_out=FILE` writes (Google Benchmark's JSON:
one entry per point, labelled "<modality>/<parameter>=<value>", the stage seconds and peak_mib as counters). Writes
  DIR/costs_<modality>.png/.pdf/.svg   one panel per parameter: seconds per stage (log–log) and peak memory,
                                      one legend below (each teacher's stage in its method's colour);
  DIR/costs.md                    per modality and parameter, the fitted growth exponent of every stage (least squares
                                  of log time on log value over the points where the stage takes ≥ 1 ms) and the
                                  stage that dominates at the smallest and the largest value.
Exit status 0; 2 for an unreadable file; 3 without matplotlib (costs.md is still written).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from typing import Any, Dict, List, Optional, Sequence, Tuple

from hscot.plots import style
from hscot.plots.output import stop_on_signals

try:
    from matplotlib.lines import Line2D
    from matplotlib.ticker import FuncFormatter, LogLocator, MaxNLocator, NullLocator
except ImportError:  # pragma: no cover - costs.md is still written
    pass

STAGES = ["candidates", "universe", "teach_hscot-implication", "teach_hscot", "teach_uniform", "teach_scot-largest",
          "teach_scot-random", "learn", "evaluate", "solve", "family"]
# The teachers' stages are their teaching alone; every run's learning and evaluation are "learning" and "evaluation".
STAGE_LABELS = {"candidates": "candidates (pools + atoms)", "universe": "universe", "teach_hscot": "HSCOT teaching",
                "teach_hscot-implication": "implication HSCOT teaching", "teach_uniform": "uniform × 10 teaching",
                "teach_scot-largest": "SCOT (largest) teaching", "teach_scot-random": "SCOT (random) teaching",
                "learn": "learning", "evaluate": "evaluation (all runs)", "solve": "solving", "family": "family"}
PARAMETER_LABELS = {"layouts": "layouts K", "side": "grid side N", "d": "feature dimension d",
                    "rollouts": "rollouts per state", "budget": "candidate budget"}
MIN_SECONDS = 1e-3  # stages below this at a point are left out of the fit (timer noise)

Points = Dict[Tuple[str, str], List[Dict[str, float]]]  # (modality, parameter) -> points sorted by value


def read_points(path: str) -> Points:
    """The benchmark file's points by (modality, parameter)."""
    with open(path, encoding="utf-8") as f:
        data = json.load(f)
    points: Points = {}
    for entry in data.get("benchmarks", []):
        label = entry.get("label", "")
        if "/" not in label or "=" not in label:
            continue
        modality, rest = label.split("/", 1)
        parameter, value = rest.split("=", 1)
        point = {k: float(v) for k, v in entry.items() if isinstance(v, (int, float))}
        point["value"] = float(value)
        points.setdefault((modality, parameter), []).append(point)
    for values in points.values():
        values.sort(key=lambda p: p["value"])
    return points


def exponent(points: List[Dict[str, float]], stage: str) -> Optional[float]:
    """The least-squares slope of log(seconds) on log(value); None with fewer than two usable points."""
    xs = [math.log(p["value"]) for p in points if p.get(stage, 0.0) >= MIN_SECONDS]
    ys = [math.log(p[stage]) for p in points if p.get(stage, 0.0) >= MIN_SECONDS]
    if len(xs) < 2 or max(xs) == min(xs):
        return None
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def dominant(point: Dict[str, float]) -> str:
    """The stage with the most seconds at a point."""
    return max(STAGES, key=lambda s: point.get(s, 0.0))


def table(points: Points) -> str:
    """costs.md: exponents and dominant stages."""
    shown = ["candidates", "universe", "teach_hscot-implication", "teach_hscot", "teach_uniform", "evaluate"]
    lines = ["# Cost curves: fitted growth exponents", "",
             "One cell on one thread, one parameter grown from the paper's point (bench/CostCurveBench.cpp). Each "
             "entry is the slope of log(seconds) on log(parameter) for that stage (blank: under 1 ms throughout). "
             "`peak` is the largest peak resident memory along the curve.", ""]
    header = ["modality", "parameter", "range"] + [STAGE_LABELS[s] for s in shown] + \
        ["total", "dominant at the small end", "dominant at the large end", "largest total (s)", "peak (MiB)"]
    lines.append("| " + " | ".join(header) + " |")
    lines.append("|" + "---|" * len(header))
    for (modality, parameter), values in sorted(points.items()):
        row = [modality, parameter, f"{values[0]['value']:g} → {values[-1]['value']:g}"]
        for stage in shown + ["total"]:
            e = exponent(values, stage)
            row.append("" if e is None else f"{e:.2f}")
        row += [STAGE_LABELS[dominant(values[0])], STAGE_LABELS[dominant(values[-1])],
                f"{values[-1].get('total', float('nan')):.2f}", f"{max(p.get('peak_mib', -1) for p in values):.0f}"]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines) + "\n"


# Each teacher's stage in its method's colour (hscot.plots.style); the stages every run shares in the colours no
# teacher of this figure uses, and the total in black.
SHARED_STAGES = {"candidates": style.Style(style.GREEN, "s", (0, (5, 1.5)), ""),
                 "universe": style.Style(style.PURPLE, "v", (0, (1.5, 1.5)), ""),
                 "learn": style.Style(style.GREY, "<", (0, (4, 1.5, 1, 1.5)), ""),
                 "evaluate": style.Style(style.GREY, ">", (0, (1, 1)), ""),
                 "solve": style.Style(style.GREY, "d", (0, (6, 2)), ""),
                 "family": style.Style(style.GREY, "p", (0, (2, 2)), ""),
                 "total": style.Style(style.BLACK, "o", "solid", "")}


def stage_style(stage: str) -> style.Style:
    if stage.startswith("teach_"):
        return style.method_style(stage[len("teach_"):])
    return SHARED_STAGES.get(stage, style.Style(style.GREY, "o", "solid", ""))


def stage_label(stage: str) -> str:
    return "total" if stage == "total" else STAGE_LABELS.get(stage, stage)


def figure(points: Points, modality: str) -> Any:
    """One modality's curves: per grown parameter, seconds per stage (log–log) over peak memory; one legend below."""
    parameters = [p for p in PARAMETER_LABELS if (modality, p) in points]
    with style.rc():
        fig, axes = style.figure(style.DOUBLE_COLUMN, 3.4, nrows=2, ncols=len(parameters), squeeze=False,
                                 gridspec_kw={"height_ratios": [3, 1], "hspace": 0.12}, sharex="col")
        shown: List[str] = []
        for col, parameter in enumerate(parameters):
            values = points[(modality, parameter)]
            ax = axes[0][col]
            xs = [p["value"] for p in values]
            for stage in STAGES + ["total"]:
                ys = [p.get(stage, 0.0) for p in values]
                if max(ys) < MIN_SECONDS:
                    continue
                look = stage_style(stage)
                line, = ax.plot(xs, [max(y, MIN_SECONDS / 2) for y in ys], marker=look.marker, markersize=2.6,
                                linestyle=look.linestyle, color=look.colour,
                                linewidth=1.8 if stage == "total" else 1.0, label=stage_label(stage))
                style.names(line, stage_label(stage))
                if stage not in shown:
                    shown.append(stage)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.grid(True, which="major")
            if col == 0:
                ax.set_ylabel("seconds (one thread)")
            mem = axes[1][col]
            line, = mem.plot(xs, [p.get("peak_mib", float("nan")) for p in values], marker="s", markersize=2.6,
                             color=style.GREY, linewidth=1.0)
            mem.set_xscale("log")
            mem.xaxis.set_major_locator(LogLocator(subs=(1.0,) if xs[-1] / xs[0] > 30 else (1.0, 3.0)))
            mem.xaxis.set_major_formatter(FuncFormatter(lambda v, _pos: style.compact(v)))
            mem.xaxis.set_minor_locator(NullLocator())
            mem.set_xlabel(PARAMETER_LABELS[parameter])
            mem.grid(True, which="major")
            mem.yaxis.set_major_locator(MaxNLocator(3))
            if col == 0:
                mem.set_ylabel("peak MiB")
        fig.suptitle(f"One cell's cost per stage, {modality}s (growth exponents: costs.md)", y=0.99)
        handles = [Line2D([], [], color=stage_style(s).colour, linestyle=stage_style(s).linestyle,
                          marker=stage_style(s).marker, markersize=2.6, linewidth=1.8 if s == "total" else 1.0,
                          label=stage_label(s)) for s in shown]
        fig.canvas.draw()
        style.legend_below(fig, handles, columns=4)
    return fig


def figures(points: Points, out_dir: str) -> List[str]:
    """costs_<modality>.png/.pdf/.svg."""
    written: List[str] = []
    for modality in sorted({m for m, _ in points}):
        written += style.save(figure(points, modality), out_dir, f"costs_{modality}")
    return written


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Draw the curves and write the exponent table."""
    stop_on_signals()
    parser = argparse.ArgumentParser(prog="python3 -m hscot.plots.costs", description=__doc__.split("\n")[0])
    parser.add_argument("benchmark_json", help="hscot_bench --benchmark_filter=CostCurve --benchmark_out=FILE")
    parser.add_argument("--out", required=True, help="where costs.md and the figures go")
    args = parser.parse_args(argv)
    try:
        points = read_points(args.benchmark_json)
    except (OSError, ValueError) as error:
        print(f"costs: {args.benchmark_json}: {error}", file=sys.stderr)
        return 2
    if not points:
        print(f"costs: {args.benchmark_json}: no CostCurve points", file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "costs.md"), "w", encoding="utf-8") as f:
        f.write(table(points))
    print(os.path.join(args.out, "costs.md"))
    try:
        written = figures(points, args.out)
    except ImportError as error:
        print(f"figures skipped: matplotlib is not available ({error})", file=sys.stderr)
        return 3
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
