"""Hand-built SVG drawings: layouts as grids (north up) and the GSN argument diagram."""

from __future__ import annotations

from html import escape
from typing import Any

import networkx as nx

VERDICT_COLOURS = {"holds": "#1a7f37", "fails": "#cf222e", "no-evidence": "#9a6700",
                   None: "#57606a"}


def layout_svg(layout: dict[str, Any], px: int = 150) -> str:
    """A layout dict drawn as a grid: dark obstacles, green start, red goal, north up."""
    w, h = (int(v) for v in layout["size"])
    cell = max(2.0, px / max(w, h))
    width, height = w * cell, h * cell
    parts = [f'<svg class="grid" viewBox="0 0 {width:g} {height:g}" width="{width:g}" '
             f'height="{height:g}" role="img" aria-label="layout {w}x{h}">',
             f'<rect width="{width:g}" height="{height:g}" fill="#f6f8fa" stroke="#8c959f"/>']

    def square(x: int, y: int, fill: str) -> str:
        return (f'<rect x="{x * cell:g}" y="{(h - 1 - y) * cell:g}" width="{cell:g}" '
                f'height="{cell:g}" fill="{fill}"/>')

    parts += [square(int(x), int(y), "#24292f") for x, y in layout.get("obstacles", [])]
    parts.append(square(*(int(v) for v in layout["start"]), "#2da44e"))
    parts.append(square(*(int(v) for v in layout["goal"]), "#cf222e"))
    parts.append("</svg>")
    return "".join(parts)


COLUMNS = (("goal", 0), ("strategy", 1), ("goal", 2), ("strategy", 3), ("goal", 4),
           ("solution", 5))
BOX_W, BOX_H, GAP_X, GAP_Y = 190, 46, 40, 10


def argument_svg(g: nx.DiGraph) -> str | None:
    """The GSN argument left to right: goals (rectangles), strategies (parallelograms),
    solutions (circles, one per requirement summarising its items), context (rounded)."""
    columns = _columns(g)
    if not columns[0]:
        return None
    height = max(len(c) for c in columns) * (BOX_H + GAP_Y) + 40
    width = len(columns) * (BOX_W + GAP_X) + 120  # room for the solutions' labels
    pos = {n: (10 + ci * (BOX_W + GAP_X), _y(ri, len(col), height))
           for ci, col in enumerate(columns) for ri, n in enumerate(col)}
    out = [f'<svg class="argument" viewBox="0 0 {width} {height}" width="{width}" '
           f'height="{height}" role="img" aria-label="safety argument">']
    # Edges between goals of one column (derived requirements) would cross the boxes; the
    # report lists "derived from" under each requirement instead.
    out += [_edge(pos[a], pos[b]) for a, b in g.edges if a in pos and b in pos
            and g.edges[a, b]["relation"] == "supported_by" and pos[a][0] < pos[b][0]]
    out += [_context_edge(pos[a], pos[b]) for a, b in g.edges if a in pos and b in pos
            and g.edges[a, b]["relation"] == "in_context_of"]
    out += [_box(g, n, *pos[n]) for n in pos]
    out.append("</svg>")
    return "".join(out)


def _columns(g: nx.DiGraph) -> list[list[str]]:
    cols: list[list[str]] = [[] for _ in range(6)]
    for node, data in g.nodes(data=True):
        if node.startswith("gsn:") and data.get("kind") in ("goal", "strategy"):
            cols[data["level"]].append(node)
    cols[5] = [f"{n}#sn" for n in cols[4]]
    for col in cols:
        col.sort()
    # Context and assumptions sit under the top goal they frame.
    cols[0] += sorted(n for n, k in g.nodes(data="kind") if k == "context" and n.startswith("gsn:"))
    return cols


def _y(row: int, n_rows: int, height: int) -> float:
    band = height / max(n_rows, 1)
    return band * row + (band - BOX_H) / 2


def _edge(a: tuple[float, float], b: tuple[float, float]) -> str:
    x1, y1, x2, y2 = a[0] + BOX_W, a[1] + BOX_H / 2, b[0], b[1] + BOX_H / 2
    return (f'<path d="M{x1:.0f},{y1:.0f} C{x1 + 20:.0f},{y1:.0f} {x2 - 20:.0f},{y2:.0f} '
            f'{x2:.0f},{y2:.0f}" fill="none" stroke="#8c959f" stroke-width="1"/>')


def _context_edge(a: tuple[float, float], b: tuple[float, float]) -> str:
    x = a[0] + BOX_W / 2
    return (f'<line x1="{x:.0f}" y1="{a[1] + BOX_H:.0f}" x2="{x:.0f}" y2="{b[1]:.0f}" '
            'stroke="#8c959f" stroke-dasharray="4 3"/>')


def _box(g: nx.DiGraph, node: str, x: float, y: float) -> str:
    if node.endswith("#sn"):
        return _solution(g, node[:-3], x, y)
    data = g.nodes[node]
    colour = VERDICT_COLOURS.get(data.get("verdict"), "#57606a")
    label = node.removeprefix("gsn:")
    text = _wrap(data.get("text", ""), 34, 2)
    if data["kind"] == "context":
        shape = (f'<rect x="{x:.0f}" y="{y:.0f}" width="{BOX_W}" height="{BOX_H}" rx="14" '
                 f'fill="#f6f8fa" stroke="#8c959f"/>')
    elif data["kind"] == "strategy":
        shape = (f'<polygon points="{x + 10:.0f},{y:.0f} {x + BOX_W:.0f},{y:.0f} '
                 f'{x + BOX_W - 10:.0f},{y + BOX_H:.0f} {x:.0f},{y + BOX_H:.0f}" '
                 f'fill="#ffffff" stroke="#57606a"/>')
    else:
        shape = (f'<rect x="{x:.0f}" y="{y:.0f}" width="{BOX_W}" height="{BOX_H}" fill="#ffffff" '
                 f'stroke="{colour}" stroke-width="{2 if data.get("verdict") else 1}"/>')
    body = _text(x, y, label, text)
    req = data.get("requirement")
    return f'<a href="#req-{escape(req)}">{shape}{body}</a>' if req else shape + body


def _solution(g: nx.DiGraph, goal: str, x: float, y: float) -> str:
    items = [t for t in g.successors(goal) if g.nodes[t].get("kind") == "solution"]
    verdict = g.nodes[goal].get("verdict")
    colour = VERDICT_COLOURS.get(verdict if items else "no-evidence")
    req = g.nodes[goal].get("requirement", "")
    label = f"Sn: {len(items)} item(s)" if items else "no solution (undeveloped)"
    cx, cy, r = x + 18, y + BOX_H / 2, 16
    return (f'<a href="#ev-{escape(req)}"><circle cx="{cx:.0f}" cy="{cy:.0f}" r="{r}" '
            f'fill="{colour}" fill-opacity="0.15" stroke="{colour}"/>'
            f'<text x="{cx + r + 6:.0f}" y="{cy + 4:.0f}" font-size="11">{escape(label)}: '
            f'{escape(verdict or "no evidence yet")}</text></a>')


def _text(x: float, y: float, label: str, lines: list[str]) -> str:
    out = [f'<text x="{x + 14:.0f}" y="{y + 13:.0f}" font-size="10" font-weight="bold">'
           f"{escape(label)}</text>"]
    out += [f'<text x="{x + 14:.0f}" y="{y + 26 + 11 * i:.0f}" font-size="9">{escape(s)}</text>'
            for i, s in enumerate(lines)]
    return "".join(out)


def _wrap(text: str, width: int, n_lines: int) -> list[str]:
    words, lines, line = text.split(), [], ""
    for word in words:
        if len(line) + len(word) + 1 > width:
            lines.append(line)
            line = word
        else:
            line = f"{line} {word}".strip()
    lines.append(line)
    if len(lines) > n_lines:
        lines = lines[:n_lines]
        lines[-1] = lines[-1][: width - 1] + "…"
    return lines
