"""The results contract: the one reader and writer of results.json (docs/results.schema.json).

Below ``safety/`` (which judges these values) and above everything that produces them
(``evaluation/``, ``scenarios/``, ``distinct/``, ``training/``); ``campaign/`` builds a
:class:`CampaignResults` and saves it, the gate and the report load it.
"""

from assure.results.campaign_results import RESULTS_FORMAT, CampaignResults
from assure.results.candidate import DEFAULT_SHIELD, Candidate
from assure.results.layout_source import LayoutSource, RandomLayouts, SuiteFile
from assure.results.records import Counts, RunKind, RunRecord

__all__ = [
    "DEFAULT_SHIELD",
    "RESULTS_FORMAT",
    "CampaignResults",
    "Candidate",
    "Counts",
    "LayoutSource",
    "RandomLayouts",
    "RunKind",
    "RunRecord",
    "SuiteFile",
]
