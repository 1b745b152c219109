"""The Layout: one Grid-World episode's map, start and goal.

The layout contract is in docs/architecture.md.

Coordinates: x grows east, y grows north, (0, 0) is the south-west cell.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from assure.errors import LayoutError
from assure.limits import MAX_GRID_SIDE

Cell = tuple[int, int]
_CONTENT_KEYS = ("size", "obstacles", "start", "goal")
_KNOWN_KEYS = {"size", "obstacles", "start", "goal", "id", "tags", "seed"}


@dataclass(frozen=True)
class Layout:
    """A validated, immutable layout. Build one with :meth:`from_dict` or :meth:`create`.

    Example:
        >>> lay = Layout.create([5, 4], [[2, 1], [1, 1]], [0, 0], [4, 3], id="tiny")
        >>> lay.obstacles, lay.label
        (((1, 1), (2, 1)), 'tiny')
        >>> lay.to_json()
        '{"size":[5,4],"obstacles":[[1,1],[2,1]],"start":[0,0],"goal":[4,3],"id":"tiny"}'
        >>> Layout.from_dict(lay.to_dict()) == lay
        True
        >>> Layout.create([5, 4], [], [0, 0], [5, 0])
        Traceback (most recent call last):
        ...
        assure.errors.LayoutError: layout: field 'goal' [5, 0] is off the 5x4 grid (x < 5, y < 4)
    """

    size: Cell
    """Grid width and height in cells."""
    obstacles: tuple[Cell, ...]
    """Blocked cells, sorted, no duplicates."""
    start: Cell
    """The drone's start cell."""
    goal: Cell
    """The anomaly's cell."""
    id: str | None = None
    """Optional name, kept in records and reports."""
    tags: tuple[str, ...] = field(default=())
    """Optional labels, e.g. ``("cul-de-sac", "depth=4")``."""
    seed: int | None = None
    """Optional seed the layout was sampled from."""

    @classmethod
    def create(cls, size: Any, obstacles: Any, start: Any, goal: Any, **extra: Any) -> Layout:
        """Validate plain values and build a Layout (obstacles are sorted)."""
        return cls.from_dict(
            {"size": size, "obstacles": obstacles, "start": start, "goal": goal, **extra}
        )

    @classmethod
    def from_dict(cls, data: Any, where: str = "layout") -> Layout:
        """Build from the JSON form; a bad field raises LayoutError naming ``where`` and it."""
        if not isinstance(data, dict):
            raise LayoutError(f"{where}: expected a JSON object with size, obstacles, start, goal")
        _check_keys(data, where)
        size = _pair(data["size"], where, "size", lo=1)
        if max(size) > MAX_GRID_SIDE:
            raise LayoutError(f"{where}: field 'size' {list(size)}: sides are at most "
                              f"{MAX_GRID_SIDE} (docs/limits.md)")
        start = _cell(data["start"], size, where, "start")
        goal = _cell(data["goal"], size, where, "goal")
        obstacles = _obstacles(data["obstacles"], size, where)
        if start == goal:
            raise LayoutError(f"{where}: field 'goal' equals 'start' {list(start)}; move one")
        blocked = set(obstacles)
        for name, cell in (("start", start), ("goal", goal)):
            if cell in blocked:
                raise LayoutError(f"{where}: field '{name}' {list(cell)} is on an obstacle")
        return cls(size, obstacles, start, goal, *_extras(data, where))

    def to_dict(self) -> dict[str, Any]:
        """The JSON form (optional keys only when set)."""
        out: dict[str, Any] = {
            "size": list(self.size),
            "obstacles": [list(c) for c in self.obstacles],
            "start": list(self.start),
            "goal": list(self.goal),
        }
        if self.id is not None:
            out["id"] = self.id
        if self.tags:
            out["tags"] = list(self.tags)
        if self.seed is not None:
            out["seed"] = self.seed
        return out

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), separators=(",", ":"))

    @property
    def content_hash(self) -> str:
        """sha256 of the canonical content (size, obstacles, start, goal; not id/tags/seed)."""
        canon = {k: v for k, v in self.to_dict().items() if k in _CONTENT_KEYS}
        text = json.dumps(canon, separators=(",", ":"), sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()

    def blocked_grid(self) -> np.ndarray:
        """Boolean array of shape (W, H), indexed ``[x, y]``, True where an obstacle is."""
        grid = np.zeros(self.size, dtype=bool)
        if self.obstacles:
            xs, ys = zip(*self.obstacles, strict=True)
            grid[list(xs), list(ys)] = True
        return grid

    @property
    def label(self) -> str:
        """A name for records: the id, else the seed, else a short content hash."""
        if self.id is not None:
            return self.id
        if self.seed is not None:
            return f"seed-{self.seed}"
        return self.content_hash[:12]


def _check_keys(data: dict[str, Any], where: str) -> None:
    for key in ("size", "obstacles", "start", "goal"):
        if key not in data:
            raise LayoutError(f"{where}: missing field '{key}'")
    unknown = sorted(set(data) - _KNOWN_KEYS)
    if unknown:
        raise LayoutError(
            f"{where}: unknown field '{unknown[0]}'; allowed: {', '.join(sorted(_KNOWN_KEYS))}"
        )


def _is_int(value: Any) -> bool:
    return isinstance(value, int | np.integer) and not isinstance(value, bool)


def _pair(value: Any, where: str, name: str, lo: int = 0) -> Cell:
    if not (isinstance(value, list | tuple) and len(value) == 2 and all(map(_is_int, value))):
        raise LayoutError(
            f"{where}: field '{name}' must be a pair of integers [x, y], got {value!r}"
        )
    x, y = int(value[0]), int(value[1])
    if x < lo or y < lo:
        raise LayoutError(f"{where}: field '{name}' {[x, y]} must be at least {lo}")
    return x, y


def _cell(value: Any, size: Cell, where: str, name: str) -> Cell:
    x, y = _pair(value, where, name)
    if x >= size[0] or y >= size[1]:
        raise LayoutError(
            f"{where}: field '{name}' {[x, y]} is off the {size[0]}x{size[1]} grid "
            f"(x < {size[0]}, y < {size[1]})"
        )
    return x, y


def _obstacles(value: Any, size: Cell, where: str) -> tuple[Cell, ...]:
    if not isinstance(value, list | tuple):
        raise LayoutError(f"{where}: field 'obstacles' must be a list of [x, y] cells")
    cells = [_cell(c, size, where, f"obstacles[{i}]") for i, c in enumerate(value)]
    seen: set[Cell] = set()
    for i, c in enumerate(cells):
        if c in seen:
            raise LayoutError(f"{where}: field 'obstacles[{i}]' {list(c)} is a duplicate")
        seen.add(c)
    return tuple(sorted(cells))


def _extras(data: dict[str, Any], where: str) -> tuple[str | None, tuple[str, ...], int | None]:
    ident = data.get("id")
    if ident is not None and not isinstance(ident, str):
        raise LayoutError(f"{where}: field 'id' must be a string")
    tags = data.get("tags", [])
    if not (isinstance(tags, list | tuple) and all(isinstance(t, str) for t in tags)):
        raise LayoutError(f"{where}: field 'tags' must be a list of strings")
    seed = data.get("seed")
    if seed is not None and not _is_int(seed):
        raise LayoutError(f"{where}: field 'seed' must be an integer")
    return ident, tuple(tags), None if seed is None else int(seed)
