"""Pictures of the queries of an export folder (reads only the queries.json that `hscot queries export` writes).

Usage: python3 -m hscot.plots.queries DIR

For every query of DIR/queries.json (format hscot-queries, version 1; docs/queries.md) this draws
  DIR/pictures/<id>.png and DIR/pictures/<id>.svg
in the answering page's conventions: the environment's grid (walls dark, each cell in its state's colour, and each
cell drawn as what it is: a goal outlined green with a "G", a failure terminal such as lava or a hole dark red and
striped with an "X", a passable hazard striped with a "!", a terminal of unknown meaning dashed with an "E"), the robot at the query's start (a triangle shows where it faces in
oriented worlds), the trajectories as arrows from cell centre to cell centre with their steps numbered from 1 (the
arrow from states[t] to states[t+1] reads t + 1; repeated moves are offset, a step that stays in its cell is a ring),
lettered trajectories (a choice between A and B, an order of A, B, C, ...) as panels side by side in their own
colours, an E-stop's stoppable steps in bold, the prompt as the title, the query id, its modality and the expected
answer below it, and a legend of the colours (named by feature_names) and of the panels' labels. What is drawn
follows the query's answer kind (answer.kind) and its trajectories, so any modality is drawn. The same input gives
the same bytes. Each file is written under a temporary name and renamed, so a failure leaves no half-written picture.
Prints "drew N query pictures in DIR/pictures". Exit status 0; 2 when queries.json is missing or invalid (one line
on stderr, no picture written); 3 when matplotlib cannot be imported; 1 when a picture cannot be written.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import pathlib
import re
import sys
import textwrap
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

from hscot.plots.output import save_figure, stop_on_signals

try:
    import matplotlib
    from matplotlib import patheffects
    from matplotlib.figure import Figure  # no pyplot: the figures never touch the caller's backend
    from matplotlib.patches import Circle, FancyArrowPatch, PathPatch, Polygon, Rectangle
    from matplotlib.path import Path

    MPL_ERROR: Optional[str] = None
except Exception as error:  # pragma: no cover - depends on the machine
    MPL_ERROR = f"{type(error).__name__}: {error}"

FORMAT, VERSION = "hscot-queries", 1
# Answer kinds (queries.json answer.kind) whose trajectories are lettered panels side by side: a choice between A
# and B, an order of A, B, C, ... Every other query shows its state or its one trajectory.
LETTERED_KINDS = ("choice", "order")
# The answering page's colours (src/queries/page/index.html), so that its pictures and these agree: the feature
# colours (index = color; larger indices take colour index mod 10, hatched), floor, walls, grid, the traces.
PALETTE = ["#E69F00", "#56B4E9", "#009E73", "#F0E442", "#0072B2", "#D55E00", "#CC79A7", "#8C6D46", "#A6D854",
           "#8E8E8E"]
FLOOR, WALL, GRID_LINE, BORDER = "#f4f2ec", "#34363b", "#c8c4b8", "#77736a"
# Cell kinds (queries.json states[s][5]), as the page draws them: failure terminals, goals, the rest by their letter.
FAILURE, FAILURE_EDGE, GOAL_EDGE = "#b2182b", "#67001f", "#00603d"
CELL_KINDS = ("goal", "failure", "hazard", "terminal", "floor")  # a cell's kind: the first of its states' in this order
KIND_LETTERS = {"goal": "G", "failure": "X", "hazard": "!", "terminal": "E"}
KIND_LABELS = {"goal": "goal (the episode ends there)", "failure": "failure: ends badly (lava, a hole)",
               "hazard": "hazard: passable, to avoid", "terminal": "end: the episode ends there"}
# Panel A (or the rollout), B, then any further ones (as the answering page's trace colours).
PATH_COLOURS = ["#1f4fd1", "#c2185b", "#2a7d2e", "#6a3d9a", "#b45309", "#0e7490", "#4d7c0f", "#9f1239"]
PANELS_PER_ROW = 3  # more panels than this wrap onto further rows
MUTED = "#9a9a9a"  # steps an E-stop cannot stop at
LEGEND_MARK = "#444444"
ARROW_HALO = [patheffects.Stroke(linewidth=4.2, foreground="white", alpha=0.85), patheffects.Normal()] \
    if MPL_ERROR is None else []
# The legend, in inches: a key, an estimate of a 7.5 pt DejaVu Sans character, the space between columns, a row.
LEGEND_FONT, LEGEND_KEY, LEGEND_CHAR, LEGEND_SPACING, LEGEND_ROW = 7.5, 0.28, 0.053, 0.25, 0.17
DIRECTIONS = [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)]  # right, down, left, up (rows grow downwards)
# Where the stays in one cell are drawn, relative to its centre: the diagonals first (arrows leave along the axes).
LOOP_SLOTS = [(0.25, -0.25), (0.25, 0.25), (-0.25, 0.25), (-0.25, -0.25), (0.3, 0.0), (0.0, 0.3), (-0.3, 0.0),
              (0.0, -0.3)]
ID_PATTERN = re.compile(r"[A-Za-z0-9_-][A-Za-z0-9._-]*")
DPI = 150
# A fixed hash salt for the SVG ids; SVG text kept as text (searchable, the step numbers readable by a program),
# in the DejaVu Sans matplotlib ships (its metrics place the labels) with a generic fallback for viewers.
RC = {"svg.hashsalt": "hscot", "svg.fonttype": "none", "font.family": "sans-serif", "font.sans-serif": ["DejaVu Sans"],
      "font.size": 9}

State = Tuple[int, int, int, int, int]  # x, y, colour, terminal, direction


class QueryFileError(ValueError):
    """queries.json is missing, unreadable or does not follow the hscot-queries format."""


# --- reading and checking queries.json ---------------------------------------------------------------------------

def _int(value: Any, where: str, low: Optional[int] = None, high: Optional[int] = None) -> int:
    """An integer field within [low, high] (bounds inclusive, None for open)."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise QueryFileError(f"{where}: expected an integer, got {json.dumps(value)[:40]}")
    if (low is not None and value < low) or (high is not None and value > high):
        span = f"{low if low is not None else '-inf'}..{high if high is not None else 'inf'}"
        raise QueryFileError(f"{where}: {value} is outside {span}")
    return value


def _list(value: Any, where: str) -> List[Any]:
    if not isinstance(value, list):
        raise QueryFileError(f"{where}: expected an array")
    return value


def _dict(value: Any, where: str) -> Dict[str, Any]:
    if not isinstance(value, dict):
        raise QueryFileError(f"{where}: expected an object")
    return value


def _str(value: Any, where: str) -> str:
    if not isinstance(value, str):
        raise QueryFileError(f"{where}: expected a string")
    return value


def _check_environment(env: Any, where: str, colours: int) -> Dict[str, Any]:
    env = _dict(env, where)
    width = _int(env.get("width"), f"{where}.width", 1, 1000)
    height = _int(env.get("height"), f"{where}.height", 1, 1000)
    states: List[State] = []
    kinds: List[str] = []
    for s, row in enumerate(_list(env.get("states"), f"{where}.states")):
        at = f"{where}.states[{s}]"
        if not isinstance(row, list) or len(row) not in (5, 7):
            raise QueryFileError(f"{at}: expected [x, y, color, terminal, direction, kind, start]")
        states.append((_int(row[0], f"{at}[0] (x)", 0, width - 1), _int(row[1], f"{at}[1] (y)", 0, height - 1),
                       _int(row[2], f"{at}[2] (color)", -1, max(colours - 1, -1)),
                       _int(row[3], f"{at}[3] (terminal)", 0, 1), _int(row[4], f"{at}[4] (direction)", -1, 3)))
        if len(row) == 7:
            if row[5] not in CELL_KINDS:
                raise QueryFileError(f"{at}[5] (kind): expected one of {', '.join(CELL_KINDS)}")
            _int(row[6], f"{at}[6] (start)", 0, 1)
            kinds.append(row[5])
        else:
            kinds.append("terminal" if row[3] else "floor")
    if not states:
        raise QueryFileError(f"{where}.states: empty")
    walls = set()
    for k, cell in enumerate(_list(env.get("walls", []), f"{where}.walls")):
        if not isinstance(cell, list) or len(cell) != 2:
            raise QueryFileError(f"{where}.walls[{k}]: expected [x, y]")
        walls.add((_int(cell[0], f"{where}.walls[{k}][0]", 0, width - 1),
                   _int(cell[1], f"{where}.walls[{k}][1]", 0, height - 1)))
    actions = [_str(a, f"{where}.action_names[{k}]")
               for k, a in enumerate(_list(env.get("action_names", []), f"{where}.action_names"))]
    name = env.get("name")
    return {"index": _int(env.get("environment"), f"{where}.environment", 0), "width": width, "height": height,
            "states": states, "kinds": kinds, "walls": walls, "action_names": actions,
            "name": name if isinstance(name, str) else f"environment {env.get('environment')}"}


def _check_trajectory(traj: Any, where: str, count: int) -> Dict[str, Any]:
    traj = _dict(traj, where)
    states = [_int(s, f"{where}.states[{t}]", 0, count - 1)
              for t, s in enumerate(_list(traj.get("states"), f"{where}.states"))]
    if not states:
        raise QueryFileError(f"{where}.states: empty")
    actions = _list(traj.get("actions", [None] * (len(states) - 1)), f"{where}.actions")
    if len(actions) != len(states) - 1:
        raise QueryFileError(f"{where}: {len(states)} states but {len(actions)} actions (expected one fewer)")
    label = traj.get("label")
    return {"label": label if isinstance(label, str) else "", "states": states, "actions": actions}


def _check_query(query: Any, where: str, environments: Dict[int, Dict[str, Any]]) -> Dict[str, Any]:
    query = _dict(query, where)
    qid = _str(query.get("id"), f"{where}.id")
    if not ID_PATTERN.fullmatch(qid) or len(qid) > 100:
        raise QueryFileError(f"{where}.id: {json.dumps(qid[:40])} is not a file name (letters, digits, '.', '_', "
                             "'-')")
    where = f"query {qid}"
    modality = _str(query.get("modality"), f"{where}: modality")
    if not modality:
        raise QueryFileError(f"{where}: empty modality")
    env_index = _int(query.get("environment"), f"{where}: environment", 0)
    if env_index not in environments:
        raise QueryFileError(f"{where}: environment {env_index} is not in environments")
    env = environments[env_index]
    count = len(env["states"])
    trajectories = [_check_trajectory(t, f"{where}: trajectories[{k}]", count)
                    for k, t in enumerate(_list(query.get("trajectories", []), f"{where}: trajectories"))]
    answer = query.get("answer", {})
    answer = answer if isinstance(answer, dict) else {}
    kind = answer.get("kind") if isinstance(answer.get("kind"), str) else ""
    checked = {"id": qid, "modality": modality, "kind": kind, "env": env,
               "prompt": _str(query.get("prompt", ""), f"{where}: prompt"), "trajectories": trajectories,
               "answer": answer}
    # Asked at a state (an action or a path from it), or about its trajectories.
    checked["at_state"] = kind == "action-or-path" or (kind not in LETTERED_KINDS and not trajectories and
                                                       "state" in query)
    if checked["at_state"]:
        checked["start"] = _int(query.get("state"), f"{where}: state", 0, count - 1)
    else:
        if not trajectories:
            raise QueryFileError(f"{where}: a {modality[:40]} query (answer kind {json.dumps(kind[:40])}) "
                                 "needs a trajectory")
        if kind in LETTERED_KINDS and len(trajectories) < 2:
            raise QueryFileError(f"{where}: a {modality[:40]} query (answer kind {json.dumps(kind)}) needs two "
                                 "trajectories or more")
        checked["start"] = trajectories[0]["states"][0]
    return checked


def read_queries(folder: Union[str, "os.PathLike[str]"]) -> Dict[str, Any]:
    """FOLDER/queries.json, checked: {'feature_names', 'environments' {index: env}, 'queries' [query]}."""
    path = os.path.join(os.fspath(folder), "queries.json")
    try:
        with open(path, encoding="utf-8") as handle:
            data = json.load(handle)
    except FileNotFoundError:
        raise QueryFileError(f"{path}: not found") from None
    except (OSError, UnicodeDecodeError) as error:
        raise QueryFileError(f"{path}: cannot be read ({error})") from None
    except ValueError as error:
        raise QueryFileError(f"{path}: not valid JSON ({error})") from None
    try:
        data = _dict(data, "top level")
        if data.get("format") != FORMAT:
            raise QueryFileError(f"format is {json.dumps(data.get('format'))[:40]}, expected \"{FORMAT}\"")
        if data.get("version") != VERSION or isinstance(data.get("version"), bool):
            raise QueryFileError(f"version is {json.dumps(data.get('version'))[:40]}, expected {VERSION}")
        names = [_str(n, f"feature_names[{k}]")
                 for k, n in enumerate(_list(data.get("feature_names"), "feature_names"))]
        environments: Dict[int, Dict[str, Any]] = {}
        for k, env in enumerate(_list(data.get("environments"), "environments")):
            checked = _check_environment(env, f"environments[{k}]", len(names))
            if checked["index"] in environments:
                raise QueryFileError(f"environments[{k}]: environment {checked['index']} appears twice")
            environments[checked["index"]] = checked
        queries = [_check_query(q, f"queries[{k}]", environments)
                   for k, q in enumerate(_list(data.get("queries"), "queries"))]
        seen = set()
        for query in queries:
            if query["id"] in seen:
                raise QueryFileError(f"query id {query['id']} appears twice")
            seen.add(query["id"])
    except QueryFileError as error:
        raise QueryFileError(f"{path}: {error}") from None
    return {"feature_names": names, "environments": environments, "queries": queries}


# --- drawing -------------------------------------------------------------------------------------------------------

def colour_of(index: int) -> str:
    """The fill of a cell of colour `index` (−1: plain floor; from 10 on the palette repeats, hatched)."""
    return FLOOR if index < 0 else PALETTE[index % len(PALETTE)]


def _cells(env: Dict[str, Any]) -> Dict[Tuple[int, int], Tuple[int, bool]]:
    """(x, y) -> (colour, terminal) of every cell holding a state (the first state's colour; terminal if any is)."""
    cells: Dict[Tuple[int, int], Tuple[int, bool]] = {}
    for x, y, colour, terminal, _ in env["states"]:
        old = cells.get((x, y))
        cells[(x, y)] = (old[0] if old else colour, bool(terminal) or (old is not None and old[1]))
    return cells


def _cell_kinds(env: Dict[str, Any]) -> Dict[Tuple[int, int], str]:
    """(x, y) -> what the cell is: the first of CELL_KINDS among its states' kinds."""
    out: Dict[Tuple[int, int], str] = {}
    for (x, y, _, _, _), kind in zip(env["states"], env["kinds"]):
        old = out.get((x, y))
        out[(x, y)] = kind if old is None or CELL_KINDS.index(kind) < CELL_KINDS.index(old) else old
    return out


def _square(x: float, y: float, half: float = 0.5) -> List[Tuple[float, float]]:
    return [(x - half, y - half), (x + half, y - half), (x + half, y + half), (x - half, y + half)]


def _squares(centres: List[Tuple[int, int]], half: float = 0.5) -> "Path":
    """One compound path of squares (one SVG element for many cells)."""
    vertices: List[Tuple[float, float]] = []
    for x, y in centres:
        vertices += _square(x, y, half) + [(x - half, y - half)]
    return Path(vertices, [Path.MOVETO, Path.LINETO, Path.LINETO, Path.LINETO, Path.CLOSEPOLY] * len(centres))


def _draw_grid(ax: Any, env: Dict[str, Any], cell_points: float) -> None:
    """Floor, colours, walls, grid lines and what each cell is (goal, failure, hazard, end: outlined and lettered)."""
    w, h = env["width"], env["height"]
    cells = _cells(env)
    kinds = _cell_kinds(env)
    groups: Dict[str, List[Tuple[int, int]]] = {}
    hatched: List[Tuple[int, int]] = []
    for y in range(h):
        for x in range(w):
            colour = cells.get((x, y), (-1, False))[0]
            wall = (x, y) in env["walls"] or (x, y) not in cells
            kind = kinds.get((x, y), "floor")
            face = WALL if wall else FAILURE if kind == "failure" else colour_of(colour)
            groups.setdefault(face, []).append((x, y))
            if not wall and (colour >= len(PALETTE) or kind in ("failure", "hazard")):
                hatched.append((x, y))
    for face, centres in groups.items():
        ax.add_artist(PathPatch(_squares(centres), facecolor=face, edgecolor="none", linewidth=0, zorder=1))
    if hatched:
        ax.add_artist(PathPatch(_squares(hatched), fill=False, edgecolor=(0, 0, 0, 0.35), linewidth=0,
                                hatch="////", zorder=1.2))
    lines = [((i - 0.5, -0.5), (i - 0.5, h - 0.5)) for i in range(1, w)]
    lines += [((-0.5, j - 0.5), (w - 0.5, j - 0.5)) for j in range(1, h)]
    if lines:
        grid = Path([p for line in lines for p in line], [Path.MOVETO, Path.LINETO] * len(lines))
        ax.add_artist(PathPatch(grid, fill=False, edgecolor=GRID_LINE, linewidth=0.6, zorder=1.5))
    size = max(5.0, min(10.0, 0.24 * cell_points))
    halo = [patheffects.withStroke(linewidth=2.5, foreground="white")]
    for kind, letter in KIND_LETTERS.items():
        marked = [c for c, k in sorted(kinds.items()) if k == kind and c not in env["walls"]]
        if not marked:
            continue
        edge = GOAL_EDGE if kind == "goal" else FAILURE_EDGE if kind in ("failure", "hazard") else "#111111"
        ax.add_artist(PathPatch(_squares(marked, 0.44), fill=False, edgecolor=edge,
                                linewidth=min(2.2, cell_points / 18.0), zorder=2,
                                linestyle="solid" if kind in ("goal", "failure") else "dashed"))
        for x, y in marked:
            ax.text(x + 0.24, y - 0.22, letter, ha="center", va="center", fontsize=size, fontweight="bold",
                    color=edge, zorder=2, path_effects=halo)
    ax.add_artist(Rectangle((-0.5, -0.5), w, h, fill=False, edgecolor=BORDER, linewidth=1.5, zorder=2))


def _pointer(ax: Any, x: float, y: float, direction: int, length: float, half_width: float, colour: str,
             zorder: float, edge: str = "black") -> None:
    """A triangle from (x, y) pointing along `direction` (its tip `length` away)."""
    dx, dy = DIRECTIONS[direction]
    base = 0.35 * length
    tip = (x + dx * length, y + dy * length)
    side = (x + dx * base - dy * half_width, y + dy * base + dx * half_width)
    other = (x + dx * base + dy * half_width, y + dy * base - dx * half_width)
    ax.add_artist(Polygon([tip, side, other], closed=True, facecolor=colour, edgecolor=edge, linewidth=0.8,
                          zorder=zorder))


def _draw_agent(ax: Any, state: State, cell_points: float) -> None:
    """The robot, as on the answering page: a white disc with a black triangle where it faces, else a black dot."""
    x, y, _, _, direction = state
    radius = 0.22
    ax.add_artist(Circle((x, y), radius, facecolor="white", edgecolor="#111111",
                         linewidth=min(2.2, cell_points / 20.0), zorder=6))
    if direction >= 0:
        dx, dy = DIRECTIONS[direction]
        tip = (x + dx * radius * 0.85, y + dy * radius * 0.85)
        side = (x - dx * radius * 0.4 - dy * radius * 0.6, y - dy * radius * 0.4 + dx * radius * 0.6)
        other = (x - dx * radius * 0.4 + dy * radius * 0.6, y - dy * radius * 0.4 - dx * radius * 0.6)
        ax.add_artist(Polygon([tip, side, other], closed=True, facecolor="#111111", edgecolor="none", zorder=6.1))
    else:
        ax.add_artist(Circle((x, y), radius * 0.36, facecolor="#111111", edgecolor="none", zorder=6.1))


class _Labels:
    """Step numbers placed so that they cover each other as little as possible (greedy, in cell units)."""

    def __init__(self, ax: Any, cell_points: float) -> None:
        self.ax = ax
        self.cell_points = cell_points
        self.size = max(6.0, min(8.5, 0.17 * cell_points))
        self.height = (self.size + 3.0) / cell_points  # text plus the box padding, in cells
        self.boxes: List[Tuple[float, float, float, float]] = []  # centre x, centre y, width, height
        self.obstacles: List[Tuple[float, float]] = []  # points of the arrows, which rings keep off

    def _choose(self, candidates: List[Tuple[float, float]], width: float, height: float,
                points: Sequence[Tuple[float, float]] = ()) -> Tuple[float, float]:
        """The first candidate that overlaps no placed box (nor covers one of `points`), else the least bad."""
        best, best_area = candidates[0], math.inf
        for cx, cy in candidates:
            area = sum(max(0.0, (width + bw) / 2 - abs(cx - bx)) * max(0.0, (height + bh) / 2 - abs(cy - by))
                       for bx, by, bw, bh in self.boxes)
            area += sum(0.01 for px, py in points if abs(cx - px) < width / 2 and abs(cy - py) < height / 2)
            if area == 0.0:
                return cx, cy
            if area < best_area:
                best, best_area = (cx, cy), area
        return best

    def ring(self, text: str, cell: Tuple[int, int], first_slot: int, colour: str, bold: bool,
             direction: int) -> None:
        """A step number in a ring in a corner of `cell`, with a pointer to the new facing when there is one."""
        radius = max(0.12, (0.3 * self.size * len(text) + 2.0) / self.cell_points)
        slots = LOOP_SLOTS[first_slot % len(LOOP_SLOTS):] + LOOP_SLOTS[:first_slot % len(LOOP_SLOTS)]
        reach = 0.44 - radius  # keep the ring inside its cell
        x, y = self._choose([(cell[0] + max(-reach, min(reach, ox)), cell[1] + max(-reach, min(reach, oy)))
                             for ox, oy in slots], 2 * radius, 2 * radius, self.obstacles)
        if direction >= 0:
            _pointer(self.ax, x, y, direction, radius + 0.1, 0.07, colour, 7.9, edge=colour)
        self.ax.add_artist(Circle((x, y), radius, facecolor="white", edgecolor=colour, linewidth=1.4, zorder=8))
        self.ax.text(x, y, text, ha="center", va="center", fontsize=self.size, color=colour,
                     fontweight="bold" if bold else "normal", zorder=8.1)
        self.boxes.append((x, y, 2 * radius, 2 * radius))

    def place(self, text: str, candidates: List[Tuple[float, float]], colour: str, bold: bool) -> None:
        """A step number in a rounded box at the best of `candidates`."""
        width = (0.62 * self.size * len(text) + 3.0) / self.cell_points
        x, y = self._choose(candidates, width, self.height)
        self.boxes.append((x, y, width, self.height))
        self.ax.text(x, y, text, ha="center", va="center", fontsize=self.size, color=colour,
                     fontweight="bold" if bold else "normal", zorder=8,
                     bbox={"boxstyle": "round,pad=0.15", "facecolor": "white", "edgecolor": colour,
                           "linewidth": 0.6, "alpha": 0.92})


def _draw_trajectory(ax: Any, env: Dict[str, Any], traj: Dict[str, Any], colour: str, labels: _Labels,
                     stoppable: Optional[Tuple[int, int]], cell_points: float) -> None:
    """The arrows of a trajectory with their step numbers (steps outside `stoppable` muted), rings for the steps
    that stay in their cell, and a square where it ends."""
    states = env["states"]
    cells = [(states[s][0], states[s][1]) for s in traj["states"]]
    moves = list(zip(cells[:-1], cells[1:]))
    directed: Dict[Tuple[Any, Any], int] = {}
    for move in moves:
        directed[move] = directed.get(move, 0) + 1
    small = cell_points < 36.0  # small cells: longer arrows, numbers beside them rather than on them
    gap = 0.14 if small else 0.22  # between an arrow's ends and the cell centres
    # Every arrow first (offset when a move repeats, or goes both ways), so that the rings can keep off them.
    used: Dict[Tuple[Any, Any], int] = {}
    arrows: Dict[int, Tuple[float, float, float, float, float, float]] = {}
    for t, (a, b) in enumerate(moves):
        if a == b:
            continue
        dx, dy = b[0] - a[0], b[1] - a[1]
        length = math.hypot(dx, dy)
        ux, uy = dx / length, dy / length
        nx, ny = -uy, ux  # to the right of travel (rows grow downwards)
        k = used.get((a, b), 0)
        used[(a, b)] = k + 1
        if directed.get((b, a), 0):
            offset = 0.09 + 0.11 * k  # both ways: each direction on its own side
        else:
            offset = (k - (directed[(a, b)] - 1) / 2) * 0.13
        offset = max(-0.4, min(0.4, offset))
        x0, y0 = a[0] + ux * gap + nx * offset, a[1] + uy * gap + ny * offset
        x1, y1 = b[0] - ux * gap + nx * offset, b[1] - uy * gap + ny * offset
        arrows[t] = (x0, y0, x1, y1, nx, ny)
        labels.obstacles += [(x0 + (x1 - x0) * f, y0 + (y1 - y0) * f) for f in (0.0, 0.25, 0.5, 0.75, 1.0)]
    head = max(6.0, min(12.0, 0.22 * cell_points))
    loops: Dict[Any, int] = {}
    for t, (a, b) in enumerate(moves):
        muted = stoppable is not None and not stoppable[0] <= t <= stoppable[1]
        tint = MUTED if muted else colour
        bold = stoppable is not None and not muted
        if t not in arrows:  # a step that stays in its cell (a turn, a bump, an absorbing state): a ring
            k = loops.get(a, 0)
            loops[a] = k + 1
            labels.ring(str(t + 1), a, k, tint, bold, states[traj["states"][t + 1]][4])
            continue
        x0, y0, x1, y1, nx, ny = arrows[t]
        ax.add_artist(FancyArrowPatch((x0, y0), (x1, y1), arrowstyle="-|>", mutation_scale=head, shrinkA=0,
                                      shrinkB=0, color=tint, linewidth=1.8, zorder=4 if muted else 4.5,
                                      path_effects=ARROW_HALO))
        mx, my = (x0 + x1) / 2, (y0 + y1) / 2
        hx, hy = (x1 - x0) / 2, (y1 - y0) / 2  # candidates along the arrow, then beside it
        on = [(mx + hx * f, my + hy * f) for f in (0.0, -0.5, 0.5, -0.9, 0.9)]
        beside = [(mx + nx * d + hx * f, my + ny * d + hy * f) for d in (-0.25, 0.25) for f in (0.0, -0.6, 0.6)]
        labels.place(str(t + 1), beside + on if small else on + beside, tint, bold)
    if len(cells) > 1:  # where the path ends
        end = cells[-1]
        ax.add_artist(Rectangle((end[0] - 0.08, end[1] - 0.08), 0.16, 0.16, facecolor=colour, edgecolor="white",
                                linewidth=0.8, zorder=5.5))


def _lettered(query: Dict[str, Any]) -> bool:
    """Whether the query's trajectories are panels side by side, each with its label: a choice between them, an
    order of them, or any other kind of answer about several trajectories."""
    return not query["at_state"] and (query["kind"] in LETTERED_KINDS or
                                      (query["kind"] not in ("stop", "path") and len(query["trajectories"]) > 1))


def _panels(query: Dict[str, Any]) -> List[Tuple[str, Optional[Dict[str, Any]]]]:
    """(caption, trajectory) of each panel: the start state, the one trajectory, or one panel per trajectory."""
    trajs = query["trajectories"]
    if query["at_state"]:
        return [("start", None)]
    if _lettered(query):
        return [(t["label"] or (chr(ord("A") + k) if k < 26 else str(k + 1)), t) for k, t in enumerate(trajs)]
    return [(trajs[0]["label"] or "rollout", trajs[0])]


def _answer_hint(query: Dict[str, Any]) -> str:
    answer, kind = query["answer"], query["kind"]
    limit = answer.get("max_length")
    upto = f" of up to {limit} steps" if isinstance(limit, int) else ""
    if kind == "action-or-path" or (not kind and query["at_state"]):
        actions = query["env"]["action_names"]
        named = f" ({', '.join(actions)})" if actions else ""
        return f"answer: an action{named} or a path{upto} from here"
    if kind == "choice":
        choices = answer.get("choices") or ["A", "B", "equal"]
        return "answer: " + " / ".join(str(c) for c in choices)
    if kind == "stop":
        span = _stop_span(query)
        never = ", or never" if answer.get("never", True) else ""
        return (f"answer: stop before step {span[0] + 1}–{span[1] + 1} (the robot stays where that step starts)"
                f"{never}")
    if kind == "path":
        return f"answer: keep the robot's path or give a better one{upto} from the start"
    if kind == "order":
        labels = answer.get("labels")
        if not (isinstance(labels, list) and labels and all(isinstance(x, str) for x in labels)):
            labels = [label for label, _ in _panels(query)]
        return f"answer: an order of {', '.join(labels)}, each once, best first"
    return f"answer kind: {kind}" if kind else "answer: as the answering page asks"


def _stop_span(query: Dict[str, Any]) -> Tuple[int, int]:
    steps = len(query["trajectories"][0]["states"]) - 1
    first, last = query["answer"].get("first", 0), query["answer"].get("last", steps - 1)
    ok = isinstance(first, int) and isinstance(last, int) and not isinstance(first, bool)
    return (first, last) if ok else (0, steps - 1)


def _legend_entries(env: Dict[str, Any], names: List[str], oriented: bool, stays: bool, paths: bool,
                    traces: Sequence[Tuple[str, str]] = ()) -> List[Tuple[str, str, str]]:
    """(kind, colour, label) of every legend entry: the colours that occur, walls, terminals, the marks, and the
    (label, colour) of each panel's trajectory in `traces`."""
    kinds = _cell_kinds(env)
    cells = _cells(env)
    entries = []
    # The colours cells show (a failure cell shows its kind instead of its feature's colour).
    for c in sorted({c for key, (c, _) in cells.items() if kinds.get(key) != "failure"}):
        label = "floor" if c < 0 else (names[c] if c < len(names) else f"colour {c}")
        entries.append(("hatched" if c >= len(PALETTE) else "cell", colour_of(c), label))
    if env["walls"]:
        entries.append(("cell", WALL, "wall"))
    present = set(_cell_kinds(env).values())
    for kind in KIND_LETTERS:
        if kind in present:
            entries.append(("kind-" + kind, FAILURE if kind == "failure" else "white", KIND_LABELS[kind]))
    entries.append(("robot-oriented", "white", "the robot (triangle: where it faces)") if oriented
                   else ("robot", "white", "the robot"))
    if paths:
        entries.append(("end", LEGEND_MARK, "end of the path"))
    if stays:
        entries.append(("ring", LEGEND_MARK, "step that stays in its cell"))
    entries += [("trace", colour, f"path {label}") for label, colour in traces]
    return entries


def _legend_layout(entries: List[Tuple[str, str, str]], width: float) -> Tuple[List[float], int]:
    """Column widths (inches) and row count of the most columns that fit `width`, filled row by row."""
    needs = [LEGEND_KEY + LEGEND_CHAR * len(label) + LEGEND_SPACING for _, _, label in entries]
    for columns in range(len(entries), 1, -1):
        widths = [max(needs[k::columns]) for k in range(columns)]
        if sum(widths) <= width:
            return widths, math.ceil(len(entries) / columns)
    return [max(needs)], len(entries)


def _draw_legend(fig: Any, entries: List[Tuple[str, str, str]], widths: List[float], fig_w: float, fig_h: float,
                 bottom: float) -> None:
    """The legend, drawn directly (inches as data units) below the panels."""
    rows = math.ceil(len(entries) / len(widths))
    height = rows * LEGEND_ROW
    ax = fig.add_axes((0.0, bottom / fig_h, 1.0, height / fig_h))
    ax.set_xlim(0.0, fig_w)
    ax.set_ylim(0.0, height)
    ax.set_axis_off()
    x0 = (fig_w - sum(widths) + LEGEND_SPACING) / 2
    for k, (kind, colour, label) in enumerate(entries):
        row, column = divmod(k, len(widths))
        x, y = x0 + sum(widths[:column]), height - (row + 0.5) * LEGEND_ROW
        key_x = x + 0.11
        if kind in ("cell", "hatched") or kind.startswith("kind-"):
            cell_kind = kind[len("kind-"):] if kind.startswith("kind-") else ""
            edge = (GOAL_EDGE if cell_kind == "goal" else FAILURE_EDGE if cell_kind in ("failure", "hazard")
                    else "#111111" if cell_kind else BORDER)
            ax.add_artist(Rectangle((x, y - 0.055), 0.22, 0.11, facecolor=colour, edgecolor=edge,
                                    linewidth=1.8 if cell_kind else 0.8,
                                    hatch="////" if kind == "hatched" or cell_kind in ("failure", "hazard") else None))
            if cell_kind:
                ax.text(key_x, y, KIND_LETTERS[cell_kind], ha="center", va="center", fontsize=6.5,
                        fontweight="bold", color="white" if cell_kind == "failure" else edge)
        elif kind.startswith("robot"):
            ax.add_artist(Circle((key_x, y), 0.065, facecolor=colour, edgecolor="#111111", linewidth=1.2))
            if kind == "robot-oriented":
                ax.add_artist(Polygon([(key_x + 0.045, y), (key_x - 0.025, y + 0.035), (key_x - 0.025, y - 0.035)],
                                      closed=True, facecolor="#111111", edgecolor="none"))
            else:
                ax.add_artist(Circle((key_x, y), 0.022, facecolor="#111111", edgecolor="none"))
        elif kind == "end":
            ax.add_artist(Rectangle((key_x - 0.035, y - 0.035), 0.07, 0.07, facecolor=colour, linewidth=0))
        elif kind == "trace":
            ax.add_artist(FancyArrowPatch((x, y), (x + 0.22, y), arrowstyle="-|>", mutation_scale=7.0, shrinkA=0,
                                          shrinkB=0, color=colour, linewidth=1.8))
        else:
            ax.add_artist(Circle((key_x, y), 0.06, facecolor="white", edgecolor=colour, linewidth=1.2))
        ax.text(x + LEGEND_KEY, y, label, ha="left", va="center", fontsize=LEGEND_FONT, parse_math=False)


def _wrap(text: str, width_in: float, points: float) -> List[str]:
    chars = max(20, int(width_in * 72.0 / (0.53 * points)))
    return textwrap.wrap(text, chars) or [""]


def _has_stays(env: Dict[str, Any], trajectories: List[Dict[str, Any]]) -> bool:
    """Whether some step of the trajectories stays in its cell."""
    states = env["states"]
    return any(states[p][:2] == states[q][:2] for t in trajectories for p, q in zip(t["states"], t["states"][1:]))


def draw_query(query: Dict[str, Any], names: List[str]) -> "Figure":
    """The figure of one checked query (see read_queries); its layout is computed in inches, no tight bbox."""
    env = query["env"]
    w, h = env["width"], env["height"]
    cell_in = max(0.3, min(0.75, 4.8 / max(w, h)))
    cell_points = cell_in * 72.0
    panels = _panels(query)
    lettered = _lettered(query)  # captions A, B, ... large, in the colour of their trajectory
    margin, gap, caption = 0.3, 0.4, 0.3 if lettered else 0.25
    # Panels side by side, PANELS_PER_ROW at most in a row; further rows below, the last one centred.
    columns = min(len(panels), PANELS_PER_ROW)
    panel_rows = math.ceil(len(panels) / columns)
    panels_w = columns * w * cell_in + (columns - 1) * gap
    row_step = caption + h * cell_in + gap  # from one row of panels to the next
    fig_w = max(4.2, panels_w + 2 * margin)
    title = _wrap(query["prompt"] or "(no prompt)", fig_w - 0.3, 12)
    meta = f"{query['id']} · {query['modality']} · {env['name']}"
    hint = _wrap(_answer_hint(query), fig_w - 0.3, 8.5)
    states = env["states"]
    drawn = [t for _, t in panels if t is not None]
    paths = [PATH_COLOURS[k % len(PATH_COLOURS)] for k in range(len(panels))]
    traces = [(label, paths[k]) for k, (label, _) in enumerate(panels)] if query["kind"] == "order" else []
    entries = _legend_entries(env, names, states[query["start"]][4] >= 0, _has_stays(env, drawn), bool(drawn),
                              traces)
    widths, rows = _legend_layout(entries, fig_w - 0.3)
    top = 0.12 + 0.24 * len(title) + 0.22 + 0.18 * len(hint) + 0.08
    legend_bottom = 0.08
    panels_bottom = legend_bottom + rows * LEGEND_ROW + 0.2
    fig_h = top + caption + h * cell_in + panels_bottom + (panel_rows - 1) * row_step
    fig = Figure(figsize=(fig_w, fig_h), dpi=DPI)
    y = fig_h - 0.12  # texts from the file are never read as mathtext ("$5" stays "$5")
    for line in title:
        fig.text(0.5, y / fig_h, line, ha="center", va="top", fontsize=12, fontweight="bold", parse_math=False)
        y -= 0.24
    fig.text(0.5, y / fig_h, meta, ha="center", va="top", fontsize=9, color="#444444", parse_math=False)
    y -= 0.22
    for line in hint:
        fig.text(0.5, y / fig_h, line, ha="center", va="top", fontsize=8.5, color="#444444", style="italic",
                 parse_math=False)
        y -= 0.18
    for k, (label, traj) in enumerate(panels):
        row, column = divmod(k, columns)
        in_row = min(columns, len(panels) - row * columns)
        left = (fig_w - (in_row * w * cell_in + (in_row - 1) * gap)) / 2
        x_in = left + column * (w * cell_in + gap)
        y_in = panels_bottom + (panel_rows - 1 - row) * row_step
        ax = fig.add_axes((x_in / fig_w, y_in / fig_h, w * cell_in / fig_w, h * cell_in / fig_h))
        ax.set_xlim(-0.5, w - 0.5)
        ax.set_ylim(h - 0.5, -0.5)
        ax.set_axis_off()
        _draw_grid(ax, env, cell_points)
        start = query["start"] if traj is None else traj["states"][0]
        if traj is not None:
            span = _stop_span(query) if query["kind"] == "stop" else None
            _draw_trajectory(ax, env, traj, paths[k], _Labels(ax, cell_points), span, cell_points)
        _draw_agent(ax, states[start], cell_points)
        # The caption as an annotation: an axes title would make matplotlib lay out the (hidden) tick labels.
        ax.annotate(label, (0.5, 1.0), xycoords="axes fraction", xytext=(0, 4), textcoords="offset points",
                    ha="center", va="bottom", fontsize=13 if lettered else 9.5, parse_math=False,
                    fontweight="bold" if lettered else "normal", color=paths[k] if traj is not None else "black")
    _draw_legend(fig, entries, widths, fig_w, fig_h, legend_bottom)
    return fig


def _save(fig: Any, path: pathlib.Path, kind: str) -> None:
    """Write one picture under a temporary name in its folder, then rename it into place."""
    metadata = {"Date": None, "Creator": None} if kind == "svg" else {"Software": None}
    options = {"pil_kwargs": {"compress_level": 3}} if kind == "png" else {}  # zlib's 6 costs 25% more, saves 15%
    save_figure(fig, path, format=kind, dpi=DPI, metadata=metadata, **options)


def draw_query_pictures(folder: Union[str, "os.PathLike[str]"]) -> List[pathlib.Path]:
    """Draw FOLDER/pictures/<id>.png and .svg for every query of FOLDER/queries.json; returns the written paths.

    Raises QueryFileError (a ValueError) for a missing or invalid queries.json, before any picture is written.
    """
    if MPL_ERROR is not None:
        raise ImportError(f"matplotlib is not available ({MPL_ERROR})")
    data = read_queries(folder)
    out = pathlib.Path(folder) / "pictures"
    out.mkdir(exist_ok=True)
    written: List[pathlib.Path] = []
    with matplotlib.rc_context(RC):
        for query in data["queries"]:
            fig = draw_query(query, data["feature_names"])
            for kind in ("png", "svg"):
                path = out / f"{query['id']}.{kind}"
                _save(fig, path, kind)
                written.append(path)
    return written


def one_line(text: str) -> str:
    """A message on one line (the CLI reports the last line of stderr)."""
    return " ".join(text.split())


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Draw the pictures of one export folder; see the module's docstring for the exit status."""
    stop_on_signals()
    parser = argparse.ArgumentParser(prog="python3 -m hscot.plots.queries", description=__doc__.split("\n")[0])
    parser.add_argument("folder", help="the export folder (queries.json; the pictures go to FOLDER/pictures)")
    args = parser.parse_args(argv)
    if MPL_ERROR is not None:
        print(f"queries: pictures skipped, matplotlib is not available ({MPL_ERROR})", file=sys.stderr)
        return 3
    try:
        written = draw_query_pictures(args.folder)
    except QueryFileError as error:
        print(f"queries: {one_line(str(error))}", file=sys.stderr)
        return 2
    except OSError as error:
        print(f"queries: cannot write the pictures ({one_line(str(error))})", file=sys.stderr)
        return 1
    print(f"drew {len(written) // 2} query pictures in {os.path.join(args.folder, 'pictures')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
