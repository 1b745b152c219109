"""Resume by provenance: nothing re-runs when nothing changed, exactly what changed re-runs."""

import importlib
import shutil
from pathlib import Path

import pytest

import assure.distinct
import assure.scenarios
from assure.campaign.run import CampaignOutcome, run_campaign
from assure.world.sampling import sample_layouts
from assure.world.suite import save_suite

FIXTURE = Path(__file__).parent / "fixtures" / "small"


@pytest.fixture(scope="module")
def finished(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, CampaignOutcome]:
    """The project (the small fixture plus a 30-layout suite) with its campaign run once:
    the tests copy it, then change one thing and run it again."""
    root = tmp_path_factory.mktemp("provenance") / "project"
    shutil.copytree(FIXTURE, root, ignore=shutil.ignore_patterns("expected"))
    save_suite(root / "extra.json", sample_layouts((10, 10), 8, 30, 9).layouts())
    cfg = (root / "campaign.yaml").read_text().replace(
        "suites:\n", "suites:\n  - {name: extra, file: extra.json}\n")
    (root / "campaign.yaml").write_text(cfg)
    return root, run_campaign(root / "campaign.yaml", out=root / "out")


@pytest.fixture
def project(finished: tuple[Path, CampaignOutcome], tmp_path: Path) -> Path:
    """A private copy of the finished project (its store included)."""
    shutil.copytree(finished[0], tmp_path / "project")
    return tmp_path / "project"


def _refuse(*_, **__):
    raise AssertionError("a finished phase ran again")


def test_a_finished_unchanged_campaign_runs_nothing_again(finished, project, monkeypatch):
    first = finished[1]
    assert first.n_units_run > 0
    monkeypatch.setattr(assure.distinct, "check_distinct", _refuse)
    monkeypatch.setattr(assure.scenarios, "coverage_report", _refuse)
    falsify_module = importlib.import_module("assure.scenarios.falsify")
    monkeypatch.setattr(falsify_module, "falsify", _refuse)
    again = run_campaign(project / "campaign.yaml", out=project / "out")
    assert again.n_units_run == 0
    assert again.results == first.results


def test_an_edited_suite_file_re_runs_only_the_units_that_read_it(project):
    save_suite(project / "extra.json", sample_layouts((10, 10), 8, 30, 10).layouts())
    again = run_campaign(project / "campaign.yaml", out=project / "out")
    # 5 navigator x shield runs evaluate the 30-layout suite, in 25-episode chunks: 2 each.
    assert again.n_units_run == 5 * 2


def test_new_code_re_runs_every_unit(finished, project, monkeypatch):
    first = finished[1]
    monkeypatch.setattr("assure.campaign.plan.code_fingerprint", lambda: "new code")
    again = run_campaign(project / "campaign.yaml", out=project / "out")
    assert again.n_units_run == first.n_units_run
    # The unit's seed does not depend on the code: the same draws, the same results.
    assert again.results["runs"] == first.results["runs"]
