"""The small fixture campaign (fixtures/small: every phase), run once per session on one
worker as its config says: the tests that only read its outputs (the stored fixture, the
schema, the process-pool comparison) share it rather than each running it again."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pytest

from assure.campaign.run import CampaignOutcome, run_campaign

SMALL = Path(__file__).parent / "fixtures" / "small"


@dataclass(frozen=True)
class Finished:
    outcome: CampaignOutcome
    out: Path


@pytest.fixture(scope="session")
def small_campaign(tmp_path_factory: pytest.TempPathFactory) -> Finished:
    """fixtures/small/campaign.yaml run into a fresh folder with one worker. Read it only:
    a test that changes it copies it first."""
    out = tmp_path_factory.mktemp("small") / "out"
    return Finished(run_campaign(SMALL / "campaign.yaml", out=out, workers=1), out)
