"""Layout seeds in bulk: numpy's SeedSequence and PCG64 seeding, vectorised over many seeds.

A family stream seeds a generator per clutter try, ``default_rng(layout_seed(seed, j, t))``,
and the two SeedSequence hashings that costs (one for the layout seed, one inside
``default_rng``) took about 25 us a try, more than the draw itself. Here the hashing is
done for a whole batch of tries with numpy's uint32 arithmetic, and one PCG64 is set to
each seeded state in turn. The words are those of ``numpy.random.SeedSequence`` (O'Neill's
seed_seq algorithm, which numpy keeps stable) and the states those of ``PCG64(seed)``:
tests/scenarios/test_seeds.py checks both against numpy itself.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from assure.scenarios.generate import layout_seed

_INIT_A, _MULT_A = 0x43B0D7E5, 0x931E8875
_INIT_B, _MULT_B = 0x8B51F9DD, 0x58F38DED
_MIX_L, _MIX_R = 0xCA01F9DD, 0x4973F715
_POOL = 4
_M32, _M128 = 0xFFFFFFFF, (1 << 128) - 1
_PCG_MULT = 0x2360ED051FC65DA44385DF649FCCF645


class _Hash:
    """seed_seq's hashmix: its constant advances with every call, the same for every row."""

    def __init__(self, init: int, mult: int) -> None:
        self.const, self.mult = init, mult

    def __call__(self, value: np.ndarray) -> np.ndarray:
        value = value ^ np.uint32(self.const)
        self.const = (self.const * self.mult) & _M32
        value = value * np.uint32(self.const)
        return value ^ (value >> np.uint32(16))


def _mix(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    r = np.uint32(_MIX_L) * x - np.uint32(_MIX_R) * y
    return r ^ (r >> np.uint32(16))


def seed_words(entropy: np.ndarray, n_words: int) -> np.ndarray:
    """(n, n_words) uint32: ``SeedSequence(list(row)).generate_state(n_words)`` per row of
    ``entropy``, an (n, m) array of ints each below 2**32 (one entropy word each)."""
    entropy = np.asarray(entropy, dtype=np.uint32)
    n, m = entropy.shape
    with np.errstate(over="ignore"):  # uint32 arithmetic wraps, as seed_seq's does
        h, zero = _Hash(_INIT_A, _MULT_A), np.zeros(n, dtype=np.uint32)
        pool = [h(entropy[:, i] if i < m else zero) for i in range(_POOL)]
        for src in range(_POOL):
            for dst in range(_POOL):
                if src != dst:
                    pool[dst] = _mix(pool[dst], h(pool[src]))
        for src in range(_POOL, m):
            for dst in range(_POOL):
                pool[dst] = _mix(pool[dst], h(entropy[:, src]))
        out = _Hash(_INIT_B, _MULT_B)
        return np.stack([out(pool[i % _POOL]) for i in range(n_words)], axis=1)


def layout_seeds(*parts: int | np.ndarray) -> np.ndarray:
    """``layout_seed(*row)`` for every row of the broadcast ``parts`` (int64 array)."""
    cols = np.broadcast_arrays(*(np.asarray(p, dtype=np.int64) for p in parts))
    entropy = np.stack([c.ravel() for c in cols], axis=1)
    if entropy.size and (entropy.min() < 0 or entropy.max() > _M32):
        # A part of 2**32 or more is several entropy words: the scalar definition.
        return np.array([layout_seed(*map(int, row)) for row in entropy], dtype=np.int64)
    return seed_words(entropy, 1)[:, 0].astype(np.int64)


def seeded(seeds: np.ndarray) -> Iterator[np.random.Generator]:
    """A generator in the state of ``default_rng(seed)`` for each seed, in order.

    One Generator is re-seeded in place, so each must be used before the next is taken.
    Seeds are 32-bit (as ``layout_seed`` makes them): a wider one is several entropy words.
    """
    seeds = np.asarray(seeds, dtype=np.int64)
    if seeds.size and (seeds.min() < 0 or seeds.max() > _M32):
        raise ValueError("seeded: seeds must be 32-bit")
    words = seed_words(np.asarray(seeds, dtype=np.int64).reshape(-1, 1), 8)
    bits = np.random.PCG64(0)
    gen = np.random.Generator(bits)
    for v in np.ascontiguousarray(words).view("<u8").tolist():
        init, seq = (v[0] << 64) | v[1], (v[2] << 64) | v[3]
        inc = ((seq << 1) | 1) & _M128
        state = (((inc + init) & _M128) * _PCG_MULT + inc) & _M128  # pcg64_srandom's steps
        bits.state = {"bit_generator": "PCG64", "state": {"state": state, "inc": inc},
                      "has_uint32": 0, "uinteger": 0}
        yield gen
