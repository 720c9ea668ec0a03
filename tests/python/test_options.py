"""The learners' and teachers' options from Python: learn_reward's keywords are the [learner] options of configs, with
the same defaults and bounds; the type stub's signature and docs/configs.md's option tables are what the module lists
(scripts/docs/options.py renders both)."""

from __future__ import annotations

import pathlib
import re
import sys

import numpy as np
import pytest

import hscot

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts/docs"))
import blocks  # noqa: E402
import options  # noqa: E402

ROWS = np.array([[1.0, 0.3], [1.0, -0.3], [0.2, 1.0]])


def config_error(tmp_path: pathlib.Path, table: str, key: str, value) -> str:
    path = tmp_path / "c.toml"
    path.write_text(f"[{table}]\n{key} = {value!r}\n")  # a number: Python's repr is TOML's
    with pytest.raises(hscot.HscotError) as error:
        hscot.read_sweep(path)
    return str(error.value)


def outside(spec: dict) -> list:
    """Values just outside the option's interval (integers for an int option)."""
    values = []
    for end, sign in (("min", -1), ("max", 1)):
        bound = spec[end]
        if bound is None:
            continue
        if spec["type"] == "int":
            values.append(int(bound) + sign)
        else:
            values.append(bound if spec[f"{end}_open"] else bound + sign * max(abs(bound), 1.0) * 1e-3)
    return values


def test_unknown_keywords_are_errors_naming_them():
    with pytest.raises(hscot.HscotError, match=r"learn_reward: unknown keyword 'penalti' \(known: epsilon, "):
        hscot.learn_reward(ROWS, objective="soft-margin", penalti=2.0)
    # A cell's setting is no keyword of a single learner's call.
    with pytest.raises(hscot.HscotError, match="unknown keyword 'uniform_epsilon'"):
        hscot.learn_reward(ROWS, uniform_epsilon=1e-3)
    with pytest.raises(hscot.HscotError, match=r"learn_reward: samples: expected an integer, got a floating-point"):
        hscot.learn_reward(ROWS, objective="bayesian", samples=10.5)
    with pytest.raises(hscot.HscotError, match="learn_reward: beta: expected a number, got str"):
        hscot.learn_reward(ROWS, objective="bayesian", beta="10")
    with pytest.raises(hscot.HscotError, match="learn_reward: penalty: expected a number, got None"):
        hscot.learn_reward(ROWS, objective="soft-margin", penalty=None)


def test_out_of_range_values_are_rejected_with_the_bounds_of_configs(tmp_path):
    with pytest.raises(hscot.HscotError, match=r"learn_reward: penalty: 0.5 is not in \[1, 1e\+12\]"):
        hscot.learn_reward(ROWS, objective="soft-margin", penalty=0.5)
    with pytest.raises(hscot.HscotError, match=r"learn_reward: penalty: 10000000000000 is not in \[1, 1e\+12\]"):
        hscot.learn_reward(ROWS, objective="soft-margin", penalty=1e13)
    checked = 0
    for spec in hscot.learner_options():
        for value in outside(spec) if spec["keyword"] else []:
            with pytest.raises(hscot.HscotError) as error:
                hscot.learn_reward(ROWS, **{spec["name"]: value})
            problem = str(error.value).removeprefix(f"learn_reward: {spec['name']}: ")
            assert problem != str(error.value), error.value
            # The config says the same of the same value, naming learner.<key>.
            assert config_error(tmp_path, "learner", spec["name"], value).endswith(f"learner.{spec['name']}: {problem}")
            checked += 1
    assert checked >= 10
    with pytest.raises(hscot.HscotError, match=r"learner.uniform_epsilon: 1 is not in \(0, 1\)"):
        hscot.read_sweep(_write(tmp_path, "[learner]\nuniform_epsilon = 1.0\n"))


def _write(tmp_path: pathlib.Path, text: str) -> pathlib.Path:
    path = tmp_path / "t.toml"
    path.write_text(text)
    return path


def test_the_defaults_are_the_configs():
    specs = {spec["name"]: spec for spec in hscot.learner_options()}
    keywords = {name: spec["default"] for name, spec in specs.items() if spec["keyword"]}
    assert set(keywords) == {"epsilon", "zero_on_failure", "unique", "penalty", "beta", "mistake_rate", "samples",
                             "burn_in", "chains", "em_mistake_rate", "em_beta", "em_iterations"}
    for objective in ("max-margin", "soft-margin", "reference-maximin"):
        assert list(hscot.learn_reward(ROWS, objective=objective, **keywords).weights) == \
            list(hscot.learn_reward(ROWS, objective=objective).weights)
    # The echo of a config that sets nothing holds the same defaults.
    cell = hscot.read_sweep(ROOT / "configs/run/default.toml")[0]["config"]
    for name, spec in specs.items():
        if spec["echo"] == "always":
            assert cell["learner"][name] == spec["default"], name
        else:  # echoed only when a config sets it to another value
            assert name not in cell["learner"], name
    for spec in hscot.teacher_options():
        assert cell["teaching"][spec["name"]] == spec["default"], spec["name"]
    # Each learner's keys are the options that name it.
    for learner in hscot.learners():
        assert learner["keys"] == [s["name"] for s in hscot.learner_options() if learner["name"] in s["learners"]]
    # mistake_rate, once missing from learn_reward, is its keyword now.
    mistaken = hscot.learn_reward(ROWS, objective="bayesian", samples=50, burn_in=50, mistake_rate=0.2, seed=1)
    assert mistaken.status == "posterior"


def test_teach_checks_cover_multiplicity_as_configs_do(tmp_path):
    spec = next(s for s in hscot.teacher_options() if s["name"] == "cover_multiplicity")
    assert spec["teachers"] == ["hscot-kfold"] and spec["range"] == "[1, 99]"
    assert config_error(tmp_path, "teaching", "cover_multiplicity", 100).endswith(
        "teaching.cover_multiplicity: 100 is out of range [1, 99]")
    assert [t["keys"] for t in hscot.teachers() if t["name"] == "uniform"] == [["uniform_trials"]]


def test_the_stub_signature_is_generated_from_the_module():
    stub = (ROOT / "python/hscot/_hscot.pyi").read_text(encoding="utf-8")
    assert options.stub_with_signature(stub, hscot.learner_options()) == stub, \
        "learn_reward's signature in the stub is stale: run scripts/docs/options.py --write"


def test_the_docs_option_tables_are_generated_from_the_module():
    found = {b.name: b for b in blocks.blocks_of(ROOT / "docs/configs.md")}
    for name, section in (("teaching-options", "teaching"), ("learner-options", "learner")):
        assert name in found, name
        assert found[name].body == options.markdown(section), \
            f"docs/configs.md: block '{name}' is stale: run scripts/docs/refresh.py --blocks {name}"
    # Every option of the module has its row.
    for spec in hscot.learner_options():
        assert re.search(rf"^\| `learner\.{spec['name']}` \|", found["learner-options"].body, re.MULTILINE)
