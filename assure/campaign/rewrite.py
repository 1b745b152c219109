"""Outputs a re-run of a finished campaign does not write again.

Each output is recorded in the store under a key of everything it is a function of,
beside the sha256 of every file written. While those files keep their bytes, writing them
again would write the same bytes, so it is skipped: results.json (some 16 MB of JSON, about
three seconds to serialise) and the safety case (the report's plots). One file edited or
removed since, and the output is written again whole.
"""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Any

from assure import strict_json
from assure.campaign.context import CampaignContext
from assure.fileio import sha256_file
from assure.results.campaign_results import CampaignResults


def written_before(ctx: CampaignContext, key: str) -> bool:
    """Every file recorded under ``key`` is on disk byte for byte as it was written."""
    made = ctx.store.get_meta(key)
    if not isinstance(made, dict) or not made:
        return False
    return all((ctx.out_dir / name).is_file() and sha256_file(ctx.out_dir / name) == sha
               for name, sha in made.items())


def record_written(ctx: CampaignContext, key: str, paths: list[Path]) -> None:
    """Record the files just written under ``key``, with their sha256."""
    ctx.store.put_meta(key, {p.name: sha256_file(p) for p in paths})


def save_results(ctx: CampaignContext, typed: CampaignResults) -> dict[str, Any]:
    """Write results.json (:meth:`CampaignResults.save`), unless it already holds exactly
    these results; their dict, as written."""
    path, results = ctx.out_dir / "results.json", typed.to_dict()
    # The compact text fixes the indented file's bytes: same keys, values and order.
    text = strict_json.dumps(results, sort_keys=True)
    key = ctx.meta_key("results-json", hashlib.sha256(text.encode()).hexdigest())
    if not written_before(ctx, key):
        typed.save(path)
        record_written(ctx, key, [path])
    return results
