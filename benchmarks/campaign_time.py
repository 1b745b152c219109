"""Wall time of the campaign from an empty output folder: targets 10 min (default), 1 min (quick).

    python benchmarks/campaign_time.py [--quick] [--config scenarios/campaign.yaml]

Runs `assure run-campaign` as a user would (a fresh process, a fresh --out), then once more
on the same folder to show that a finished campaign resumes in seconds.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time


def timed(args: list[str]) -> float:
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "assure", "run-campaign", *args], check=True,
                   stdout=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--config", default="scenarios/campaign.yaml")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as out:
        flags = ["--config", args.config, "--out", out] + (["--quick"] if args.quick else [])
        first = timed(flags)
        again = timed(flags)
    target = 60 if args.quick else 600
    mode = "quick" if args.quick else "default"
    print(f"{mode} campaign from scratch: {first:.1f} s (target < {target} s)")
    print(f"{mode} campaign again on the finished store: {again:.1f} s")


if __name__ == "__main__":
    main()
