"""The training record of each policy the campaign evaluates: its manifest and its log."""

from __future__ import annotations

import csv
import io
from pathlib import Path
from typing import Any

from assure.campaign.context import CampaignContext
from assure.errors import InputError
from assure.inputs import read_json, read_text
from assure.navigators.manifest import is_policy_folder, read_manifest

LOG_JSON, LOG_CSV = "training_log.json", "training_log.csv"
"""The log files a policy folder holds (assure.training writes both)."""
MAX_LOG_ROWS = 1_000_000
"""Most training windows a log may hold (a paper-length run writes a few thousand)."""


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


def check_training_records(folders: list[Path]) -> None:
    """Read each policy folder's manifest and log now (the preflight): a bad one is refused
    before the evaluation, not after it, in the report phase."""
    for folder in folders:
        if _manifest(folder) is not None:
            _read_log(folder)


def _manifest(folder: Path) -> dict[str, Any] | None:
    return read_manifest(folder) if is_policy_folder(folder) else None


def _run_seed(manifest: dict[str, Any]) -> int | None:
    seeds = manifest.get("seeds")
    return seeds.get("run") if isinstance(seeds, dict) else None


def _read_log(folder: Path) -> list[dict[str, Any]]:
    """The training log, read back as untrusted input (a policy folder is the candidate's
    author's): bounded, and rows of scalars, before anything is computed from it."""
    path = folder / LOG_JSON
    if path.is_file():
        data = read_json(path, "training log")
        rows = data.get("windows", data) if isinstance(data, dict) else data
    elif (folder / LOG_CSV).is_file():
        path = folder / LOG_CSV
        text = read_text(path, "training log")
        rows = [_numbers(row) for row in csv.DictReader(io.StringIO(text))]
    else:
        return []
    _check_rows(rows, path)
    return rows


def _check_rows(rows: Any, path: Path) -> None:
    fix = "restore the policy folder (assure train writes this file)"
    if not isinstance(rows, list) or len(rows) > MAX_LOG_ROWS:
        what = f"a JSON {type(rows).__name__}" if not isinstance(rows, list) else \
            f"{len(rows):,} rows (limit {MAX_LOG_ROWS:,})"
        raise InputError(f"{path}: {what}, not a list of training windows; {fix}")
    for i, row in enumerate(rows):
        if not isinstance(row, dict) or not all(
                isinstance(k, str) and (v is None or isinstance(v, str | int | float))
                for k, v in row.items()):
            raise InputError(f"{path}: window {i} is not an object of numbers and text; {fix}")


def _numbers(row: dict[str, str]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in row.items():
        try:
            out[key] = float(value) if "." in value or "e" in value else int(value)
        except (TypeError, ValueError):
            out[key] = value
    return out
