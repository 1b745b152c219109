"""The report's figures (inline SVG): Fig. 9-style box plots, Fig. 7/8-style training curves
and the coverage heatmap (the fault curves: assure.report.fault_plots). Each returns None
when it has nothing to draw."""

from __future__ import annotations

import math
from typing import Any

import matplotlib
import numpy as np
from matplotlib import cbook

from assure.report.svg import figure_svg, fixed_layout, new_figure, styled


@styled
def length_boxplots(groups: dict[str, dict[str, list[int]]]) -> str | None:
    """One panel per configuration, one box per navigator: ``{config: {label: lengths}}``."""
    panels = {c: v for c, v in groups.items() if any(len(x) for x in v.values())}
    if not panels:
        return None
    ncols = min(4, len(panels))
    nrows = math.ceil(len(panels) / ncols)
    fig, axes = new_figure(2.6 * ncols, 2.4 * nrows, nrows, ncols)
    for ax, (config, boxes) in zip(axes.flat, panels.items(), strict=False):
        labels = [k for k, v in boxes.items() if len(v)]
        stats = cbook.boxplot_stats([boxes[k] for k in labels])
        for box in stats:  # each flier drawn once: 2000 lengths repeat few values (timeouts)
            box["fliers"] = np.unique(box["fliers"])
        ax.bxp(stats, showfliers=True, flierprops={"markersize": 2})
        ax.set_xticks(range(1, len(labels) + 1), labels, rotation=30, ha="right", fontsize=7)
        ax.set_title(config, fontsize=8)
        # Timeouts (1000 steps) sit far above typical lengths; a log axis shows both.
        ax.set_yscale("log")
        ax.set_ylabel("episode length (steps, log)")
    for ax in list(axes.flat)[len(panels):]:
        ax.set_visible(False)
    # Below each row, its longest navigator label (7 pt, at 30 degrees), then the next
    # row's title; the trim keeps a label longer than this estimate whole.
    longest = max(len(k) for boxes in panels.values() for k in boxes)
    bottom = 0.35 + 0.027 * longest
    gap = bottom + 0.17
    panel_h = (fig.get_figheight() - 0.31 - bottom - (nrows - 1) * gap) / nrows
    fixed_layout(fig, left=0.70, right=0.13, top=0.31, bottom=bottom, wspace=0.38,
                 hspace=gap / max(panel_h, 0.1))
    return figure_svg(fig)


TRAINING_PANELS = ((("mean_reward", "reward_mean"), ("std_reward", "reward_std"), "mean reward"),
                   (("mean_length", "length_mean"), ("std_length", "length_std"),
                    "mean episode length"),
                   (("success_rate",), (), "success rate"))
"""(value keys, spread keys, title): assure.training.log names first, the brief's second."""


def _pick(row: dict[str, Any], keys: tuple[str, ...]) -> float | None:
    return next((_num(row[k]) for k in keys if _num(row.get(k)) is not None), None)


@styled
def training_curves(policy: str, log: list[dict[str, Any]]) -> str | None:
    """Reward, length and success over training steps (band: +-1 std), lesson changes dotted."""
    rows = [r for r in log if isinstance(r, dict) and _num(r.get("steps")) is not None]
    panels = [p for p in TRAINING_PANELS if any(_pick(r, p[0]) is not None for r in rows)]
    if not panels:
        return None
    fig, axes = new_figure(3.0 * len(panels), 2.4, 1, len(panels))
    for ax, (keys, spread, title) in zip(axes.flat, panels, strict=True):
        pts = [(r["steps"], _pick(r, keys), _pick(r, spread)) for r in rows
               if _pick(r, keys) is not None]
        x, y = np.array([p[0] for p in pts], float), np.array([p[1] for p in pts], float)
        ax.plot(x, y, lw=1.2)
        if spread and all(p[2] is not None for p in pts):
            s = np.array([p[2] for p in pts], float)
            ax.fill_between(x, y - s, y + s, alpha=0.2, lw=0)
        _lesson_marks(ax, rows)
        ax.set_title(f"{policy}: {title}", fontsize=8)
        ax.set_xlabel("training steps")
    fixed_layout(fig, left=0.42, right=0.14, top=0.31, bottom=0.54, wspace=0.2)
    return figure_svg(fig)


def _lesson_marks(ax: Any, rows: list[dict[str, Any]]) -> None:
    last = None
    for r in rows:
        lesson = r.get("lesson")
        if last is not None and lesson != last:
            ax.axvline(r["steps"], color="0.7", lw=0.6, ls=":")
        last = lesson


def _num(v: Any) -> float | None:
    if isinstance(v, bool) or not isinstance(v, int | float):
        return None
    return None if math.isnan(v) else float(v)


@styled
def coverage_heatmap(counts: dict[str, dict[str, int]]) -> str | None:
    """Layouts per bin: a row per feature, its bins left to right, each cell labelled."""
    rows = sorted(counts)
    if not rows:
        return None
    width = max(len(counts[f]) for f in rows)
    grid = np.full((len(rows), width), np.nan)
    fig, axes = new_figure(min(11.0, 1.4 * width + 1.5), 0.42 * len(rows) + 0.9)
    ax = axes[0][0]
    for i, feature in enumerate(rows):
        for j, (label, n) in enumerate(counts[feature].items()):
            grid[i, j] = math.log10(n + 1)
            ax.text(j, i, f"{_short_label(label)}\n{n}", ha="center", va="center", fontsize=5.5,
                    color="white" if n == 0 else "black")
    cmap = matplotlib.colormaps["YlGn"].with_extremes(bad="white", under="#cf222e")
    ax.imshow(np.ma.masked_invalid(np.where(grid == 0, -1, grid)), cmap=cmap, aspect="auto",
              vmin=0.0, vmax=max(1.0, float(np.nanmax(grid))))
    ax.set_yticks(range(len(rows)), rows, fontsize=7)
    ax.set_xticks([])
    ax.set_title("layouts per coverage bin (red: uncovered)", fontsize=8)
    fig.tight_layout()
    return figure_svg(fig)


def _short_label(label: str, width: int = 14) -> str:
    return label if len(label) <= width else label[: width - 1] + "…"
