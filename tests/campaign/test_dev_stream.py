"""The development stream: its own seed, recorded, distinct from the release stream's layouts,
and never accepted by the gate as release evidence."""

import json
from pathlib import Path

import pytest
import yaml

from assure.campaign.config import load_campaign
from assure.campaign.run import run_campaign
from assure.errors import CheckFailed, InputError
from assure.gate.decision import run_gate


def _config(tmp_path: Path, **over) -> Path:
    cfg = {"name": "streams", "root": ".", "seed": 4, "development_seed": 40, "max_steps": 100,
           "chunk": 20, "navigators": [{"name": "heuristic"}],
           "paper": {"episodes": 20, "configurations": [[10, 8]]}, "output": "out", **over}
    path = tmp_path / "campaign.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


@pytest.fixture(scope="module")
def streams(tmp_path_factory) -> dict[str, dict]:
    tmp = tmp_path_factory.mktemp("streams")
    cfg = _config(tmp)
    out = {}
    for stream in ("release", "development"):
        run_campaign(cfg, out=tmp / stream, stream=stream)
        out[stream] = json.loads((tmp / stream / "results.json").read_text())
    out["dirs"] = {s: tmp / s for s in ("release", "development")}
    return out


def test_each_stream_records_its_seed_and_flies_its_own_layouts(streams):
    rel, dev = streams["release"], streams["development"]
    assert rel["stream"] == {"name": "release", "seed": 4, "release_seed": 4,
                             "development_seed": 40}
    assert dev["stream"]["name"] == "development" and dev["stream"]["seed"] == 40
    (a,), (b,) = rel["runs"], dev["runs"]
    assert a["suite"] == b["suite"] == "paper-10-8"
    assert a["layout_source"] != b["layout_source"]


def test_the_release_stream_checks_its_layouts_against_the_development_streams(streams):
    found = streams["release"]["distinctness"]["development-stream"]
    assert found["passed"] and found["n_test"] == 20
    assert found["train_source"] == "development stream (seed 40)"
    assert "development-stream" not in (streams["development"]["distinctness"] or {})


def test_the_gate_refuses_development_results_as_release_evidence(streams):
    with pytest.raises(CheckFailed, match="development stream .seed 40. are for choosing"):
        run_gate(streams["dirs"]["development"])


@pytest.mark.parametrize("dev_seed", [4, 5, 3])
def test_a_development_seed_next_to_the_release_seed_is_refused(tmp_path, dev_seed):
    with pytest.raises(InputError, match="development_seed .* by more than 1"):
        load_campaign(_config(tmp_path, development_seed=dev_seed))
