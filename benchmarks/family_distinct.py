"""Issue 27: the scenario-family layouts of a policy's training set against the suites.

A curriculum that mixes family layouts in (cul-de-sacs, pockets, spirals with clutter) could
draw near copies of the edge-case suite's layouts. This checks the family entries of
FOLDER/training_set.json (the random ones are the campaign's full check) against the
release edge-case suite, its development copy (benchmarks/dev_quality.py) and the fresh
cul-de-sacs (benchmarks/training_quality.py), and prints per kind the test layouts hit.

    .venv/bin/python benchmarks/family_distinct.py policies/ppo-lstm-16
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from dev_quality import EDGE, dev_edge_layouts  # noqa: E402
from training_quality import fresh_culdesacs  # noqa: E402

from assure.distinct import check_distinct  # noqa: E402
from assure.scenarios import generate_suite  # noqa: E402


def main() -> None:
    folder = Path(sys.argv[1])
    spec = json.loads((folder / "training_set.json").read_text(encoding="utf-8"))
    spec["lessons"] = [e for e in spec["lessons"] if "recipes" in e]
    print("family entries (size, layouts):", [(e["size"], e["n_layouts"]) for e in spec["lessons"]])
    for name, layouts in (("edge-cases (release)", generate_suite(EDGE)),
                          ("edge-cases (development copy)", dev_edge_layouts()),
                          ("fresh cul-de-sacs", fresh_culdesacs(200))):
        t0 = time.time()
        report = check_distinct(spec, layouts)
        hits = {k: v.test_layouts for k, v in report.kinds.items()}
        print(f"{name}: distinct {report.distinct} {hits} ({time.time() - t0:.0f} s)",
              flush=True)


if __name__ == "__main__":
    main()
