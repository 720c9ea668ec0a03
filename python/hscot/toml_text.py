"""A dict as TOML text: the configs ``hscot.run`` accepts as dicts are handed to the library as TOML.

Supported values are what configs hold: tables (nested dicts), strings, booleans, integers, floats (inf and nan
included), and lists of those or of lists. A key whose value is None is left out (the config's default: the way
result files and ``FeedbackSettings.to_dict()`` write an unset value, e.g. β of the rational teacher). Anything else
raises TypeError naming the key.
"""

from __future__ import annotations

import json
import math
from typing import Any, List, Mapping


def _value(value: Any, where: str) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)  # the shortest text that reads back to the same double
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string is a JSON string
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_value(item, f"{where}[{i}]") for i, item in enumerate(value)) + "]"
    raise TypeError(f"to_toml: {where} has a value of type {type(value).__name__}, which a config cannot hold")


def _key(key: Any, where: str) -> str:
    if not isinstance(key, str):
        raise TypeError(f"to_toml: {where} has a key of type {type(key).__name__}; keys are strings")
    return key if key and all(c.isalnum() or c in "_-" for c in key) else json.dumps(key)


def _table(table: Mapping[str, Any], path: List[str], lines: List[str]) -> None:
    where = ".".join(path) or "the config"
    scalars = [(k, v) for k, v in table.items() if not isinstance(v, Mapping) and v is not None]
    tables = [(k, v) for k, v in table.items() if isinstance(v, Mapping)]
    if path and (scalars or not tables):
        lines.append("[" + ".".join(_key(p, where) for p in path) + "]")
    for key, value in scalars:
        lines.append(f"{_key(key, where)} = {_value(value, f'{where}.{key}' if path else str(key))}")
    for key, value in tables:
        _table(value, path + [key], lines)


def to_toml(config: Mapping[str, Any]) -> str:
    """The TOML text of a config dict (tables as nested dicts)."""
    if not isinstance(config, Mapping):
        raise TypeError(f"to_toml: expected a dict, got {type(config).__name__}")
    lines: List[str] = []
    _table(config, [], lines)
    return "\n".join(lines) + "\n"
