"""The campaign's distinctness phase alone, this tree against another commit, side by side.

    python benchmarks/distinct_phase.py [--against COMMIT] [--config scenarios/campaign.yaml]
        [--repeats 1] [--this-config]

Runs the phase as the campaign does (every evaluated layout against every evaluated
policy's training set, and the release stream against the development stream) into an
empty store, in a fresh process per run: with ``--against``, COMMIT's code (a git
worktree of it, with its own copy of the config and the policies) and this tree's
alternate. Prints each run's wall time and CPU time (the process and its worker
processes), the ratio of the medians, and whether both trees produced the same
distinctness section, key for key (the target: identical), and if not, which fields
differ. ``--this-config``: both trees read this tree's config, so they check the same
training sets and only the code differs.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path

from worktree import ROOT, checkout, describe

PHASE = r'''
import json, resource, sys, tempfile, time
from pathlib import Path
from assure.campaign import analyses
from assure.campaign import run as R
from assure.campaign.config import load_campaign
from assure.campaign.context import CampaignContext
from assure.campaign.store import ResultStore
from assure.campaign.streams import Stream, on_stream, stream_record
from assure.campaign.suites import prepare_suites
from assure.safety import signing

config = Path(sys.argv[1])
written = load_campaign(config)
cfg = on_stream(written, Stream.RELEASE)
root = (config.parent / cfg.root).resolve()
declared = R.declared_candidates(cfg, None)
cfg = R.with_candidates(cfg, root, declared)
out = Path(tempfile.mkdtemp())
store = ResultStore(out / "c.sqlite", signing.store_secret())
ctx = CampaignContext(cfg, config, root, out, store, False, tuple(declared),
                      stream_record(written, Stream.RELEASE))
suites = prepare_suites(ctx)
t0 = time.perf_counter()
found = analyses.distinctness(ctx, suites.prepared)
wall = time.perf_counter() - t0
cpu = sum(getattr(resource.getrusage(w), f) for w in (resource.RUSAGE_SELF,
          resource.RUSAGE_CHILDREN) for f in ("ru_utime", "ru_stime"))
Path(sys.argv[2]).write_text(json.dumps({"wall": wall, "cpu": cpu, "value": found.value},
                                        sort_keys=True))
'''


def run_phase(tree: Path, config: Path) -> dict:
    """One run of the phase by the code in ``tree``: wall, CPU and the section."""
    with tempfile.TemporaryDirectory() as tmp:
        dump = Path(tmp) / "phase.json"
        env = {**os.environ, "PYTHONPATH": str(tree)}
        subprocess.run([sys.executable, "-c", PHASE, str(config), str(dump)], check=True,
                       env=env, cwd=tmp)
        return json.loads(dump.read_text())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--against", help="a commit to time beside this tree")
    parser.add_argument("--config", type=Path, default=Path("scenarios/campaign.yaml"),
                        help="relative to each tree")
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--this-config", action="store_true",
                        help="both trees run this tree's config and policies: the code alone "
                             "differs (the other commit must read this config)")
    args = parser.parse_args()
    if args.against is None:
        found = run_phase(ROOT, ROOT / args.config)
        print(f"this tree: {found['wall']:.1f} s wall, {found['cpu']:.1f} s CPU")
        return
    with checkout(args.against) as old:
        runs: dict[str, list[dict]] = {"old": [], "new": []}
        for i in range(args.repeats):
            for name, tree in (("old", old), ("new", ROOT)):
                found = run_phase(tree, (ROOT if args.this_config else tree) / args.config)
                runs[name].append(found)
                print(f"[{i + 1}] {name}: {found['wall']:.1f} s wall, "
                      f"{found['cpu']:.1f} s CPU", flush=True)
    wall = {k: statistics.median(r["wall"] for r in v) for k, v in runs.items()}
    cpu = {k: statistics.median(r["cpu"] for r in v) for k, v in runs.items()}
    differ = list(differences(runs["old"][0]["value"], runs["new"][0]["value"]))
    print(f"against {describe(args.against)}")
    print(f"wall: {wall['old']:.1f} s -> {wall['new']:.1f} s "
          f"({wall['old'] / wall['new']:.2f}x); CPU: {cpu['old']:.1f} s -> "
          f"{cpu['new']:.1f} s ({cpu['old'] / cpu['new']:.2f}x)")
    print(f"distinctness sections identical: {not differ}")
    kinds = sorted({path.rsplit(".", 1)[-1] for path in differ})
    if differ:  # which fields, so a deliberate change (a new field's value) can be told apart
        print(f"  {len(differ)} values differ, in the fields: {', '.join(kinds)}")


def differences(a: object, b: object, path: str = "") -> Iterator[str]:
    """Key paths where two JSON values differ."""
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b)):
            yield from differences(a.get(key), b.get(key), f"{path}.{key}")
    elif isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            yield from differences(x, y, f"{path}[{i}]")
    elif a != b:
        yield path


if __name__ == "__main__":
    main()
