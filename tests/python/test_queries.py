"""Queries for people from Python (docs/queries.md): a teaching set exported as questions, its designed answers
learnt back to the cell's reward (the same LEARNED.json bytes as `hscot answers import`), simulated respondents, a
question pool asked in rounds, and bad input as HscotError with nothing written."""

from __future__ import annotations

import json
import pathlib
import subprocess
import tomllib

import pytest

import hscot

CONFIG = pathlib.Path(__file__).resolve().parent.parent / "data" / "queries" / "gridworld.toml"


@pytest.fixture(scope="module")
def planned(tmp_path_factory):
    """The config's cell run into a results folder and its HSCOT teaching set exported (no pictures)."""
    work = tmp_path_factory.mktemp("queries")
    hscot.run(CONFIG, out=work / "r", threads=2)
    result_file = work / "r" / "gridworld-queries" / "seed_3.json"
    lines = hscot.export_queries(result_file, work / "q", method="hscot", threads=2, pictures=False)
    assert any("queries.json" in line for line in lines), lines
    design = json.loads((work / "q" / "design.json").read_text())
    designed = {"format": "hscot-answers", "version": 1, "export_id": design["export_id"],
                "answers": design["answers"]}
    (work / "designed.json").write_text(json.dumps(designed))
    return work, json.loads(result_file.read_text())


def test_strategies():
    assert hscot.query_strategies() == ["random", "volume-removal", "max-min", "hscot-estimate", "verify"]


def test_designed_answers_teach_the_cells_reward(planned, cli):
    work, result = planned
    queries = json.loads((work / "q" / "queries.json").read_text())
    assert {q["modality"] for q in queries["queries"]} == {"demonstration", "comparison", "estop", "correction"}
    learned = hscot.import_answers(work / "q", work / "designed.json", work / "learned.json", threads=1)
    assert learned == json.loads((work / "learned.json").read_text())
    taught = result["methods"]["hscot"]["result"]
    assert learned["truth"]["heldout"]["mean_regret"] == 0
    assert learned["learner"]["weights"] == taught["learner"]["weights"]
    assert learned["truth"]["agreement"] == 1.0 and not learned["contradictory"]
    assert learned["cone_volume"]["value"] > 0
    # Python and the CLI write the same file (without G(D), the slow part of an import).
    hscot.import_answers(work / "q", work / "designed.json", work / "py.json", volume=False)
    subprocess.run([str(cli), "answers", "import", str(work / "q"), str(work / "designed.json"), "--out",
                    str(work / "cli.json"), "--no-volume"], check=True, capture_output=True)
    assert (work / "py.json").read_bytes() == (work / "cli.json").read_bytes()


def test_simulated_answers_follow_the_seed(planned, cli):
    work, _ = planned
    first = hscot.simulate_answers(work / "q", work / "sim1.json", teacher="mistake:0.5", seed=3)
    second = hscot.simulate_answers(work / "q", work / "sim2.json", teacher="mistake:0.5", seed=3)
    assert first == second == json.loads((work / "sim1.json").read_text())
    assert first["format"] == "hscot-answers" and first["answers"]
    subprocess.run([str(cli), "answers", "simulate", str(work / "q"), "--teacher", "mistake:0.5", "--seed", "3",
                    "--out", str(work / "sim3.json")], check=True, capture_output=True)
    assert (work / "sim1.json").read_bytes() == (work / "sim2.json").read_bytes() == (work / "sim3.json").read_bytes()


def test_a_question_pool_asked_in_rounds(planned):
    work, _ = planned
    pool = work / "pool"
    config = tomllib.loads(CONFIG.read_text())  # a config dict, as hscot.run takes
    hscot.export_queries(config, pool, method="candidates", threads=2, pictures=False)
    assert (pool / "candidates.json").is_file()
    for round_ in range(2):
        ids = hscot.next_queries(pool, batch=3, pictures=False)
        assert len(ids) == 3 == len(set(ids))
        sheet = hscot.simulate_answers(pool, work / f"round{round_}.json", seed=2)
        assert [a["id"] for a in sheet["answers"]] == ids
        learned = hscot.import_answers(pool, work / f"round{round_}.json", work / "pooled.json", volume=False)
        assert learned["answered"] == 3 * (round_ + 1) and "cone_volume" not in learned
    answered = [a["id"] for a in json.loads((pool / "answered.json").read_text())["answers"]]
    assert len(answered) == 6 == len(set(answered))

    # Errors leave the pool as it was.
    before = {f.name: f.read_bytes() for f in pool.iterdir() if f.is_file()}
    with pytest.raises(hscot.HscotError, match='unknown query strategy "best"'):
        hscot.next_queries(pool, strategy="best")
    with pytest.raises(hscot.HscotError, match='next_queries: learner: unknown learner "nope"'):
        hscot.next_queries(pool, learner="nope")
    with pytest.raises(hscot.HscotError, match="answered in an earlier round"):
        hscot.import_answers(pool, work / "round1.json", work / "bad.json", volume=False)
    # The pool's last batch has an export id of its own: its answers are not for the teaching set's folder.
    with pytest.raises(hscot.HscotError, match="are for export"):
        hscot.import_answers(work / "q", work / "round1.json", work / "bad.json", volume=False)
    assert {f.name: f.read_bytes() for f in pool.iterdir() if f.is_file()} == before
    # The estimate the strategy reads may come from another learner, as `queries next --learner`.
    ids = hscot.next_queries(pool, strategy="verify", batch=2, learner="robust-em", pictures=False)
    assert len(ids) == 2 and not set(ids) & set(answered)
    assert not (work / "bad.json").exists()


def test_bad_input_is_an_error_with_nothing_written(planned):
    work, _ = planned
    bad = work / "bad"
    with pytest.raises(hscot.HscotError, match="not a respondent model"):
        hscot.simulate_answers(work / "q", bad / "sim.json", teacher="skip:0.1")
    (work / "truncated.json").write_text((work / "designed.json").read_text()[:200])
    with pytest.raises(hscot.HscotError, match="truncated.json"):
        hscot.import_answers(work / "q", work / "truncated.json", bad / "learned.json", volume=False)
    with pytest.raises(hscot.HscotError, match="max-min"):
        hscot.import_answers(work / "q", work / "designed.json", bad / "learned.json", learner="max-min")
    # Arguments: one-line errors naming them, before any work.
    calls = [
        (lambda: hscot.import_answers(work / "q", work / "designed.json", bad / "l.json", seed=-1),
         r"import_answers: seed: -1 is out of range \[0, 18446744073709551615\]"),
        (lambda: hscot.simulate_answers(work / "q", bad / "s.json", seed=2**64), "simulate_answers: seed: 1844"),
        (lambda: hscot.import_answers(work / "q", work / "designed.json", bad / "l.json", threads=10**6),
         r"import_answers: threads: 1000000 is out of range \[0, 4096\]"),
        (lambda: hscot.import_answers(work / "q", work / "designed.json", bad / "l.json", volume="no"),
         "import_answers: volume: expected True or False, got str"),
        (lambda: hscot.next_queries(work / "q", batch=0), r"next_queries: batch: 0 is out of range \[1, 10000\]"),
        (lambda: hscot.next_queries(work / "q", batch=2.5), "next_queries: batch: expected an integer, got float"),
        (lambda: hscot.next_queries(work / "q", seed=True), "next_queries: seed: expected an integer, got bool"),
        (lambda: hscot.next_queries(work / "q"), "is not a question pool"),
        (lambda: hscot.simulate_answers(work / "q", bad / "s.json", teacher=None), "teacher: expected a string"),
        (lambda: hscot.simulate_answers(work / "q", ""), "simulate_answers: out: the path is empty"),
        (lambda: hscot.import_answers(42, work / "designed.json", bad / "l.json"), "folder: expected a path"),
        (lambda: hscot.export_queries(42, bad), "export_queries: source: expected a config dict or a path, got int"),
        (lambda: hscot.export_queries(CONFIG, bad, run=-1), r"export_queries: run: -1 is out of range"),
        (lambda: hscot.export_queries({}, bad, cell="x"), "a config dict is one cell"),
    ]
    for call, message in calls:
        with pytest.raises(hscot.HscotError, match=message) as raised:
            call()
        assert "\n" not in str(raised.value)
    assert not bad.exists()


def test_many_respondents(planned, cli):
    work, _ = planned
    files = []
    for seed, teacher in enumerate(["rational", "boltzmann:2", "mistake:0.2"], start=11):
        files.append(work / f"respondent{seed}.json")
        hscot.simulate_answers(work / "q", files[-1], teacher=teacher, seed=seed)
    for pool in ["all", "majority", "noise-weighted"]:
        learned = hscot.import_answers(work / "q", files, work / f"many-{pool}.json", volume=False, pool=pool)
        assert learned == json.loads((work / f"many-{pool}.json").read_text())
        assert learned["pool"] == pool and len(learned["respondents"]) == 3
        assert [r["name"] for r in learned["respondents"]] == [
            "simulated rational seed 11", "simulated boltzmann:2 seed 12", "simulated mistake:0.2 seed 13"]
        assert learned["agreement"]["questions"] > 0 and learned["truth"]["heldout"]["mean_regret"] >= 0
        subprocess.run([str(cli), "answers", "import", str(work / "q"), *map(str, files), "--pool", pool,
                        "--out", str(work / f"many-cli-{pool}.json"), "--no-volume"], check=True, capture_output=True)
        assert (work / f"many-{pool}.json").read_bytes() == (work / f"many-cli-{pool}.json").read_bytes()
    # A single path is one respondent.
    one = hscot.import_answers(work / "q", files[0], work / "one.json", volume=False)
    assert len(one["respondents"]) == 1 and one["agreement"]["alpha"] is None
    bad = work / "bad-many"
    for call, message in [
            (lambda: hscot.import_answers(work / "q", files, bad / "l.json", pool="best"), 'unknown pooling "best"'),
            (lambda: hscot.import_answers(work / "q", [], bad / "l.json"), "answers: the list is empty"),
            (lambda: hscot.import_answers(work / "q", [files[0], files[0]], bad / "l.json"), "is given twice"),
            (lambda: hscot.import_answers(work / "q", [files[0], 3], bad / "l.json"), r"answers\[1\]: expected a path")]:
        with pytest.raises(hscot.HscotError, match=message):
            call()
    assert not bad.exists()
