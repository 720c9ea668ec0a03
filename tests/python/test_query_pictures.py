"""The query pictures (hscot.plots.queries): one PNG and one SVG per query of a queries.json, deterministic, and
nothing written for a bad file. Pure Python: needs matplotlib, neither the compiled module nor the CLI."""

from __future__ import annotations

import importlib
import importlib.util
import json
import os
import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

import pytest

pytest.importorskip("matplotlib")


def load_module():
    """hscot.plots.queries from PYTHONPATH, else from the source tree beside this file."""
    try:
        return importlib.import_module("hscot.plots.queries")
    except ImportError:
        path = pathlib.Path(__file__).resolve().parents[2] / "python" / "hscot" / "plots" / "queries.py"
        spec = importlib.util.spec_from_file_location("hscot_plots_queries", path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        return module


queries = load_module()
# The folder holding the package `hscot` that was loaded, for `python -m` in a child process.
PACKAGE_ROOT = pathlib.Path(queries.__file__).resolve().parents[2]

WIDTH = HEIGHT = 4
WALLS = [(1, 1), (2, 1)]
GOAL = (3, 3)
MOVES = [(1, 0), (0, 1), (-1, 0), (0, -1)]  # right, down, left, up


def environment() -> dict:
    """A 4×4 grid with two walls, one goal, three colours and plain floor, four moves (states[s] = [x, y, colour,
    terminal, direction, kind, start])."""
    cells = [(x, y) for y in range(HEIGHT) for x in range(WIDTH) if (x, y) not in WALLS]
    index = {cell: s for s, cell in enumerate(cells)}
    colours = {(0, 0): 0, (1, 0): 0, (3, 0): 1, (0, 2): 2, (3, 3): 1}
    states = [[x, y, colours.get((x, y), -1), int((x, y) == GOAL), -1, "goal" if (x, y) == GOAL else "floor", 0]
              for x, y in cells]
    moves = [[-1] * 4 if (x, y) == GOAL else [index.get((x + dx, y + dy), index[(x, y)]) for dx, dy in MOVES]
             for x, y in cells]
    return {"environment": 3, "family_index": 3, "name": "grid[3]", "gamma": 0.9, "width": WIDTH, "height": HEIGHT,
            "states": states, "walls": [list(w) for w in WALLS], "action_names": ["right", "down", "left", "up"],
            "moves": moves, "mdp": {}}


def walk(env: dict, label: str, start: int, actions: list) -> dict:
    states = [start]
    for a in actions:
        states.append(env["moves"][states[-1]][a])
    return {"label": label, "states": states, "actions": actions}


def queries_document() -> dict:
    env = environment()
    right, down, left, up = range(4)
    a = walk(env, "A", 0, [right, right, right, down, down, down])
    # B goes back and forth over the top row, bumps into the top edge (a step that stays) and revisits cells.
    b = walk(env, "B", 0, [right, left, right, up, right, right, down, down, left, right, down])
    assert len(set(b["states"])) < len(b["states"]) - 1 and b["states"][3] == b["states"][4]
    rollout = walk(env, "rollout", 10, [right, up, up, up, right])
    return {
        "format": "hscot-queries", "version": 1, "export_id": "0123456789abcdef", "title": "test export",
        "source": {"kind": "result", "file": "seed_1.json", "cell": "grid", "seed": 1, "method": "hscot",
                   "config_hash": "0000000000000000"},
        "family": {"name": "grid", "kind": "gridworld", "seed": 1, "parameters": {}},
        "settings": {"estop_halt": "stay", "equal_answers": "pair", "demonstration_tie_rows": False},
        "feature_names": ["color 0", "color 1", "color 2"],
        "environments": [env],
        "queries": [
            {"id": "q01", "modality": "demonstration", "environment": 3, "prompt": "What would you do here?",
             "state": 7, "trajectories": [], "answer": {"kind": "action-or-path", "max_length": 30}},
            {"id": "q02", "modality": "comparison", "environment": 3, "prompt": "Which is better?",
             "trajectories": [a, b], "answer": {"kind": "choice", "choices": ["A", "B", "equal"]}},
            {"id": "q03", "modality": "estop", "environment": 3, "prompt": "Where would you stop this?",
             "trajectories": [rollout], "answer": {"kind": "stop", "first": 0, "last": 4, "never": True}},
            {"id": "q04", "modality": "correction", "environment": 3, "prompt": "Improve this",
             "trajectories": [walk(env, "rollout", 4, [left, down, down, right])],
             "answer": {"kind": "path", "start": 4, "max_length": 30}},
        ],
    }


def write_folder(folder: pathlib.Path, document=None, text=None) -> pathlib.Path:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "queries.json").write_text(text if text is not None else json.dumps(document or queries_document()))
    return folder


def run_module(folder: pathlib.Path) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=str(PACKAGE_ROOT), MPLBACKEND="Agg", PYTHONDONTWRITEBYTECODE="1")
    return subprocess.run([sys.executable, "-m", "hscot.plots.queries", str(folder)], env=env, capture_output=True,
                          text=True, timeout=300)


def png_size(path: pathlib.Path) -> tuple:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    assert data[12:16] == b"IHDR"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


def svg_texts(path: pathlib.Path) -> list:
    root = ElementTree.parse(path).getroot()
    assert root.tag.endswith("svg")
    return ["".join(node.itertext()).strip() for node in root.iter() if node.tag.endswith("text")]


def check_pictures(folder: pathlib.Path, document: dict) -> None:
    pictures = folder / "pictures"
    names = sorted(p.name for p in pictures.iterdir())
    ids = [q["id"] for q in document["queries"]]
    assert names == sorted([f"{i}.png" for i in ids] + [f"{i}.svg" for i in ids]), "stray or missing files"
    for query in document["queries"]:
        width, height = png_size(pictures / f"{query['id']}.png")
        assert 400 <= width <= 3000 and 300 <= height <= 3000, (query["id"], width, height)
        texts = svg_texts(pictures / f"{query['id']}.svg")
        joined = " ".join(texts)
        assert query["prompt"] in joined and query["id"] in joined
        for trajectory in query["trajectories"]:
            for t in range(len(trajectory["actions"])):  # step t reads t + 1, as on the answering page
                assert str(t + 1) in texts, f"{query['id']}: step {t} is not drawn as text"
        assert "color 1" in texts and "goal (the episode ends there)" in texts and "G" in texts
    comparison = svg_texts(pictures / "q02.svg")
    assert "A" in comparison and "B" in comparison
    # A has 6 steps and B 11: every number of both is there as its own label.
    assert sorted(int(text) for text in comparison if text.isdigit()) == sorted(list(range(1, 7)) + list(range(1, 12)))
    assert "stop before step 1–5" in " ".join(svg_texts(pictures / "q03.svg"))


def test_function_draws_every_query(tmp_path):
    document = queries_document()
    folder = write_folder(tmp_path / "export", document)
    written = queries.draw_query_pictures(folder)
    assert [p.name for p in written] == [f"q0{k}.{e}" for k in range(1, 5) for e in ("png", "svg")]
    assert all(p.parent == folder / "pictures" for p in written)
    check_pictures(folder, document)


def test_module_draws_every_query(tmp_path):
    document = queries_document()
    folder = write_folder(tmp_path / "export", document)
    done = run_module(folder)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == f"drew 4 query pictures in {folder / 'pictures'}"
    check_pictures(folder, document)


def test_same_input_gives_the_same_bytes(tmp_path):
    first = write_folder(tmp_path / "one")
    second = write_folder(tmp_path / "two")
    queries.draw_query_pictures(first)
    assert run_module(second).returncode == 0
    for name in ("q01", "q02", "q03", "q04"):
        assert (first / "pictures" / f"{name}.svg").read_bytes() == (second / "pictures" / f"{name}.svg").read_bytes()
        assert (first / "pictures" / f"{name}.png").read_bytes() == (second / "pictures" / f"{name}.png").read_bytes()
    # Drawing again over existing pictures leaves the same bytes and no temporary file.
    before = {p.name: p.read_bytes() for p in (first / "pictures").iterdir()}
    queries.draw_query_pictures(first)
    assert {p.name: p.read_bytes() for p in (first / "pictures").iterdir()} == before


def test_oriented_states_share_cells(tmp_path):
    document = queries_document()
    env = document["environments"][0]
    # Four facings per cell: states 4s..4s+3 share the cell of the plain state s.
    plain = env["states"]
    env["states"] = [[x, y, c, t, d] + rest for x, y, c, t, _, *rest in plain for d in range(4)]
    env["action_names"] = ["left", "right", "forward"]
    env["moves"] = [[-1] * 3] * len(env["states"])
    # Turn right and back at (0, 0), forward to (1, 0), turn right there.
    turn_and_go = {"label": "rollout", "states": [0, 1, 0, 4, 5], "actions": [1, 0, 2, 1]}
    document["queries"] = [
        {"id": "o1", "modality": "demonstration", "environment": 3, "prompt": "Here?", "state": 30,
         "trajectories": [], "answer": {"kind": "action-or-path", "max_length": 5}},
        {"id": "o2", "modality": "estop", "environment": 3, "prompt": "Stop?", "trajectories": [turn_and_go],
         "answer": {"kind": "stop", "first": 1, "last": 3, "never": False}}]
    folder = write_folder(tmp_path / "oriented", document)
    queries.draw_query_pictures(folder)
    texts = svg_texts(folder / "pictures" / "o2.svg")
    assert all(str(t) in texts for t in range(1, 5))
    assert "stop before step 2–4" in " ".join(texts)  # first 1, last 3: steps 1..3 read 2..4
    assert "step that stays in its cell" in texts


def order_document(count: int) -> dict:
    """An order question (modality "ranking", answer kind "order") of `count` trajectories from one start."""
    document = queries_document()
    env = document["environments"][0]
    right, down, left, up = range(4)
    walks = [[right, right, right, down, down, down], [down, down, right, right, right, down],
             [right, down, down, right, right, down], [down, down, down, right, right, right],
             [right, right, down, down, right, down]]
    labels = [chr(ord("A") + k) for k in range(count)]
    document["queries"] = [
        {"id": "r1", "modality": "ranking", "environment": 3, "prompt": "Put these in order, best first",
         "trajectories": [walk(env, label, 0, walks[k % len(walks)]) for k, label in enumerate(labels)],
         "answer": {"kind": "order", "labels": labels}}]
    return document


@pytest.mark.parametrize("count", [3, 5])
def test_order_query_draws_every_trajectory_in_its_colour(tmp_path, count):
    document = order_document(count)
    folder = write_folder(tmp_path / f"order{count}", document)
    written = queries.draw_query_pictures(folder)
    assert [p.name for p in written] == ["r1.png", "r1.svg"]
    width, height = png_size(folder / "pictures" / "r1.png")
    assert 400 <= width <= 3000 and 300 <= height <= 3000, (width, height)
    texts = svg_texts(folder / "pictures" / "r1.svg")
    joined = " ".join(texts)
    labels = document["queries"][0]["answer"]["labels"]
    assert "r1 · ranking · grid[3]" in texts  # the modality as given
    assert f"answer: an order of {', '.join(labels)}, each once, best first" in joined
    for label in labels:  # a panel caption and a legend entry per label
        assert label in texts and f"path {label}" in texts
    steps = sorted(int(text) for text in texts if text.isdigit())
    assert steps == sorted(n for traj in document["queries"][0]["trajectories"]
                           for n in range(1, len(traj["actions"]) + 1))
    svg = (folder / "pictures" / "r1.svg").read_text()
    for colour in queries.PATH_COLOURS[:count]:  # each trajectory in its own colour
        assert colour in svg
    if count > queries.PANELS_PER_ROW:  # wrapped onto a second row of panels
        three = write_folder(tmp_path / "order3", order_document(3))
        queries.draw_query_pictures(three)
        assert png_size(folder / "pictures" / "r1.png")[1] > png_size(three / "pictures" / "r1.png")[1]


def test_any_modality_is_drawn_by_its_answer_kind(tmp_path):
    document = queries_document()
    renamed = {"q01": "at-a-state", "q02": "pairwise", "q03": "halt", "q04": "fix"}
    for query in document["queries"]:
        query["modality"] = renamed[query["id"]]
    folder = write_folder(tmp_path / "renamed", document)
    queries.draw_query_pictures(folder)
    check_pictures(folder, document)  # drawn as before: A and B side by side, the E-stop's span
    for query in document["queries"]:
        assert f"{query['id']} · {query['modality']} · grid[3]" in svg_texts(folder / "pictures" /
                                                                          f"{query['id']}.svg")


def test_texts_are_taken_literally(tmp_path):
    document = queries_document()
    document["queries"][0]["prompt"] = "Worth $5 & <more> than $x^2$?"
    document["feature_names"][1] = "lava_$cost"
    folder = write_folder(tmp_path / "literal", document)
    queries.draw_query_pictures(folder)
    texts = svg_texts(folder / "pictures" / "q01.svg")
    assert "Worth $5 & <more> than $x^2$?" in texts and "lava_$cost" in texts


def bad_documents() -> dict:
    wrong_version = queries_document()
    wrong_version["version"] = 2
    wrong_format = queries_document()
    wrong_format["format"] = "hscot-answers"
    bad_state = queries_document()
    bad_state["queries"][1]["trajectories"][1]["states"][3] = 99
    duplicate = queries_document()
    duplicate["queries"][3]["id"] = "q01"
    lone_order = order_document(3)
    del lone_order["queries"][0]["trajectories"][1:]
    no_modality = queries_document()
    del no_modality["queries"][2]["modality"]
    full = json.dumps(queries_document())
    return {"wrong version": json.dumps(wrong_version), "wrong format": json.dumps(wrong_format),
            "state out of range": json.dumps(bad_state), "duplicate id": json.dumps(duplicate),
            "order of one trajectory": json.dumps(lone_order), "no modality": json.dumps(no_modality),
            "truncated": full[: len(full) // 2], "not an object": "[1, 2]"}


@pytest.mark.parametrize("case", list(bad_documents()))
def test_bad_file_fails_with_one_line_and_no_pictures(tmp_path, case):
    folder = write_folder(tmp_path / "bad", text=bad_documents()[case])
    done = run_module(folder)
    assert done.returncode == 2
    assert done.stdout == ""
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("queries: ") and "queries.json" in lines[0], done.stderr
    assert not (folder / "pictures").exists()
    with pytest.raises(queries.QueryFileError):
        queries.draw_query_pictures(folder)
    assert not (folder / "pictures").exists()


def test_missing_file_fails(tmp_path):
    done = run_module(tmp_path)
    assert done.returncode == 2 and "not found" in done.stderr and len(done.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "pictures").exists()
