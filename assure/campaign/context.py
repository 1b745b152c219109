"""What every campaign phase is given: the config, where things are, the store, the mode."""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from assure.campaign.config import CampaignConfig
from assure.campaign.store import ResultStore
from assure.environment import environment_fingerprint
from assure.fingerprint import code_fingerprint
from assure.results.candidate import Candidate
from assure.safety import default_ffa_path, default_requirements_path


@dataclass(frozen=True)
class CampaignContext:
    """One campaign run's options, passed to each phase instead of long argument lists."""

    cfg: CampaignConfig
    config_path: Path
    """The campaign YAML (its hash is an input of the evidence)."""
    root: Path
    """Folder relative paths in the config start from."""
    out_dir: Path
    store: ResultStore
    quick: bool = False
    """A smoke run: the config's ``quick`` overrides apply."""
    candidates: tuple[Candidate, ...] = ()
    """The candidates judged, as declared (with their risk declarations), in config order."""

    def cached(self, phase: str, inputs: Any, compute: Callable[[], Any]) -> Any:
        """``compute()``'s JSON value, stored under the phase, its inputs and the code.

        A finished, unchanged campaign then re-runs no phase; a changed input or new code
        re-runs exactly the phases that read it.
        """
        key = self.meta_key(phase, inputs)
        found = self.store.get_meta(key)
        if found is None:
            found = compute()
            self.store.put_meta(key, found)
        return found

    def meta_key(self, phase: str, inputs: Any) -> str:
        """The store's key of a phase result: the phase, the code, the environment and the
        inputs' hash."""
        made_by = [code_fingerprint(), environment_fingerprint()]
        text = json.dumps([phase, *made_by, inputs], sort_keys=True, default=str)
        return f"{phase}:{hashlib.sha256(text.encode()).hexdigest()}"

    @property
    def ffa_path(self) -> Path:
        return self.root / self.cfg.ffa if self.cfg.ffa else default_ffa_path()

    @property
    def requirements_path(self) -> Path:
        cfg = self.cfg
        return self.root / cfg.requirements if cfg.requirements else default_requirements_path()


@dataclass(frozen=True)
class Found:
    """What a phase found, and what it skipped and why."""

    value: Any
    notes: tuple[str, ...] = field(default=())
