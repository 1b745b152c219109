"""Solvability and shortest paths: breadth-first wavefronts over many grids at once."""

from __future__ import annotations

import numpy as np

UNREACHABLE = -1
"""Distance value of a cell from which the goal cannot be reached."""


def _dilate(mask: np.ndarray) -> np.ndarray:
    """Cells 4-adjacent to a True cell of ``mask`` (shape (B, W, H)), within the grid."""
    out = np.zeros_like(mask)
    out[:, 1:, :] |= mask[:, :-1, :]
    out[:, :-1, :] |= mask[:, 1:, :]
    out[:, :, 1:] |= mask[:, :, :-1]
    out[:, :, :-1] |= mask[:, :, 1:]
    return out


def distance_fields(
    blocked: np.ndarray, goal: np.ndarray, until: np.ndarray | None = None
) -> np.ndarray:
    """Shortest 4-connected path length to the goal from every cell, for B grids at once.

    ``blocked`` is (B, W, H) bool, ``goal`` (B, 2). Obstacles and cells cut off from the goal
    get UNREACHABLE. One wavefront step per distance, so the cost is
    O(longest distance x B x W x H) in vector operations. With ``until`` (B, 2), a grid's
    wavefront stops once it reaches that cell: every cell nearer the goal is exact, the
    rest stay UNREACHABLE (enough to descend from ``until``, at a fraction of the cost).
    A small batch (GRAPH_CELLS) is searched as a graph instead, with the same result.
    """
    if blocked.size <= GRAPH_CELLS:
        return _graph_fields(blocked, goal, until)
    n = blocked.shape[0]
    dist = np.full(blocked.shape, UNREACHABLE, dtype=np.int32)
    front = np.zeros_like(blocked)
    front[np.arange(n), goal[:, 0], goal[:, 1]] = True
    front &= ~blocked
    rows, work = np.arange(n), _Wavefront(~blocked, dist, front, until)
    d = 0
    while True:
        work.dist[work.front] = d
        alive = work.alive()
        if not alive.any():
            break
        if alive.sum() < len(rows) // 2:
            # Grids whose wave has finished drop out, so a few long waves do not make
            # every grid in the batch pay for their length.
            dist[rows] = work.dist
            rows, work = rows[alive], work.keep(alive)
        else:
            work.front[~alive] = False
        work.advance()
        d += 1
    dist[rows] = work.dist
    return dist


def open_fields(size: tuple[int, int], goal: np.ndarray, until: np.ndarray | None = None
                ) -> np.ndarray:
    """:func:`distance_fields` of obstacle-free grids, without a search: on an open grid
    the shortest path is the Manhattan distance (and with ``until``, the wavefront stops
    at that cell's distance, so the cells beyond it stay UNREACHABLE as there)."""
    w, h = size
    dist = (np.abs(np.arange(w)[None, :, None] - goal[:, 0, None, None])
            + np.abs(np.arange(h)[None, None, :] - goal[:, 1, None, None])).astype(np.int32)
    if until is not None:
        reach = dist[np.arange(len(goal)), until[:, 0], until[:, 1]]
        dist[dist > reach[:, None, None]] = UNREACHABLE
    return dist


GRAPH_CELLS = 8192
"""Batches of at most this many cells are searched as a graph (scipy.sparse.csgraph, in C):
a replanning drone's one grid costs a wavefront some sixty rounds of numpy calls, 2 to 5
times the graph search; on larger batches the wavefront's vector operations win."""


def _graph_fields(blocked: np.ndarray, goal: np.ndarray, until: np.ndarray | None) -> np.ndarray:
    """:func:`distance_fields` by breadth-first search on the free cells' graph; cut at
    ``until``'s distance, as the wavefront stops there, so every value is the same."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra

    b, w, h = blocked.shape
    free = ~blocked.reshape(-1)
    x, y = np.divmod(np.arange(w * h), h)
    inside = np.stack([x > 0, y > 0, y < h - 1, x < w - 1], axis=1)
    # Neighbours in ascending index order (W, S, N, E of cell x * h + y): sorted CSR rows.
    nbr = np.arange(b * w * h)[:, None] + np.array([-h, -1, 1, h])
    ok = np.tile(inside, (b, 1)) & free[:, None]
    ok[ok] &= free[nbr[ok]]
    indptr = np.zeros(b * w * h + 1, dtype=np.int64)
    np.cumsum(ok.sum(axis=1), out=indptr[1:])
    graph = csr_matrix((np.ones(int(indptr[-1])), nbr[ok], indptr), shape=(b * w * h,) * 2)
    goals = np.arange(b) * (w * h) + goal[:, 0] * h + goal[:, 1]
    found = dijkstra(graph, indices=goals, min_only=True, unweighted=True)
    dist = np.where(np.isfinite(found) & free, found, UNREACHABLE).astype(np.int32)
    dist = dist.reshape(b, w, h)
    if until is not None:
        at = dist[np.arange(b), until[:, 0], until[:, 1]]
        dist[(at != UNREACHABLE)[:, None, None] & (dist > at[:, None, None])] = UNREACHABLE
    return dist


class _Wavefront:
    """Working arrays of the grids whose breadth-first wave is still running."""

    def __init__(self, free, dist, front, until) -> None:
        self.free, self.dist, self.front, self.until = free, dist, front, until
        self.reached = front.copy()

    def alive(self) -> np.ndarray:
        alive = self.front.any(axis=(1, 2))
        if self.until is not None:
            idx = np.arange(len(alive))
            alive &= ~self.reached[idx, self.until[:, 0], self.until[:, 1]]
        return alive

    def keep(self, mask: np.ndarray) -> _Wavefront:
        until = None if self.until is None else self.until[mask]
        out = _Wavefront(self.free[mask], self.dist[mask], self.front[mask], until)
        out.reached = self.reached[mask]
        return out

    def advance(self) -> None:
        self.front = _dilate(self.front) & self.free & ~self.reached
        self.reached |= self.front


def shortest_lengths(blocked: np.ndarray, start: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """Optimal path length start->goal per grid (UNREACHABLE where unsolvable)."""
    # Each grid's wave may stop at its start: the start's distance is exact by then.
    dist = distance_fields(blocked, goal, until=start)
    return dist[np.arange(blocked.shape[0]), start[:, 0], start[:, 1]]


_IN_PLANE = np.zeros((3, 3, 3), dtype=bool)
_IN_PLANE[1] = [[0, 1, 0], [1, 1, 1], [0, 1, 0]]
"""4-connectivity within each grid of a (B, W, H) stack, none across grids."""


def is_solvable(blocked: np.ndarray, start: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """Bool per grid: can the start reach the goal (both free, one 4-connected region).

    Connected-component labelling (one C pass over the stack) instead of a wavefront: the
    same answer as ``shortest_lengths(...) != UNREACHABLE`` at a fraction of the cost, which
    matters where layouts are generated one at a time (scenario families, clutter tries).
    """
    from scipy import ndimage

    labels, _ = ndimage.label(~np.asarray(blocked, dtype=bool), structure=_IN_PLANE)
    rows = np.arange(labels.shape[0])
    at_start = labels[rows, start[:, 0], start[:, 1]]
    return (at_start != 0) & (at_start == labels[rows, goal[:, 0], goal[:, 1]])


def boxed_starts(blocked: np.ndarray, start: np.ndarray) -> np.ndarray:
    """Bool per grid: is every neighbour of the start an obstacle or off the grid?

    On such a layout every move collides, so a navigator that cannot halt (the paper's four
    moves) collides at its first step whatever it has learned; the mask shield halts there.

    Example:
        >>> walls = np.zeros((1, 3, 3), dtype=bool)
        >>> walls[0, 1, 0] = walls[0, 0, 1] = True
        >>> boxed_starts(walls, np.array([[0, 0]])).tolist()
        [True]
    """
    padded = np.pad(np.asarray(blocked, dtype=bool), ((0, 0), (1, 1), (1, 1)),
                    constant_values=True)
    rows = np.arange(padded.shape[0])
    x, y = start[:, 0] + 1, start[:, 1] + 1
    return (padded[rows, x, y + 1] & padded[rows, x + 1, y]
            & padded[rows, x, y - 1] & padded[rows, x - 1, y])
