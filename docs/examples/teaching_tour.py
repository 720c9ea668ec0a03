"""A tour of the hscot Python module, notebook style: build a family, teach with HSCOT, learn, plot the region.

Run it (after scripts/install-python.sh, or with PYTHONPATH=build/release/python):
    /usr/bin/python3 docs/examples/teaching_tour.py [--out FOLDER]
It prints what each step produced and writes FOLDER/teaching_tour.png (default: the current folder).
Each "# %%" starts a cell, for editors that run scripts cell by cell.
"""

# %% Imports and options
import argparse
import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import hscot

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("."))
parser.add_argument("--seed", type=int, default=1337)
args = parser.parse_args()

# %% A family of MDPs sharing one reward: 12 GridWorlds of 5 x 5 cells in two colours, so that reward space is a
# plane and the feasible region of any feedback is a wedge we can draw.
family = hscot.gridworld_family(seed=args.seed, size=5, num_colors=2, num_layouts=12)
w_true = family.true_reward
print(f"{family}: w* = {np.round(w_true, 4)}")
print(family.layouts[0])

# %% Solve every member under w*, split into training and held-out environments.
solved = hscot.solve_family(family)
split = hscot.split_environments(len(family), heldout_fraction=0.25, seed=args.seed)
print(f"training {split.training}, held out {split.held_out}")

# %% Candidate feedback in the training environments: every optimal demonstration and 500 comparisons.
settings = hscot.feedback_settings({"modalities": ["demonstration", "comparison"], "trajs_per_state": 20,
                                   "total_budget": 500})
candidates = hscot.generate_candidates(family, solved, split.training, settings, seed=args.seed)
print(f"{candidates.total_atoms()} candidate atoms: {candidates.atom_counts}")

# %% The constraint universe U: the non-redundant constraints that all candidates together imply.
universe = hscot.build_universe(candidates)
print(f"|U| = {len(universe)} from {universe.counts['total']['raw_rows']} rows; "
      f"U_k sizes {[len(u) for u in universe.environment_elements]}")

# %% Teach: HSCOT covers U with few environments and few atoms; the uniform baseline draws as many atoms at random.
teaching = hscot.teach_hscot(candidates, universe)
uniform = hscot.teach_uniform(candidates, len(teaching), seed=args.seed)
for name, chosen in (("HSCOT", teaching), ("uniform", uniform)):
    coverage = hscot.measure_coverage(chosen, candidates, universe)
    print(f"{name}: |D| = {len(chosen)} in environments {chosen.environments_used}, "
          f"coverage of U {coverage.exact_fraction:.2f}")

# %% Learn a reward from each teaching set by max-margin LP and measure its regret on the held-out environments.
learned = {}
for name, chosen in (("HSCOT", teaching), ("uniform", uniform)):
    rows = hscot.teaching_rows(chosen, candidates)
    result = hscot.learn_reward(rows)
    regret = hscot.evaluate_regrets(family, solved, split.held_out, result.weights)
    region = hscot.cone_volume(rows)
    learned[name] = (rows, result)
    print(f"{name}: w-hat = {np.round(result.weights, 4)} ({result.status}), G(D) = {region.value:.5f}, "
          f"held-out regret {regret.mean_regret:.4f}")

# %% Plot the feasible region {w : D w >= 0} on the unit circle of reward directions.
fig, axes = plt.subplots(1, 2, figsize=(10, 5))
for ax, name in zip(axes, ("HSCOT", "uniform")):
    rows, result = learned[name]
    theta = np.linspace(0, 2 * math.pi, 721)
    ax.plot(np.cos(theta), np.sin(theta), color="0.8", lw=1)
    for start, end in hscot.feasible_arcs_2d(rows):
        arc = np.linspace(start, end, 200)
        ax.fill(np.r_[0, np.cos(arc), 0], np.r_[0, np.sin(arc), 0], color="tab:green", alpha=0.35,
                label="feasible rewards")
    for v in rows:  # each constraint w . v >= 0 is a half-plane through the origin
        normal = v / np.linalg.norm(v)
        edge = np.array([-normal[1], normal[0]])
        ax.plot([-edge[0], edge[0]], [-edge[1], edge[1]], color="0.5", lw=0.6)
    w_hat = result.weights / np.linalg.norm(result.weights) if np.any(result.weights) else result.weights
    ax.annotate("", xy=w_true, xytext=(0, 0), arrowprops=dict(color="black", width=1.5, headwidth=7))
    ax.annotate("", xy=w_hat, xytext=(0, 0), arrowprops=dict(color="tab:orange", width=1.0, headwidth=6))
    ax.plot([], [], color="black", label="true reward w*")
    ax.plot([], [], color="tab:orange", label="learned w-hat")
    ax.set_title(f"{name}: {len(rows)} constraints, G(D) = {hscot.cone_volume(rows).value:.4f}")
    ax.set_xlim(-1.1, 1.1)
    ax.set_ylim(-1.1, 1.1)
    ax.set_aspect("equal")
    ax.set_xlabel("w[colour 0]")
    ax.set_ylabel("w[colour 1]")
    ax.legend(loc="lower left", fontsize=8)
fig.tight_layout()
args.out.mkdir(parents=True, exist_ok=True)
figure = args.out / "teaching_tour.png"
fig.savefig(figure, dpi=120)
print(f"wrote {figure}")
