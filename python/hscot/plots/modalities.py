"""The feedback modalities as the library's table lists them (include/hscot/feedback/Modality.hpp), for figures.

The commands that draw (`hscot report`, `hscot analyze`, `hscot queries export`, ...) pass the table in the
environment variable HSCOT_MODALITIES: a JSON list of {"name", "label", "column", "always_listed"} in the table's
order (`hscot.modalities()` returns the same from the compiled module). A figure module run by hand without it
treats every modality name it meets as its own label, in the order met, so no figure ever needs a list of names.
"""

import json
import os
from typing import Dict, Iterable, List

from hscot.plots import style

ENVIRONMENT_VARIABLE = "HSCOT_MODALITIES"


def listing() -> List[Dict[str, object]]:
    """The table's entries, or [] when no command passed it (or it is malformed)."""
    text = os.environ.get(ENVIRONMENT_VARIABLE, "")
    if not text:
        return []
    try:
        entries = json.loads(text)
    except ValueError:
        return []
    if not isinstance(entries, list):
        return []
    return [e for e in entries if isinstance(e, dict) and isinstance(e.get("name"), str)]


def names(found: Iterable[str] = ()) -> List[str]:
    """The table's modality names in its order, then any other name of `found` in the order met."""
    out = [str(e["name"]) for e in listing()]
    for name in found:
        if name not in out:
            out.append(name)
    return out


def paper_names() -> List[str]:
    """The modalities every result file lists (the paper's four): the settings a paper figure expects."""
    return [str(e["name"]) for e in listing() if e.get("always_listed")]


def label(name: str) -> str:
    """The modality's figure label ("Demo", "E-stop"), or its name."""
    for e in listing():
        if e["name"] == name and isinstance(e.get("label"), str):
            return str(e["label"])
    return name


def labels() -> Dict[str, str]:
    """name -> label for every modality of the table."""
    return {str(e["name"]): label(str(e["name"])) for e in listing()}


def order_key(name: str) -> int:
    """A sort key: the table's position (unknown names last)."""
    known = names()
    return known.index(name) if name in known else len(known)


def look(name: str) -> style.Style:
    """The modality's style (hscot.plots.style): its colour and marker by its table position, so that a modality
    keeps them in every figure (grey when unknown)."""
    known = names()
    return style.modality_style(known.index(name) if name in known else -1)


def colour(name: str) -> str:
    return look(name).colour
