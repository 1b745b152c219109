import json
from pathlib import Path

import jsonschema
import pytest

from assure.errors import InputError
from assure.results import RESULTS_FORMAT
from assure.results.campaign_results import CampaignResults
from assure.results.records import RunKind, RunRecord

SCHEMA = json.loads((Path(__file__).parents[2] / "docs" / "results.schema.json").read_text())
FIXTURE = Path(__file__).parent / "fixtures" / "small" / "campaign.yaml"


@pytest.fixture
def results(small_campaign) -> dict:
    """The small fixture campaign's results.json (run once per session; a fresh copy per
    test, so a test may edit it)."""
    return json.loads((small_campaign.out / "results.json").read_text())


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


EQUIVALENCE = {"reference": "policies/p", "artifact": "policies/p.onnx", "seed": 3,
               "deterministic": False, "tolerance": 1e-5, "episodes": 4,
               "episodes_matching": 4, "max_prob_diff": 0.0, "max_prob_diff_own_memory": 0.0,
               "matching_fraction": 1.0, "min_matching": 1.0, "mismatch_min_steps": None,
               "equivalent": True, "configurations": [{"size": 8, "obstacles": 4}],
               "reference_manifest_sha256": "a" * 64, "artifact_sha256": "b" * 64,
               "artifact_source_manifest_sha256": "a" * 64, "source_matches": True}
TRAINING = [{"policy": "policies/p", "manifest": {"algo": "ppo"}, "seed": 0,
             "log": [{"steps": 1000, "mean_reward": 0.5}],
             "seeds": [{"policy": "policies/seeds/p-1", "seed": 1}]},
            {"policy": "policies/q", "manifest": {}, "seed": None, "log": []}]


def _sections(results: dict) -> dict:
    """The fixture's sections, with a training and an equivalence section besides (the
    fixture has no policy folder)."""
    return {**results, "training": TRAINING, "equivalence": {"policies/p@mask": EQUIVALENCE}}


def test_every_section_round_trips_through_its_type(results):
    """Each typed section gives back exactly what results.json holds; the sections travel
    as written, so results.json's bytes are the phases' own (test_fixture.py)."""
    from assure.results.campaign_results import SECTIONS

    data = _sections(results)
    typed = CampaignResults.from_dict(data)
    for section in SECTIONS:
        found = section.of(data)  # rare_events: none in the fixture (its own tests have one)
        assert (None if found is None else found.to_dict()) == data[section.KEY], section.KEY
    fals = typed.falsification_section()
    assert fals is not None and fals.runs[0].navigator == "heuristic" and fals.complete
    assert typed.training_section().seed_names() == {"policies/seeds/p-1"}
    distinct = typed.distinctness_section()
    assert distinct is not None and distinct.reports["development-stream"].configurations
    comparisons = typed.comparisons_section()
    assert comparisons is not None and comparisons.rule("paper-12-10").min_episodes == 2000
    assert comparisons.rule("counterexamples-x").per_layout


@pytest.mark.parametrize(("key", "edit", "message"), [
    ("falsification", lambda s: {**s, "runs": [{**s["runs"][0], "episodes": -1}]},
     "falsification run field 'episodes' = -1: must be a count"),
    ("falsification", lambda s: {k: v for k, v in s.items() if k != "complete"},
     "falsification lacks field 'complete'"),
    ("distinctness", lambda s: {**s, "training_set.json": {**s["training_set.json"],
                                                           "passed": "yes"}},
     "distinctness report 'training_set.json' field 'passed' = 'yes': must be true or false"),
    ("comparisons", lambda s: {**s, "runs": [{**s["runs"][0], "metrics": "success"}]},
     "comparisons run field 'metrics' = 'success': must be a list of text"),
    ("training", lambda s: [{**s[0], "log": {"steps": 1}}],
     "training record field 'log' = {'steps': 1}: must be a list of objects"),
    ("training", lambda s: {"policy": "p"}, "training must be a list of records"),
    ("equivalence", lambda s: {"c": {**s["policies/p@mask"], "equivalent": 1}},
     "equivalence 'c' field 'equivalent' = 1: must be true or false"),
])
def test_a_malformed_section_is_refused_on_load_in_one_line(results, tmp_path, key, edit,
                                                             message):
    data = _sections(results)
    path = tmp_path / "results.json"
    path.write_text(json.dumps({**data, key: edit(data[key])}))
    with pytest.raises(InputError) as caught:
        CampaignResults.load(path)
    text = str(caught.value)
    assert text.startswith(f"{path}: ") and message in text and "\n" not in text
    assert text.endswith("re-run the campaign")


def test_the_schema_names_exactly_what_the_section_types_write(results):
    """The closed sections of docs/results.schema.json list exactly the fields their types
    write; the schema accepts what the types accept."""
    from assure.results.campaign_results import SECTIONS

    data = _sections(results)
    jsonschema.validate(data, SCHEMA)
    typed = {s.KEY: s.of(data) for s in SECTIONS}
    props = SCHEMA["properties"]
    fals = props["falsification"]
    assert set(fals["properties"]) == set(typed["falsification"].to_dict())
    assert set(fals["properties"]["runs"]["items"]["properties"]) == set(
        typed["falsification"].runs[0].to_dict())
    comp = props["comparisons"]
    assert set(comp["properties"]["runs"]["items"]["properties"]) == set(
        typed["comparisons"].runs[0].to_dict())
    record = props["training"]["items"]
    assert set(record["properties"]) == set(typed["training"].records[0].to_dict())
    equivalence = props["equivalence"]["additionalProperties"]
    assert set(equivalence["properties"]) == set(EQUIVALENCE)
    for key in ("falsification", "comparisons", "training", "equivalence"):
        with pytest.raises(jsonschema.ValidationError):
            jsonschema.validate({**data, key: {"extra": 1}}, SCHEMA)
