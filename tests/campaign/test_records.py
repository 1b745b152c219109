import json
from pathlib import Path

import jsonschema
import pytest

from assure.campaign.run import run_campaign
from assure.errors import InputError
from assure.results import RESULTS_FORMAT
from assure.results.campaign_results import CampaignResults
from assure.results.records import RunKind, RunRecord

SCHEMA = json.loads((Path(__file__).parents[2] / "docs" / "results.schema.json").read_text())
FIXTURE = Path(__file__).parent / "fixtures" / "small" / "campaign.yaml"


@pytest.fixture(scope="module")
def results(tmp_path_factory) -> dict:
    out = tmp_path_factory.mktemp("records") / "out"
    run_campaign(FIXTURE, out=out)
    return json.loads((out / "results.json").read_text())


def test_results_json_follows_the_documented_schema(results):
    jsonschema.validate(results, SCHEMA)


def test_results_round_trip_through_the_typed_records(results):
    typed = CampaignResults.from_dict(results)
    assert typed.to_dict() == results
    kinds = {r.kind for r in typed.runs}
    assert kinds == {RunKind.PAPER, RunKind.SUITE}
    assert {r.kind for r in typed.faults} == {RunKind.FAULT}
    paper = next(r for r in typed.runs if r.kind is RunKind.PAPER)
    assert paper.config == f"{paper.size}/{paper.n_obstacles}"


def test_a_run_that_breaks_the_format_is_refused(results):
    run = results["runs"][0]
    with pytest.raises(InputError, match="lacks successes"):
        RunRecord.from_dict({k: v for k, v in run.items() if k != "successes"})
    with pytest.raises(InputError, match="must be a count"):
        RunRecord.from_dict({**run, "collisions": -1})
    with pytest.raises(InputError, match="outcomes for"):
        RunRecord.from_dict({**run, "outcomes": run["outcomes"][:-1]})
    with pytest.raises(InputError, match="run kind"):
        RunRecord.from_dict({**run, "kind": "other"})
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({**results, "runs": [{**run, "kind": "other"}]}, SCHEMA)


def test_results_without_the_format_marker_are_refused_in_one_line(results, tmp_path):
    """An older results.json (written before the marker) or another format is not read."""
    older = tmp_path / "results.json"
    older.write_text(json.dumps({k: v for k, v in results.items() if k != "format"}))
    with pytest.raises(InputError, match="no format marker .*re-run the campaign") as caught:
        CampaignResults.load(older)
    assert "\n" not in str(caught.value)
    with pytest.raises(InputError, match="format 'assure-results/0'"):
        CampaignResults.from_dict({**results, "format": "assure-results/0"})
    assert results["format"] == RESULTS_FORMAT


def test_a_fault_run_filed_as_a_paper_run_is_refused(results):
    moved = {**results, "runs": results["runs"] + results["faults"][:1]}
    with pytest.raises(InputError, match="wrong section"):
        CampaignResults.from_dict(moved)


def test_fault_runs_say_where_they_flew_and_risk_runs_their_model(results):
    faults = results["faults"]
    assert {r["configuration"] for r in faults} == {"12/20", "edges"}
    assert {r["suite"] for r in faults} == {"fault-12-20", "fault-edges"}
    risky = [r for r in faults if "risk" in r["shield"]]
    assert risky and all(r["risk"] == {"assume": "wind=0.1,sensor-miss=0", "delta": 0.06,
                                       "fallback": "least-risky"} for r in risky)
    assert all(0 <= r["risk_bound"] <= 1 for r in risky)
    assert not any("risk" in r for r in faults if "risk" not in r["shield"])


@pytest.mark.parametrize("drop", ["configuration", "risk"])
def test_the_schema_refuses_a_fault_run_that_hides_its_layouts_or_model(results, drop):
    run = next(r for r in results["faults"] if "risk" in r["shield"])
    with pytest.raises(jsonschema.ValidationError, match=drop):
        jsonschema.validate({**results, "faults": [{k: v for k, v in run.items()
                                                    if k != drop}]}, SCHEMA)
    with pytest.raises(InputError, match="risk"):
        RunRecord.from_dict({**run, "risk": {"assume": "wind=0.1"}})


def test_two_runs_with_one_identity_are_refused(results):
    # The same navigator, suite, shield and fault twice (say under two risk models) would
    # make the gate's matching of runs ambiguous.
    twin = {**results["faults"][0], "risk": {"assume": "wind=0.2,sensor-miss=0", "delta": 0.1,
                                             "fallback": "halt"}}
    with pytest.raises(InputError, match="appears twice"):
        CampaignResults.from_dict({**results, "faults": results["faults"] + [twin]})


def test_a_candidate_with_a_malformed_risk_record_is_refused():
    from assure.results import Candidate

    good = {"policy": "policies/p", "shield": "mask+risk",
            "risk": {"assume": "wind=0.02", "delta": 0.05, "fallback": "halt"}}
    assert Candidate.from_dict(good).risk == "wind=0.02,sensor-miss=0;delta=0.05;fallback=halt"
    for risk in ({"assume": "wind=0.02"}, {"delta": 0.05}, "wind=0.02", {"assume": 1, "delta": 0}):
        with pytest.raises(InputError, match="candidate field 'risk'"):
            Candidate.from_dict({**good, "risk": risk})


def test_the_coverage_section_round_trips_and_a_malformed_one_is_refused(results):
    from assure.results.coverage import CoverageSection

    cov = CoverageSection.from_dict(results["coverage"])
    assert cov.to_dict() == results["coverage"]
    assert sum(len(b) for b in cov.bins().values()) == cov.n_bins
    for bad, field in (({**results["coverage"], "counts": {"family = maze": -1}}, "counts"),
                       ({**results["coverage"], "counts": [["family = maze", 3]]}, "counts"),
                       ({**results["coverage"], "percent": "most"}, "percent")):
        with pytest.raises(InputError, match=f"coverage field '{field}'"):
            CoverageSection.from_dict(bad)


def test_the_schema_names_exactly_what_the_types_write(results):
    """docs/results.schema.json and the types cannot drift: the closed parts of the schema
    list exactly the fields CampaignResults, Candidate and CoverageSection write."""
    from assure.results import CampaignResults, Candidate
    from assure.results.coverage import CoverageSection

    typed = CampaignResults.from_dict(results)
    assert SCHEMA["additionalProperties"] is False
    assert set(SCHEMA["properties"]) == set(typed.to_dict()) == set(SCHEMA["required"])
    cand = SCHEMA["properties"]["candidates"]["items"]
    written = Candidate.from_dict({"policy": "p", "shield": "mask+risk", "deployment": "p.onnx",
                                   "risk": {"assume": "wind=0.02", "delta": 0.05,
                                            "fallback": "halt"}}).to_dict()
    assert cand["additionalProperties"] is False and set(cand["properties"]) == set(written)
    assert set(cand["properties"]["risk"]["properties"]) == set(written["risk"])
    cov = SCHEMA["properties"]["coverage"]
    assert set(cov["properties"]) == set(CoverageSection.from_dict(results["coverage"]).to_dict())
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({**results, "extra": 1}, SCHEMA)
