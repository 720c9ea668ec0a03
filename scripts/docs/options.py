"""The learners' and teachers' option tables, as the compiled module lists them (hscot.learner_options(),
hscot.teacher_options(), hscot.options_markdown(); declared once in C++, include/hscot/core/OptionTable.hpp): the
bodies of docs/configs.md's option blocks (scripts/docs/renderers.py) and learn_reward's signature in the type stub.

    python3 scripts/docs/options.py [--python DIR] --write   rewrite learn_reward's signature in python/hscot/_hscot.pyi
    python3 scripts/docs/options.py [--python DIR] --check   exit 1 when it differs from the module's

DIR is the build's package folder (default build/release/python). tests/python/test_options.py checks that the stub's
signature and docs/configs.md's blocks are what this renders from the module under test.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
STUB = ROOT / "python/hscot/_hscot.pyi"
WIDTH = 120  # the stub's line length

# learn_reward's own parameters around its option keywords: (text, keyword only).
LEADING = ['rows: ArrayLike', 'objective: str = "max-margin"', '*']
TRAILING = ['seed: int = 0', 'threads: int = 1']
TYPES = {"bool": "bool", "int": "int", "float": "float", "float | None": "Optional[float]"}
DEF = re.compile(r"^def learn_reward\(.*?\) -> LearnerResult: \.\.\.$", re.DOTALL | re.MULTILINE)


def module(python_dir: Path | None = None):
    """hscot, from python_dir when given (else the build's package folder, unless hscot is importable already)."""
    if python_dir is not None:
        sys.path.insert(0, str(python_dir))
    try:
        import hscot
    except ImportError:
        sys.path.insert(0, str(ROOT / "build/release/python"))
        import hscot
    return hscot


def markdown(section: str) -> str:
    """The body of the block of a section's options ("learner" or "teaching"): the module's table on its own lines."""
    return "\n" + module().options_markdown(section)


def learn_reward_signature(options: list[dict]) -> str:
    """`def learn_reward(...) -> LearnerResult: ...` with one keyword per option that is a keyword, wrapped as the stub
    wraps (continuation lines under the first parameter)."""
    keywords = [f"{o['name']}: {TYPES[o['type']]} = {o['default']!r}" for o in options if o["keyword"]]
    head = "def learn_reward("
    lines, line = [], head
    parameters = LEADING + keywords + TRAILING
    for i, parameter in enumerate(parameters):
        piece = parameter + (", " if i + 1 < len(parameters) else ") -> LearnerResult: ...")
        if len(line) + len(piece.rstrip()) > WIDTH and line.strip() != head.strip():
            lines.append(line.rstrip())
            line = " " * len(head)
        line += piece
    lines.append(line)
    return "\n".join(lines)


def stub_with_signature(text: str, options: list[dict]) -> str:
    """The stub's text with learn_reward's definition replaced by the one rendered from the options."""
    if len(DEF.findall(text)) != 1:
        raise SystemExit(f"{STUB}: expected one definition of learn_reward")
    return DEF.sub(lambda _: learn_reward_signature(options), text)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--python", type=Path, help="the build's package folder (default build/release/python)")
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument("--write", action="store_true", help="rewrite the stub's learn_reward signature")
    group.add_argument("--check", action="store_true", help="exit 1 when the stub's signature is not the module's")
    args = parser.parse_args()
    options = module(args.python).learner_options()
    text = STUB.read_text(encoding="utf-8")
    generated = stub_with_signature(text, options)
    if args.check:
        if generated != text:
            sys.exit(f"{STUB.relative_to(ROOT)}: learn_reward's signature is not the module's; run "
                     f"scripts/docs/options.py --write")
        print("options: the stub's learn_reward signature is the module's")
    elif generated != text:
        STUB.write_text(generated, encoding="utf-8")
        print(f"options: rewrote learn_reward's signature in {STUB.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
