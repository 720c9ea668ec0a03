#!/usr/bin/env python3
"""A small hand-written query export for the answering page: DIR/queries.json, DIR/design.json, DIR/index.html.

Usage: make_fixture.py DIR [--template src/queries/page/index.html]

The export has a 4x4 four-move grid (actions right, down, left, up; two walls; a goal) and a 3x3 oriented grid
(turn left, turn right, forward; the robot faces a direction, so four states share each cell), with questions of
every modality and every answer kind. index.html is filled from the template the way the exporter fills it: one
placeholder replaced by the queries.json text, the other by the listing of question kinds (QUESTION_KINDS), every
"<" written as "\\u003c".
"""

import argparse
import hashlib
import json
import sys
from pathlib import Path

PLACEHOLDER = "__HSCOT_QUERIES_JSON__"
KINDS_PLACEHOLDER = "__HSCOT_QUESTION_KINDS_JSON__"
# The listing of question kinds the exporter embeds (per modality: label, title, instructions, answer kind).
QUESTION_KINDS = {
    "demonstration": {
        "label": "Demo", "title": "What would you do",
        "instructions": "Show what the robot should do from where it is: choose one action, or \"Walk a path\" to "
                        "show several steps.",
        "answer": "action-or-path"},
    "comparison": {
        "label": "Comparison", "title": "Comparison",
        "instructions": "Two paths of the robot, A and B. Which is better? Choose \"Can't tell\" if you cannot "
                        "decide.",
        "answer": "choice"},
    "estop": {
        "label": "E-stop", "title": "Stop",
        "instructions": "The robot follows the numbered steps. Would you stop it, and before which step? Click a step "
                        "number, or \"Never stop it\" if the whole path is fine.",
        "answer": "stop"},
    "correction": {
        "label": "Correction", "title": "Correction",
        "instructions": "The robot's path is dashed. Show a better one from its start, step by step, or keep it as "
                        "it is.",
        "answer": "path"},
    "ranking": {
        "label": "Ranking", "title": "Ranking",
        "instructions": "Several paths of the robot. Put them in order, best first: drag a path in the list, use "
                        "its Move up / Move down buttons, or press its number and the arrow keys. Then press "
                        "\"Save this order\".",
        "answer": "order"},
}
DEFAULT_TEMPLATE = Path(__file__).resolve().parents[2] / "src" / "queries" / "page" / "index.html"


class Grid:
    """A grid environment in the queries.json layout: states [x, y, colour, terminal, direction] and moves."""

    def __init__(self, index, name, width, height, walls, colours, goals, oriented):
        self.index, self.name, self.width, self.height = index, name, width, height
        self.walls, self.oriented = set(walls), oriented
        self.states, self.ids = [], {}
        for y in range(height):
            for x in range(width):
                if (x, y) in self.walls:
                    continue
                for d in range(4) if oriented else [-1]:
                    self.ids[(x, y, d)] = len(self.states)
                    self.states.append([x, y, colours.get((x, y), -1), int((x, y) in goals), d])
        self.action_names = ["left", "right", "forward"] if oriented else ["right", "down", "left", "up"]
        self.moves = [self._moves(s) for s in range(len(self.states))]

    def free(self, x, y):
        return 0 <= x < self.width and 0 <= y < self.height and (x, y) not in self.walls

    def _moves(self, s):
        x, y, _, terminal, d = self.states[s]
        if terminal:
            return [-1] * len(self.action_names)
        steps = [(1, 0), (0, 1), (-1, 0), (0, -1)]  # right, down, left, up (also the facing directions)
        if self.oriented:
            dx, dy = steps[d]
            ahead = (x + dx, y + dy, d) if self.free(x + dx, y + dy) else (x, y, d)
            return [self.ids[(x, y, (d + 3) % 4)], self.ids[(x, y, (d + 1) % 4)], self.ids[ahead]]
        out = []
        for dx, dy in steps:
            out.append(self.ids[(x + dx, y + dy, -1)] if self.free(x + dx, y + dy) else s)
        return out

    def state(self, x, y, d=-1):
        return self.ids[(x, y, d)]

    def walk(self, start, actions):
        """The trajectory {states, actions} of taking actions from start along moves."""
        states = [start]
        for a in actions:
            states.append(self.moves[states[-1]][a])
        return {"states": states, "actions": list(actions)}

    def json(self):
        return {"environment": self.index, "family_index": self.index, "name": self.name, "gamma": 0.95,
                "width": self.width, "height": self.height, "states": self.states,
                "walls": [list(w) for w in sorted(self.walls)], "action_names": self.action_names,
                "moves": self.moves}


def build():
    """(queries.json, design.json) of the fixture."""
    grid = Grid(0, "fixture-grid[0]", 4, 4, walls=[(1, 1), (2, 1)],
                colours={(0, 1): 0, (1, 2): 1, (2, 3): 2, (3, 0): 3}, goals={(3, 0)}, oriented=False)
    turn = Grid(1, "fixture-oriented[0]", 3, 3, walls=[(1, 1)], colours={(0, 2): 1, (2, 2): 3}, goals={(2, 2)},
                oriented=True)
    R, D, L, U = 0, 1, 2, 3
    TL, TR, F = 0, 1, 2
    g = grid.state
    queries, answers = [], []

    def add(query, answer):
        query["id"] = "q%02d" % (len(queries) + 1)
        queries.append(query)
        answers.append(dict({"id": query["id"]}, **answer))

    def path_answer(env, start, actions):
        return {"path": env.walk(start, actions)}

    add({"modality": "demonstration", "environment": 0, "prompt": "What would you do here?", "state": g(0, 3),
         "trajectories": [], "answer": {"kind": "action-or-path", "max_length": 30}}, {"action": U})
    add({"modality": "comparison", "environment": 0, "prompt": "Which is better?",
         "trajectories": [dict(label="A", **grid.walk(g(0, 3), [U, U, U, R, R, R])),
                          dict(label="B", **grid.walk(g(0, 3), [R, R, R, U, U, U]))],
         "answer": {"kind": "choice", "choices": ["A", "B", "equal"]}}, {"choice": "A"})
    add({"modality": "estop", "environment": 0, "prompt": "Where would you stop this?",
         "trajectories": [dict(label="rollout", **grid.walk(g(0, 2), [R, R, D, R, U]))],
         "answer": {"kind": "stop", "first": 0, "last": 4, "never": True}}, {"stop": 2})
    add({"modality": "correction", "environment": 0, "prompt": "Improve this",
         "trajectories": [dict(label="rollout", **grid.walk(g(2, 2), [L, D, R]))],
         "answer": {"kind": "path", "start": g(2, 2), "max_length": 30}}, path_answer(grid, g(2, 2), [R, U, U]))
    add({"modality": "demonstration", "environment": 0, "prompt": "Show the way from here", "state": g(1, 3),
         "trajectories": [], "answer": {"kind": "action-or-path", "max_length": 30}},
        path_answer(grid, g(1, 3), [R, R, U, U, U]))
    add({"modality": "comparison", "environment": 0, "prompt": "Which is better?",
         "trajectories": [dict(label="A", **grid.walk(g(0, 0), [R, R, R])),
                          dict(label="B", **grid.walk(g(3, 3), [U, U, U]))],
         "answer": {"kind": "choice", "choices": ["A", "B", "equal"]}}, {"choice": "equal"})
    add({"modality": "estop", "environment": 0, "prompt": "Where would you stop this?",
         "trajectories": [dict(label="rollout", **grid.walk(g(3, 3), [U, U, U]))],
         "answer": {"kind": "stop", "first": 0, "last": 2, "never": True}}, {"stop": "never"})
    add({"modality": "correction", "environment": 0, "prompt": "Improve this",
         "trajectories": [dict(label="rollout", **grid.walk(g(3, 2), [U, U]))],
         "answer": {"kind": "path", "start": g(3, 2), "max_length": 30}}, {"keep": True})
    start = turn.state(0, 0, 0)
    add({"modality": "demonstration", "environment": 1, "prompt": "What would you do here?", "state": start,
         "trajectories": [], "answer": {"kind": "action-or-path", "max_length": 10}},
        path_answer(turn, start, [F, F, TR, F, F]))
    add({"modality": "estop", "environment": 1, "prompt": "Where would you stop this?",
         "trajectories": [dict(label="rollout", **turn.walk(turn.state(0, 0, 1), [F, F, TL, F, F]))],
         "answer": {"kind": "stop", "first": 1, "last": 4, "never": False}}, {"stop": 3})
    add({"modality": "correction", "environment": 1, "prompt": "Improve this",
         "trajectories": [dict(label="rollout", **turn.walk(turn.state(2, 0, 2), [F, TL, TL]))],
         "answer": {"kind": "path", "start": turn.state(2, 0, 2), "max_length": 10}},
        path_answer(turn, turn.state(2, 0, 2), [TL, TL, TR, F, F]))
    add({"modality": "ranking", "environment": 0, "prompt": "Put these in order, best first",
         "trajectories": [dict(label="A", **grid.walk(g(0, 3), [U, U, U, R, R, R])),
                          dict(label="B", **grid.walk(g(0, 3), [R, R, R, U, U, U])),
                          dict(label="C", **grid.walk(g(0, 3), [R, U, R, R, U, U]))],
         "answer": {"kind": "order", "labels": ["A", "B", "C"]}}, {"order": ["C", "A", "B"]})

    for q in queries:  # the key order of queries.json
        q.update({k: q.pop(k) for k in ["modality", "environment", "prompt", "state", "trajectories", "answer"]
                  if k in q})
    body = {
        "format": "hscot-queries", "version": 1, "export_id": "",
        "title": "Fixture: a 4\u00d74 grid and an oriented grid </script> (\u03b2 = 1)",
        "source": {"kind": "fixture", "file": "make_fixture.py"},
        "family": {"name": "fixture", "kind": "gridworld", "seed": 1, "parameters": {}},
        "settings": {"estop_halt": "stay", "equal_answers": "pair", "demonstration_tie_rows": False},
        "feature_names": ["color 0", "color 1", "color 2", "color 3"],
        "environments": [grid.json(), turn.json()],
        "queries": queries,
    }
    rest = dict(body)
    del rest["export_id"]
    body["export_id"] = hashlib.sha256(json.dumps(rest, sort_keys=True).encode()).hexdigest()[:16]
    design = {"format": "hscot-queries-design", "version": 1, "export_id": body["export_id"], "true_reward": None,
              "answers": answers}
    return body, design


def fill_template(template_text, queries_json_text, kinds_json_text):
    """The page: each placeholder (exactly once in the template) replaced by its JSON, with every "<" as "\\u003c"
    (the same string in JSON; no "</script>" or "<!--" reaches the HTML)."""
    for placeholder in (PLACEHOLDER, KINDS_PLACEHOLDER):
        if template_text.count(placeholder) != 1:
            raise ValueError("the template must contain %s exactly once" % placeholder)
    at = template_text.index(PLACEHOLDER)
    head, tail = template_text[:at], template_text[at + len(PLACEHOLDER):]
    kinds = kinds_json_text.replace("<", "\\u003c")
    head, tail = head.replace(KINDS_PLACEHOLDER, kinds), tail.replace(KINDS_PLACEHOLDER, kinds)
    return head + queries_json_text.replace("<", "\\u003c") + tail


def write_fixture(out_dir, template=DEFAULT_TEMPLATE):
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    (out / "pictures").mkdir(exist_ok=True)
    queries, design = build()
    text = json.dumps(queries, ensure_ascii=False)
    (out / "queries.json").write_text(json.dumps(queries, ensure_ascii=False, indent=2) + "\n", encoding="utf-8")
    (out / "design.json").write_text(json.dumps(design, indent=2) + "\n", encoding="utf-8")
    kinds = json.dumps(QUESTION_KINDS, ensure_ascii=False)
    page = fill_template(Path(template).read_text(encoding="utf-8"), text, kinds)
    (out / "index.html").write_text(page, encoding="utf-8")
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir")
    parser.add_argument("--template", default=str(DEFAULT_TEMPLATE))
    args = parser.parse_args()
    out = write_fixture(args.dir, args.template)
    print("wrote %s" % (out / "index.html"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
