#!/usr/bin/python3
"""A family of FrozenLake-style lakes built in Python from Gymnasium-style P dicts, run as a cell (the people
profile, segments of at most 15 steps), its result written as `hscot run --out` does.

Usage: make_lake.py RESULTS_DIR     (needs the compiled module: PYTHONPATH=<build>/python)

Each lake is an N x N grid: S start, F frozen, H hole (a failure terminal), G goal (the goal terminal); moves are
deterministic (FrozenLake's is_slippery=False), entering a hole or the goal ends the episode. Features per state
entered: [hole, goal, frozen]; w* = (-1, 1, -0.05). The P dicts carry state labels (x, y) = (s mod N, s div N) and
cell kinds, so that the family's questions can be drawn and the holes shown as failures.
"""

import sys

import numpy as np

import hscot

LAKES = [
    ["SFFF", "FHFH", "FFFH", "HFFG"],  # Gymnasium's 4x4 map
    ["SFFH", "FFHF", "HFFF", "FFHG"],
    ["SFHF", "FFFF", "FHFH", "FFFG"],
    ["SFFF", "HHFF", "FFFH", "FHFG"],
    ["SFFF", "FFFF", "FHHF", "FFHG"],
    ["SHFF", "FFFH", "HFFF", "FFHG"],
]
MOVES = [(-1, 0), (0, 1), (1, 0), (0, -1)]  # FrozenLake's actions: left, down, right, up
TRUE_REWARD = np.array([-1.0, 1.0, -0.05])


def lake_mdp(rows, name):
    n = len(rows)
    cells = "".join(rows)
    P = {}
    for s in range(n * n):
        x, y = s % n, s // n
        P[s] = {}
        for a, (dx, dy) in enumerate(MOVES):
            if cells[s] in "HG":
                P[s][a] = [(1.0, s, 0.0, True)]
                continue
            nx, ny = min(max(x + dx, 0), n - 1), min(max(y + dy, 0), n - 1)
            t = ny * n + nx
            P[s][a] = [(1.0, t, 0.0, cells[t] in "HG")]
    features = np.array([[c == "H", c == "G", c in "SF"] for c in cells], dtype=float)
    labels = [(s % n, s // n) for s in range(n * n)]
    kinds = ["failure" if c == "H" else "goal" if c == "G" else "floor" for c in cells]
    start = np.array([1.0 if c == "S" else 0.0 for c in cells])
    return hscot.mdp_from_transition_dict(P, features, 0.95, start=start, name=name,
                                          action_names=["left", "down", "right", "up"],
                                          feature_names=["hole", "goal", "frozen"], labels=labels, kinds=kinds)


def main():
    out = sys.argv[1]
    family = hscot.EnvironmentFamily.from_mdps([lake_mdp(rows, "lake-%d" % i) for i, rows in enumerate(LAKES)],
                                               TRUE_REWARD, name="lake")
    hscot.run({"cell": {"name": "lake-people"}, "environment": {"family": family, "seed": 1, "heldout_fraction": 0.34},
               "feedback": {"modalities": ["comparison", "estop"], "trajs_per_state": 50, "max_horizon": 40,
                            "segment_length": 15, "total_budget": 2000},
               "teaching": {"methods": ["hscot"]}}, out=out)


if __name__ == "__main__":
    main()
