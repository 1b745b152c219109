"""The results contract: the one reader and writer of results.json (docs/results.schema.json).

Below ``safety/`` (which judges these values) and above everything that produces them
(``evaluation/``, ``scenarios/``, ``distinct/``, ``training/``); ``campaign/`` builds a
:class:`CampaignResults` and saves it, the gate and the report load it.
"""

from assure.results.campaign_results import RESULTS_FORMAT, CampaignResults
from assure.results.candidate import DEFAULT_SHIELD, Candidate
from assure.results.comparisons import ComparisonsSection
from assure.results.coverage import CoverageSection
from assure.results.distinctness import DistinctnessSection
from assure.results.equivalence import EquivalenceSection
from assure.results.falsification import FalsificationSection
from assure.results.layout_source import LayoutSource, RandomLayouts, SuiteFile
from assure.results.records import Counts, RunKind, RunRecord
from assure.results.training import TrainingSection

__all__ = [
    "DEFAULT_SHIELD",
    "RESULTS_FORMAT",
    "CampaignResults",
    "Candidate",
    "ComparisonsSection",
    "Counts",
    "CoverageSection",
    "DistinctnessSection",
    "EquivalenceSection",
    "FalsificationSection",
    "LayoutSource",
    "RandomLayouts",
    "RunKind",
    "RunRecord",
    "SuiteFile",
    "TrainingSection",
]
