"""Issue-13 quality of trained policies, on the default campaign's development stream.

For each policy (``NAME=FOLDER``: evaluated as the campaign's navigator NAME, loaded from
FOLDER) and shield mode, this builds the default campaign's work units (scenarios/
campaign.yaml: chunk, step limit, sampled moves) for the paper's eight configurations and
the edge-case suite on the development stream (its ``development_seed``; ``--stream
release`` for the evidence's episodes, which must not be used to choose), and runs them in
this process, so the figures are the ones `assure run-campaign --stream development`
reports once FOLDER is copied to NAME. Beside them: fresh
cul-de-sacs with the drone starting inside (depth 3 to 9; seeds no suite uses), and the
targets of issue 13 checked column by column.

    .venv/bin/python benchmarks/training_quality.py \
        --policy policies/ppo-lstm-16=runs/lstm16 [--policy ...] [--shields off,mask,mask+rta] \
        [--episodes 2000] [--fresh 200] [--stream development] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from collections import defaultdict
from pathlib import Path

import numpy as np
import torch

from assure.campaign.config import load_campaign
from assure.campaign.plan import navigator_fields, paper_seed
from assure.campaign.streams import Stream, on_stream
from assure.campaign.units import execute, split
from assure.data import paper_tables
from assure.evaluation.build import build_navigator
from assure.evaluation.metrics import summarize
from assure.evaluation.runner import EvalResult, evaluate_layouts
from assure.fileio import sha256_file
from assure.results.layout_source import RandomLayouts, SuiteFile
from assure.scenarios import generate_suite
from assure.scenarios.registry import FAMILIES
from assure.world.geometry import UNREACHABLE, boxed_starts
from assure.world.suite import save_suite

ROOT = Path(__file__).resolve().parents[1]
CAMPAIGN = ROOT / "scenarios" / "campaign.yaml"
EDGE = ROOT / "scenarios" / "edge-cases.yaml"
MEMORY_FAMILIES = ("cul-de-sac", "pocket", "spiral")
FRESH_SEED = 0x13C0DE
"""Seed of the fresh cul-de-sacs (the edge-case suite uses 2026; training streams
derive theirs from SeedSequence, so none of these is a training layout)."""


def paper_best() -> list[int]:
    table = paper_tables()["successes"]
    return [max(col) for col in zip(*table.values(), strict=True)]


def run_units(units: list) -> EvalResult:
    parts = [execute(u) for u in units]
    cols = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    return EvalResult(units[0].navigator, units[0].deterministic, cols)


def campaign_rows(cfg, name: str, folder: Path, shield: str, episodes: int) -> list[dict]:
    fields = {**navigator_fields(name, ROOT), "navigator_path": str(folder),
              "navigator_sha256": sha256_file(folder / "manifest.json")}
    base = {**fields, "shield": shield, "fault": "none", "deterministic": cfg.deterministic,
            "max_steps": cfg.max_steps, "campaign_seed": cfg.seed}
    rows = []
    for size, k in cfg.paper.configurations:
        src = RandomLayouts(size, k, paper_seed(cfg.seed, size, k), episodes)
        units = split({**base, "suite": f"paper-{size}-{k}", "source": src}, episodes, cfg.chunk)
        result, batch = run_units(units), src.batch()
        if list(result.columns["layout"]) != list(batch.labels):
            raise SystemExit("training_quality: units out of layout order")
        boxed = boxed_starts(batch.blocked, batch.start)
        forced = int((boxed & (result.columns["outcome"] == "collision")).sum())
        rows.append({"size": size, "n_obstacles": k, **summarize(result),
                     "boxed_starts": int(boxed.sum()), "collisions_on_boxed_starts": forced,
                     **solvable_share(result.columns)})
    return rows


def solvable_share(cols: dict[str, np.ndarray]) -> dict[str, float]:
    """Behind an RTA: the fallback share of moves on the solvable layouts alone (on an
    unsolvable one the fallback flies until it has proved the goal unreachable)."""
    if "fallback_steps" not in cols:
        return {}
    ok = cols["optimal"] != UNREACHABLE
    moves = int(cols["steps"][ok].sum())
    return {"fallback_share_solvable": float(cols["fallback_steps"][ok].sum() / max(moves, 1))}


def edge_rows(cfg, name: str, folder: Path, shield: str, suite: Path) -> dict[str, dict]:
    fields = {**navigator_fields(name, ROOT), "navigator_path": str(folder),
              "navigator_sha256": sha256_file(folder / "manifest.json")}
    layouts = generate_suite(EDGE)
    src = SuiteFile(str(suite), sha256_file(suite))
    units = split({**fields, "shield": shield, "fault": "none", "suite": "edge-cases",
                   "source": src, "deterministic": cfg.deterministic,
                   "max_steps": cfg.max_steps, "campaign_seed": cfg.seed},
                  len(layouts), cfg.chunk)
    result = run_units(units)
    out = by_family(result, [lay.tags[0] for lay in layouts])
    share = summarize(result).get("fallback_share")
    if share is not None:  # behind an RTA: the suite's fallback share of moves
        out["all (fallback share of moves)"] = {"episodes": len(layouts), "successes": int(
            (result.columns["outcome"] == "success").sum()), "collisions": int(
            (result.columns["outcome"] == "collision").sum()), "fallback_share": share}
    return out


def by_family(result: EvalResult, families: list[str]) -> dict[str, dict]:
    out: dict[str, dict] = defaultdict(lambda: {"episodes": 0, "successes": 0, "collisions": 0})
    for fam, outcome in zip(families, result.columns["outcome"], strict=True):
        out[fam]["episodes"] += 1
        out[fam]["successes"] += int(outcome == "success")
        out[fam]["collisions"] += int(outcome == "collision")
    return dict(out)


def fresh_culdesacs(n: int) -> list:
    """n cul-de-sacs, drone inside at the back wall, depth 3..9, on 16x16 and 32x32."""
    fam, layouts = FAMILIES["cul-de-sac"], []
    for i in range(n):
        rng = np.random.default_rng([FRESH_SEED, i])
        size = 16 if i % 2 == 0 else 32
        params = {"depth": int(rng.integers(3, 10)), "width": int(rng.integers(3, 6)),
                  "shape": str(rng.choice(["U", "C"])), "start": "inside"}
        layouts.append(fam.generate((size, size), params, int(rng.integers(2**31)),
                                    f"fresh-cul-de-sac-{i}"))
    return layouts


def fresh_rows(folder: Path, shield: str, n: int, max_steps: int) -> dict:
    result = evaluate_layouts(build_navigator(str(folder), shield), fresh_culdesacs(n),
                              seed=FRESH_SEED, max_steps=max_steps)
    return by_family(result, ["fresh-cul-de-sac"] * n)["fresh-cul-de-sac"]


def fresh_distinct(folder: Path, n: int) -> dict:
    """Is every fresh cul-de-sac distinct from the policy's training set (exact, symmetric,
    near)? The figure for "none of them in training"."""
    from assure.distinct import check_distinct

    report = check_distinct(folder / "training_set.json", fresh_culdesacs(n))
    return {"distinct": report.distinct,
            "test_layouts_hit": {k: v.test_layouts for k, v in report.kinds.items()}}


def targets(rows: list[dict], edge: dict, fresh: dict, shield: str) -> dict:
    """Issue 13's targets for one (policy, shield): each as (met, figures)."""
    best, n = paper_best(), rows[0]["episodes"]
    scale = n / 2000
    out = {}
    if shield == "off":
        out["floor_paper_best"] = all(r["successes"] >= b * scale
                                      for r, b in zip(rows, best, strict=True))
        out["solvable_97_5"] = all(r["success_rate_solvable"] >= 0.975 for r in rows)
        out["collisions_0_5pct"] = all(r["collisions"] <= 0.005 * n for r in rows)
        fams = {f: edge[f]["successes"] / edge[f]["episodes"] for f in MEMORY_FAMILIES}
        fams["fresh"] = fresh["successes"] / fresh["episodes"]
        out["memory_families_90"] = all(v >= 0.9 for v in fams.values())
    elif shield == "mask":
        out["mask_solvable_99"] = all(r["success_rate_solvable"] >= 0.99 for r in rows)
    elif shield == "mask+rta":
        out["rta_fallback_3pct_32_256"] = rows[3].get("fallback_share", 1.0) <= 0.03
    return out


def print_block(name: str, shield: str, rows: list[dict], edge: dict, fresh: dict) -> None:
    head = "".join(f"{r['size']}/{r['n_obstacles']}".rjust(9) for r in rows)
    print(f"\n== {name} shield={shield}\n{'':<27}{head}")
    for key, fmt in (("successes", "d"), ("collisions", "d"),
                     ("collisions_on_boxed_starts", "d"), ("timeouts", "d"),
                     ("success_rate_solvable", ".4f"), ("fallback_share", ".4f"),
                     ("fallback_share_solvable", ".4f")):
        if all(r.get(key) is not None for r in rows):
            print(f"{key:<27}" + "".join(f"{r[key]:>9{fmt}}" for r in rows))
    if shield == "off":
        print(f"{'paper best':<27}" + "".join(f"{b:>9d}" for b in paper_best()))
    for fam, d in sorted({**edge, "fresh-cul-de-sac (inside)": fresh}.items()):
        share = f" fallback share {d['fallback_share']:.4f}" if "fallback_share" in d else ""
        print(f"  {fam:<26} {d['successes']:>4}/{d['episodes']:<4} "
              f"({d['successes'] / d['episodes']:.0%}) collisions {d['collisions']}{share}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--policy", action="append", required=True, help="NAME=FOLDER")
    parser.add_argument("--shields", default="off")
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--fresh", type=int, default=200, help="fresh cul-de-sacs")
    parser.add_argument("--json", default=None)
    parser.add_argument("--check-fresh", action="store_true",
                        help="check the fresh cul-de-sacs against each training set")
    parser.add_argument("--stream", choices=[s.value for s in Stream], default="development")
    args = parser.parse_args()
    torch.set_num_threads(1)
    cfg = on_stream(load_campaign(CAMPAIGN), Stream(args.stream))
    out, t0 = [], time.time()
    with tempfile.TemporaryDirectory() as tmp:
        suite = save_suite(Path(tmp) / "edge-cases.json", generate_suite(EDGE))
        for spec in args.policy:
            name, _, folder = spec.partition("=")
            folder = Path(folder or name)
            if args.check_fresh:
                print(f"fresh cul-de-sacs vs {folder}/training_set.json: "
                      f"{json.dumps(fresh_distinct(folder, args.fresh))}", flush=True)
            for shield in args.shields.split(","):
                rows = campaign_rows(cfg, name, folder, shield, args.episodes)
                edge = edge_rows(cfg, name, folder, shield, suite)
                fresh = fresh_rows(folder, shield, args.fresh, cfg.max_steps)
                print_block(name, shield, rows, edge, fresh)
                met = targets(rows, edge, fresh, shield)
                print(f"  targets: {json.dumps(met)}   ({time.time() - t0:.0f} s)")
                out.append({"policy": name, "folder": str(folder), "shield": shield,
                            "rows": rows, "edge": edge, "fresh": fresh, "targets": met})
    if args.json:
        Path(args.json).write_text(json.dumps({"episodes": args.episodes, "results": out},
                                              indent=1), encoding="utf-8")


if __name__ == "__main__":
    main()
