"""What the gate checks before it trusts an evidence folder: nothing changed, nothing forged.

- results.json is the file the evidence was derived from (its sha256 is in evidence.json);
- each run's counts agree with its own per-episode outcomes;
- every input file (config, requirements, FFA, policy files, suite sources and copies,
  training-set specs, ONNX files, deployment artifacts, plugin sources) still has the
  sha256 the evidence records, read only inside the evidence folder, the project root and
  the package, and the code and environment are those that made it (assure.fingerprint,
  assure.environment).
"""

from __future__ import annotations

from pathlib import Path

from assure.environment import differences, environment
from assure.errors import InputError
from assure.fileio import PACKAGE_INPUT, input_path, sha256_file
from assure.fingerprint import code_fingerprint
from assure.limits import SAFE_NAME
from assure.results.campaign_results import CampaignResults
from assure.results.records import RunRecord
from assure.safety.evidence import CampaignEvidence, RequirementVerdict

SUITE_PREFIX, PLUGIN_PREFIX = "suite:", "plugin:"


def forged_results(folder: Path, evidence: CampaignEvidence, results: CampaignResults) -> list[str]:
    """Why results.json cannot be the file the evidence came from ('' reasons: none)."""
    found = []
    digest = sha256_file(folder / "results.json")
    if digest != evidence.results_sha256:
        found.append(f"{folder / 'results.json'}: changed after the evidence was made (sha256 "
                     f"{evidence.results_sha256[:12]} recorded, {digest[:12]} now); re-run the "
                     "campaign")
    for run in (*results.runs, *results.faults):
        found.extend(_inconsistent(run))
    return found


def _inconsistent(run: RunRecord) -> list[str]:
    return [f"results.json: run {run.label}: {w}; the file was edited"
            for w in run.tally_mismatches()]


def stale_inputs(folder: Path, root: Path, inputs: dict[str, str], code: str,
                 environment_then: dict | None = None, also: tuple[Path, ...] = ()
                 ) -> list[str]:
    """Inputs (and code, and environment) that differ from those the evidence was made
    from, each named. Hashing stops at the first changed input: the gate has its answer, and
    hashing on would only spend time and tell what other files hold. ``also``: folders the
    gate's caller named (a candidate outside the root), read like the root."""
    found = []
    if code != code_fingerprint():
        found.append(f"code: the installed assure differs from the code that made the evidence "
                     f"(fingerprint {code[:12]} then, {code_fingerprint()[:12]} now); re-run "
                     "the campaign")
    changed = differences(environment_then, environment())
    if changed:
        found.append(f"environment: the evidence was made in another environment than the "
                     f"gate's ({'; '.join(changed[:4])}); re-run the campaign where the gate "
                     "runs")
    for name, recorded in sorted(inputs.items()):
        why = _changed(name, recorded, folder, root, also)
        if why:
            found.append(f"input {name}: {why}")
            break
    return found


def _changed(name: str, recorded: str, folder: Path, root: Path, also: tuple[Path, ...] = ()
             ) -> str:
    """Why one input is not as recorded ('' when it is)."""
    if name.startswith(PLUGIN_PREFIX):
        from assure.navigators.plugins import plugin_sha256

        now = plugin_sha256(name[len(PLUGIN_PREFIX):])
        return "" if now == recorded else (f"its module tree changed since the evidence was "
                                           f"made (sha256 {recorded[:12]} recorded); re-run "
                                           "the campaign")
    try:
        path = readable_input(name, folder, root, also)
        if not path.is_file():
            return f"no longer at {path}; re-run the campaign"
        if sha256_file(path) != recorded:
            return (f"changed since the evidence was made (sha256 {recorded[:12]} recorded); "
                    "re-run the campaign")
    except InputError as exc:
        return f"{exc}"
    return ""


def readable_input(name: str, folder: Path, root: Path, also: tuple[Path, ...] = ()) -> Path:
    """Where the gate reads input ``name``: inside the evidence folder (``suite:NAME``),
    the project root, the installed package or a folder the gate's caller named (``also``:
    the candidate's policy folder given on the command line), never elsewhere (InputError
    otherwise), so results.json cannot make the gate open, hash or report on any file of
    the machine."""
    if name.startswith(SUITE_PREFIX):
        suite = name[len(SUITE_PREFIX):]
        if not SAFE_NAME.match(suite):
            raise InputError(f"suite name {suite!r} is not a plain name; the results were "
                             "edited")
        return _inside(folder / "suites" / f"{suite}.json", folder)
    if name.startswith(PACKAGE_INPUT):
        return _inside(input_path(name, root), Path(__file__).resolve().parents[1])
    path = input_path(name, root)
    for base in also:
        if path.resolve().is_relative_to(base.resolve()):
            return path
    return _inside(path, root)


def _inside(path: Path, base: Path) -> Path:
    if not path.resolve().is_relative_to(base.resolve()):
        raise InputError(f"{path}: lies outside {base} (the project root, the evidence "
                         "folder, the package or a candidate folder named to the gate); the "
                         "gate reads nothing else (a candidate elsewhere: name its folder "
                         "with --candidate)")
    return path


def disagreements(shown: CampaignEvidence, rederived: CampaignEvidence) -> list[str]:
    """Where evidence.json says other than what the results give, by candidate and requirement."""
    if shown.to_dict() == rederived.to_dict():
        return []
    found = []
    for new in rederived.cases:
        name = new.candidate["name"] if new.candidate else "every run"
        old = shown.case(name) if new.candidate else shown.primary
        if old is None:
            found.append(f"evidence.json: no case for candidate {name}; the evidence was edited")
            continue
        for req in new.requirements:
            was = old.get(req.id)
            if was is None or _req(was) != _req(req):
                said = was.verdict if was else "nothing"
                found.append(f"evidence.json: {req.id} for {name} says {said}; re-derived from "
                             f"results.json: {req.verdict}; the evidence was edited")
    return found or ["evidence.json: differs from the evidence re-derived from results.json; "
                     "the evidence was edited"]


def _req(r: RequirementVerdict) -> tuple:
    return (r.verdict, r.required, r.statement, [i.to_dict() for i in r.items])
