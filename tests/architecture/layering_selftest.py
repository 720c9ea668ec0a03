#!/usr/bin/env python3
"""The layering test (layering_test.py) shown to fail: tiny trees in a temporary folder, each with a picture of its
own, on which the test must pass (a clean tree) or fail naming each offending file, line and rule (an include no
arrow allows, one a "never" rule forbids, a file of no part, a broken picture, modality dispatch outside the
allow-list, a figure importing the compiled module).

    /usr/bin/python3 tests/architecture/layering_selftest.py
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from pathlib import Path

TEST = Path(__file__).resolve().parent / "layering_test.py"

PICTURE = {
    "parts": {
        "Base": {"is": ["include/hscot/base/", "src/base/"], "says": "", "at": [0, 0]},
        "Mid": {"is": ["include/hscot/mid/", "src/mid/"], "says": "", "at": [0, 1]},
        "Top": {"is": ["include/hscot/top/", "src/top/", "apps/"], "says": "", "at": [0, 2]},
        "Bindings": {"is": ["bindings/"], "says": "", "at": [1, 2]},
        "Python": {"is": ["python/"], "says": "", "at": [2, 2]},
        "Plots": {"is": ["python/hscot/plots/"], "says": "", "at": [2, 1]},
    },
    "arrows": [["Mid", "Base"], ["Top", "Mid"], ["Bindings", "Top"], ["Python", "Bindings"]],
    "never": [["Base", "Top", "the base knows no top"], ["Plots", "Bindings", "figures draw without the module"]],
    "notes": [],
    "modality_dispatch_allowed": [],
}

CLEAN = {
    "include/hscot/base/Base.hpp": "#pragma once\nint base();\n",
    "src/base/Base.cpp": '#include "hscot/base/Base.hpp"\n\nint base() { return 1; }\n',
    "include/hscot/mid/Mid.hpp": '#pragma once\n#include "hscot/base/Base.hpp"\n',
    "src/mid/Mid.cpp": '#include "hscot/mid/Mid.hpp"\n#include "Local.hpp"\n',
    "src/mid/Local.hpp": '#pragma once\n#include "hscot/mid/Mid.hpp"\n',
    "include/hscot/top/Top.hpp": '#pragma once\n#include "hscot/mid/Mid.hpp"\n',
    "src/top/Top.cpp": ('#include "hscot/top/Top.hpp"\n'
                        '// #include "hscot/base/Base.hpp" in a comment is no include\n'
                        '/* #include "hscot/base/Base.hpp"\n   nor in a block comment */\n'
                        'const char* text = "switch (modality) { case Modality::A: }";  // nor in a string\n'),
    "apps/tool/main.cpp": '#include "Commands.hpp"\n#include "hscot/top/Top.hpp"\n#include <vector>\n',
    "apps/tool/Commands.hpp": '#pragma once\n#include "hscot/top/Top.hpp"\n',
    "bindings/Module.cpp": '#include "hscot/top/Top.hpp"\n',
    "python/hscot/__init__.py": "try:\n    from ._hscot import *\nexcept ImportError:\n    pass\n",
    "python/hscot/toml_text.py": "import json\n",
    "python/hscot/plots/__init__.py": "",
    "python/hscot/plots/fig.py": ("import json\nfrom hscot import toml_text\n\n\ndef lazy():\n"
                                  "    from hscot import run  # only when called\n    return run\n"
                                  'NAMES = ["demonstration+comparison", "estop"]\n'),
}

failed = 0


def write_tree(root: Path, files: dict[str, str], picture: dict) -> Path:
    for rel, text in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    picture_path = root / "picture.json"
    picture_path.write_text(json.dumps(picture, indent=1))
    return picture_path


def run(files: dict[str, str], picture: dict) -> subprocess.CompletedProcess:
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        picture_path = write_tree(root, files, picture)
        return subprocess.run([sys.executable, str(TEST), "--root", str(root), "--picture", str(picture_path)],
                              capture_output=True, text=True)


def expect(name: str, result: subprocess.CompletedProcess, code: int, lines: list[str], absent: list[str] = ()) -> None:
    global failed
    problems = []
    if result.returncode != code:
        problems.append(f"exit status {result.returncode}, expected {code}")
    out = result.stdout
    for line in lines:
        if line not in out:
            problems.append(f"missing: {line}")
    for line in absent:
        if line in out:
            problems.append(f"unexpected: {line}")
    if not out.strip() or "files scanned" not in out.strip().splitlines()[-1]:
        problems.append("no summary line")
    if problems:
        failed += 1
        print(f"FAIL {name}:")
        for p in problems:
            print("   ", p)
        print("   output:\n" + "".join("      " + l + "\n" for l in (out + result.stderr).splitlines()))
    else:
        print(f"ok   {name}")


def picture_with(**keys) -> dict:
    picture = json.loads(json.dumps(PICTURE))
    picture.update(keys)
    return picture


def main() -> int:
    expect("a clean tree passes", run(CLEAN, PICTURE), 0, [": OK"], ["no arrow", "never", "warning"])

    files = dict(CLEAN)
    files["src/top/Skip.cpp"] = '#include "hscot/top/Top.hpp"\n\n#include "hscot/base/Base.hpp"\n'
    files["src/top/Up.cpp"] = '#include "../base/Private.hpp"\n'
    files["src/base/Private.hpp"] = "#pragma once\n"
    files["src/base/Never.cpp"] = '#include "hscot/base/Base.hpp"\n#include "hscot/top/Top.hpp"\n'
    files["src/stray/Lost.cpp"] = "int lost();\n"
    files["src/top/Bad.cpp"] = '#include "hscot/top/Missing.hpp"\n'
    expect("forbidden, never-rule and unmapped files fail, each named", run(files, PICTURE), 1, [
        'src/top/Skip.cpp:3: Top -> Base (#include "hscot/base/Base.hpp"): no arrow allows it',
        'src/top/Up.cpp:1: Top -> Base (#include "../base/Private.hpp"): no arrow allows it',
        'src/base/Never.cpp:2: Base -> Top (#include "hscot/top/Top.hpp"): never: the base knows no top',
        "src/stray/Lost.cpp: belongs to no part of the picture",
        'src/top/Bad.cpp:1: #include "hscot/top/Missing.hpp" names no file of include/',
        "FAILED (5 failures)",
    ])

    # The most specific "is" entry wins: a single file of Base's folder is a part of its own.
    geo = {"is": ["include/hscot/base/Geo.hpp"], "says": "", "at": [1, 0]}
    picture = picture_with(parts=dict(PICTURE["parts"], Geo=geo))
    files = dict(CLEAN)
    files["include/hscot/base/Geo.hpp"] = "#pragma once\n"
    files["src/mid/Uses.cpp"] = '#include "hscot/base/Geo.hpp"\n'
    expect("a file part inside a folder part is its own part", run(files, picture), 1,
           ['src/mid/Uses.cpp:1: Mid -> Geo (#include "hscot/base/Geo.hpp"): no arrow allows it'])
    picture["arrows"].append(["Mid", "Geo"])
    expect("... and an arrow to it allows the include", run(files, picture), 0, [": OK"])

    picture = picture_with(parts=dict(PICTURE["parts"], Twin={"is": ["src/mid/"], "says": "", "at": [1, 1]}))
    expect("a file two parts claim alike fails", run(CLEAN, picture), 1,
           ["src/mid/Mid.cpp: belongs to more than one part (Mid, Twin)"])

    picture = picture_with(arrows=PICTURE["arrows"] + [["Base", "Top"], ["Mid", "Nowhere"]],
                           parts=dict(PICTURE["parts"], Gone={"is": ["src/gone/"], "says": "", "at": [3, 3]}))
    expect("a broken picture fails", run(CLEAN, picture), 1, [
        "picture: never Base -> Top (the base knows no top) contradicts the arrow Base -> Top",
        "picture: arrow Mid -> Nowhere names Nowhere, which is not a part",
        "picture: part Gone: \"is\" names the folder src/gone/, which does not exist",
    ])

    dispatch = ("enum class Modality { A, B };\n"
                "int f(Modality m) {\n"
                "  switch (m) { default: break; }\n"
                "  switch (\n      query.modality) {\n    case Modality::A: return 1;\n    default: break;\n  }\n"
                "  if (m == Modality::B) return 2;\n"
                "  return hscot::Modality::A != m ? 3 : 4;\n"
                "}\n")
    files = dict(CLEAN)
    files["src/mid/Dispatch.cpp"] = '#include "hscot/mid/Mid.hpp"\n' + dispatch
    files["python/hscot/plots/names.py"] = 'MODALITIES = ("demonstration", "comparison", "estop", "correction")\n'
    expect("modality dispatch fails outside the allow-list", run(files, PICTURE), 1, [
        "src/mid/Dispatch.cpp:5: modality dispatch outside the modality descriptors: switch (query.modality)",
        "src/mid/Dispatch.cpp:7: modality dispatch outside the modality descriptors: case Modality::A",
        "src/mid/Dispatch.cpp:10: modality dispatch outside the modality descriptors: == Modality::B",
        "src/mid/Dispatch.cpp:11: modality dispatch outside the modality descriptors: hscot::Modality::A !=",
        "python/hscot/plots/names.py:1: the modality names spelled out",
    ], ["Dispatch.cpp:4:", "Dispatch.cpp:3:", "plots/fig.py"])
    allowed = [{"path": path, "why": "to be moved"}
               for path in ("src/mid/", "python/hscot/plots/names.py", "src/base/Base.cpp", "src/gone.cpp")]
    expect("... and passes inside it, warning of unused entries",
           run(files, picture_with(modality_dispatch_allowed=allowed)), 0, [
               "warning: modality_dispatch_allowed: src/base/Base.cpp no longer dispatches on the modality",
               "warning: modality_dispatch_allowed: src/gone.cpp does not exist",
               ": OK",
           ], ["src/mid/", "names.py:"])

    files = dict(CLEAN)
    files["python/hscot/plots/a.py"] = "from hscot import _hscot\n"
    files["python/hscot/plots/b.py"] = "import hscot._hscot as m\n"
    files["python/hscot/plots/c.py"] = "try:\n    from .. import _hscot\nexcept ImportError:\n    pass\n"
    files["python/hscot/plots/d.py"] = "from hscot import run_toml, toml_text\n"
    files["python/hscot/plots/e.py"] = "def f():\n    from .._hscot import run_file\n    return run_file\n"
    rule = "Plots -> Bindings ({}: the compiled module hscot._hscot): never: figures draw without the module"
    expect("a figure importing the compiled module fails", run(files, PICTURE), 1, [
        "python/hscot/plots/a.py:1: " + rule.format("from hscot import _hscot"),
        "python/hscot/plots/b.py:1: " + rule.format("import hscot._hscot as m"),
        "python/hscot/plots/c.py:2: " + rule.format("from .. import _hscot"),
        "python/hscot/plots/d.py:1: " + rule.format("from hscot import run_toml, toml_text"),
        "python/hscot/plots/e.py:2: " + rule.format("from .._hscot import run_file"),
    ], ["plots/fig.py", "python/hscot/__init__.py"])

    print("layering self-test:", "OK" if not failed else f"{failed} FAILED")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
