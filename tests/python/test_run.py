"""Whole cells and sweeps from Python, cross-checked against the CLI's files."""

from __future__ import annotations

import json
import pathlib
import subprocess

import pytest

import hscot


def cli_run(cli: pathlib.Path, config: pathlib.Path, out: pathlib.Path, *args: str) -> None:
    subprocess.run([str(cli), "run", str(config), "--out", str(out), "--quiet", *args], check=True,
                   stdout=subprocess.DEVNULL)


def test_cell_from_python_equals_the_cli_json(cli, small_cell, tmp_path):
    config = tmp_path / "cell.toml"
    config.write_text(hscot.to_toml(small_cell))
    cli_run(cli, config, tmp_path / "cli", "--seed", "1341", "--threads", "1")
    from_cli = json.loads((tmp_path / "cli" / "small" / "seed_1341.json").read_text())
    from_dict = hscot.run(small_cell, seed=1341, threads=2)
    assert from_dict == from_cli
    assert from_dict["config_hash"] == from_cli["config_hash"]
    from_file = hscot.run(config, seed=1341)
    assert from_file == from_cli


def test_result_dict_has_the_documented_fields(small_cell):
    result, timings = hscot.run(small_cell, timings=True)
    assert result["seed"] == 1340
    assert list(result["methods"]) == ["hscot", "uniform", "scot-largest"]
    assert "total" in json.dumps(timings)
    assert result["methods"]["hscot"]["summary"]["mean_exact_coverage"] == 1.0
    assert result["methods"]["uniform"]["summary"]["runs"] == 3


def test_sweep_from_python_equals_the_cli_sweep(cli, small_cell, tmp_path):
    sweep = dict(small_cell)
    sweep.pop("cell")
    sweep["sweep"] = {"modalities": [["demonstration"], ["comparison"]], "seeds": [1337, 1338]}
    config = tmp_path / "sweep.toml"
    config.write_text(hscot.to_toml(sweep))
    cells = hscot.read_sweep(config)
    assert [(c["cell"], c["seed"]) for c in cells] == [
        ("gridworld-demonstration", 1337), ("gridworld-demonstration", 1338),
        ("gridworld-comparison", 1337), ("gridworld-comparison", 1338)]

    done = hscot.run_sweep(config, tmp_path / "py", threads=2)
    assert done["computed"] == 4 and done["skipped"] == 0
    again = hscot.run_sweep(config, tmp_path / "py", threads=1)
    assert again["computed"] == 0 and again["skipped"] == 4
    cli_run(cli, config, tmp_path / "cli")
    for cell in cells:
        name = f"{cell['cell']}/seed_{cell['seed']}.json"
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name

    for index in range(3):  # the same files again, from three shards into one folder
        hscot.run_sweep(config, tmp_path / "shards", threads=1, shard=f"{index}/3")
    for cell in cells:
        name = f"{cell['cell']}/seed_{cell['seed']}.json"
        assert (tmp_path / "shards" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    with pytest.raises(hscot.HscotError, match="--shard"):
        hscot.run_sweep(config, tmp_path / "bad", shard="3/3")

    records = hscot.read_results(tmp_path / "py")
    assert {(r["cell"], r["seed"], r["method"]) for r in records} == {
        (c["cell"], c["seed"], m) for c in cells for m in ("hscot", "uniform", "scot-largest")}
    rows = hscot.aggregate_results(tmp_path / "py")
    mean = next(r for r in rows if r["setting"] == "comparison" and r["method"] == "hscot"
                and r["metric"] == "heldout_regret")
    values = [r["heldout_regret"] for r in records if r["setting"] == "comparison" and r["method"] == "hscot"]
    assert mean["n"] == 2 and mean["mean"] == pytest.approx(sum(values) / 2)
    report = hscot.write_report(tmp_path / "py")
    assert report["files"] == 4 and report["missing"] == []
    assert (tmp_path / "py" / "summary.csv").exists()


def test_trajectory_record_from_python_equals_the_cli_flag(cli, small_cell, tmp_path):
    cell = dict(small_cell)
    cell["feedback"] = {**cell.get("feedback", {}), "modalities": ["comparison"]}
    config = tmp_path / "cell.toml"
    config.write_text(hscot.to_toml(cell))
    cli_run(cli, config, tmp_path / "cli", "--trajectories", "seeds")
    name = "small/seed_1340.json"
    lean = hscot.run(cell, out=tmp_path / "py", trajectories="seeds")
    assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    full = hscot.run(cell)
    assert lean["trajectories"] and len(lean["trajectories"]) == len(full["trajectories"])
    assert all("states" not in t for t in lean["trajectories"])
    assert all("states" in t and "actions" in t for t in full["trajectories"])
    assert [t["seed"] for t in lean["trajectories"]] == [t["seed"] for t in full["trajectories"]]
    with pytest.raises(hscot.HscotError, match="run_toml: trajectories must be 'once' or 'seeds', not 'all'"):
        hscot.run(cell, trajectories="all")
    with pytest.raises(hscot.HscotError, match="run_sweep: trajectories must be"):
        hscot.run_sweep(config, tmp_path / "bad", trajectories="")
    assert not (tmp_path / "bad").exists()


def test_a_cell_beyond_the_cost_limits_is_refused_before_it_runs(tmp_path):
    # The estimate (docs/configs.md "Cost limits") refuses before anything is allocated, naming the key and the keyword.
    trials = {"feedback": {"modalities": ["comparison"]}, "teaching": {"uniform_trials": 1000000}}
    with pytest.raises(hscot.HscotError, match=r"^<dict>: teaching\.uniform_trials: 1e\+06: about .* more than the "
                                               r"2 GiB a run may use \(raise it with max_memory=GIB\)$"):
        hscot.run(trials, out=tmp_path / "r")
    assert not (tmp_path / "r").exists()
    corrections = {"feedback": {"modalities": ["correction"], "correction_trials": 100000000}}
    with pytest.raises(hscot.HscotError, match=r"feedback\.correction_trials: 1e\+08: .*\(raise it with max_work=STEPS\)"):
        hscot.run(corrections)
    with pytest.raises(hscot.HscotError, match=r"max_memory: 0 is not a positive number of GiB"):
        hscot.run(trials, max_memory=0)
    config = tmp_path / "trials.toml"
    config.write_text(hscot.to_toml({**trials, "sweep": {"seeds": [1, 2]}}))
    with pytest.raises(hscot.HscotError, match=r"teaching\.uniform_trials"):
        hscot.run_sweep(config, tmp_path / "sweep")
    assert not (tmp_path / "sweep").exists()
    with pytest.raises(hscot.HscotError, match=r"raise it with max_memory=GIB"):
        hscot.export_queries(trials, tmp_path / "q")
    assert not (tmp_path / "q").exists()


def test_max_memory_lets_a_cell_over_the_default_run():
    # Its recorded trajectories may be as long as the horizon: about 2.2 GiB estimated, a few MB used.
    over = {"environment": {"family": "gridworld", "count": 4},
            "feedback": {"modalities": ["comparison"], "trajs_per_state": 2, "max_horizon": 600000,
                         "total_budget": 40},
            "teaching": {"uniform_trials": 2}}
    with pytest.raises(hscot.HscotError, match=r"feedback\.max_horizon: 600000: about 2\.1"):
        hscot.run(over)
    assert hscot.run(over, max_memory=2.5)["methods"]["uniform"]["summary"]["runs"] == 2
    assert hscot.run(over, max_memory=2.5, max_work=1e12) == hscot.run(over, max_memory=3)
