"""The training record of each policy the campaign evaluates: its manifest and its log."""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any

from assure.campaign.context import CampaignContext

LOG_JSON, LOG_CSV = "training_log.json", "training_log.csv"
"""The log files a policy folder holds (assure.training writes both)."""


def training_logs(ctx: CampaignContext) -> list[dict[str, Any]]:
    """Manifest and training log of each policy navigator that has them; a navigator that
    is another seed of one (``seed_of``) is listed under that one's ``seeds``."""
    out: dict[str, dict[str, Any]] = {}
    seeds: dict[str, list[dict[str, Any]]] = {}
    for entry in ctx.cfg.navigators:
        data = _manifest(ctx.root / entry.name)
        if data is None:
            continue
        if entry.seed_of is not None:
            seeds.setdefault(entry.seed_of, []).append(
                {"policy": entry.name, "seed": _run_seed(data)})
            continue
        out[entry.name] = {"policy": entry.name, "manifest": data, "seed": _run_seed(data),
                           "log": _read_log(ctx.root / entry.name)}
    for name, listed in seeds.items():
        if name in out:
            out[name]["seeds"] = listed
    return list(out.values())


def _manifest(folder: Path) -> dict[str, Any] | None:
    manifest = folder / "manifest.json"
    if not manifest.is_file():
        return None
    return json.loads(manifest.read_text(encoding="utf-8"))


def _run_seed(manifest: dict[str, Any]) -> int | None:
    seeds = manifest.get("seeds")
    return seeds.get("run") if isinstance(seeds, dict) else None


def _read_log(folder: Path) -> list[dict[str, Any]]:
    if (folder / LOG_JSON).is_file():
        data = json.loads((folder / LOG_JSON).read_text(encoding="utf-8"))
        return data.get("windows", data) if isinstance(data, dict) else data
    if (folder / LOG_CSV).is_file():
        with open(folder / LOG_CSV, encoding="utf-8") as handle:
            return [_numbers(row) for row in csv.DictReader(handle)]
    return []


def _numbers(row: dict[str, str]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in row.items():
        try:
            out[key] = float(value) if "." in value or "e" in value else int(value)
        except (TypeError, ValueError):
            out[key] = value
    return out
