"""Matplotlib figures as inline SVG text: no files, no external references, stable ids."""

from __future__ import annotations

import functools
import io
import itertools
import re
from collections.abc import Callable
from typing import ParamSpec, TypeVar

import matplotlib

matplotlib.use("Agg")  # headless: the report is rendered on CI machines without a display

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

P = ParamSpec("P")
R = TypeVar("R")

STYLE = {
    "svg.hashsalt": "assure",     # deterministic element ids, so reports diff cleanly
    "svg.fonttype": "none",       # keep text as text: smaller, searchable, printable
    "font.size": 9,
    "axes.spines.top": False,
    "axes.spines.right": False,
}
"""Matplotlib settings of the report's figures (applied per figure, never globally)."""


def styled(draw: Callable[P, R]) -> Callable[P, R]:
    """Run a plotting function under STYLE, so other matplotlib users are left alone."""

    @functools.wraps(draw)
    def wrapper(*args: P.args, **kwargs: P.kwargs) -> R:
        with plt.rc_context(STYLE):
            return draw(*args, **kwargs)

    return wrapper


_counter = itertools.count()
_space = "f"


def reset_ids(space: str = "f") -> None:
    """Number figures from 0 again, their ids prefixed ``<space><n>-``: the same report
    renders to the same bytes. A section drawn in another process takes a space of its own,
    so its ids never meet the others' (assure.report.parallel)."""
    global _counter, _space
    _counter, _space = itertools.count(), space


def id_state() -> tuple[itertools.count, str]:
    """Where figure numbering stands (to draw a section aside and carry on after it)."""
    return _counter, _space


def set_id_state(state: tuple[itertools.count, str]) -> None:
    global _counter, _space
    _counter, _space = state


def figure_svg(fig: Figure, trim: bool = True) -> str:
    """The figure as an ``<svg>`` element; closes the figure.

    Ids are prefixed per figure so several inline SVGs never share one, and the RDF metadata
    (which names external vocabularies) is dropped. ``trim`` fits the canvas to what is
    drawn (a label longer than its margin stays whole); without it the figure keeps its
    size, for figures whose labels are all known (one draw fewer).
    """
    buf = io.StringIO()
    fig.savefig(buf, format="svg", metadata={"Date": None},
                bbox_inches="tight" if trim else None)
    plt.close(fig)
    text = buf.getvalue()
    text = text[text.index("<svg"):]
    text = re.sub(r"<metadata>.*?</metadata>\s*", "", text, flags=re.S)
    prefix = f"{_space}{next(_counter)}-"
    text = re.sub(r'id="([^"]+)"', lambda m: f'id="{prefix}{m.group(1)}"', text)
    text = re.sub(r'href="#([^"]+)"', lambda m: f'href="#{prefix}{m.group(1)}"', text)
    text = re.sub(r"url\(#([^)]+)\)", lambda m: f"url(#{prefix}{m.group(1)})", text)
    return text.replace("<svg ", '<svg class="plot" role="img" ', 1)


def fixed_layout(fig: Figure, left: float, right: float, top: float, bottom: float,
                 wspace: float = 0.2, hspace: float = 0.2) -> None:
    """Margins in inches (gaps as shares of a panel, as matplotlib's ``wspace``/``hspace``).

    ``tight_layout`` measures every tick label to find them, half of drawing a figure of
    many panels; the report's figures pass what it found for them instead.
    """
    width, height = fig.get_figwidth(), fig.get_figheight()
    fig.subplots_adjust(left=left / width, right=1 - right / width, top=1 - top / height,
                        bottom=bottom / height, wspace=wspace, hspace=hspace)


def new_figure(width: float, height: float, nrows: int = 1, ncols: int = 1, **kw):
    """A figure and its axes (size in inches)."""
    return plt.subplots(nrows, ncols, figsize=(width, height), squeeze=False, **kw)
