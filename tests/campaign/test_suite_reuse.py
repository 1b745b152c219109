"""A resumed campaign reads the suites it wrote instead of generating them again, unless
the written file or the suite's source changed."""

from pathlib import Path

import pytest
import yaml

from assure.campaign import suites as campaign_suites
from assure.campaign.config import load_campaign
from assure.campaign.context import CampaignContext
from assure.campaign.store import ResultStore
from assure.world.sampling import sample_layouts
from assure.world.suite import load_suite, save_suite


@pytest.fixture
def context(tmp_path: Path):
    save_suite(tmp_path / "tiny.json", sample_layouts((8, 8), 6, 12, 5).layouts())
    cfg = {"name": "tiny", "root": ".", "seed": 1, "max_steps": 50, "chunk": 20,
           "navigators": [{"name": "heuristic"}],
           "suites": [{"name": "tiny", "file": "tiny.json"}], "output": "out"}
    path = tmp_path / "campaign.yaml"
    path.write_text(yaml.safe_dump(cfg))
    store = ResultStore(tmp_path / "out" / "campaign.sqlite")
    yield CampaignContext(load_campaign(path), path, tmp_path, tmp_path / "out", store)
    store.close()


def _counting(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    calls: list[str] = []
    real = campaign_suites._suite_layouts

    def counted(*args):
        calls.append(str(args))
        return real(*args)

    monkeypatch.setattr(campaign_suites, "_suite_layouts", counted)
    return calls


def test_a_resumed_campaign_reads_its_suite(context, monkeypatch) -> None:
    calls = _counting(monkeypatch)
    first = campaign_suites.prepare_suites(context)
    again = campaign_suites.prepare_suites(context)
    assert len(calls) == 1  # read back, not made again
    assert first == again


def test_a_changed_copy_or_source_is_made_again(context, monkeypatch, tmp_path) -> None:
    calls = _counting(monkeypatch)
    first = campaign_suites.prepare_suites(context)
    written = first.prepared[0].path
    save_suite(written, load_suite(written)[:3])  # someone edited the evaluated copy
    again = campaign_suites.prepare_suites(context)
    assert len(calls) == 2 and again == first
    save_suite(tmp_path / "tiny.json", sample_layouts((8, 8), 6, 9, 6).layouts())
    changed = campaign_suites.prepare_suites(context)
    assert len(calls) == 3 and changed.prepared[0].n_layouts == 9
