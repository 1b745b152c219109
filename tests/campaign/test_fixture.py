"""The small fixture campaign gives the stored results.json and evidence.json.

The expected files were first written by the code before the architecture refactor (issue
18), which this test showed changed no result or verdict. They were written again once, by
the release-gate work (issue 12), whose changes are deliberate: evidence per candidate
(format 2), distinctness over the fault-study layouts too, falsification budgeted in
episodes, provenance fields. And by the deployment-equivalence work (issue 15): an
``equivalence`` section (null: no candidate names a deployment artifact), REQ-015 and its
FFA link (no evidence here), so the shipped requirements and FFA files' hashes. The report
work (issue 16) changed one value on purpose: distinctness names its training set relative
to the root (``train_source``), no longer by absolute path. The fault-tolerant shield work
(issue 14): REQ-007 and REQ-008 restated (their fixture items become insufficient at 30
episodes), REQ-016 for anomaly-sensor faults and its FFA links; results unchanged. The
fault-study configurations (issue 14, later): the study's grids are listed
(``configurations:``, the old ``size``/``obstacles`` refused), it also flies the ``edges``
suite (``fault-edges``, at wind=0.1) and a ``mask+memory+risk`` shield with its declared
model (``risk`` on its runs, with ``risk_bound``); every fault run says where it flew
(``configuration``); REQ-007/008/009/016 select the 32/128 study runs by name, so the
requirements file's hash changed. The runs that were there before are unchanged. A
structural change that alters any result or verdict shows up here; a deliberate one
rewrites the expected files and says why. The results contract (issue 22) moved the types
into assure/results/ and added one thing only: results.json's ``format`` marker, checked
apart here. Evidence that proves itself (issue 24) added results.json's ``environment`` (the
machine's interpreter and package versions, left out of the comparison like the code
fingerprint). The statistics work (issue 25) rewrote both on
purpose: every episode's random draws now derive from (campaign seed, the run's layouts and
fault, episode index), so every sampled outcome changed; runs record their ``conditions``;
the shipped requirements pin the deployed conditions (1000 steps, sampled moves), so the
fixture flies at the 1000-step limit (it flew at 300) and the requirements' hash changed.
The release policy (issue 23) added, on purpose: per-run ``moves``, ``takeover_episodes``
and per-episode ``episode_optimal`` (and ``episode_takeovers`` behind rta), zero fallback
counts behind shields without rta and the comparisons' ``metrics``; REQ-002 required and
selecting by run kind (items now for every unshielded paper run, all no-evidence here),
REQ-017, and their FFA links (so the requirements and FFA hashes). The rare-event
estimates (issue 28) added results.json's ``rare_events`` (null: the fixture lists none).
Requirements on them (issue 28, later) added REQ-018, a ``rare`` criterion (no-evidence
here: no estimate), and its FFA link, so the requirements and FFA files' hashes changed;
nothing else did. REQ-017's and REQ-018's texts were reworded (their figures are those of
the PPO-LSTM-16 their limits were set from, not of the one shipped now): the requirements
file's hash, nothing else. The near-duplicate check became exact (issue 26: every pair with
its ends in the radius is compared, no MinHash sketch), so ``near_recall`` reads 1.0; no
count changed.
"""

import json
import sys
from pathlib import Path

from assure.results import RESULTS_FORMAT

sys.path.insert(0, str(Path(__file__).parent))
from fixture_norm import normalised  # noqa: E402

FIXTURE = Path(__file__).parent / "fixtures" / "small"


def _strict(text: str) -> object:
    def refuse(name: str) -> None:
        raise ValueError(f"not JSON (RFC 8259): {name}")

    return json.loads(text, parse_constant=refuse)


def test_small_campaign_matches_the_stored_fixture(small_campaign):
    written = sorted(small_campaign.out.rglob("*.json"))
    assert {p.name for p in written} >= {"results.json", "evidence.json"}
    for path in written:  # every JSON file the campaign writes is strict JSON
        _strict(path.read_text(encoding="utf-8"))
    for name in ("results.json", "evidence.json"):
        expected = json.loads((FIXTURE / "expected" / name).read_text(encoding="utf-8"))
        got = normalised(small_campaign.out / name, FIXTURE)
        if name == "results.json":
            assert got.pop("format") == RESULTS_FORMAT
        assert got == expected, name
