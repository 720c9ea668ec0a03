"""The figure check: what a reader needs of a figure, verified from its artists as Matplotlib's Agg renderer lays
them out (tests/python/test_figures.py runs it on every figure function).

``check_figure(fig)`` raises FigureCheckError naming every problem:
  - text over text: two drawn texts (titles, axis and tick labels, value labels, legend entries) whose boxes overlap;
  - a legend over data: a legend's box meets a line, bar, band, error bar or image of the axes it covers;
  - a legend entry that matches nothing: its handle has not the colour (and line style, marker or hatch) of any
    data drawn under its name (hscot.plots.style.names), nor a colour of an image it explains;
  - a value label over data: a value label (hscot.plots.style.value_label) meets a bar, an error bar or a line;
  - a number shown falsely: a tick or value label with more significant digits than the figure's (style.set_display)
    or a nonzero value below its display floor ("1.27e-19" where "< 0.001" belongs).
"""

from __future__ import annotations

import math
import re
from typing import Any, Iterable, List, Optional, Tuple

import matplotlib
from matplotlib.collections import Collection, PathCollection
from matplotlib.colors import to_rgb
from matplotlib.image import AxesImage
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.text import Text
from matplotlib.transforms import Bbox

from hscot.plots import style

TOLERANCE = 1.0  # pixels two boxes may share (anti-aliasing, rounding)


class FigureCheckError(AssertionError):
    """A figure a reader would not accept; the message lists every problem, one per line."""


def check_figure(fig: Any) -> None:
    """Raise FigureCheckError when the figure has any problem (see the module's docstring)."""
    found = problems(fig)
    if found:
        raise FigureCheckError(f"{len(found)} problem(s):\n  " + "\n  ".join(found))


def problems(fig: Any) -> List[str]:
    """Every problem of the figure, drawn with Agg; [] for a figure a reader accepts."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg  # pylint: disable=import-outside-toplevel

    if not isinstance(fig.canvas, FigureCanvasAgg):
        FigureCanvasAgg(fig)
    with matplotlib.rc_context(getattr(fig, "hscot_rc", {})):
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        texts = drawn_texts(fig)
        boxes = [(t, t.get_window_extent(renderer)) for t in texts]
        found = overlapping_texts(boxes)
        found += legends_over_data(fig, renderer)
        found += unmatched_entries(fig)
        found += labels_over_data(fig, boxes, renderer)
        found += false_numbers(fig, texts)
    return found


# --- what is drawn ------------------------------------------------------------------------------------------------

def drawn_tick_labels(ax: Any) -> List[Text]:
    """The tick labels the axes draws (ticks inside the view, labels switched on)."""
    labels: List[Text] = []
    if not ax.axison:
        return labels
    for axis in (ax.xaxis, ax.yaxis):
        if not axis.get_visible():
            continue
        for tick in axis._update_ticks():  # pylint: disable=protected-access  # the ticks a draw draws
            labels += [label for label in (tick.label1, tick.label2) if label.get_visible()]
    return labels


def drawn_texts(fig: Any) -> List[Text]:
    """Every visible, non-empty text the figure draws."""
    ticks = {id(t) for ax in fig.axes for axis in (ax.xaxis, ax.yaxis)
             for tick in axis.get_major_ticks() + axis.get_minor_ticks() for t in (tick.label1, tick.label2)}
    axis_texts = {id(t): ax for ax in fig.axes for axis in (ax.xaxis, ax.yaxis)
                  for t in (axis.label, axis.get_offset_text())}
    out = []
    for text in fig.findobj(Text):
        if id(text) in ticks or not visible(text) or not text.get_text().strip():
            continue
        ax = axis_texts.get(id(text))
        if ax is not None and not ax.axison:
            continue
        out.append(text)
    for ax in fig.axes:
        if ax.get_visible():
            out += [t for t in drawn_tick_labels(ax) if t.get_text().strip()]
    return out


def visible(artist: Any) -> bool:
    """Whether the artist and the axes or legend holding it are visible."""
    while artist is not None:
        if not artist.get_visible():
            return False
        artist = getattr(artist, "axes", None) if getattr(artist, "axes", None) is not artist else None
    return True


def data_artists(ax: Any) -> List[Any]:
    """The axes' plotted data: lines (error bars' caps among them), bars and other patches, collections (bands,
    error bars, scatter), images."""
    return [a for a in list(ax.lines) + list(ax.patches) + list(ax.collections) + list(ax.images)
            if a.get_visible() and (a.get_alpha() is None or a.get_alpha() > 0)]


def meets(artist: Any, box: Bbox, renderer: Any) -> bool:
    """Whether the drawn artist reaches into the display box (clipped to its axes, shrunk by TOLERANCE)."""
    ax = artist.axes
    clip = ax.bbox if artist.get_clip_on() else None
    region = box if clip is None else Bbox.intersection(box, clip)
    if region is None:
        return False
    region = Bbox.from_extents(region.x0 + TOLERANCE, region.y0 + TOLERANCE, region.x1 - TOLERANCE,
                               region.y1 - TOLERANCE)
    if region.width <= 0 or region.height <= 0:
        return False
    if isinstance(artist, AxesImage):
        return artist.get_window_extent(renderer).overlaps(region)
    if isinstance(artist, Line2D):
        points = artist.get_transform().transform(artist.get_xydata())
        if any(region.contains(x, y) for x, y in points if math.isfinite(x) and math.isfinite(y)):
            return True
        if artist.get_linestyle() in ("None", "none", "", " "):
            return False
        path = artist.get_transform().transform_path(artist.get_path())
        return path.intersects_bbox(region, filled=False)
    if isinstance(artist, Patch):
        path = artist.get_transform().transform_path(artist.get_path())
        return path.intersects_bbox(region, filled=artist.get_fill())
    if isinstance(artist, Collection):
        if isinstance(artist, PathCollection):  # markers at offsets
            points = artist.get_offset_transform().transform(artist.get_offsets())
            return any(region.contains(x, y) for x, y in points)
        transform = artist.get_transform()
        filled = len(artist.get_facecolor()) > 0 and artist.get_facecolor()[0][3] > 0
        return any(transform.transform_path(p).intersects_bbox(region, filled=filled) for p in artist.get_paths())
    return False


# --- the checks ---------------------------------------------------------------------------------------------------

def describe(text: Text) -> str:
    return repr(text.get_text()[:40])


def overlapping_texts(boxes: List[Tuple[Text, Bbox]]) -> List[str]:
    found = []
    for i, (a, box_a) in enumerate(boxes):
        for b, box_b in boxes[i + 1:]:
            shared = Bbox.intersection(box_a, box_b)
            if shared is not None and shared.width > TOLERANCE and shared.height > TOLERANCE:
                found.append(f"text over text: {describe(a)} and {describe(b)}")
    return found


def legends(fig: Any) -> List[Tuple[Any, List[Any]]]:
    """(legend, the axes it may cover): a figure legend covers every axes, an axes legend its own."""
    out = [(legend, list(fig.axes)) for legend in fig.legends]
    out += [(ax.get_legend(), [ax]) for ax in fig.axes if ax.get_legend() is not None]
    return [(legend, axes) for legend, axes in out if legend.get_visible()]


def legends_over_data(fig: Any, renderer: Any) -> List[str]:
    found = []
    for legend, axes in legends(fig):
        box = legend.get_window_extent(renderer)
        for ax in axes:
            for artist in data_artists(ax):
                if meets(artist, box, renderer):
                    name = getattr(artist, "hscot_entry", None) or artist.get_label() or type(artist).__name__
                    found.append(f"legend over data: the legend covers {type(artist).__name__} {name!r}")
                    break
    return found


def handles_of(legend: Any) -> List[Any]:
    return list(getattr(legend, "legend_handles", None) or getattr(legend, "legendHandles", []))


def key_colour(artist: Any) -> Optional[Tuple[float, ...]]:
    """The colour a reader matches: a line's colour, a filled patch's face, an open patch's edge."""
    if isinstance(artist, Line2D):
        return rgb(artist.get_color())
    if isinstance(artist, Patch):
        return rgb(artist.get_facecolor() if artist.get_fill() and artist.get_facecolor()[3] > 0
                   else artist.get_edgecolor())
    if isinstance(artist, Collection):
        colours = artist.get_facecolor() if len(artist.get_facecolor()) else artist.get_edgecolor()
        return rgb(colours[0]) if len(colours) else None
    return None


def rgb(colour: Any) -> Tuple[float, ...]:
    return tuple(round(c, 3) for c in to_rgb(colour))


def dashes(artist: Any) -> Any:
    pattern = getattr(artist, "_unscaled_dash_pattern", None)  # the dash pattern, however it was given
    if pattern is None or pattern[1] is None:
        return None
    return (round(pattern[0], 2), tuple(round(d, 2) for d in pattern[1]))


def agrees(handle: Any, artist: Any) -> bool:
    """Whether a legend handle looks like the data artist: colour, and line style, marker or hatch."""
    if key_colour(handle) != key_colour(artist):
        return False
    if isinstance(handle, Line2D) and isinstance(artist, Line2D):
        return handle.get_marker() == artist.get_marker() and dashes(handle) == dashes(artist) and \
            (handle.get_linestyle() in ("None", "none")) == (artist.get_linestyle() in ("None", "none"))
    if isinstance(handle, Patch) and isinstance(artist, Patch):
        return (handle.get_hatch() or "") == (artist.get_hatch() or "") and \
            handle.get_linestyle() == artist.get_linestyle()
    return True


def image_has(fig: Any, colour: Tuple[float, ...]) -> bool:
    import numpy as np  # pylint: disable=import-outside-toplevel

    for ax in fig.axes:
        for image in ax.images:
            array = np.asarray(image.get_array(), dtype=float)
            if array.ndim == 3 and np.any(np.all(np.abs(array[..., :3] - np.array(colour)) < 2e-3, axis=-1)):
                return True
    return False


def unmatched_entries(fig: Any) -> List[str]:
    found = []
    for legend, axes in legends(fig):
        artists = [a for ax in axes for a in data_artists(ax)]
        for handle, text in zip(handles_of(legend), legend.get_texts()):
            label = text.get_text()
            named = [a for a in artists if getattr(a, "hscot_entry", None) == label or a.get_label() == label]
            if named:
                if not any(agrees(handle, a) for a in named):
                    found.append(f"legend entry {label!r}: its handle looks like none of the data it names")
            elif not (isinstance(handle, Patch) and image_has(fig, key_colour(handle))):
                found.append(f"legend entry {label!r}: names no data drawn")
    return found


def labels_over_data(fig: Any, boxes: List[Tuple[Text, Bbox]], renderer: Any) -> List[str]:
    found = []
    for text, box in boxes:
        if not getattr(text, "hscot_value", False) or text.axes is None:
            continue
        for artist in data_artists(text.axes):
            if meets(artist, box, renderer):
                found.append(f"value label {describe(text)} over {type(artist).__name__} "
                             f"{getattr(artist, 'hscot_entry', None) or artist.get_label()!r}")
                break
    return found


# --- numbers ------------------------------------------------------------------------------------------------------

NUMBER = re.compile(r"^\s*(?P<less><\s*)?(?P<number>[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)\s*(?P<unit>%|×)?\s*$")
POWER = re.compile(r"^\s*(?P<less><\s*)?10\^\{?(?P<exponent>[-+]?\d+)\}?\s*$")
UNSUPER = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺", "0123456789-+")


def parse_number(text: str) -> Optional[Tuple[float, int, bool]]:
    """(value, significant digits, stated as a floor "< x") of a label that is one number; None otherwise."""
    text = text.replace("−", "-").replace("$", "").replace("\\mathdefault", "").replace("{", "").replace("}", "")
    text = re.sub(r"10([⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺]+)", lambda m: "10^" + m.group(1).translate(UNSUPER), text)
    text = text.replace("\\times", "×").replace("^-", "^-").strip()
    power = POWER.match(text)
    if power:
        return 10.0 ** int(power.group("exponent")), 1, bool(power.group("less"))
    match = NUMBER.match(text)
    if not match:
        return None
    number = match.group("number")
    mantissa = re.split("[eE]", number)[0].lstrip("+-")
    digits = mantissa.replace(".", "").lstrip("0")
    if "." not in mantissa:
        digits = digits.rstrip("0")
    return float(number), max(1, len(digits)), bool(match.group("less"))


def false_numbers(fig: Any, texts: Iterable[Text]) -> List[str]:
    floor = getattr(fig, "hscot_floor", None)
    most = getattr(fig, "hscot_digits", style.SIGNIFICANT_DIGITS)
    ticks = {id(t) for ax in fig.axes for t in drawn_tick_labels(ax)}
    found = []
    for text in texts:
        if id(text) not in ticks and not getattr(text, "hscot_value", False):
            continue
        parsed = parse_number(text.get_text())
        if parsed is None:
            continue
        value, digits, stated = parsed
        if digits > most:
            found.append(f"number {describe(text)}: {digits} significant digits, more than {most}")
        if floor is not None and value != 0 and abs(value) < floor * (1 - 1e-9) and not stated:
            found.append(f"number {describe(text)}: below the display floor {style.plain(floor)}")
    return found
