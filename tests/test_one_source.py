"""Facts written once in the code, and the data files that must agree with them."""

from __future__ import annotations

from pathlib import Path

import yaml

from assure.data import paper_tables
from assure.world.sampling import PAPER_CONFIGURATIONS

ROOT = Path(__file__).parents[1]


def test_the_paper_tables_and_the_shipped_campaign_fly_the_paper_configurations():
    tables = [tuple(int(v) for v in c.split("/")) for c in paper_tables()["configurations"]]
    assert tuple(tables) == PAPER_CONFIGURATIONS
    campaign = yaml.safe_load((ROOT / "scenarios" / "campaign.yaml").read_text())
    assert tuple(tuple(c) for c in campaign["paper"]["configurations"]) == PAPER_CONFIGURATIONS
