"""Regenerate, or check, the generated blocks of README.md and docs/ (scripts/docs/blocks.py).

    python3 scripts/docs/refresh.py --run [--hscot BIN] [--results DIR]   run every sweep the docs quote, timed, then
                                                                         rewrite every block (scripts/refresh-docs.sh)
    python3 scripts/docs/refresh.py --run --sweeps NAME...              run only the named sweeps, then rewrite every block
    python3 scripts/docs/refresh.py [--results DIR]                      rewrite every block from existing results
    python3 scripts/docs/refresh.py --blocks NAME...                     rewrite only the named blocks (the option
                                                                         tables need no sweep: --blocks
                                                                         teaching-options learner-options)
    python3 scripts/docs/refresh.py --check [--root DIR]                 exit 1, naming each block, when one is not
                                                                         fresh (tests/docs/freshness_test.py)

The option tables are read from the compiled module: --python DIR, the build's package folder (default
build/release/python).
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import blocks  # noqa: E402
import renderers  # noqa: E402

GOLDEN = ["tests/data/golden/expected"]


def machine() -> str:
    model = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{os.cpu_count()}-core {model}"


def run_sweeps(hscot: Path, results: Path, only: list[str] | None = None) -> None:
    for name, sweep in renderers.SWEEPS.items():
        if only is not None and name not in only:
            continue
        out = results / name
        if out.exists():
            subprocess.run(["rm", "-rf", str(out)], check=True)
        command = [str(hscot), *sweep.command, sweep.config, *sweep.args, "--out", str(out)]
        if sweep.command == ("run",):
            command.append("--quiet")  # no progress lines
        print("refresh-docs:", " ".join(command), flush=True)
        start = time.monotonic()
        child = subprocess.Popen(command, cwd=renderers.ROOT, stdout=subprocess.DEVNULL)
        _, status, usage = os.wait4(child.pid, 0)
        wall = time.monotonic() - start
        if os.waitstatus_to_exitcode(status) != 0:
            sys.exit(f"refresh-docs: {' '.join(command)} failed")
        timing = {"command": " ".join(["hscot", *sweep.command, sweep.config, *sweep.args]), "wall_seconds": wall,
                  "cpu_seconds": usage.ru_utime + usage.ru_stime, "peak_mib": usage.ru_maxrss / 1024.0,
                  "machine": machine(), "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")}
        (out / "timing.json").write_text(json.dumps(timing, indent=1) + "\n")


def commit(root: Path) -> str:
    head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=root, capture_output=True, text=True)
    return head.stdout.strip() or "unknown"


def rewrite(root: Path, results: Path, only: list[str] | None = None) -> int:
    """Rewrites every block (only those named in `only`, when given); returns how many."""
    golden = blocks.tree_fingerprint(root, GOLDEN)
    head = commit(root)
    count = 0
    for path in blocks.markdown_files(root):
        text = path.read_text(encoding="utf-8")
        found = blocks.blocks_of(path, text)
        if only is not None:
            found = [b for b in found if b.name in only]
        if not found:
            continue
        pieces, last = [], 0
        for block in found:
            if block.name not in renderers.RENDERERS:
                sys.exit(f"{block.place}: no renderer for block '{block.name}' (scripts/docs/renderers.py)")
            body = renderers.render(block.name, results)
            inputs = blocks.tree_fingerprint(root, renderers.inputs_of(block.name))
            pieces += [text[last:block.start], blocks.render_block(block.name, body, head, golden, inputs)]
            last = block.end
            count += 1
        pieces.append(text[last:])
        path.write_text("".join(pieces), encoding="utf-8")
    return count


def check(root: Path) -> list[str]:
    """One line per stale block: a hand edit, golden results or configs changed since, or an unknown name."""
    golden = blocks.tree_fingerprint(root, GOLDEN)
    problems = []
    for path in blocks.markdown_files(root):
        for block in blocks.blocks_of(path):
            place = f"{path.relative_to(root)}:{block.line}: block '{block.name}'"
            if block.name not in renderers.RENDERERS:
                problems.append(f"{place}: no renderer of that name (scripts/docs/renderers.py)")
                continue
            if blocks.fnv1a64(block.body.encode()) != block.meta.get("body"):
                problems.append(f"{place}: its text was edited by hand; rerun scripts/refresh-docs.sh")
            if block.meta.get("golden") != golden:
                problems.append(f"{place}: the golden results changed since it was generated (the code's numbers "
                                f"did); rerun scripts/refresh-docs.sh")
            if block.meta.get("inputs") != blocks.tree_fingerprint(root, renderers.inputs_of(block.name)):
                problems.append(f"{place}: its configs ({', '.join(renderers.inputs_of(block.name))}) changed since "
                                f"it was generated; rerun scripts/refresh-docs.sh")
    return problems


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--run", action="store_true", help="run the sweeps first (timed)")
    parser.add_argument("--check", action="store_true", help="only check that every block is fresh")
    parser.add_argument("--root", type=Path, default=renderers.ROOT, help="the checkout (default: this one)")
    parser.add_argument("--results", type=Path, default=renderers.ROOT / "results/docs", help="the sweeps' folders")
    parser.add_argument("--hscot", type=Path, default=renderers.ROOT / "build/release/bin/hscot")
    parser.add_argument("--python", type=Path, default=renderers.ROOT / "build/release/python",
                        help="the build's package folder, for the option tables")
    parser.add_argument("--blocks", nargs="+", metavar="NAME", help="rewrite only these blocks")
    parser.add_argument("--sweeps", nargs="+", metavar="NAME", help="with --run: run only these sweeps")
    args = parser.parse_args()
    if args.check:
        problems = check(args.root)
        for p in problems:
            print(p)
        count = sum(len(blocks.blocks_of(p)) for p in blocks.markdown_files(args.root))
        print(f"docs freshness: {count} generated blocks, {len(problems)} problems")
        sys.exit(1 if problems else 0)
    sys.path.insert(0, str(args.python.resolve()))  # the module the option tables come from
    if args.blocks:
        unknown = sorted(set(args.blocks) - set(renderers.RENDERERS))
        if unknown:
            sys.exit(f"refresh-docs: no renderer for {', '.join(unknown)} (scripts/docs/renderers.py)")
    if args.sweeps:
        unknown = sorted(set(args.sweeps) - set(renderers.SWEEPS))
        if unknown:
            sys.exit(f"refresh-docs: no sweep {', '.join(unknown)} (scripts/docs/renderers.py SWEEPS)")
    if args.run:
        run_sweeps(args.hscot.resolve(), args.results.resolve(), args.sweeps)
    rewritten = rewrite(args.root, args.results.resolve(), args.blocks)
    print(f"refresh-docs: rewrote {rewritten} generated blocks")


if __name__ == "__main__":
    main()
