"""What each generated block of README.md and docs/ says, rendered from the result folders of the sweeps below.

SWEEPS names every sweep the docs quote (its config and arguments of `hscot run`); RENDERERS maps a block name to
the sweeps it reads, the configs whose fingerprint it records, and the function that renders it. Every number comes
from summary.csv, report.md, a result file or the run's timing.json of a sweep folder: none is typed. The option
tables of docs/configs.md read no sweep: they are the compiled module's listing of the learners' and teachers'
options (scripts/docs/options.py).
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import options

ROOT = Path(__file__).resolve().parents[2]


@dataclass(frozen=True)
class Sweep:
    """`hscot COMMAND... CONFIG ARGS... --out FOLDER`."""
    config: str
    args: tuple[str, ...] = ()
    command: tuple[str, ...] = ("run",)


SWEEPS = {
    "paper-quick": Sweep("configs/paper/all.toml", ("--seeds", "1337-1339")),  # scripts/run.sh without arguments
    "paper": Sweep("configs/paper/all.toml"),
    "paper-reference": Sweep("configs/paper-reference/all.toml"),
    "identifiability": Sweep("configs/identifiability/all.toml"),
    "robustness": Sweep("configs/robustness/all.toml"),
    "active-queries": Sweep("configs/queries/active.toml", ("--threads", "2"), ("queries", "benchmark")),
    "rankings": Sweep("configs/rankings/gridworld.toml"),
    "readability": Sweep("configs/queries/readability/all.toml"),
}


class Results:
    """One sweep's folder: summary.csv as (domain, setting, method, metric) → (mean, se), result files, timing."""

    def __init__(self, folder: Path):
        self.folder = folder
        self.rows: dict[tuple[str, str, str, str], tuple[float, float]] = {}
        self.groups: list[tuple[str, str]] = []
        if not (folder / "summary.csv").exists():  # not a folder of hscot run (hscot queries benchmark)
            return
        with open(folder / "summary.csv", newline="") as f:
            for r in csv.DictReader(f):
                key = (r["domain"], r["setting"], r["method"], r["metric"])
                self.rows[key] = (float(r["mean"]) if r["mean"] else math.nan, float(r["se"]) if r["se"] else math.nan)
                if (r["domain"], r["setting"]) not in self.groups:
                    self.groups.append((r["domain"], r["setting"]))

    def value(self, domain: str, setting: str, method: str, metric: str) -> tuple[float, float] | None:
        return self.rows.get((domain, setting, method, metric))

    def result(self, cell: str, seed: int) -> dict:
        return json.loads((self.folder / cell / f"seed_{seed}.json").read_text())

    def cells(self, prefix: str = "") -> list[Path]:
        return sorted(p for p in self.folder.iterdir() if p.is_dir() and p.name.startswith(prefix)
                      and any(p.glob("seed_*.json")))

    def timing(self) -> dict:
        return json.loads((self.folder / "timing.json").read_text())

    def findings(self, family: str, title: str) -> str:
        """The table or list under `**title...**` in the `## family` section of robustness.md (the noise findings of
        python/hscot/plots/robustness.py)."""
        text = (self.folder / "robustness.md").read_text()
        section = text[text.index(f"\n## {family}\n"):]
        section = section[:section.find("\n## ", 4)] if section.find("\n## ", 4) > 0 else section
        start = section.index(f"**{title}")
        body = section[section.index("\n\n", start) + 2:]
        return body[:body.index("\n\n")] if "\n\n" in body else body.rstrip("\n")

    def report_section(self, heading: str) -> str:
        """The text of report.md's section `## heading`, without its heading."""
        text = (self.folder / "report.md").read_text()
        start = text.index(f"\n## {heading}\n") + len(heading) + 5
        end = text.find("\n## ", start)
        return text[start:end if end >= 0 else len(text)].strip("\n")


# --- number formats ----------------------------------------------------------------------------------------------

def plus_minus(value: tuple[float, float] | None, decimals: int = 4) -> str:
    if value is None or math.isnan(value[0]):
        return "–"
    return f"{value[0]:.{decimals}f} ± {value[1]:.{decimals}f}"


def adaptive(value: tuple[float, float] | None) -> str:
    """mean ± se with the se to two significant digits (four decimals below 0.01)."""
    if value is None or math.isnan(value[0]):
        return "–"
    mean, se = value
    if se <= 0 or (abs(mean) < 0.01 and se < 0.01):
        return plus_minus(value, 4)
    decimals = min(4, max(1, 1 - math.floor(math.log10(se))))
    return plus_minus(value, decimals)


def mean_only(value: tuple[float, float] | None, decimals: int = 1) -> str:
    return "–" if value is None or math.isnan(value[0]) else f"{value[0]:.{decimals}f}"


def published(domain: str, setting: str, method: str, metric: str) -> str:
    values = json.loads((ROOT / "data/reference/reference-numbers.json").read_text())["paper"]["report_values"]
    return values.get(domain, {}).get(setting, {}).get(method, {}).get(metric, "–")


# --- renderers ----------------------------------------------------------------------------------------------------

def run_summary(r: Results) -> str:
    """The summary table `hscot run` prints (apps/hscot/RunCommand.cpp), from summary.csv: HSCOT and its same-size
    control, uniform teaching, each column as wide as its header or the numbers."""
    compared = (("hscot", "HSCOT"), ("uniform", "Uniform"))
    columns = [(f"{label} held-out", max(17, len(label) + 9), m, "heldout_regret", 4) for m, label in compared]
    columns += [(f"{label} envs", max(11, len(label) + 5), m, "environments", 1) for m, label in compared]
    lines = [f"{'domain':<10} {'setting':<25}" + "".join(f" {h:>{w}}" for h, w, *_ in columns)]
    for d, s in r.groups:
        lines.append(f"{d:<10} {s:<25}" +
                     "".join(f" {plus_minus(r.value(d, s, m, metric), decimals):>{w}}" for _, w, m, metric, decimals in columns))
    return "\n```\n" + "\n".join(lines) + "\n```\n"


def sweep_timing(r: Results) -> str:
    """`N s wall, C CPU-seconds, M MiB peak memory (machine, date)` of the sweep as refresh.py ran it."""
    t = r.timing()
    return (f"{t['wall_seconds']:.0f} s wall with its report and figures, {t['cpu_seconds']:.0f} CPU-seconds and "
            f"{t['peak_mib']:.0f} MiB peak memory ({t['machine']}, {t['date']})")


REPRODUCTION_ROWS = [("gridworld", "demonstration", "GridWorld demonstration"),
                     ("gridworld", "comparison", "GridWorld comparison"),
                     ("gridworld", "estop", "GridWorld E-stop"),
                     ("gridworld", "correction", "GridWorld correction"),
                     ("lavaworld", "demonstration", "LavaWorld demonstration"),
                     ("lavaworld", "comparison", "LavaWorld comparison"),
                     ("lavaworld", "estop", "LavaWorld E-stop"),
                     ("lavaworld", "correction", "LavaWorld correction"),
                     ("lavaworld", "demonstration+estop", "LavaWorld demo + E-stop")]


def reference_domain(domain: str) -> str:
    """The authors' LavaMiniGrid has no walls: the reference profile's family is "lavaworld-open"."""
    return "lavaworld-open" if domain == "lavaworld" else domain


def reproduction_regret(paper: Results, reference: Results) -> str:
    lines = ["| domain / setting | HSCOT, paper semantics | uniform, paper semantics | HSCOT, reference | uniform, "
             "reference | published HSCOT / uniform |", "|---|---|---|---|---|---|"]
    for d, s, label in REPRODUCTION_ROWS:
        rd = reference_domain(d)
        cells = [adaptive(paper.value(d, s, m, "heldout_regret")) for m in ("hscot", "uniform")]
        cells += [adaptive(reference.value(rd, s, m, "heldout_regret")) for m in ("hscot", "uniform")]
        cells.append(f"{published(d, s, 'hscot', 'heldout_regret')} / {published(d, s, 'uniform', 'heldout_regret')}")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n" + "\n".join(lines) + "\n"


def reproduction_environments(paper: Results, reference: Results) -> str:
    lines = ["| setting | GridWorld HSCOT / uniform (paper sem.) | LavaWorld HSCOT / uniform (paper sem.) | LavaWorld "
             "HSCOT / uniform (reference) | published GridWorld | published LavaWorld |", "|---|---|---|---|---|---|"]
    pair = lambda r, d, s: " / ".join(mean_only(r.value(d, s, m, "environments")) for m in ("hscot", "uniform"))
    for s, label in [("demonstration", "demonstration"), ("correction", "correction"), ("comparison", "comparison"),
                     ("estop", "E-stop")]:
        cells = [pair(paper, "gridworld", s), pair(paper, "lavaworld", s), pair(reference, "lavaworld-open", s)]
        for d in ("gridworld", "lavaworld"):
            cells.append(" / ".join(published(d, s, m, "environments").split(" ±")[0] for m in ("hscot", "uniform")))
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n" + "\n".join(lines) + "\n"


SETTINGS = ["demonstration", "comparison", "estop", "correction", "demonstration+comparison", "demonstration+estop",
            "demonstration+correction"]
WIN_MARGIN = 0.001  # the report's: HSCOT lower by more than this is a win, within it a tie


def oracle_outcomes(r: Results, family: str, setting: str | None = None) -> tuple[int, int, int]:
    """Win / tie / loss of HSCOT's held-out regret against the best single environment's, over (setting, seed)."""
    win = tie = loss = 0
    for cell in r.cells(family + "-"):
        if cell.name[len(family) + 1:] not in SETTINGS or (setting and cell.name != f"{family}-{setting}"):
            continue
        for f in sorted(cell.glob("seed_*.json")):
            if f.name.endswith(".timings.json"):
                continue
            methods = json.loads(f.read_text())["methods"]
            h = methods["hscot"]["summary"]["mean_heldout_regret"]
            o = methods["scot-best"]["summary"]["mean_heldout_regret"]
            win, tie, loss = (win + 1, tie, loss) if h < o - WIN_MARGIN else (
                (win, tie + 1, loss) if h <= o + WIN_MARGIN else (win, tie, loss + 1))
    return win, tie, loss


def benchmark_summary(r: Results, family: str) -> str:
    lines = ["| setting | HSCOT | uniform | SCOT (largest) | SCOT (random) | best single env. (oracle) | HSCOT vs oracle: "
             "win / tie / loss | blind directions: HSCOT / oracle | envs: HSCOT / uniform |",
             "|---|---|---|---|---|---|---|---|---|"]
    for s in SETTINGS:
        regret = [adaptive(r.value(family, s, m, "heldout_regret"))
                  for m in ("hscot", "uniform", "scot-largest", "scot-random", "scot-best")]
        outcome = " / ".join(str(n) for n in oracle_outcomes(r, family, s))
        blind = " / ".join(mean_only(r.value(family, s, m, "blind_directions")) for m in ("hscot", "scot-best"))
        envs = " / ".join(mean_only(r.value(family, s, m, "environments")) for m in ("hscot", "uniform"))
        lines.append(f"| {s} | " + " | ".join(regret + [outcome, blind, envs]) + " |")
    return "\n" + "\n".join(lines) + "\n"


def benchmark_outcome_totals(r: Results, family: str) -> str:
    win, tie, loss = oracle_outcomes(r, family)
    return f"wins {win}, ties {tie} and loses {loss} of the {win + tie + loss}"


def regret_range(r: Results, family: str, *methods: str) -> str:
    """The lowest and highest mean held-out regret of the methods over the seven settings: `a–b`."""
    values = [r.value(family, s, m, "heldout_regret")[0] for s in SETTINGS for m in methods]
    return f"{min(values):.2g}–{max(values):.2g}"


def estop_blind_spot(r: Results, part: str) -> str:
    """Facts of HSCOT's run in the paper's GridWorld E-stop cell, seed 1342 (docs/feedback.md "What E-stops cannot
    see"): the fit ŵ ≈ a·w* + b·1 by least squares, the regrets, EPIC and cosine."""
    result = r.result("gridworld-estop", 1342)
    run = result["methods"]["hscot"]["result"]
    w = run["learner"]["weights"]
    truth = result["true_reward"]
    # Least squares for w ≈ a·w* + b·1: the 2 × 2 normal equations.
    n = len(w)
    saa, sa1, s11 = sum(t * t for t in truth), sum(truth), float(n)
    saw, s1w = sum(t * x for t, x in zip(truth, w)), sum(w)
    det = saa * s11 - sa1 * sa1
    a, b = (saw * s11 - sa1 * s1w) / det, (saa * s1w - sa1 * saw) / det
    residual = math.sqrt(sum((x - a * t - b) ** 2 for t, x in zip(truth, w)))
    regrets = run["heldout"]["regret"]
    facts = {
        "fit": f"{a:.2f}·w* + {b:.2f}·1 (a least-squares fit of the ŵ in its result file, residual {residual:.2f})",
        "weights": "(" + ", ".join(f"{x:.3f}" for x in w) + ")",
        "regret": f"{run['heldout']['mean_regret']:.2f}",
        "regret-range": f"{min(regrets):.1f}–{max(regrets):.1f}",
        "epic": f"{run['reward_distance']['mean_heldout_epic']:.3f}",
        "cosine": f"{run['reward_distance']['cosine_similarity']:.2f}",
    }
    return facts[part]


def metric_mean(r: Results, domain: str, setting: str, method: str, metric: str, decimals: int) -> str:
    return mean_only(r.value(domain, setting, method, metric), decimals)


def fewer_environments(r: Results) -> str:
    """In how many (domain, setting) groups HSCOT activates no more environments than uniform teaching, on average."""
    no_more = sum(1 for d, s in r.groups
                  if r.value(d, s, "hscot", "environments")[0] <= r.value(d, s, "uniform", "environments")[0])
    return f"{no_more} of the {len(r.groups)}"


def readme_identifiability(r: Results) -> str:
    lines = ["| setting | feature-sparse: HSCOT | feature-sparse: best single env. | blocked: HSCOT | blocked: best "
             "single env. |", "|---|---|---|---|---|"]
    for s in SETTINGS:
        cells = [adaptive(r.value(f, s, m, "heldout_regret"))
                 for f in ("gridworld-sparse", "gridworld-blocked") for m in ("hscot", "scot-best")]
        lines.append(f"| {s} | " + " | ".join(cells) + " |")
    return "\n" + "\n".join(lines) + "\n"


@dataclass(frozen=True)
class Renderer:
    sweeps: tuple[str, ...]
    render: Callable[..., str]


def _e(part: str) -> Renderer:
    return Renderer(("paper",), lambda r: estop_blind_spot(r, part))


RENDERERS: dict[str, Renderer] = {
    "readme-quick-summary": Renderer(("paper-quick",), run_summary),
    "readme-paper-summary": Renderer(("paper",), run_summary),
    "quick-timing": Renderer(("paper-quick",), sweep_timing),
    "paper-timing": Renderer(("paper",), sweep_timing),
    "paper-fewer-environments": Renderer(("paper",), fewer_environments),
    "readme-identifiability": Renderer(("identifiability",), readme_identifiability),
    "reference-timing": Renderer(("paper-reference",), sweep_timing),
    "identifiability-timing": Renderer(("identifiability",), sweep_timing),
    "reproduction-regret": Renderer(("paper", "paper-reference"), reproduction_regret),
    "reproduction-environments": Renderer(("paper", "paper-reference"), reproduction_environments),
    "benchmarks-sparse": Renderer(("identifiability",), lambda r: benchmark_summary(r, "gridworld-sparse")),
    "benchmarks-blocked": Renderer(("identifiability",), lambda r: benchmark_summary(r, "gridworld-blocked")),
    "benchmarks-blocked-outcomes": Renderer(("identifiability",),
                                            lambda r: benchmark_outcome_totals(r, "gridworld-blocked")),
    "benchmarks-sparse-outcomes": Renderer(("identifiability",),
                                           lambda r: benchmark_outcome_totals(r, "gridworld-sparse")),
    "benchmarks-sparse-oracle-range": Renderer(("identifiability",),
                                               lambda r: regret_range(r, "gridworld-sparse", "scot-best")),
    "benchmarks-blocked-oracle-range": Renderer(("identifiability",),
                                                lambda r: regret_range(r, "gridworld-blocked", "scot-best")),
    "benchmarks-sparse-uniform-range": Renderer(("identifiability",),
                                                lambda r: regret_range(r, "gridworld-sparse", "uniform")),
    "benchmarks-sparse-scot-range": Renderer(
        ("identifiability",), lambda r: regret_range(r, "gridworld-sparse", "scot-largest", "scot-random")),
    "benchmarks-blocked-scot-largest-range": Renderer(
        ("identifiability",), lambda r: regret_range(r, "gridworld-blocked", "scot-largest")),
    "benchmarks-seed-by-seed": Renderer(
        ("identifiability",),
        lambda r: "\n" + r.report_section("HSCOT against the best single environment (oracle), seed by seed") + "\n"),
    "estop-1342-fit": _e("fit"),
    "estop-1342-weights": _e("weights"),
    "estop-1342-regret": _e("regret"),
    "estop-1342-regret-range": _e("regret-range"),
    "estop-1342-epic": _e("epic"),
    "estop-1342-cosine": _e("cosine"),
    "paper-epic-gridworld-comparison": Renderer(
        ("paper",), lambda r: f"{metric_mean(r, 'gridworld', 'comparison', 'hscot', 'heldout_epic', 4)} for GridWorld "
                              f"comparisons (uniform {metric_mean(r, 'gridworld', 'comparison', 'uniform', 'heldout_epic', 2)})"),
    "paper-epic-gridworld-estop": Renderer(
        ("paper",), lambda r: f"{metric_mean(r, 'gridworld', 'estop', 'hscot', 'heldout_epic', 2)} for GridWorld "
                              f"E-stops (uniform {metric_mean(r, 'gridworld', 'estop', 'uniform', 'heldout_epic', 2)})"),
}


# One number of a sweep's summary.csv (mean ± standard error, digits as `adaptive`), quoted in prose:
# name → (sweep, domain, setting, method, metric).
VALUES = {
    "paper-gridworld-estop-hscot": ("paper", "gridworld", "estop", "hscot", "heldout_regret"),
    "paper-gridworld-estop-uniform": ("paper", "gridworld", "estop", "uniform", "heldout_regret"),
    "reference-lavaworld-estop-hscot": ("paper-reference", "lavaworld-open", "estop", "hscot", "heldout_regret"),
    "reference-lavaworld-estop-uniform": ("paper-reference", "lavaworld-open", "estop", "uniform", "heldout_regret"),
    "reference-lavaworld-correction-uniform": ("paper-reference", "lavaworld-open", "correction", "uniform",
                                               "heldout_regret"),
    "reference-lavaworld-demo-estop-hscot": ("paper-reference", "lavaworld-open", "demonstration+estop", "hscot",
                                             "heldout_regret"),
    "reference-lavaworld-demo-estop-uniform": ("paper-reference", "lavaworld-open", "demonstration+estop", "uniform",
                                               "heldout_regret"),
    "reference-lavaworld-demonstration-hscot": ("paper-reference", "lavaworld-open", "demonstration", "hscot",
                                                "heldout_regret"),
    "reference-gridworld-demonstration-uniform": ("paper-reference", "gridworld", "demonstration", "uniform",
                                                  "heldout_regret"),
    "paper-gridworld-demonstration-uniform-coverage": ("paper", "gridworld", "demonstration", "uniform",
                                                       "exact_coverage"),
    "benchmarks-sparse-hscot-estop": ("identifiability", "gridworld-sparse", "estop", "hscot", "heldout_regret"),
    "benchmarks-sparse-hscot-demo-estop": ("identifiability", "gridworld-sparse", "demonstration+estop", "hscot",
                                           "heldout_regret"),
}
for _name, (_sweep, *_key) in VALUES.items():
    RENDERERS[_name] = Renderer((_sweep,), lambda r, key=tuple(_key): adaptive(r.value(*key)))


def seed_regrets(r: Results, cell: str, method: str = "hscot") -> dict[int, float]:
    """Held-out regret of a method per seed of a cell."""
    out = {}
    for f in sorted((r.folder / cell).glob("seed_*.json")):
        if not f.name.endswith(".timings.json"):
            result = json.loads(f.read_text())
            out[result["seed"]] = result["methods"][method]["summary"]["mean_heldout_regret"]
    return out


def seeds_above(r: Results, cell: str, threshold: float) -> str:
    """`k of n seeds (s: v, ...)` whose HSCOT held-out regret exceeds the threshold."""
    regrets = seed_regrets(r, cell)
    above = {s: v for s, v in regrets.items() if v > threshold}
    listed = ", ".join(f"{s}: {v:.1f}" for s, v in above.items())
    return f"{len(above)} of {len(regrets)} seeds" + (f" ({listed})" if above else "")


RENDERERS.update({
    "paper-gridworld-estop-other-seeds": Renderer(
        ("paper",), lambda r: f"{max(v for s, v in seed_regrets(r, 'gridworld-estop').items() if s != 1342):.2g}"),
    "reference-gridworld-demonstration-max": Renderer(
        ("paper-reference",), lambda r: f"{max(seed_regrets(r, 'gridworld-demonstration').values()):.2g}"),
    "reference-lavaworld-demonstration-seeds": Renderer(
        ("paper-reference",), lambda r: seeds_above(r, "lavaworld-open-demonstration", 0.01)),
    "reference-lavaworld-estop-environments": Renderer(
        ("paper-reference",), lambda r: " against ".join(mean_only(r.value("lavaworld-open", "estop", m, "environments"))
                                                          for m in ("hscot", "uniform"))),
})


ROBUSTNESS_FAMILIES = ("gridworld", "lavaworld", "gridworld-sparse")
ROBUSTNESS_SECTIONS = {"degrades": "Which modality degrades first", "recovers": "Which learner recovers",
                       "k-costs": "What k costs in atoms"}
for _family in ROBUSTNESS_FAMILIES:
    for _key, _title in ROBUSTNESS_SECTIONS.items():
        RENDERERS[f"robustness-{_family}-{_key}"] = Renderer(
            ("robustness",), lambda r, f=_family, t=_title: "\n" + r.findings(f, t) + "\n")


def findings_cell(r: Results, family: str, title: str, row: str, column: int) -> str:
    """One number of a findings table: the row whose first cell is `row`, column `column` (1 = the first value)."""
    for line in r.findings(family, title).splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if cells[0] == row:
            return f"{float(cells[column]):.1f}"
    raise KeyError(f"{family}: no row {row!r} in {title!r}")


ROBUST_CELL = "comparison @mistake:0.1"
ROBUST_METHODS = (("hscot", "HSCOT, k = 1"), ("hscot-kfold", "HSCOT, k = 3"), ("uniform", "uniform"))
ROBUST_LEARNERS = ("max-margin", "soft-margin", "bayesian")


def robustness_mistakes_table(r: Results) -> str:
    """GridWorld comparisons at mistake rate 0.1: held-out regret per teacher and learner, with the atoms taught."""
    lines = ["| | " + " | ".join(ROBUST_LEARNERS) + " |", "|---|---|---|---|"]
    for method, label in ROBUST_METHODS:
        atoms = mean_only(r.value("gridworld", f"{ROBUST_CELL} / max-margin", method, "atoms"))
        cells = [plus_minus(r.value("gridworld", f"{ROBUST_CELL} / {learner}", method, "heldout_regret"), 1)
                 for learner in ROBUST_LEARNERS]
        lines.append(f"| {label} ({atoms} atoms) | " + " | ".join(cells) + " |")
    return "\n" + "\n".join(lines) + "\n"


def robustness_mistakes_epic(r: Results) -> str:
    epic = lambda method, learner: plus_minus(r.value("gridworld", f"{ROBUST_CELL} / {learner}", method, "heldout_epic"), 2)
    return (f"HSCOT {epic('hscot', 'max-margin')}, k = 3 {epic('hscot-kfold', 'max-margin')} (Bayesian "
            f"{epic('hscot-kfold', 'bayesian')}), uniform {epic('uniform', 'max-margin')}")


RENDERERS.update({
    "robustness-timing": Renderer(("robustness",), sweep_timing),
    "robustness-mistakes-table": Renderer(("robustness",), robustness_mistakes_table),
    "robustness-mistakes-epic": Renderer(("robustness",), robustness_mistakes_epic),
    "robustness-gridworld-hscot-noisy": Renderer(
        ("robustness",), lambda r: findings_cell(r, "gridworld", ROBUSTNESS_SECTIONS["recovers"], "HSCOT", 1)),
    "robustness-gridworld-uniform-noisy": Renderer(
        ("robustness",), lambda r: findings_cell(r, "gridworld", ROBUSTNESS_SECTIONS["recovers"], "Uniform", 1)),
    "robustness-gridworld-comparison-bayesian-rational": Renderer(
        ("robustness",), lambda r: plus_minus(r.value("gridworld", "comparison / bayesian", "hscot", "heldout_regret"), 1)),
    "robustness-gridworld-comparison-max-margin-rational": Renderer(
        ("robustness",), lambda r: plus_minus(r.value("gridworld", "comparison / max-margin", "hscot", "heldout_regret"), 3)),
})


RANKING_SETTINGS = ("comparison", "ranking", "demonstration+comparison", "demonstration+ranking")
RANKING_CELLS = (("rational", "", "max-margin"), ("rational", "", "bayesian"), ("mistake:0.1", " @mistake:0.1", "max-margin"),
                 ("mistake:0.1", " @mistake:0.1", "bayesian"))


def rankings_table(r: Results) -> str:
    """GridWorld comparisons and rankings (K = 3): HSCOT's held-out regret and |D|, uniform's regret, per teacher and
    learner."""
    lines = ["| setting | teacher | learner | HSCOT held-out | HSCOT \\|D\\| | HSCOT envs | uniform held-out |",
             "|---|---|---|---|---|---|---|"]
    for setting in RANKING_SETTINGS:
        for teacher, suffix, learner in RANKING_CELLS:
            cell = f"{setting}{suffix} / {learner}"
            lines.append(f"| {setting} | {teacher} | {learner} | "
                         f"{plus_minus(r.value('gridworld', cell, 'hscot', 'heldout_regret'), 3)} | "
                         f"{plus_minus(r.value('gridworld', cell, 'hscot', 'atoms'), 1)} | "
                         f"{plus_minus(r.value('gridworld', cell, 'hscot', 'environments'), 1)} | "
                         f"{plus_minus(r.value('gridworld', cell, 'uniform', 'heldout_regret'), 3)} |")
    return "\n" + "\n".join(lines) + "\n"


RENDERERS.update({
    "rankings-table": Renderer(("rankings",), rankings_table),
    "rankings-timing": Renderer(("rankings",), sweep_timing),
})


READABILITY_DOMAINS = (("gridworld", "GridWorld"), ("lavaworld", "LavaWorld"), ("lavagap", "LavaGapS6"))
READABILITY_SETTINGS = (("comparison", "comparison"), ("estop", "E-stop"), ("correction", "correction"))


def readability_table(r: Results) -> str:
    """HSCOT's held-out regret and |D| under the paper profile (whole random walks) and the people profile (segments
    of at most 15 steps), per family and modality (configs/queries/readability/)."""
    lines = ["| family | modality | paper held-out | people held-out | paper \\|D\\| | people \\|D\\| |",
             "|---|---|---|---|---|---|"]
    for domain, family in READABILITY_DOMAINS:
        for setting, modality in READABILITY_SETTINGS:
            regret = [adaptive(r.value(d, setting, "hscot", "heldout_regret")) for d in (domain, f"{domain}-people")]
            atoms = [plus_minus(r.value(d, setting, "hscot", "atoms"), 1) for d in (domain, f"{domain}-people")]
            lines.append(f"| {family} | {modality} | {regret[0]} | {regret[1]} | {atoms[0]} | {atoms[1]} |")
    return "\n" + "\n".join(lines) + "\n"


RENDERERS.update({
    "readability-table": Renderer(("readability",), readability_table),
    "readability-timing": Renderer(("readability",), sweep_timing),
})


def active_queries_sections(r: Results) -> list[tuple[str, str, list[list[str]]]]:
    """The sections of active-queries.md (hscot queries benchmark): (title, the HSCOT line, table rows as cells)."""
    text = (r.folder / "active-queries.md").read_text()
    sections = []
    for part in text.split("\n## ")[1:]:
        title, _, rest = part.partition("\n")
        hscot_line = next(line for line in rest.splitlines() if line.startswith("HSCOT with w*"))
        rows = [[c.strip() for c in line.strip("|").split("|")] for line in rest.splitlines()
                if line.startswith("|") and not line.startswith("|---")]
        sections.append((title, hscot_line, rows))
    return sections


def active_queries_summary(r: Results) -> str:
    """Per modality and respondent: HSCOT's |D| and regret with w*, uniform's, and per strategy the questions to reach
    the target with the regret after the last question in brackets, all read from active-queries.md."""
    sections = active_queries_sections(r)
    strategies = [row[0] for row in sections[0][2][1:]]
    lines = ["| modality, respondent | HSCOT with w\\*: \\|D\\| (regret) | uniform at \\|D\\| | " + " | ".join(strategies) + " |",
             "|" + "---|" * (3 + len(strategies))]
    for title, hscot_line, rows in sections:
        # "HSCOT with w*: |D| = 5.6, held-out regret 0.0019; uniform at |D|: 0.118 (5 seeds)."
        atoms = hscot_line.split("|D| = ")[1].split(",")[0]
        regret = hscot_line.split("held-out regret ")[1].split(";")[0]
        uniform = hscot_line.split("uniform at |D|: ")[1].split(" ")[0]
        header, body = rows[0], rows[1:]
        cells = [f"{row[-1]} ({row[header.index('n = 30')]})" for row in body]
        lines.append(f"| {title.replace(' respondent', '')} | {atoms} ({regret}) | {uniform} | " + " | ".join(cells) + " |")
    return "\n" + "\n".join(lines) + "\n"


def active_comparison_reach(r: Results) -> str:
    """Rational comparisons: the questions the informed strategies need to reach the target, against HSCOT's |D|."""
    title, hscot_line, rows = next(s for s in active_queries_sections(r) if s[0] == "comparison, respondent rational")
    reach = [float(row[-1]) for row in rows[1:] if row[0] != "random" and row[-1] != "not reached"]
    atoms = hscot_line.split("|D| = ")[1].split(",")[0]
    return f"{min(reach):.1f}–{max(reach):.1f} answers (mean of the seeds), about the size of HSCOT's teaching set with " \
           f"the true reward ({atoms} questions)"


def optimal_faces(r: Results) -> str:
    """Over every max-margin run of a sweep: how many had an optimal face larger than a point."""
    runs = wider = 0
    for cell in r.cells():
        for f in sorted(cell.glob("seed_*.json")):
            if f.name.endswith(".timings.json"):
                continue
            for method in json.loads(f.read_text())["methods"].values():
                for run in method.get("trials", [method.get("result")]):
                    dimension = run["learner"].get("face_dimension", -1)
                    if dimension >= 0:
                        runs += 1
                        wider += dimension > 0
    return f"{wider} of the {runs} runs whose face was found"


RENDERERS.update({
    "paper-optimal-faces": Renderer(("paper",), optimal_faces),
    "active-queries-comparison-reach": Renderer(("active-queries",), active_comparison_reach),
    "active-queries-summary": Renderer(("active-queries",), active_queries_summary),
    "active-queries-timing": Renderer(("active-queries",), sweep_timing),
})


# The [teaching] and [learner] options of docs/configs.md, from the option tables of the teachers and learners.
RENDERERS.update({
    "teaching-options": Renderer((), lambda: options.markdown("teaching")),
    "learner-options": Renderer((), lambda: options.markdown("learner")),
})


def inputs_of(name: str) -> list[str]:
    """The config folders a block's sweeps read (their fingerprint goes into the block)."""
    return sorted({str(Path(SWEEPS[s].config).parent) for s in RENDERERS[name].sweeps})


def render(name: str, results_root: Path) -> str:
    renderer = RENDERERS[name]
    return renderer.render(*(Results(results_root / s) for s in renderer.sweeps))
