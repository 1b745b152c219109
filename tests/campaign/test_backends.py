import sys
from pathlib import Path

import pytest
import yaml

from assure.campaign.run import run_campaign
from assure.errors import InputError
from assure.world.sampling import sample_layouts
from assure.world.suite import save_suite

sys.path.insert(0, str(Path(__file__).parent))
from fixture_norm import stripped  # noqa: E402


def _config(tmp_path):
    save_suite(tmp_path / "tiny.json", sample_layouts((8, 8), 6, 24, 5).layouts())
    cfg = {"name": "backends", "seed": 3, "max_steps": 150, "chunk": 15,
           "navigators": [{"name": "heuristic"}, {"name": "random"}],
           "paper": {"episodes": 45, "configurations": [[12, 12]]},
           "suites": [{"name": "tiny", "file": "tiny.json"}]}
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


def _comparable(outcome):
    return stripped(outcome.results), stripped(outcome.evidence.to_dict())


EVERY_PHASE = Path(__file__).parent / "fixtures" / "small" / "campaign.yaml"
"""Paper runs, a generated suite, coverage, distinctness, faults and falsification."""


def test_process_pool_gives_the_same_evidence_as_one_process(tmp_path, small_campaign):
    one = small_campaign.outcome  # EVERY_PHASE on one worker
    two = run_campaign(EVERY_PHASE, out=tmp_path / "two", workers=2)
    assert _comparable(one) == _comparable(two)
    results = one.results
    assert results["faults"] and results["distinctness"] and results["coverage"]
    assert results["falsification"]["runs"] and results["falsification"]["complete"]


def test_unknown_backend_is_refused(tmp_path):
    with pytest.raises(InputError, match="backend"):
        run_campaign(_config(tmp_path), out=tmp_path / "x", backend="spark")


@pytest.mark.slow  # about 30 s (Ray's start-up): the optional backend, run with -m slow
def test_ray_gives_the_same_evidence_as_local(tmp_path):
    ray = pytest.importorskip("ray", reason="Ray is not installed: pip install 'assure[ray]'")
    cfg = EVERY_PHASE
    local = run_campaign(cfg, out=tmp_path / "local", workers=1)
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        remote = run_campaign(cfg, out=tmp_path / "ray", backend="ray", workers=2)
    finally:
        ray.shutdown()
    assert _comparable(local) == _comparable(remote)
    assert remote.n_units_run == local.n_units_run > 0
