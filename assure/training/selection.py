"""The manifest's ``selection`` block: how a shipped policy was chosen among its seeds.

Choosing on the release evidence makes the winner's luck part of it, so a shipped policy
records the development-stream figures it was chosen on: the stream and its campaign seed,
the episodes and shield, the rule, the command, and each candidate's successes and
collisions per paper configuration with the one chosen. ``benchmarks/seed_spread.py
--record`` writes it; :func:`check_selection` holds it to this shape wherever a manifest is
read (assure.training.artifact), and the report's seed spread shows it.

Example:
    >>> block = selection_block(
    ...     stream="development", campaign_seed=1000, episodes=2000, shield="off",
    ...     rule=RULE, command="python benchmarks/seed_spread.py ...",
    ...     configurations=["32/256"],
    ...     candidates=[{"policy": "a", "seed": 2, "successes": [1907], "collisions": [19]},
    ...                 {"policy": "b", "seed": 0, "successes": [1884], "collisions": [21]}],
    ...     chosen="a")
    >>> check_selection(block, "manifest.json")["candidates"][0]["chosen"]
    True
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from assure.errors import InputError
from assure.fileio import atomic_write_json
from assure.inputs import read_json

RULE = ("assure.training.spread.rank_key: most columns at or above the paper's best, then "
        "fewest collisions summed, then most successes summed")
"""The rule the seed ranking applies (benchmarks/seed_spread.py)."""
STREAMS = ("development",)
"""Streams a selection may rest on: never the release stream (its episodes are evidence)."""
_TEXT = ("stream", "shield", "rule", "command")
_COUNTS = ("successes", "collisions")
MAX_CANDIDATES = 64
"""Most candidates a block may list (a seed sweep lists a handful)."""


def selection_block(*, stream: str, campaign_seed: int, episodes: int, shield: str, rule: str,
                    command: str, configurations: list[str], candidates: list[dict[str, Any]],
                    chosen: str) -> dict[str, Any]:
    """The block, checked; ``chosen`` names the candidate policy that ships."""
    block = {"stream": stream, "campaign_seed": campaign_seed, "episodes": episodes,
             "shield": shield, "rule": rule, "command": command,
             "configurations": list(configurations),
             "candidates": [{**c, "chosen": c["policy"] == chosen} for c in candidates]}
    return check_selection(block, "selection")


def check_selection(block: Any, where: str) -> dict[str, Any]:
    """``block`` if it has the shape above; InputError naming ``where`` and the field."""
    fix = "rewrite it with benchmarks/seed_spread.py --record, or remove the block"

    def bad(field: str, what: str) -> InputError:
        return InputError(f"{where}: selection.{field}: {what}; {fix}")

    if not isinstance(block, dict):
        raise bad("", "must be an object")
    odd = sorted(set(block) ^ {*_TEXT, "campaign_seed", "episodes", "configurations",
                               "candidates"})
    if odd:
        raise bad(odd[0], "unknown field" if odd[0] in block else "missing")
    for key in _TEXT:
        if not isinstance(block[key], str) or not block[key]:
            raise bad(key, "must be non-empty text")
    if block["stream"] not in STREAMS:
        raise bad("stream", f"{block['stream']!r}: a selection rests on the development "
                  "stream, never on the release evidence")
    for key in ("campaign_seed", "episodes"):
        if not _count(block[key]):
            raise bad(key, "must be a whole number, 0 or more")
    configs = block["configurations"]
    if not isinstance(configs, list) or not configs or not all(
            isinstance(c, str) for c in configs):
        raise bad("configurations", "must be a non-empty list of names such as '32/256'")
    cands = block["candidates"]
    if not isinstance(cands, list) or not 0 < len(cands) <= MAX_CANDIDATES:
        raise bad("candidates", f"must list 1 to {MAX_CANDIDATES} candidates")
    for i, cand in enumerate(cands):
        _check_candidate(cand, len(configs), block["episodes"], lambda f, w, i=i: bad(
            f"candidates[{i}].{f}", w))
    if sum(c["chosen"] for c in cands) != 1:
        raise bad("candidates", "exactly one candidate must be chosen")
    return block


def _check_candidate(cand: Any, n_configs: int, episodes: int, bad: Any) -> None:
    if not isinstance(cand, dict):
        raise bad("", "must be an object")
    odd = sorted(set(cand) ^ {"policy", "seed", "successes", "collisions", "chosen"})
    if odd:
        raise bad(odd[0], "unknown field" if odd[0] in cand else "missing")
    if not isinstance(cand["policy"], str) or not cand["policy"]:
        raise bad("policy", "must be non-empty text")
    if cand["seed"] is not None and not _count(cand["seed"]):
        raise bad("seed", "must be a whole number or null")
    for key in _COUNTS:
        values = cand[key]
        if not isinstance(values, list) or len(values) != n_configs or not all(
                _count(v) and v <= episodes for v in values):
            raise bad(key, f"must list {n_configs} counts between 0 and {episodes}")
    if not isinstance(cand["chosen"], bool):
        raise bad("chosen", "must be true or false")


def _count(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def chosen(block: dict[str, Any]) -> dict[str, Any]:
    """The chosen candidate of a checked block."""
    return next(c for c in block["candidates"] if c["chosen"])


def record_selection(folder: Path, block: dict[str, Any]) -> None:
    """Write ``block`` into ``folder``'s manifest.json (atomically; the other fields and the
    files' hashes stay as they are: the manifest covers every file but itself)."""
    path = Path(folder) / "manifest.json"
    manifest = read_json(path, "policy manifest")
    if not isinstance(manifest, dict):
        raise InputError(f"{path}: not a manifest object; restore the policy folder")
    manifest["selection"] = check_selection(block, str(path))
    atomic_write_json(path, manifest)
