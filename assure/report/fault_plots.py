"""The fault study's figures (inline SVG): one panel set per navigator and configuration."""

from __future__ import annotations

import math

import matplotlib
import numpy as np
from matplotlib.ticker import MaxNLocator

from assure.report.fault_view import FaultPanelSet, FaultPoint, fault_rows, panel_sets
from assure.report.svg import figure_svg, fixed_layout, new_figure, styled
from assure.shield.modes import ShieldMode

METRICS = (("collision rate", "collision rate (95% CP)"),
           ("success", "success over solvable (95% CP)"),
           ("steps", "steps per successful episode"))
"""(what, panel title): the three panels of each fault kind."""


MARKERS = "osD^vPX*<>"


def shield_styles(modes: list[str]) -> dict[str, dict]:
    """The same colour and marker for a shield mode in every figure of the report; ``off``
    dashed. Distinct markers keep lines that coincide (off and mask for a navigator that
    never proposes a blocked move) both visible."""
    cmap = matplotlib.colormaps["tab10"]
    return {mode: {"color": cmap(i % 10), "marker": MARKERS[i % len(MARKERS)],
                   "ls": "--" if mode == "off" else "-"} for i, mode in enumerate(modes)}


def _values(points: list[FaultPoint], what: str) -> tuple[np.ndarray, np.ndarray | None]:
    """(y, yerr (2, n) or None) of one metric along a curve."""
    if what == "steps":
        return np.array([p.mean_steps for p in points]), None
    if what == "success":
        y, bounds = [p.success for p in points], [p.success_bounds for p in points]
    else:
        y, bounds = [p.collisions.value for p in points], [p.collisions.bounds for p in points]
    y = np.array(y, float)
    lo, hi = np.array([b[0] for b in bounds]), np.array([b[1] for b in bounds])
    if np.isnan(lo).all():
        return y, None
    # Interval ends as distances from the point; an unknown end draws no bar.
    return y, np.nan_to_num(np.vstack([y - lo, hi - y]), nan=0.0).clip(min=0.0)


@styled
def fault_panels(panel: FaultPanelSet, styles: dict[str, dict]) -> str | None:
    """A row per fault kind: collisions, success and path length against the level."""
    kinds = list(panel.curves)  # the config's order: the sensing and motion faults first
    if not kinds:
        return None
    fig, axes = new_figure(10.5, 1.9 * len(kinds) + 0.6, len(kinds), len(METRICS))
    for row, kind in enumerate(kinds):
        for col, (what, title) in enumerate(METRICS):
            ax = axes[row][col]
            curves = panel.curves[kind]
            for shield in sorted(curves, key=_canonical):  # legend in the canonical order
                _draw(ax, sorted(curves[shield], key=lambda p: p.level), what,
                      styles.get(shield, {}), shield)
            ax.margins(x=0.06)  # interval bars at the first and last level clear the spines
            ax.set_title(f"{kind}: {title}", fontsize=8)
            ax.tick_params(labelsize=7)
            # Few ticks: levels such as 0.005 would otherwise run into each other.
            ax.xaxis.set_major_locator(MaxNLocator(4, steps=[1, 2, 5, 10]))
            ax.yaxis.set_major_locator(MaxNLocator(5, steps=[1, 2, 5, 10]))
            # From zero, so a small rate or a small extra cost is not drawn as a large one.
            # A line at zero sits just above the axis, not hidden under it.
            top = ax.get_ylim()[1] if what == "steps" else min(1.02, ax.get_ylim()[1])
            ax.set_ylim(bottom=-0.03 * top, top=top)
        axes[row][0].set_ylabel("rate", fontsize=7)
        axes[row][2].set_ylabel("steps", fontsize=7)
    for col in range(len(METRICS)):
        axes[-1][col].set_xlabel("fault level (0: none)", fontsize=7)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", ncol=min(4, len(labels)), fontsize=7,
               frameon=False, title="shield", title_fontsize=7)
    legend_in = 0.25 + 0.17 * math.ceil(len(labels) / 4)  # its title and rows, in inches
    # Every label here is known (fault kinds, metrics, levels): fixed margins, no trim.
    fixed_layout(fig, left=0.66, right=0.14, top=legend_in + 0.14, bottom=0.49,
                 wspace=0.18, hspace=0.37)
    return figure_svg(fig, trim=False)


def _draw(ax, points: list[FaultPoint], what: str, style: dict, label: str) -> None:
    x = np.array([p.level for p in points])
    y, yerr = _values(points, what)
    look = {"ms": 3, "lw": 1.0, "mfc": "none", **style}
    if yerr is None:
        ax.plot(x, y, label=label, **look)
    else:
        ax.errorbar(x, y, yerr=yerr, capsize=2, elinewidth=0.7, label=label, **look)


def faults_section(results: dict) -> dict:
    """The report's fault section: a figure per panel set, and every run as a table row."""
    panels = panel_sets(results)
    modes = sorted({s for p in panels for c in p.curves.values() for s in c}, key=_canonical)
    styles = shield_styles(modes)
    figures = [{"title": p.title, "svg": fault_panels(p, styles)} for p in panels]
    return {"figures": [f for f in figures if f["svg"]], "rows": fault_rows(results)}


def _canonical(mode: str) -> tuple[int, str]:
    """A shield mode's place in ShieldMode.choices() (off, mask, then by parts)."""
    choices = ShieldMode.choices()
    return (choices.index(mode), mode) if mode in choices else (len(choices), mode)
