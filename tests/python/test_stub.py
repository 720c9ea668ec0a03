"""The type stub python/hscot/_hscot.pyi and the compiled module declare the same names."""

from __future__ import annotations

import ast
import inspect
import pathlib

import hscot._hscot as compiled


def stub_names():
    tree = ast.parse((pathlib.Path(compiled.__file__).parent / "_hscot.pyi").read_text())
    functions, classes = set(), {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            functions.add(node.name)
        elif isinstance(node, ast.ClassDef):
            classes[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
    return functions, classes


def module_names():
    functions, classes = set(), {}
    for name, value in vars(compiled).items():
        if name.startswith("_"):
            continue
        if inspect.isclass(value):
            members = {m for m in vars(value) if not m.startswith("_") or m in ("__init__", "__len__",
                                                                                 "__getitem__", "__eq__")}
            classes[name] = members
        elif callable(value):
            functions.add(name)
    return functions, classes


def test_stub_matches_module():
    stub_functions, stub_classes = stub_names()
    functions, classes = module_names()
    assert stub_functions == functions
    assert set(stub_classes) == set(classes)
    for name, members in classes.items():
        if name == "HscotError":
            continue
        # pybind11 adds __init__ to every class (raising TypeError where none is bound); the stub lists real ones
        assert members - {"__init__"} == stub_classes[name] - {"__init__"}, name


def test_docstrings():
    for name, value in vars(compiled).items():
        if not name.startswith("_") and callable(value) and not inspect.isclass(value):
            doc = value.__doc__ or ""
            assert len(doc.splitlines()) >= 3, f"{name} has no docstring"
