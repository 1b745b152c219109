"""Spread across training seeds of one configuration, on the development stream.

Each FOLDER (one seed's policy) runs the default campaign's paper configurations on its
development stream (as benchmarks/training_quality.py does: the campaign's
``development_seed``, chunk and sampled moves, scored as navigator NAME), unshielded; then
per column the mean, min, max and Student-t 95% interval of successes and collisions across
the seeds, and which seed is best (most columns at or above the paper's best, then fewest
collisions, then most successes). Choosing on the release stream's episodes (``--stream
release``) would make the winner's luck part of the evidence: do not ship from it.

    .venv/bin/python benchmarks/seed_spread.py --name policies/ppo-lstm-16 \
        runs/lstm16-s0 runs/lstm16-s1 runs/lstm16-s2 [--episodes 2000] [--json out.json] \
        [--record]

``--record`` (development stream only) writes the ranking into the best seed's manifest as
its ``selection`` block (assure.training.selection), which the report's seed spread shows.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from training_quality import CAMPAIGN, campaign_rows, paper_best  # noqa: E402

from assure.campaign.config import load_campaign  # noqa: E402
from assure.campaign.streams import Stream, on_stream  # noqa: E402
from assure.training.selection import RULE, record_selection, selection_block  # noqa: E402
from assure.training.spread import column_spread  # noqa: E402
from assure.training.spread import rank_key as seed_rank  # noqa: E402


def rank_key(rows: list[dict]) -> tuple[int, int, int]:
    return seed_rank([r["successes"] for r in rows], [r["collisions"] for r in rows],
                     paper_best())


def _interval(col: dict) -> str:
    if col["ci95"] is None:
        return f"{'-':>9}"
    lo, hi = col["ci95"]
    return f" {lo:.0f}-{hi:.0f}".rjust(9)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+", type=Path)
    parser.add_argument("--name", required=True, help="the campaign navigator name to score as")
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--json", default=None)
    parser.add_argument("--stream", choices=[s.value for s in Stream], default="development")
    parser.add_argument("--record", action="store_true",
                        help="write the ranking into the best seed's manifest (selection)")
    args = parser.parse_args()
    if args.record and args.stream != Stream.DEVELOPMENT.value:
        parser.error("--record: a selection rests on the development stream only")
    torch.set_num_threads(1)
    cfg = on_stream(load_campaign(CAMPAIGN), Stream(args.stream))
    per_seed = {str(f): campaign_rows(cfg, args.name, f, "off", args.episodes)
                for f in args.folders}
    cols = [f"{r['size']}/{r['n_obstacles']}" for r in next(iter(per_seed.values()))]
    print(f"{'':<34}" + "".join(c.rjust(9) for c in cols))
    for folder, rows in per_seed.items():
        print(f"{folder:<34}" + "".join(f"{r['successes']:>9d}" for r in rows)
              + f"   collisions {[r['collisions'] for r in rows]}")
    summary = {}
    for key in ("successes", "collisions"):
        summary[key] = column_spread([[r[key] for r in rows] for rows in per_seed.values()])
        for stat in ("mean", "min", "max"):
            print(f"{key + ' ' + stat:<34}" + "".join(f"{c[stat]:>9.1f}" for c in summary[key]))
        print(f"{key + ' 95% interval':<34}" + "".join(_interval(c) for c in summary[key]))
    print(f"{'paper best':<34}" + "".join(f"{b:>9d}" for b in paper_best()))
    best = max(per_seed, key=lambda f: rank_key(per_seed[f]))
    print(f"best seed: {best} (columns at/above paper best, fewest collisions, most successes)")
    if args.json:
        Path(args.json).write_text(json.dumps({"name": args.name, "episodes": args.episodes,
                                               "stream": args.stream, "seed": cfg.seed,
                                               "seeds": per_seed, "spread": summary,
                                               "best": best}, indent=1), encoding="utf-8")
    if args.record:
        block = selection_block(
            stream=args.stream, campaign_seed=cfg.seed, episodes=args.episodes, shield="off",
            rule=RULE, command="python benchmarks/seed_spread.py " + " ".join(sys.argv[1:]),
            configurations=cols, chosen=best,
            candidates=[{"policy": f, "seed": _run_seed(Path(f)),
                         "successes": [r["successes"] for r in rows],
                         "collisions": [r["collisions"] for r in rows]}
                        for f, rows in per_seed.items()])
        record_selection(Path(best), block)
        print(f"selection recorded in {Path(best) / 'manifest.json'}")


def _run_seed(folder: Path) -> int | None:
    seeds = json.loads((folder / "manifest.json").read_text(encoding="utf-8")).get("seeds")
    return seeds.get("run") if isinstance(seeds, dict) else None


if __name__ == "__main__":
    main()
