"""The near-duplicate query with and without the table of end keys in use (assure.distinct.near).

65,536 training layouts of 32x32/256 against 2000 test layouts, alternating the two ways,
best of three; the pairs found must be the same:

    .venv/bin/python benchmarks/near_lookup.py
"""

from __future__ import annotations

import time

import numpy as np

from assure.distinct import near
from assure.distinct.variants import TestSet
from assure.world.sampling import LayoutStream, SamplerSpec, sample_layouts


def run(dense: bool, test, train) -> tuple[float, list]:
    near.DENSE_KEYS = (1 << 25) if dense else 0
    index = near.NearIndex(TestSet.of(test), 0.8, 1)
    t = time.perf_counter()
    found = []
    for lo in range(0, len(train), 8192):
        part = train.subset(slice(lo, lo + 8192))
        pairs = index.query(part.blocked, part.start, part.goal)
        found.append((pairs.row + lo, pairs.owner))
    return time.perf_counter() - t, found


def main() -> None:
    test = sample_layouts((32, 32), 256, 2000, 5)
    train = LayoutStream(SamplerSpec((32, 32), 256, 77)).take(65536)
    times: dict[bool, list[float]] = {True: [], False: []}
    results = {}
    for _ in range(3):
        for dense in (True, False):
            dt, results[dense] = run(dense, test, train)
            times[dense].append(dt)
    same = all(np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
               for a, b in zip(results[True], results[False], strict=True))
    print(f"with the table {min(times[True]):.3f} s, without {min(times[False]):.3f} s: "
          f"{min(times[False]) / min(times[True]):.2f}x; same pairs: {same}")


if __name__ == "__main__":
    main()
