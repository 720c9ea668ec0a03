"""Figures of `hscot analyze` (reads only the JSON files the command writes).

Usage: python3 -m hscot.plots.analysis NAME DIR

NAME is the stem of DIR/NAME.json: volume, two-mdp, identifiability, budget-sweep, budget-sweep-reference, heatmap,
heatmap-reference, unlimited or layout-sweep. The figures are written beside it as DIR/NAME*.png.
"""

import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from hscot.plots import modalities as modality_table  # noqa: E402
from hscot.plots.output import save_figure, stop_on_signals  # noqa: E402

# Action order of the grid worlds: UP, DOWN, LEFT, RIGHT (dx, dy with y downwards).
ACTION_DELTAS = [(0, -1), (0, 1), (-1, 0), (1, 0)]


def load(directory, name):
    with open(os.path.join(directory, name + ".json"), encoding="utf-8") as f:
        return json.load(f)


def save(fig, directory, name):
    path = os.path.join(directory, name + ".png")
    save_figure(fig, path, dpi=130, bbox_inches="tight")
    plt.close(fig)
    return path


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
    circle = plt.Circle((0, 0), 1.0, fill=False, color="0.6", lw=0.6)
    ax.add_patch(circle)
    poly = feasible_arc(rows)
    if poly is not None:
        ax.fill(poly[:, 0], poly[:, 1], facecolor="gold", alpha=0.45, edgecolor="goldenrod",
                hatch="///" if hatch else None, lw=0.5)
    if lines:
        for v in rows:
            v = np.asarray(v, dtype=float)
            n = np.linalg.norm(v)
            if n == 0:
                continue
            t = np.array([-v[1], v[0]]) / n
            ax.plot([-t[0], t[0]], [-t[1], t[1]], color="tab:red", lw=0.8)
    if w_star is not None:
        ax.plot([w_star[0]], [w_star[1]], "ko", ms=3)
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=8)


def draw_grid(ax, width, height, colors, goal, states, title=None, fontsize=8):
    """Cells (feature 0 gray, feature 1 white), T on the terminal, one arrow per tied optimal action."""
    for c in range(width * height):
        x, y = c % width, c // width
        face = "0.65" if colors[c] == 0 else "white"
        ax.add_patch(plt.Rectangle((x, y), 1, 1, facecolor=face, edgecolor="black", lw=0.8))
        if goal[c]:
            ax.text(x + 0.5, y + 0.5, "T", ha="center", va="center", fontsize=fontsize, weight="bold")
    for s in states:
        if s.get("terminal"):
            continue
        cx, cy = s["x"] + 0.5, s["y"] + 0.5
        for a in s["optimal_actions"]:
            dx, dy = ACTION_DELTAS[a]
            ax.arrow(cx, cy, 0.28 * dx, 0.28 * dy, head_width=0.12, head_length=0.1, length_includes_head=True,
                     color="tab:blue", lw=0.8)
    ax.set_xlim(0, width)
    ax.set_ylim(height, 0)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=8)


def plot_two_mdp(directory, name):
    data = load(directory, name)
    w = data["true_reward"]
    fig, axes = plt.subplots(1, 4, figsize=(12, 3.2))
    for k, m in enumerate(data["members"]):
        g = m["grid"]
        draw_grid(axes[2 * k], g["width"], g["height"], g["colors"], g["goal"], g["states"],
                  title="%s (gray = [1,0], white = [0,1])" % m["name"])
        draw_region(axes[2 * k + 1], m["kept_rows"], w,
                    title="gBEC in %s\nG = %.4f, grid area %.4f" % (m["name"], m["volume"]["value"], m["grid_area"]))
    return [save(fig, directory, name)]


def plot_volume(directory, name):
    data = load(directory, name)
    cases = data["cases"]
    fig, ax = plt.subplots(figsize=(9, 0.28 * len(cases) + 1.5))
    labels = []
    for i, c in enumerate(cases):
        labels.append("%s (d=%d)" % (c["name"], c["d"]))
        for key, colour, off in (("sampling", "tab:orange", -0.15), ("hit_and_run", "tab:blue", 0.15)):
            e = c[key]
            if e["value"] is None or e["value"] <= 0:
                continue
            lo, hi = e["lower"], e["upper"]
            marker = "o" if e["status"] == "converged" else "x"
            ax.errorbar([e["value"]], [i + off], xerr=[[e["value"] - lo], [hi - e["value"]]], fmt=marker,
                        color=colour, ms=4, capsize=2, label=key.replace("_", "-") if i == 0 else None)
        if c["reference"] is not None:
            ax.plot([c["reference"]], [i], "k|", ms=10, label="exact" if i == 0 else None)
    ax.set_yticks(range(len(cases)))
    ax.set_yticklabels(labels, fontsize=7)
    ax.set_xscale("log")
    ax.invert_yaxis()
    ax.set_xlabel("G (fraction of the unit ball); x = not converged")
    ax.legend(fontsize=7, loc="lower left")
    ax.set_title("Volume estimators against exact values (95% intervals)", fontsize=9)
    return [save(fig, directory, name)]


def plot_budget_sweep(directory, name):
    data = load(directory, name)
    budgets = data["budgets"]
    fig, ax = plt.subplots(figsize=(6.5, 4))
    for m in data["modalities"]:
        cells = [c for c in data["cells"] if c["modality"] == m]
        mean = np.array([c["mean"] for c in cells])
        std = np.array([c["std"] for c in cells])
        colour = modality_table.colour(m)
        ax.plot(budgets, mean, "-o", color=colour, ms=3, label=modality_table.label(m))
        ax.fill_between(budgets, mean - std, mean + std, color=colour, alpha=0.18)
        if data["protocol"] == "reference" and "authors_mean" in cells[0]:
            ax.plot(budgets, [c["authors_mean"] for c in cells], "--", color=colour, lw=0.9)
    ax.set_xlabel("budget B (queries)")
    ax.set_ylabel("G(D) (fraction of the unit disk)")
    title = "Feasible-region volume vs budget (%s protocol, %d sets per point)" % (data["protocol"],
                                                                                 data["repetitions"])
    if data["protocol"] == "reference":
        title += "\ndashed: the authors' stored means"
    ax.set_title(title, fontsize=9)
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=8)
    return [save(fig, directory, name)]


def heat_panel(ax, panel, n, reps, w):
    counts = np.asarray(panel["counts"], dtype=float).reshape(n, n) / reps
    xs = np.linspace(-1, 1, n)
    xx, yy = np.meshgrid(xs, xs)
    counts[xx * xx + yy * yy > 1.0] = np.nan
    ax.imshow(counts, origin="lower", extent=(-1, 1, -1, 1), cmap="Blues", vmin=0, vmax=1, interpolation="nearest")
    ax.add_patch(plt.Circle((0, 0), 1.0, fill=False, color="0.5", lw=0.5))
    ax.plot([w[0]], [w[1]], "r*", ms=6)
    ax.set_xticks([])
    ax.set_yticks([])


def plot_heatmap(directory, name):
    data = load(directory, name)
    n, reps, w = data["resolution"], data["repetitions"], data["true_reward"]
    budgets, mods = data["budgets"], data["modalities"]
    panels = {(p["budget"], p["modality"]): p for p in data["panels"]}
    fig, axes = plt.subplots(len(budgets), len(mods), figsize=(2.2 * len(mods), 2.2 * len(budgets)), squeeze=False)
    for i, b in enumerate(budgets):
        for j, m in enumerate(mods):
            p = panels[(b, m)]
            heat_panel(axes[i][j], p, n, reps, w)
            axes[i][j].set_title("%s, B=%d (G=%.3f)" % (modality_table.label(m), b, p["mean_G"]), fontsize=7)
    fig.suptitle("Feasibility probability over %d random feedback sets (darker = feasible more often; * = w*)" % reps,
                 fontsize=9)
    out = [save(fig, directory, name)]
    if 5 in budgets:  # the paper's Fig. 2: B = 5
        fig, axes = plt.subplots(1, len(mods), figsize=(2.6 * len(mods), 2.8))
        for j, m in enumerate(mods):
            p = panels[(5, m)]
            heat_panel(axes[j], p, n, reps, w)
            axes[j].set_title("%s (B=5)" % modality_table.label(m), fontsize=8)
        out.append(save(fig, directory, name + "-b5"))
    return out


def plot_unlimited(directory, name):
    data = load(directory, name)
    chosen = [m for m in data["mdps"] if m["name"].startswith("two-mdp")][:2] or data["mdps"][:2]
    order = ["comparison", "correction", "demonstration", "estop"]
    fig, axes = plt.subplots(len(chosen), 4, figsize=(10, 2.7 * len(chosen)), squeeze=False)
    for i, m in enumerate(chosen):
        for j, region in enumerate(order):
            r = m["regions"][region]
            rows = r["rows"]
            if rows and len(rows[0]) == 2:
                draw_region(axes[i][j], rows, None, title="%s\n%s, G = %.4f" % (m["name"], modality_table.label(region),
                                                                                r["G"]["value"]))
            else:
                axes[i][j].axis("off")
    fig.suptitle("Unlimited-data feasible regions H_m (episodes of at most %d steps)" % data["horizon"], fontsize=9)
    return [save(fig, directory, name)]


def plot_layout_sweep(directory, name):
    data = load(directory, name)
    layouts = data["layouts"]
    w = data["true_reward"]
    cols = 20
    rows = int(math.ceil(len(layouts) / cols))
    out = []
    fig, axes = plt.subplots(rows, cols, figsize=(cols * 0.9, rows * 0.65), squeeze=False)
    for idx, ax in enumerate(axes.flat):
        if idx >= len(layouts):
            ax.axis("off")
            continue
        lay = layouts[idx]
        colors = [0 if r else 1 for r in lay["red"]]
        goal = [c == lay["terminal"] for c in range(6)]
        states = [{"x": s % 3, "y": s // 3, "terminal": s == lay["terminal"], "optimal_actions": a}
                  for s, a in enumerate(lay["optimal_actions"])]
        draw_grid(ax, 3, 2, colors, goal, states, fontsize=5)
    fig.suptitle("200 sampled 2x3 layouts (rows grouped by k gray cells) with every tied optimal action", fontsize=10)
    out.append(save(fig, directory, name + "-layouts"))
    fig, axes = plt.subplots(rows, cols, figsize=(cols * 0.8, rows * 0.8), squeeze=False)
    for idx, ax in enumerate(axes.flat):
        if idx >= len(layouts):
            ax.axis("off")
            continue
        draw_region(ax, layouts[idx]["kept_rows"], w, hatch=False)
    fig.suptitle("Feasible regions gBEC(D) of the layouts above (gold: feasible wedge; red: retained constraint lines)",
                 fontsize=10)
    out.append(save(fig, directory, name + "-regions"))
    fig, ax = plt.subplots(figsize=(6, 3.8))
    ks = sorted({lay["k"] for lay in layouts})
    ax.boxplot([[lay["grid_area"] for lay in layouts if lay["k"] == k] for k in ks], labels=[str(k) for k in ks])
    authors = data.get("authors", {}).get("grid_mean")
    if authors:
        ax.plot(range(1, len(authors) + 1), authors, "rx", label="authors' mean (their run)")
        ax.legend(fontsize=8)
    ax.set_xlabel("k (gray cells)")
    ax.set_ylabel("area (fraction of [-1,1]^2, 300x300 grid)")
    ax.set_title("gBEC area by number of gray cells (%d layouts)" % len(layouts), fontsize=9)
    out.append(save(fig, directory, name + "-box"))
    return out


def plot_identifiability(directory, name):
    data = load(directory, name)
    fams = data["families"]
    fig, axes = plt.subplots(1, len(fams), figsize=(4 * len(fams), 3), squeeze=False)
    for ax, f in zip(axes[0], fams):
        k = np.arange(len(f["trajectory_ranks"]))
        ax.bar(k - 0.2, f["trajectory_ranks"], width=0.4, label="rank V_k (trajectories)")
        ax.bar(k + 0.2, f["demonstration_ranks"], width=0.4, label="rank U_k (optimal demos)")
        ax.axhline(f["d"], color="k", lw=0.8, ls="--")
        ax.set_title("%s: d = %d" % (f["family"], f["d"]), fontsize=8)
        ax.set_xlabel("environment")
        ax.set_ylim(0, f["d"] + 0.8)
        ax.legend(fontsize=6, loc="lower right")
    return [save(fig, directory, name)]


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
