"""Figures of `hscot analyze` (reads only the JSON files the command writes).

Usage: python3 -m hscot.plots.analysis NAME DIR

NAME is the stem of DIR/NAME.json: volume, two-mdp, identifiability, budget-sweep, budget-sweep-reference, heatmap,
heatmap-reference, unlimited or layout-sweep. The figures are written beside it as DIR/NAME*.png, with .pdf and .svg beside each (hscot.plots.style).
"""

import json
import math
import os
import sys

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Rectangle
from matplotlib.ticker import MaxNLocator

from hscot.plots import modalities as modality_table
from hscot.plots import style
from hscot.plots.output import stop_on_signals

# Action order of the grid worlds: UP, DOWN, LEFT, RIGHT (dx, dy with y downwards).
ACTION_DELTAS = [(0, -1), (0, 1), (-1, 0), (1, 0)]


def load(directory, name):
    with open(os.path.join(directory, name + ".json"), encoding="utf-8") as f:
        return json.load(f)


def save(fig, directory, name):
    """DIR/NAME.png (and .pdf, .svg beside it); returns the PNG's path."""
    return style.save(fig, directory, name)[0]


def feasible_arc(rows, samples=1441):
    """The feasible directions of a 2-D cone as a polygon (origin + arc), or None when empty."""
    rows = np.asarray(rows, dtype=float).reshape(-1, 2)
    theta = np.linspace(0.0, 2.0 * math.pi, samples, endpoint=False)
    dirs = np.stack([np.cos(theta), np.sin(theta)], axis=1)
    ok = np.all(dirs @ rows.T >= 0.0, axis=1) if len(rows) else np.ones(samples, dtype=bool)
    if not ok.any():
        return None
    if ok.all():
        return np.vstack([dirs, dirs[:1]])
    start = int(np.argmax(ok & ~np.roll(ok, 1)))
    idx = [(start + i) % samples for i in range(samples)]
    arc = [dirs[i] for i in idx if ok[i]]
    # The arc is contiguous: keep the leading run only.
    run = []
    for i in idx:
        if not ok[i]:
            break
        run.append(dirs[i])
    arc = run if run else arc
    return np.vstack([[0.0, 0.0], arc, [0.0, 0.0]])


def draw_region(ax, rows, w_star=None, lines=True, hatch=True, title=None, limit=1.05):
    circle = Circle((0, 0), 1.0, fill=False, color="0.6", lw=0.6)
    ax.add_patch(circle)
    poly = feasible_arc(rows)
    if poly is not None:
        ax.fill(poly[:, 0], poly[:, 1], facecolor=style.ORANGE, alpha=0.4, edgecolor=style.ORANGE,
                hatch="///" if hatch else None, lw=0.5)
    if lines:
        for v in rows:
            v = np.asarray(v, dtype=float)
            n = np.linalg.norm(v)
            if n == 0:
                continue
            t = np.array([-v[1], v[0]]) / n
            ax.plot([-t[0], t[0]], [-t[1], t[1]], color=style.VERMILLION, lw=0.8)
    if w_star is not None:
        ax.plot([w_star[0]], [w_star[1]], "ko", ms=3)
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=7)


def draw_grid(ax, width, height, colors, goal, states, title=None, fontsize=8):
    """Cells (feature 0 gray, feature 1 white), T on the terminal, one arrow per tied optimal action."""
    for c in range(width * height):
        x, y = c % width, c // width
        face = "0.65" if colors[c] == 0 else "white"
        ax.add_patch(Rectangle((x, y), 1, 1, facecolor=face, edgecolor="black", lw=0.8))
        if goal[c]:
            ax.text(x + 0.5, y + 0.5, "T", ha="center", va="center", fontsize=fontsize, weight="bold")
    for s in states:
        if s.get("terminal"):
            continue
        cx, cy = s["x"] + 0.5, s["y"] + 0.5
        for a in s["optimal_actions"]:
            dx, dy = ACTION_DELTAS[a]
            ax.arrow(cx, cy, 0.28 * dx, 0.28 * dy, head_width=0.12, head_length=0.1, length_includes_head=True,
                     color=style.BLUE, lw=0.8)
    ax.set_xlim(0, width)
    ax.set_ylim(height, 0)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=7)


def draw_two_mdp(data):
    w = data["true_reward"]
    fig, axes = style.figure(style.DOUBLE_COLUMN, 2.3, nrows=1, ncols=4)
    for k, m in enumerate(data["members"]):
        g = m["grid"]
        draw_grid(axes[2 * k], g["width"], g["height"], g["colors"], g["goal"], g["states"],
                  title="%s\n(grey = [1,0], white = [0,1])" % m["name"])
        draw_region(axes[2 * k + 1], m["kept_rows"], w,
                    title="gBEC in %s\nG = %s, grid area %s" % (m["name"], style.format_value(m["volume"]["value"],
                                                                                              floor=None),
                                                                 style.format_value(m["grid_area"], floor=None)))
    return [("", fig)]


def draw_volume(data):
    cases = data["cases"]
    fig, ax = style.figure(style.DOUBLE_COLUMN, 0.16 * len(cases) + 1.0, nrows=1, ncols=1)
    labels = []
    looks = {"sampling": style.Style(style.ORANGE, "s", "solid", ""),
             "hit_and_run": style.Style(style.BLUE, "o", "solid", "")}
    for i, c in enumerate(cases):
        labels.append("%s (d=%d)" % (c["name"], c["d"]))
        for key, off in (("sampling", -0.15), ("hit_and_run", 0.15)):
            e = c[key]
            if e["value"] is None or e["value"] <= 0:
                continue
            lo, hi = e["lower"], e["upper"]
            converged = e["status"] == "converged"
            line = ax.errorbar([e["value"]], [i + off], xerr=[[e["value"] - lo], [hi - e["value"]]],
                               fmt=looks[key].marker, color=looks[key].colour, ms=3,
                               mfc=looks[key].colour if converged else "white", capsize=1.5, lw=0.7)
            style.names(line.lines[0], key.replace("_", "-"))
        if c["reference"] is not None:
            style.names(ax.plot([c["reference"]], [i], "|", color=style.BLACK, ms=7)[0], "exact")
    ax.set_yticks(range(len(cases)))
    ax.set_yticklabels(labels, fontsize=6)
    ax.set_xscale("log")
    ax.invert_yaxis()
    ax.set_xlabel("G (fraction of the unit ball); open marker = not converged")
    ax.set_title("Volume estimators against exact values (95% intervals)")
    handles = [Line2D([], [], marker=looks[k].marker, color=looks[k].colour, linestyle="none", ms=3,
                      label=k.replace("_", "-")) for k in looks]
    handles.append(Line2D([], [], marker="|", color=style.BLACK, linestyle="none", ms=7, label="exact"))
    fig.canvas.draw()
    style.legend_below(fig, handles)
    return [("", fig)]


def draw_budget_sweep(data):
    budgets = data["budgets"]
    fig, ax = style.figure(style.SINGLE_COLUMN, 2.4, nrows=1, ncols=1)
    handles = []
    for m in data["modalities"]:
        cells = [c for c in data["cells"] if c["modality"] == m]
        mean = np.array([c["mean"] for c in cells])
        std = np.array([c["std"] for c in cells])
        look = modality_table.look(m)
        label = modality_table.label(m)
        style.names(ax.plot(budgets, mean, "-", marker=look.marker, color=look.colour, ms=3, label=label)[0], label)
        ax.fill_between(budgets, np.maximum(mean - std, 0), mean + std, color=look.colour, alpha=0.15, lw=0)
        if data["protocol"] == "reference" and "authors_mean" in cells[0]:
            ax.plot(budgets, [c["authors_mean"] for c in cells], "--", color=look.colour, lw=0.8)
        handles.append(Line2D([], [], marker=look.marker, color=look.colour, ms=3, label=label))
    ax.set_xlabel("budget B (queries)")
    ax.set_ylabel("G(D) (fraction of the unit disk)")
    title = "G(D) against budget (%s protocol,\n%d sets per point, band ± 1 std)" % (data["protocol"],
                                                                                   data["repetitions"])
    if data["protocol"] == "reference":
        title += "; dashed: the authors' means"
    ax.set_title(title)
    ax.set_ylim(bottom=0)
    ax.grid(True)
    fig.canvas.draw()
    style.legend_below(fig, handles)
    return [("", fig)]


def heat_panel(ax, panel, n, reps, w):
    counts = np.asarray(panel["counts"], dtype=float).reshape(n, n) / reps
    xs = np.linspace(-1, 1, n)
    xx, yy = np.meshgrid(xs, xs)
    counts[xx * xx + yy * yy > 1.0] = np.nan
    ax.imshow(counts, origin="lower", extent=(-1, 1, -1, 1), cmap="Blues", vmin=0, vmax=1, interpolation="nearest")
    ax.add_patch(Circle((0, 0), 1.0, fill=False, color="0.5", lw=0.5))
    ax.plot([w[0]], [w[1]], "*", color=style.VERMILLION, ms=5)
    ax.set_xticks([])
    ax.set_yticks([])


def draw_heatmap(data):
    n, reps, w = data["resolution"], data["repetitions"], data["true_reward"]
    budgets, mods = data["budgets"], data["modalities"]
    panels = {(p["budget"], p["modality"]): p for p in data["panels"]}
    side = min(1.6, style.DOUBLE_COLUMN / len(mods))
    fig, axes = style.figure(side * len(mods), side * len(budgets) + 0.5, nrows=len(budgets), ncols=len(mods),
                             squeeze=False)
    for i, b in enumerate(budgets):
        for j, m in enumerate(mods):
            p = panels[(b, m)]
            heat_panel(axes[i][j], p, n, reps, w)
            axes[i][j].set_title("%s, B=%d\nG = %s" % (modality_table.label(m), b,
                                                      style.format_value(p["mean_G"], floor=None)), fontsize=6)
    fig.suptitle("Feasibility probability over %d random feedback sets\n(darker = feasible more often; * = w*)" % reps)
    out = [("", fig)]
    if 5 in budgets:  # the paper's Fig. 2: B = 5
        fig, axes = style.figure(side * len(mods), side + 0.5, nrows=1, ncols=len(mods), squeeze=False)
        for j, m in enumerate(mods):
            heat_panel(axes[0][j], panels[(5, m)], n, reps, w)
            axes[0][j].set_title("%s (B=5)" % modality_table.label(m))
        out.append(("-b5", fig))
    return out


def draw_unlimited(data):
    chosen = [m for m in data["mdps"] if m["name"].startswith("two-mdp")][:2] or data["mdps"][:2]
    order = ["comparison", "correction", "demonstration", "estop"]
    fig, axes = style.figure(style.DOUBLE_COLUMN, 2.0 * len(chosen) + 0.3, nrows=len(chosen), ncols=4,
                             squeeze=False)
    for i, m in enumerate(chosen):
        for j, region in enumerate(order):
            r = m["regions"][region]
            rows = r["rows"]
            if rows and len(rows[0]) == 2:
                draw_region(axes[i][j], rows, None, title="%s\n%s, G = %s" % (
                    m["name"], modality_table.label(region), style.format_value(r["G"]["value"], floor=None)))
            else:
                axes[i][j].axis("off")
    fig.suptitle("Unlimited-data feasible regions H_m (episodes of at most %d steps)" % data["horizon"])
    return [("", fig)]


def draw_layout_sweep(data):
    layouts = data["layouts"]
    w = data["true_reward"]
    cols = 20
    rows = int(math.ceil(len(layouts) / cols))
    out = []
    fig, axes = style.figure(style.DOUBLE_COLUMN, rows * 0.26 + 0.4, nrows=rows, ncols=cols, squeeze=False)
    for idx, ax in enumerate(axes.flat):
        if idx >= len(layouts):
            ax.axis("off")
            continue
        lay = layouts[idx]
        colors = [0 if r else 1 for r in lay["red"]]
        goal = [c == lay["terminal"] for c in range(6)]
        states = [{"x": s % 3, "y": s // 3, "terminal": s == lay["terminal"], "optimal_actions": a}
                  for s, a in enumerate(lay["optimal_actions"])]
        draw_grid(ax, 3, 2, colors, goal, states, fontsize=3)
    fig.suptitle("%d sampled 2x3 layouts (rows grouped by k grey cells) with every tied optimal action" % len(layouts))
    out.append(("-layouts", fig))
    fig, axes = style.figure(style.DOUBLE_COLUMN, rows * 0.36 + 0.4, nrows=rows, ncols=cols, squeeze=False)
    for idx, ax in enumerate(axes.flat):
        if idx >= len(layouts):
            ax.axis("off")
            continue
        draw_region(ax, layouts[idx]["kept_rows"], w, hatch=False)
    fig.suptitle("Feasible regions gBEC(D) of the layouts above (orange: feasible wedge; vermillion: retained "
                 "constraint lines)")
    out.append(("-regions", fig))
    fig, ax = style.figure(style.SINGLE_COLUMN, 2.4, nrows=1, ncols=1)
    ks = sorted({lay["k"] for lay in layouts})
    ax.boxplot([[lay["grid_area"] for lay in layouts if lay["k"] == k] for k in ks], labels=[str(k) for k in ks])
    authors = data.get("authors", {}).get("grid_mean")
    ax.set_xlabel("k (grey cells)")
    ax.set_ylabel("area (fraction of [-1,1]²)")
    ax.set_title("gBEC area by number of grey cells (%d layouts)" % len(layouts))
    if authors:
        style.names(ax.plot(range(1, len(authors) + 1), authors, "x", color=style.VERMILLION)[0],
                    "authors' mean (their run)")
        fig.canvas.draw()
        style.legend_below(fig, [Line2D([], [], marker="x", color=style.VERMILLION, linestyle="none",
                                        label="authors' mean (their run)")])
    out.append(("-box", fig))
    return out


def spans(count, d):
    """How many environments a family needs to span R^d, in a few words."""
    power = "R" + str(d).translate(style.SUPERSCRIPTS)
    if count is None:
        return "never spans " + power
    return "spans %s with %d env%s" % (power, count, "" if count == 1 else "s")


def draw_identifiability(data):
    """Per family: the rank of every member's spans V_k and U_k (integers, against d), and how many environments
    the family needs to span R^d."""
    fams = data["families"]
    fig, axes = style.figure(min(style.DOUBLE_COLUMN, style.SINGLE_COLUMN * len(fams)), 2.3, nrows=1,
                             ncols=len(fams), squeeze=False)
    looks = {"trajectory_ranks": ("rank V_k (trajectories)", style.Style(style.BLUE, "o", "none", ""), -0.12),
             "demonstration_ranks": ("rank U_k (optimal demonstrations)", style.Style(style.VERMILLION, "x", "none", ""),
                                     0.12)}
    for ax, f in zip(axes[0], fams):
        for key, (label, look, offset) in looks.items():
            ranks = f[key]
            line, = ax.plot(np.arange(len(ranks)) + offset, ranks, linestyle="none", marker=look.marker,
                            color=look.colour, ms=3, mfc="none" if look.marker == "o" else look.colour, mew=0.8)
            style.names(line, label)
        style.names(ax.axhline(f["d"], color=style.GREY, lw=0.8, ls="--", zorder=0), "d (full rank)")
        ax.set_title("%s (d = %d)\nfamily of V_k: %s\nfamily of U_k: %s" % (
            f["family"], f["d"], spans(f.get("trajectory_envs_to_full"), f["d"]),
            spans(f.get("demonstration_envs_to_full"), f["d"])), fontsize=6.5)
        ax.set_xlabel("member k")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True, nbins=6))
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_xlim(-0.6, len(f["trajectory_ranks"]) - 0.4)
        ax.set_ylim(-0.2, f["d"] + 0.5)
        ax.grid(axis="y")
    axes[0][0].set_ylabel("rank")
    handles = [Line2D([], [], linestyle="none", marker=look.marker, color=look.colour, ms=3,
                      mfc="none" if look.marker == "o" else look.colour, mew=0.8, label=label)
               for label, look, _ in looks.values()]
    handles.append(Line2D([], [], color=style.GREY, lw=0.8, ls="--", label="d (full rank)"))
    fig.canvas.draw()
    style.legend_below(fig, handles)
    return [("", fig)]


def plotter(draw):
    """The plotter of DIR/NAME.json: draw its figures in the style, write each as DIR/NAME<suffix>.png/.pdf/.svg."""
    def plot(directory, name):
        with style.rc():
            return [save(fig, directory, name + suffix) for suffix, fig in draw(load(directory, name))]
    return plot


plot_two_mdp, plot_volume, plot_budget_sweep, plot_heatmap, plot_unlimited, plot_layout_sweep, plot_identifiability = (
    plotter(d) for d in (draw_two_mdp, draw_volume, draw_budget_sweep, draw_heatmap, draw_unlimited,
                         draw_layout_sweep, draw_identifiability))


PLOTTERS = [
    ("two-mdp", plot_two_mdp),
    ("volume", plot_volume),
    ("budget-sweep", plot_budget_sweep),
    ("heatmap", plot_heatmap),
    ("unlimited", plot_unlimited),
    ("layout-sweep", plot_layout_sweep),
    ("identifiability", plot_identifiability),
]


def main(argv):
    stop_on_signals()
    if len(argv) != 2:
        print("usage: python3 -m hscot.plots.analysis NAME DIR", file=sys.stderr)
        return 2
    name, directory = argv
    for prefix, plotter in PLOTTERS:
        if name == prefix or name.startswith(prefix + "-"):
            for path in plotter(directory, name):
                print(path)
            return 0
    print("hscot.plots.analysis: unknown analysis %r" % name, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
