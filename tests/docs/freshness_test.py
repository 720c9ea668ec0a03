"""Every generated block of README.md and docs/ is fresh (scripts/docs/blocks.py): not edited by hand, generated
after the last change of the golden results (the code's numbers) and of its configs, and named after a renderer that
exists. Then the checker is shown to fail: a copy of the checkout with one digit of a generated table changed, a
golden result file touched, or a config edited, is reported, block by block.

    /usr/bin/python3 tests/docs/freshness_test.py
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts/docs"))
import blocks  # noqa: E402
import renderers  # noqa: E402

REFRESH = ROOT / "scripts/docs/refresh.py"


def check(root: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(REFRESH), "--check", "--root", str(root)], capture_output=True, text=True)


def fail(message: str) -> None:
    print("FAIL:", message)
    sys.exit(1)


def main() -> None:
    found = [b for p in blocks.markdown_files(ROOT) for b in blocks.blocks_of(p)]
    if len(found) < 20:
        fail(f"only {len(found)} generated blocks in README.md and docs/")
    unused = sorted(set(renderers.RENDERERS) - {b.name for b in found})
    if unused:
        fail(f"renderers no block uses: {', '.join(unused)}")

    fresh = check(ROOT)
    if fresh.returncode != 0:
        fail("stale generated blocks; run scripts/refresh-docs.sh\n" + fresh.stdout)
    print(fresh.stdout.strip().splitlines()[-1])

    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp)
        shutil.copy(ROOT / "README.md", copy / "README.md")
        for folder in ("docs", "configs", "tests/data/golden/expected"):
            shutil.copytree(ROOT / folder, copy / folder)
        if check(copy).returncode != 0:
            fail("the copy of the checkout is not fresh before any edit")

        # 1. One digit of the full sweep's table in README.md, changed by hand.
        readme = copy / "README.md"
        text = readme.read_text()
        block = next(b for b in blocks.blocks_of(readme, text) if b.name == "readme-paper-summary")
        digit = re.search(r"\d\.\d{4}", block.body)
        position = block.start + text[block.start:].index(block.body) + digit.start()
        edited = text[:position] + str((int(text[position]) + 1) % 10) + text[position + 1:]
        readme.write_text(edited)
        out = check(copy)
        if out.returncode == 0 or "block 'readme-paper-summary': its text was edited by hand" not in out.stdout:
            fail("a hand edit of a generated number was not reported:\n" + out.stdout)
        print("a hand-edited number is reported:", out.stdout.splitlines()[0])
        readme.write_text(text)

        # 2. The golden results change (the code's numbers changed): every block is stale.
        golden = sorted((copy / "tests/data/golden/expected").rglob("seed_*.json"))[0]
        golden.write_text(golden.read_text().replace("1", "2", 1))
        out = check(copy)
        stale = out.stdout.count("the golden results changed since it was generated")
        if out.returncode == 0 or stale != len(found):
            fail(f"{stale} of {len(found)} blocks reported after a golden result changed:\n" + out.stdout)
        shutil.copytree(ROOT / "tests/data/golden/expected", copy / "tests/data/golden/expected", dirs_exist_ok=True)

        # 3. A config of the identifiability sweep changes: its blocks, and only they, are stale.
        config = copy / "configs/identifiability/all.toml"
        config.write_text(config.read_text() + "\n# edited\n")
        out = check(copy)
        expected = sum(1 for b in found if "configs/identifiability" in renderers.inputs_of(b.name))
        reported = out.stdout.count("changed since it was generated; rerun")
        if out.returncode == 0 or reported != expected or expected == 0:
            fail(f"{reported} blocks reported after an identifiability config changed, expected {expected}:\n"
                 + out.stdout)
    print("docs freshness: ok")


if __name__ == "__main__":
    main()
