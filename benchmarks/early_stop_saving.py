"""Episodes the campaign's early stop saves: the plan's bound, then the measured stops.

    python benchmarks/early_stop_saving.py [--config scenarios/campaign.yaml] [--quick]
        [--measure OUT]

From the plan alone (no episode flown): the evaluation's planned episodes, the runs the
config's ``early_stop:`` section monitors (and the claims that read each), and the most
early stop can save (each monitored run stopped at its first look).

``--measure OUT`` then flies exactly the monitored runs, from the campaign's own seed and
the same layouts and fault draws (a sub-campaign: the candidates' fault study on the
monitored configurations and settings only; episode i of a run draws from the seed, the
layouts, the fault and i alone, so they are the default campaign's episodes), first in
full (cut at the looks), then with early stop on the same store (nothing flown again),
and prints per run where it stopped, the claim's fixed-n bound at the full episodes and
the anytime-valid bound at the stop: the episodes saved on the default campaign, measured.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import yaml

from assure.campaign.config import load_campaign
from assure.campaign.context import CampaignContext
from assure.campaign.early_stop import monitored_claims
from assure.campaign.plan import declared_candidates, plan_units, with_candidates
from assure.campaign.run import run_campaign
from assure.campaign.store import ResultStore
from assure.campaign.suites import prepare_suites
from assure.safety import default_requirements_path
from assure.safety.stats import lower_bound, upper_bound


def plan(config: Path, quick: bool) -> tuple[dict, int, dict]:
    """(monitored run -> claims, planned episodes of the evaluation, planned per run)."""
    cfg = load_campaign(config)
    root = (config.parent / cfg.root).resolve()
    cands = declared_candidates(cfg, None)
    cfg = with_candidates(cfg, root, cands)
    reqs = root / cfg.requirements if cfg.requirements else default_requirements_path()
    with tempfile.TemporaryDirectory() as tmp:
        store = ResultStore(Path(tmp) / "s.sqlite")
        ctx = CampaignContext(cfg, config, root, Path(tmp), store, quick, tuple(cands))
        suites = prepare_suites(ctx).prepared
        store.close()
    units, _ = plan_units(cfg, root, suites, quick)
    per_run: dict = {}
    for u in units:
        per_run[u.run_key] = max(per_run.get(u.run_key, 0), u.stop)
    monitored, notes = monitored_claims(cfg, reqs, cands, units)
    for note in notes:
        print(f"  {note}")
    return monitored, sum(u.stop - u.start for u in units), per_run


def measure(config: Path, monitored: dict, out: Path, quick: bool) -> None:
    data = yaml.safe_load(config.read_text())
    data["root"] = str((config.parent / data.get("root", ".")).resolve())
    keys = list(monitored)
    configs = sorted({k[1].removeprefix("fault-") for k in keys})
    study = dict(data["faults"])
    study.update(navigators=[], suites=[], suite_settings=[],
                 settings=sorted({k[3] for k in keys}),
                 configurations=[c for c in study["configurations"]
                                 if f"{c['size']}-{c['obstacles']}" in configs])
    sub = {k: v for k, v in data.items() if k in (
        "root", "seed", "development_seed", "max_steps", "deterministic", "workers",
        "candidates", "requirements", "early_stop", "quick")}
    every = data["early_stop"]["every"]
    sub.update(name=f"{data.get('name', 'campaign')}-early-stop", chunk=every,
               workers=1,
               navigators=[{"name": "heuristic"}], faults=study, controls=None,
               output=str(out))
    full = {k: v for k, v in sub.items() if k != "early_stop"}
    results = {}
    for name, spec in (("full", full), ("early", sub)):
        path = out.parent / f"{out.name}-{name}.yaml"
        out.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(yaml.safe_dump(spec))
        start = time.monotonic()
        done = run_campaign(path, out=out, quick=quick)
        print(f"  {name}: {done.n_units_run} unit(s) flown in {time.monotonic() - start:.1f} s")
        results[name] = json.loads((out / "results.json").read_text())
    rows = {(r["navigator"], r["suite"], r["shield"], r["fault"], r["deterministic"]): r
            for r in results["full"]["faults"]}
    saved = planned = 0
    print("| suite | shield | fault | claim | limit | fixed-n bound at planned | stopped at | "
          "decision | anytime bound there |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in results["early"]["faults"]:
        key = (r["navigator"], r["suite"], r["shield"], r["fault"], r["deterministic"])
        stop = r.get("early_stop")
        if key not in monitored or stop is None:
            continue
        whole = rows[key]
        planned += stop["planned"]
        saved += stop["planned"] - stop["episodes"]
        for c in stop["claims"]:
            k, n = whole[c["events"]], whole[c["trials"]]
            fixed = (upper_bound(k, n, c["confidence"]) if c["side"] == "upper"
                     else lower_bound(k, n, c["confidence"]))
            print(f"| {' | '.join(map(str, key[1:4]))} | {c['criterion']} | {c['limit']:g} | "
                  f"{fixed:.3f} ({k}/{n}) | {stop['episodes']} of {stop['planned']} | "
                  f"{c['decision']} | {c['bound']:.3f} |")
    print(f"saved {saved:,} of the monitored runs' {planned:,} planned episodes")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--config", type=Path, default=Path("scenarios/campaign.yaml"))
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--measure", type=Path, default=None)
    args = parser.parse_args()
    monitored, total, per_run = plan(args.config, args.quick)
    every = load_campaign(args.config).early_stop
    bound = sum(per_run[k] - (every.every if every else 0) for k in monitored)
    print(f"{args.config}{' --quick' if args.quick else ''}: {total:,} planned episodes "
          f"in {len(per_run)} runs; {len(monitored)} monitored "
          f"({sum(per_run[k] for k in monitored):,} episodes); at most {max(bound, 0):,} "
          f"saved ({max(bound, 0) / total:.1%} of the plan)")
    for key, claims in monitored.items():
        said = ", ".join(f"{c.criterion} ({'<=' if c.at_most else '>='} {c.limit:g} at "
                         f"{c.confidence:.4g})" for c in claims)
        print(f"  {' | '.join(map(str, key[:4]))}: {said}")
    if args.measure is not None and monitored:
        measure(args.config, monitored, args.measure, args.quick)


if __name__ == "__main__":
    main()
