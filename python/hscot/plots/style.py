"""The one visual language of hscot's figures: colours, markers and line styles per method, sizes for a paper's
column, honest value labels and axes, and the writing of every figure as PNG, PDF and SVG.

Every figure module draws through this one, so that
  - a teacher (method) has the same colour, marker, line style and hatch in every figure, whatever the registry's
    order or the methods present (METHODS; tests/python/test_figures.py checks it covers the registry);
  - the colours are the Okabe–Ito colour-blind-safe palette, with marker, line style or hatch as a second channel;
  - fonts are sized for a single column (SINGLE_COLUMN wide) or a double column (DOUBLE_COLUMN) at print size;
  - values below a stated display floor are never printed as measurements ("< 0.001", "0"), value labels keep the
    significant digits the standard error supports (at most SIGNIFICANT_DIGITS), and quantities spanning orders of
    magnitude get a symmetric-log axis whose ticks are plain decimals;
  - legends sit outside the axes, below the panels.
hscot.plots.check verifies the result of each figure from its artists.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple

from hscot.plots.output import save_figure

# Okabe & Ito (2008), "Color Universal Design": eight colours distinguishable under the common colour-vision
# deficiencies; GREY completes it for a ninth series.
BLACK, ORANGE, SKY_BLUE, GREEN = "#000000", "#E69F00", "#56B4E9", "#009E73"
YELLOW, BLUE, VERMILLION, PURPLE, GREY = "#F0E442", "#0072B2", "#D55E00", "#CC79A7", "#999999"
PALETTE = [BLUE, VERMILLION, GREEN, ORANGE, PURPLE, SKY_BLUE, BLACK, YELLOW, GREY]

SINGLE_COLUMN, DOUBLE_COLUMN = 3.3, 7.0  # inches, a two-column paper's text columns
SIGNIFICANT_DIGITS = 3  # the most a tick or value label shows
REGRET_FLOOR = 1e-3  # regret and EPIC below this are shown as "< 0.001" (or "0" when exactly zero)
FORMATS = ("png", "pdf", "svg")
PNG_DPI = 200

# Sizes in points at print size: a paper's caption is about 8–9 pt, so labels are 8 and ticks 7.
RC: Dict[str, Any] = {
    "font.family": "sans-serif", "font.sans-serif": ["DejaVu Sans"], "font.size": 8, "axes.titlesize": 8,
    "axes.labelsize": 8, "xtick.labelsize": 7, "ytick.labelsize": 7, "legend.fontsize": 7, "figure.titlesize": 9,
    "axes.linewidth": 0.6, "xtick.major.width": 0.6, "ytick.major.width": 0.6, "lines.linewidth": 1.3,
    "lines.markersize": 4, "hatch.linewidth": 0.6, "grid.linewidth": 0.4, "grid.alpha": 0.5, "legend.frameon": False,
    "axes.spines.top": False, "axes.spines.right": False, "svg.hashsalt": "hscot", "svg.fonttype": "path",
    "pdf.fonttype": 42, "axes.unicode_minus": True, "axes.formatter.useoffset": False,
}


@dataclass(frozen=True)
class Style:
    """How one series is drawn: its colour, and the second channel for lines (marker, line style) and bars
    (hatch)."""

    colour: str
    marker: str
    linestyle: Any
    hatch: str


# One entry per teacher of the registry (src/teaching/TeacherRegistry.cpp): HSCOT is blue everywhere, uniform
# teaching vermillion, k-fold HSCOT green, the single-environment SCOT baselines orange, yellow and black.
METHODS: Dict[str, Style] = {
    "hscot": Style(BLUE, "o", "solid", ""),
    "hscot-implication": Style(SKY_BLUE, "s", (0, (5, 1.5)), "...."),
    "uniform": Style(VERMILLION, "^", (0, (1.5, 1.5)), "////"),
    "hscot-kfold": Style(GREEN, "D", (0, (4, 1.5, 1, 1.5)), "xxx"),
    "uniform-kfold": Style(PURPLE, "v", (0, (1, 1)), "\\\\\\\\"),
    "scot-largest": Style(ORANGE, "P", (0, (6, 2)), "++"),
    "scot-random": Style(YELLOW, "X", (0, (3, 1, 1, 1, 1, 1)), "oo"),
    "scot-best": Style(BLACK, "*", (0, (2, 2)), "--"),
    "largest-first": Style(GREY, "h", (0, (8, 2, 1, 2)), "||"),
}
# The query strategies of `hscot queries next`; "hscot-estimate" is HSCOT under the current estimate, so it keeps
# HSCOT's colour with a line style of its own.
STRATEGIES: Dict[str, Style] = {
    "random": Style(GREY, "o", (0, (1.5, 1.5)), ""),
    "volume-removal": Style(ORANGE, "s", (0, (5, 1.5)), ""),
    "max-min": Style(PURPLE, "^", (0, (4, 1.5, 1, 1.5)), ""),
    "hscot-estimate": Style(BLUE, "D", (0, (6, 2)), ""),
}
# The feedback modalities by their position in the modality table (hscot.plots.modalities), for figures whose series
# are modalities (budget sweeps, the questions on a teaching map).
MODALITY_COLOURS = [BLUE, VERMILLION, PURPLE, GREEN, ORANGE, SKY_BLUE, BLACK, YELLOW]
MODALITY_MARKERS = ["o", "s", "^", "D", "v", "P", "X", "h"]
FALLBACK_MARKERS = ["o", "s", "^", "D", "v", "P", "X", "h", "*"]


def _fallback(name: str) -> Style:
    """A stable style for a name no table lists (a teacher added later): a grey with a marker from its name."""
    code = sum(ord(c) * (k + 1) for k, c in enumerate(name))
    return Style(GREY, FALLBACK_MARKERS[code % len(FALLBACK_MARKERS)], "solid", ["..", "++", "oo"][code % 3])


def method_style(name: str) -> Style:
    """The style of a teacher, the same in every figure."""
    return METHODS.get(name) or _fallback(name)


def strategy_style(name: str) -> Style:
    return STRATEGIES.get(name) or _fallback(name)


def modality_style(position: int) -> Style:
    """The style of the modality at `position` of the modality table (grey for an unknown one, position < 0)."""
    if position < 0:
        return Style(GREY, "o", "solid", "")
    return Style(MODALITY_COLOURS[position % len(MODALITY_COLOURS)],
                 MODALITY_MARKERS[position % len(MODALITY_MARKERS)], "solid", "")


# --- figures ------------------------------------------------------------------------------------------------------

def figure(width: float, height: float, **subplots: Any) -> Tuple[Any, Any]:
    """A figure of `width` × `height` inches (SINGLE_COLUMN or DOUBLE_COLUMN wide) in this style, with subplots; no
    pyplot, so that drawing never touches the caller's backend."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg  # pylint: disable=import-outside-toplevel
    from matplotlib.figure import Figure  # pylint: disable=import-outside-toplevel

    with rc():
        fig = Figure(figsize=(width, height))
        FigureCanvasAgg(fig)  # text extents are measured with Agg, as the PNG is drawn
        axes = fig.subplots(**subplots) if subplots else None
    fig.hscot_rc = dict(RC)
    fig.hscot_floor = None
    fig.hscot_digits = SIGNIFICANT_DIGITS
    return fig, axes


def rc():
    """The style's rc context (for drawing into a figure made by figure())."""
    import matplotlib  # pylint: disable=import-outside-toplevel

    return matplotlib.rc_context(RC)


def set_display(fig: Any, floor: Optional[float], digits: int = SIGNIFICANT_DIGITS) -> None:
    """Record the figure's display floor and significant digits (what hscot.plots.check holds its labels to)."""
    fig.hscot_floor = floor
    fig.hscot_digits = digits


def names(artist: Any, entry: str) -> Any:
    """Mark `artist` as data of the legend entry `entry` (hscot.plots.check compares the entry's handle with it)."""
    artist.hscot_entry = entry
    return artist


def value_label(text: Any) -> Any:
    """Mark a text as a value label (held to the display floor and the significant digits)."""
    text.hscot_value = True
    return text


def save(fig: Any, out_dir: str, stem: str, formats: Sequence[str] = FORMATS) -> List[str]:
    """Write the figure as OUT_DIR/STEM.png, .pdf and .svg (deterministic bytes), each whole or not at all; returns
    the paths."""
    metadata = {"png": {"Software": None}, "pdf": {"CreationDate": None, "ModDate": None, "Producer": None,
                                                   "Creator": None},
                "svg": {"Date": None, "Creator": None}}
    written = []
    import matplotlib  # pylint: disable=import-outside-toplevel

    with matplotlib.rc_context(RC):
        for kind in formats:
            path = os.path.join(out_dir, f"{stem}.{kind}")
            options: Dict[str, Any] = {"metadata": metadata[kind], "bbox_inches": "tight", "pad_inches": 0.03}
            if kind == "png":
                options["dpi"] = PNG_DPI
            save_figure(fig, path, **options)
            written.append(path)
    return written


# --- numbers ------------------------------------------------------------------------------------------------------

SUPERSCRIPTS = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def plain(value: float) -> str:
    """A tick value as a plain decimal with at most SIGNIFICANT_DIGITS digits: 0.001, 0.5, 10, 2000."""
    if value == 0:
        return "0"
    text = f"{value:.{SIGNIFICANT_DIGITS}g}"
    if "e" in text:  # 1e+04 → 10000, 1e-05 → 0.00001
        exponent = int(text.split("e")[1])
        text = f"{value:.{max(0, -exponent + SIGNIFICANT_DIGITS - 1)}f}".rstrip("0").rstrip(".") \
            if exponent < 0 else f"{value:.0f}"
    return text.replace("-", "−")


def compact(value: float) -> str:
    """A tick value in few characters: 500, 3k, 10k, 1M."""
    for factor, suffix in ((1e6, "M"), (1e3, "k")):
        if abs(value) >= factor:
            return plain(value / factor) + suffix
    return plain(value)


def floor_text(floor: float) -> str:
    return "< " + plain(floor)


def decimals_for(se: float) -> int:
    """Decimals that show a standard error's leading digit (two digits when it starts with 1 or 2)."""
    exponent = math.floor(math.log10(se))
    leading = se / 10 ** exponent
    return max(0, -exponent + (1 if leading < 3 else 0))


def format_value(value: float, se: Optional[float] = None, floor: Optional[float] = REGRET_FLOOR,
                 digits: int = SIGNIFICANT_DIGITS) -> str:
    """A value label: "0" for an exact zero, "< FLOOR" below the display floor, else the value with the decimals its
    standard error supports (at most `digits` significant digits)."""
    if math.isnan(value):
        return "n/a"
    if value == 0:
        return "0"
    if floor is not None and abs(value) < floor:
        return floor_text(floor)
    magnitude = math.floor(math.log10(abs(value)))
    most = max(0, digits - 1 - magnitude)  # decimals that keep `digits` significant digits
    decimals = most if se is None or math.isnan(se) or se <= 0 else min(most, decimals_for(se))
    text = f"{value:.{decimals}f}"
    if floor is not None and abs(float(text)) < floor:
        return floor_text(floor)
    return text.replace("-", "−")


def symlog_axis(ax: Any, top: float, floor: float = REGRET_FLOOR, axis: str = "y") -> None:
    """A symmetric-log axis from 0 to above `top`: linear below `floor`, one decade per tick above it, the ticks
    plain decimals (0, 0.001, 0.01, ..., 100)."""
    from matplotlib.ticker import FixedLocator, FuncFormatter, NullLocator  # pylint: disable=import-outside-toplevel

    top = max(top, floor * 10)
    high = math.ceil(math.log10(top) + 1e-9)
    low = round(math.log10(floor))
    ticks = [0.0] + [10.0 ** k for k in range(low, high + 1)]
    target = ax.yaxis if axis == "y" else ax.xaxis
    (ax.set_yscale if axis == "y" else ax.set_xscale)("symlog", linthresh=floor, linscale=0.6)
    target.set_major_locator(FixedLocator(ticks))
    target.set_minor_locator(NullLocator())
    target.set_major_formatter(FuncFormatter(lambda v, _pos: plain(v)))
    (ax.set_ylim if axis == "y" else ax.set_xlim)(0.0, 10.0 ** high)


def spans_orders(values: Iterable[float], floor: float = REGRET_FLOOR) -> bool:
    """Whether positive values span more than two orders of magnitude above the floor (a symmetric-log axis then)."""
    positive = [v for v in values if v is not None and not math.isnan(v) and v > floor]
    return bool(positive) and max(positive) / max(min(positive), floor) > 100


# --- layout -------------------------------------------------------------------------------------------------------

def legend_below(fig: Any, handles: List[Any], columns: Optional[int] = None, gap: float = 0.04) -> Any:
    """The figure's legend centred below every axes, their tick labels and axis labels (so it covers no data and no
    label); `columns` entries per row (default: as many as fit the figure's width)."""
    renderer = fig.canvas.get_renderer()
    fig.canvas.draw()
    bottom = min(ax.get_tightbbox(renderer).y0 for ax in fig.axes if ax.get_visible()) / fig.bbox.height
    columns = columns or len(handles)
    with rc():
        while True:
            legend = fig.legend(handles=handles, loc="upper center", ncol=max(1, columns),
                                bbox_to_anchor=(0.5, bottom - gap / fig.get_figheight()), frameon=False,
                                handlelength=2.4, columnspacing=1.2)
            width = legend.get_window_extent(renderer).width
            if width <= fig.bbox.width * 1.02 or columns <= 1:
                return legend
            legend.remove()
            columns -= 1


def lift_labels(ax: Any, texts: List[Any], factor: float = 1.25) -> None:
    """Raise the axes' top until every text of `texts` (value labels above bars) lies inside it."""
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    for _ in range(40):
        top = ax.get_window_extent(renderer).y1
        if all(t.get_window_extent(renderer).y1 <= top for t in texts):
            return
        low, high = ax.get_ylim()
        if ax.get_yscale() == "symlog":
            ax.set_ylim(low, high * factor ** 2)
        else:
            ax.set_ylim(low, low + (high - low) * factor)
