#!/usr/bin/env python3
"""The code's include layering against the architecture picture (tests/architecture/architecture.json).

Every C++ file under include/, src/, apps/ and bindings/ belongs to exactly one part of the picture (the most
specific "is" entry wins: an exact file beats a folder, a longer folder a shorter one). Every quoted include of a
project file ("hscot/..." from include/, or "Foo.hpp" beside the including file) is an edge between two parts; an
edge within a part is always fine, any other needs its own arrow (arrows are not transitive) and must not be a
"never" rule. The Python package's imports of the compiled module hscot._hscot are edges to Bindings, checked the
same way (the figures, python/hscot/plots/, must draw without it).

A second check keeps dispatch on the feedback modality in the modality descriptors: a `switch` on a modality, a
`case Modality::` or a `==` / `!=` comparison with a `Modality::` value, and a line of python/hscot/plots/ that
spells out the modality names, fail outside the picture's "modality_dispatch_allowed" list.

    /usr/bin/python3 tests/architecture/layering_test.py [--root DIR] [--picture FILE]

Prints one line per failure and a one-line summary; exits 0 when the code matches the picture, 1 otherwise.
"""

from __future__ import annotations

import argparse
import ast
import json
import re
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
CPP_ROOTS = ("include", "src", "apps", "bindings")
CPP_SUFFIXES = (".hpp", ".cpp", ".h", ".cpp.in")
PLOTS_GLOB = "python/hscot/plots/*.py"
PYTHON_ROOT = "python"
COMPILED_MODULE = "hscot._hscot"
COMPILED_MODULE_PART = "Bindings"  # the part that builds hscot._hscot

INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*"')
INCLUDE_PATH = re.compile(r'^[ \t]*#[ \t]*include[ \t]*"([^"]+)"')
SWITCH = re.compile(r"\bswitch\s*\(")
MODALITY_VALUE = r"(?:\b(?:hscot\s*::\s*)?Modality\s*::\s*\w+)"
MODALITY_CASE = re.compile(r"\bcase\s+" + MODALITY_VALUE)
MODALITY_COMPARE = re.compile(r"[=!]=\s*" + MODALITY_VALUE + "|" + MODALITY_VALUE + r"\s*[=!]=")
RAW_PREFIX = re.compile(r"(?:^|\W)(?:u8|[uUL])?R$")  # what precedes the quote of a raw string literal
MODALITY_NAME_LITERAL = re.compile(r"""(['"])(demonstration|comparison|estop)\1""")


class Failures:
    def __init__(self) -> None:
        self.lines: list[str] = []

    def add(self, line: str) -> None:
        self.lines.append(line)


# ---------------------------------------------------------------------------------------------------------------
# The picture


class Part:
    def __init__(self, name: str, entries: list[str], root: Path) -> None:
        self.name = name
        self.entries = entries
        # Folders end in "/" (also a folder named without one); anything else is a single file.
        self.folders = [e if e.endswith("/") else e + "/" for e in entries if e.endswith("/") or (root / e).is_dir()]
        self.files = [e for e in entries if not e.endswith("/") and not (root / e).is_dir()]


def load_picture(picture_path: Path, failures: Failures) -> dict | None:
    try:
        picture = json.loads(picture_path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as error:
        failures.add(f"{picture_path}: cannot read the picture: {error}")
        return None
    if not isinstance(picture, dict) or not isinstance(picture.get("parts"), dict):
        failures.add(f"{picture_path}: the picture has no \"parts\" object")
        return None
    return picture


def check_picture(root: Path, picture: dict, failures: Failures) -> tuple[dict[str, Part], set, dict]:
    parts: dict[str, Part] = {}
    for name, body in picture["parts"].items():
        entries = body.get("is") if isinstance(body, dict) else None
        if not isinstance(entries, list) or not entries or not all(isinstance(e, str) and e for e in entries):
            failures.add(f"picture: part {name}: \"is\" must be a non-empty list of paths")
            continue
        for entry in entries:
            path = root / entry
            if entry.endswith("/") and not path.is_dir():
                failures.add(f"picture: part {name}: \"is\" names the folder {entry}, which does not exist")
            elif not entry.endswith("/") and not path.exists():
                failures.add(f"picture: part {name}: \"is\" names {entry}, which does not exist")
        parts[name] = Part(name, entries, root)

    arrows: set[tuple[str, str]] = set()
    for i, arrow in enumerate(picture.get("arrows", [])):
        if not (isinstance(arrow, list) and len(arrow) == 2 and all(isinstance(a, str) for a in arrow)):
            failures.add(f"picture: arrows[{i}] must be [from, to]")
            continue
        for name in arrow:
            if name not in parts:
                failures.add(f"picture: arrow {arrow[0]} -> {arrow[1]} names {name}, which is not a part")
        arrows.add((arrow[0], arrow[1]))

    never: dict[tuple[str, str], str] = {}
    for i, rule in enumerate(picture.get("never", [])):
        if not (isinstance(rule, list) and len(rule) == 3 and all(isinstance(a, str) for a in rule)):
            failures.add(f"picture: never[{i}] must be [from, to, why]")
            continue
        for name in rule[:2]:
            if name not in parts:
                failures.add(f"picture: never {rule[0]} -> {rule[1]} names {name}, which is not a part")
        if (rule[0], rule[1]) in arrows:
            failures.add(f"picture: never {rule[0]} -> {rule[1]} ({rule[2]}) contradicts the arrow "
                         f"{rule[0]} -> {rule[1]}")
        never[(rule[0], rule[1])] = rule[2]
    return parts, arrows, never


def part_of(rel: str, parts: dict[str, Part]) -> tuple[str | None, list[str]]:
    """The part a repository-relative path belongs to: the most specific entry wins (an exact file beats every
    folder, a longer folder a shorter one). Returns (the part or None, the parts tied for the most specific entry)."""
    best_rank = -1
    best: list[str] = []
    for part in parts.values():
        ranks = [1 << 30 for f in part.files if rel == f] + [len(f) for f in part.folders if rel.startswith(f)]
        for rank in ranks:
            if rank > best_rank:
                best_rank, best = rank, [part.name]
            elif rank == best_rank and rank >= 0 and part.name not in best:
                best.append(part.name)
    if best_rank < 0:
        return None, []
    return (best[0] if len(best) == 1 else None), best


# ---------------------------------------------------------------------------------------------------------------
# C++ text: comments and literals blanked, lines kept


def blank_cpp(text: str) -> str:
    """The text with comments and the contents of string and character literals replaced by spaces (newlines
    kept, so line numbers stay), so that a scan sees only code. The quotes of a literal are kept."""
    out: list[str] = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c == "/" and text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif c == "/" and text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == '"' and RAW_PREFIX.search(text[max(0, i - 4):i]):
            m = re.match(r'"([^()\\ \n]{0,16})\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            close = ")" + m.group(1) + '"'
            j = text.find(close, i + m.end())
            j = n if j < 0 else j + len(close)
            out.append('"' + re.sub(r"[^\n]", " ", text[i + 1:j - 1]) + '"')
            i = j
        elif c == '"' or (c == "'" and not (i > 0 and text[i - 1].isalnum())):  # not a digit separator 1'000
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j, n - 1)
            out.append(c + re.sub(r"[^\n]", " ", text[i + 1:j]) + text[j])
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def line_of(text: str, offset: int) -> int:
    return text.count("\n", 0, offset) + 1


def cpp_files(root: Path) -> list[Path]:
    found = []
    for top in CPP_ROOTS:
        folder = root / top
        if folder.is_dir():
            found += [p for p in folder.rglob("*") if p.is_file() and p.name.endswith(CPP_SUFFIXES)]
    return sorted(found)


def resolve_include(root: Path, including: Path, written: str) -> Path | None:
    """A quoted include as the compiler finds it: beside the including file, then in include/."""
    for candidate in (including.parent / written, root / "include" / written):
        if candidate.is_file():
            return candidate
    return None


# ---------------------------------------------------------------------------------------------------------------
# Python: imports of the compiled module


def python_module_of(root: Path, path: Path) -> str:
    rel = path.relative_to(root / PYTHON_ROOT).with_suffix("")
    names = list(rel.parts)
    if names[-1] == "__init__":
        names.pop()
    return ".".join(names)


def compiled_imports(root: Path, path: Path, source: str) -> list[tuple[int, str]]:
    """(line, statement) of every import in a file of the Python package that reaches the compiled module: an import
    of hscot._hscot (absolute or relative), and, at module level, a name imported from the package root hscot (whose
    names are the compiled module's) unless it is one of the package's own pure-Python submodules."""
    tree = ast.parse(source, filename=str(path))
    module = python_module_of(root, path)
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    package_dir = root / PYTHON_ROOT / "hscot"
    pure_submodules = {p.stem for p in package_dir.glob("*.py") if p.stem not in ("__init__", "_hscot")}
    pure_submodules |= {p.parent.name for p in package_dir.glob("*/__init__.py")}
    stack = list(tree.body)
    top_nodes = set()
    while stack:  # module-level statements, also inside if/try/with at module level, not inside def or class bodies
        node = stack.pop()
        top_nodes.add(id(node))
        if isinstance(node, (ast.If, ast.Try, ast.With, ast.For, ast.While)):
            for field in ("body", "orelse", "finalbody"):
                stack += getattr(node, field, [])
            stack += [s for h in getattr(node, "handlers", []) for s in h.body]
    lines = re.split(r"\r\n|\r|\n", source)  # as the parser counts lines
    found: list[tuple[int, str]] = []
    for node in ast.walk(tree):
        hit = False
        if isinstance(node, ast.Import):
            hit = any(a.name == COMPILED_MODULE or a.name.startswith(COMPILED_MODULE + ".") for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".") if package else []
                base = base[:len(base) - (node.level - 1)] if node.level > 1 else base
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target == COMPILED_MODULE or target.startswith(COMPILED_MODULE + "."):
                hit = True
            elif target == "hscot":
                names = {a.name for a in node.names}
                hit = "_hscot" in names or (id(node) in top_nodes and bool(names - pure_submodules))
        if hit:
            found.append((node.lineno, lines[node.lineno - 1].strip()))
    return sorted(found)


# ---------------------------------------------------------------------------------------------------------------
# Modality dispatch


def balanced_parens(text: str, open_at: int) -> str:
    depth, j = 0, open_at
    while j < len(text):
        if text[j] == "(":
            depth += 1
        elif text[j] == ")":
            depth -= 1
            if depth == 0:
                return text[open_at + 1:j]
        j += 1
    return text[open_at + 1:]


def modality_dispatch_cpp(code: str) -> list[tuple[int, str]]:
    found = []
    for m in SWITCH.finditer(code):
        controlled = balanced_parens(code, m.end() - 1)
        if "modality" in controlled.lower():
            found.append((line_of(code, m.start()), f"switch ({' '.join(controlled.split())})"))
    for pattern in (MODALITY_CASE, MODALITY_COMPARE):
        for m in pattern.finditer(code):
            found.append((line_of(code, m.start()), " ".join(m.group(0).split())))
    return sorted(set(found))


def modality_names_python(source: str) -> list[tuple[int, str]]:
    found = []
    for number, line in enumerate(re.split(r"\r\n|\r|\n", source), 1):
        if {m.group(2) for m in MODALITY_NAME_LITERAL.finditer(line)} == {"demonstration", "comparison", "estop"}:
            found.append((number, "the modality names spelled out"))
    return found


# ---------------------------------------------------------------------------------------------------------------


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", type=Path, default=HERE.parents[1], help="the repository root")
    parser.add_argument("--picture", type=Path, default=None,
                        help="the picture (default: ROOT/tests/architecture/architecture.json)")
    args = parser.parse_args(argv)
    root = args.root.resolve()
    picture_path = args.picture or (root / "tests/architecture/architecture.json")

    failures = Failures()
    warnings: list[str] = []
    picture = load_picture(picture_path, failures)
    if picture is None:
        for line in failures.lines:
            print(line)
        print("architecture: FAILED (no picture)")
        return 1
    parts, arrows, never = check_picture(root, picture, failures)

    allowed = []
    for i, entry in enumerate(picture.get("modality_dispatch_allowed", [])):
        if not (isinstance(entry, dict) and isinstance(entry.get("path"), str) and isinstance(entry.get("why"), str)):
            failures.add(f"picture: modality_dispatch_allowed[{i}] must be {{\"path\": ..., \"why\": ...}}")
            continue
        allowed.append(entry)
    used_allowances: set[str] = set()

    def allowed_here(rel: str) -> bool:  # marks every entry that allows rel as used
        paths = [e["path"] for e in allowed if rel == e["path"] or rel.startswith(e["path"].rstrip("/") + "/")]
        used_allowances.update(paths)
        return bool(paths)

    part_of_file: dict[str, str | None] = {}

    def mapped(rel: str) -> str | None:  # each file's failure once, however often it is included
        if rel not in part_of_file:
            part, ties = part_of(rel, parts)
            if part is None and ties:
                failures.add(f"{rel}: belongs to more than one part ({', '.join(ties)}): make one \"is\" entry more "
                             "specific")
            elif part is None:
                failures.add(f"{rel}: belongs to no part of the picture")
            part_of_file[rel] = part
        return part_of_file[rel]

    edges: dict[tuple[str, str], int] = {}
    includes = 0
    files = cpp_files(root)
    for path in files:
        rel = path.relative_to(root).as_posix()
        source = path.read_text(encoding="utf-8", errors="replace")
        code = blank_cpp(source)
        here = mapped(rel)
        original_lines = source.split("\n")
        for number, line in enumerate(code.split("\n"), 1):
            if not INCLUDE.match(line):
                continue
            m = INCLUDE_PATH.match(original_lines[number - 1])
            if not m:
                continue
            written = m.group(1)
            target = resolve_include(root, path, written)
            if target is None:
                if written.startswith("hscot/"):
                    failures.add(f"{rel}:{number}: #include \"{written}\" names no file of include/")
                continue  # a quoted include of something outside the tree
            try:
                target_rel = target.resolve().relative_to(root).as_posix()
            except ValueError:
                continue
            includes += 1
            there = mapped(target_rel) if target_rel.startswith(tuple(t + "/" for t in CPP_ROOTS)) else None
            if here is None or there is None or here == there:
                continue
            edges[(here, there)] = edges.get((here, there), 0) + 1
            edge = f"{rel}:{number}: {here} -> {there} (#include \"{written}\")"
            if (here, there) in never:
                failures.add(f"{edge}: never: {never[(here, there)]}")
            elif (here, there) not in arrows:
                failures.add(f"{edge}: no arrow allows it")

        for number, what in modality_dispatch_cpp(code):
            if not allowed_here(rel):
                failures.add(f"{rel}:{number}: modality dispatch outside the modality descriptors: {what}")

    python_files = sorted((root / PYTHON_ROOT).rglob("*.py")) if (root / PYTHON_ROOT).is_dir() else []
    plots = set((root).glob(PLOTS_GLOB))
    for path in python_files:
        rel = path.relative_to(root).as_posix()
        source = path.read_text(encoding="utf-8", errors="replace")
        here = mapped(rel)
        try:
            found = compiled_imports(root, path, source)
        except SyntaxError as error:
            failures.add(f"{rel}:{error.lineno}: cannot parse: {error.msg}")
            found = []
        for number, statement in found:
            includes += 1
            there = COMPILED_MODULE_PART
            if here is None or here == there:
                continue
            edges[(here, there)] = edges.get((here, there), 0) + 1
            edge = f"{rel}:{number}: {here} -> {there} ({statement}: the compiled module {COMPILED_MODULE})"
            if (here, there) in never:
                failures.add(f"{edge}: never: {never[(here, there)]}")
            elif (here, there) not in arrows:
                failures.add(f"{edge}: no arrow allows it")
        if path in plots:
            for number, what in modality_names_python(source):
                if not allowed_here(rel):
                    failures.add(f"{rel}:{number}: {what} (take them from the result files)")

    for entry in allowed:
        if not (root / entry["path"]).exists():
            warnings.append(f"warning: modality_dispatch_allowed: {entry['path']} does not exist: remove its entry")
        elif entry["path"] not in used_allowances:
            warnings.append(f"warning: modality_dispatch_allowed: {entry['path']} no longer dispatches on the "
                            "modality: remove its entry")

    for line in failures.lines:
        print(line)
    for line in warnings:
        print(line)
    status = "OK" if not failures.lines else f"FAILED ({len(failures.lines)} failures)"
    print(f"architecture: {len(files)} C++ and {len(python_files)} Python files scanned, {includes} project includes, "
          f"{len(edges)} part-to-part edges, {len(parts)} parts, {len(allowed)} modality allowances: {status}")
    return 0 if not failures.lines else 1


if __name__ == "__main__":
    sys.exit(main())
