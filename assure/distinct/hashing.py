"""Canonical 64-bit hashes of layouts, computed for whole batches at once.

The obstacle bitmap of a layout is packed into 64-bit words and folded through the
splitmix64 finaliser (a bijection on 64-bit words, so two bitmaps that differ only in the
last word never collide); the grid size seeds the fold, and start and goal are folded in
last. Two distinct layouts collide with probability about 2**-64 per pair, so among
n_train x n_variants pairs the expected number of false matches is n_train * n_variants / 2**64
(4e-7 for 10 million training layouts against 800,000 test variants). Reported example pairs
are checked cell by cell, not by hash.
"""

from __future__ import annotations

import numpy as np

HASH_BITS = 64
"""Width of the hashes; part of what a report states about its own false-match odds."""

_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)
_GOLDEN = np.uint64(0x9E3779B97F4A7C15)


def mix64(x: np.ndarray) -> np.ndarray:
    """splitmix64's finaliser, elementwise on a uint64 array (wraps mod 2**64 by design)."""
    x = x ^ (x >> np.uint64(30))
    x = x * _M1
    x = x ^ (x >> np.uint64(27))
    x = x * _M2
    return x ^ (x >> np.uint64(31))


def pack_grids(blocked: np.ndarray) -> np.ndarray:
    """(B, W, H) bool grids as (B, n_words) uint64: the bitmap in ``x * H + y`` order."""
    n = blocked.shape[0]
    packed = np.packbits(blocked.reshape(n, -1), axis=1)
    pad = -packed.shape[1] % 8
    if pad:
        packed = np.concatenate([packed, np.zeros((n, pad), dtype=np.uint8)], axis=1)
    return np.ascontiguousarray(packed).view("<u8")


def obstacle_hashes(words: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """Hash of (size, obstacle bitmap) per row of ``pack_grids`` output."""
    w, h = size
    acc = mix64(np.full(words.shape[0], (w << 32) | h, dtype=np.uint64) ^ _GOLDEN)
    for j in range(words.shape[1]):
        acc = mix64(acc ^ words[:, j])
    return acc


def layout_hashes(
    obstacle_hash: np.ndarray, size: tuple[int, int], start: np.ndarray, goal: np.ndarray
) -> np.ndarray:
    """Hash of the whole layout (size, obstacles, start, goal) from its obstacle hash."""
    h = size[1]
    start_idx = (start[:, 0] * h + start[:, 1]).astype(np.uint64)
    goal_idx = (goal[:, 0] * h + goal[:, 1]).astype(np.uint64)
    ends = mix64(((start_idx << np.uint64(32)) | goal_idx) ^ _GOLDEN)
    return mix64(obstacle_hash ^ ends)
