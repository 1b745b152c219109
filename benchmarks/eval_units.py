"""The default campaign's evaluation work units, run in this one process and timed by kind.

Plans the units as ``assure run-campaign`` does (release stream, suites prepared in a
temporary folder) and executes those whose kind (``navigator family / shield / run``, as
benchmarks/campaign_profile.py names them) contains ``--kind``, printing seconds and
environment steps per kind. One process, so a sampling profiler sees every unit:

    .venv/bin/python benchmarks/eval_units.py [--kind "lstm / mask"] [--limit N] \
        [--bundled] [--digest out.json]

``--bundled`` flies the units as the campaign does, in bundles (assure.evaluation.bundle;
a bundle's seconds are shared out over its units by episodes); ``--digest`` writes a hash
of every unit's columns, so two runs (bundled and not) can be compared unit by unit.
    py-spy record -f raw -o eval.raw -- .venv/bin/python benchmarks/eval_units.py
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import tempfile
import time
from collections import Counter, defaultdict
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from campaign_profile import unit_kind  # noqa: E402

import assure.training  # noqa: E402,F401  (registers the policy-folder loader)
from assure.campaign.bundling import bundles, execute_bundle  # noqa: E402
from assure.campaign.config import load_campaign  # noqa: E402
from assure.campaign.context import CampaignContext  # noqa: E402
from assure.campaign.plan import declared_candidates, plan_units, with_candidates  # noqa: E402
from assure.campaign.store import ResultStore  # noqa: E402
from assure.campaign.streams import Stream, on_stream, stream_record  # noqa: E402
from assure.campaign.suites import prepare_suites  # noqa: E402
from assure.safety import signing  # noqa: E402


def planned_units(config: Path, out: Path) -> list:
    written = load_campaign(config)
    cfg = on_stream(written, Stream.RELEASE)
    root = (config.parent / cfg.root).resolve()
    declared = declared_candidates(cfg, None)
    cfg = with_candidates(cfg, root, declared)
    store = ResultStore(out / "campaign.sqlite", signing.store_secret())
    ctx = CampaignContext(cfg, config, root, out, store, False, tuple(declared),
                          stream_record(written, Stream.RELEASE))
    units, _ = plan_units(cfg, root, prepare_suites(ctx).prepared, False)
    return units


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", type=Path, default=Path("scenarios/campaign.yaml"))
    parser.add_argument("--kind", default="", help="run only kinds containing this text")
    parser.add_argument("--limit", type=int, default=None, help="at most this many units")
    parser.add_argument("--bundled", action="store_true", help="fly the units in bundles")
    parser.add_argument("--digest", type=Path, default=None, help="write each unit's hash")
    args = parser.parse_args()
    torch.set_num_threads(1)
    with tempfile.TemporaryDirectory() as tmp:
        units = planned_units(args.config, Path(tmp))
        chosen = [u for u in units if args.kind in unit_kind(u)][: args.limit]
        print(f"{len(units)} units planned, {len(chosen)} run", flush=True)
        seconds: dict[str, float] = defaultdict(float)
        steps: Counter[str] = Counter()
        digests: dict[str, str] = {}
        t0 = time.perf_counter()
        for group in bundles(chosen) if args.bundled else [(u,) for u in chosen]:
            t = time.perf_counter()
            results = execute_bundle(group)
            spent = time.perf_counter() - t
            episodes = sum(u.stop - u.start for u in group)
            for unit, columns in zip(group, results, strict=True):
                seconds[unit_kind(unit)] += spent * (unit.stop - unit.start) / episodes
                steps[unit_kind(unit)] += int(columns["steps"].sum())
                digests[unit.key] = digest(columns)  # the content key: code-independent
    if args.digest:
        Path(args.digest).write_text(json.dumps(digests, indent=0, sort_keys=True))
    print(f"{'kind':<45} {'s':>8} {'steps':>10} {'us/step':>8}")
    for kind, s in sorted(seconds.items(), key=lambda kv: -kv[1]):
        print(f"{kind:<45} {s:8.2f} {steps[kind]:10d} {s / max(steps[kind], 1) * 1e6:8.1f}")
    print(f"total {time.perf_counter() - t0:.1f} s")


def digest(columns: dict) -> str:
    h = hashlib.sha256()
    for key in columns:
        h.update(key.encode())
        h.update(json.dumps(columns[key].tolist()).encode())
    return h.hexdigest()


if __name__ == "__main__":
    main()
