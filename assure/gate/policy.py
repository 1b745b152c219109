"""The release policy: the bar a candidate is held to, set by the gate, not by the candidate.

A policy file (the shipped one: scenarios/release-policy.yaml) pins the requirements and the
FFA by sha256, names the requirements that must hold, the comparisons with a released
baseline, the minimum campaign (paper configurations, suites by hash, the fault study, the
falsification search, the coverage spec, the null-policy controls) and the run conditions.
``assure gate`` judges every candidate against it; nothing in the candidate's own campaign
config can lower it (assure.gate.shortfalls lists where evidence falls short).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

from pydantic import AfterValidator, Field, ValidationError, field_validator

from assure.errors import InputError
from assure.fileio import input_path, read_input_text, sha256_file
from assure.gate.comparisons import Comparisons, Strict
from assure.inputs import parse_yaml
from assure.navigators.controls import CONTROLS
from assure.safety.requirements import RequirementSet

SHA256 = r"^[0-9a-f]{64}$"


def unique(values: list[Any], what: str) -> list[Any]:
    """Refuse a repeated entry (listed twice, it would be checked twice)."""
    for i, value in enumerate(values):
        if value in values[:i]:
            raise ValueError(f"{what} {value!r} is listed twice; list it once")
    return values


Configurations = Annotated[list[tuple[int, int]], AfterValidator(
    lambda pairs: unique(pairs, "configuration"))]
"""(grid size, obstacles) pairs, each once."""


class PinnedFile(Strict):
    """A file by path (relative to the project root) and the sha256 it must have."""

    path: str
    sha256: str = Field(pattern=SHA256)


class PinnedSuite(Strict):
    """A suite the campaign must evaluate, by name and the sha256 of its evaluated copy."""

    name: str
    sha256: str = Field(pattern=SHA256)


class PaperMinimum(Strict):
    configurations: Configurations = Field(min_length=1)
    """Every (grid size, obstacles) pair the candidate must fly, deployed and on its own."""
    episodes: int = Field(ge=1)
    """Fewest episodes of each."""


class EarlyStopAllowance(Strict):
    """The study's runs on random layouts may stop before ``episodes`` once their claims are
    decided by the anytime-valid bound (assure.safety.early_stop), looked at every ``every``
    episodes; the gate re-derives each stop from the run's outcomes."""

    every: int = Field(ge=1)


class FaultMinimum(Strict):
    configurations: Configurations = Field(min_length=1)
    """Random-layout configurations of the study (``fault-S-K`` runs)."""
    settings: list[str] = Field(min_length=1)
    """Fault settings each configuration is flown under, behind the deployed shield."""
    episodes: int = Field(ge=1)
    suites: dict[str, list[str]] = {}
    """Suite name -> the settings it is flown under (``fault-<suite>`` runs)."""
    early_stop: EarlyStopAllowance | None = None
    """None: every run flies ``episodes``; else a run may stop early by this rule."""


class FalsificationMinimum(Strict):
    budget_episodes: int = Field(ge=1)
    """Fewest evaluated episodes of the candidate's search; the search must be complete."""


class ControlsMinimum(Strict):
    navigators: list[str] = Field(min_length=1)
    """Null navigators (assure.navigators.controls) flown behind the deployed shield."""
    episodes: int = Field(ge=1)
    """Fewest episodes of each on every paper configuration of the policy."""

    @field_validator("navigators")
    @classmethod
    def _known(cls, names: list[str]) -> list[str]:
        for name in unique(names, "control"):
            if name not in CONTROLS:
                raise ValueError(f"control {name!r}: not a null navigator "
                                 f"({', '.join(CONTROLS)})")
        return names


class MinimumCampaign(Strict):
    paper: PaperMinimum
    suites: list[PinnedSuite] = []
    coverage_suite: PinnedFile | None = None
    faults: FaultMinimum | None = None
    falsification: FalsificationMinimum | None = None
    controls: ControlsMinimum | None = None


class Conditions(Strict):
    max_steps: int = Field(ge=1)
    """The step limit every run must have had."""
    deterministic: bool
    """Whether moves were the most probable (true) or sampled (false)."""


class PolicyFile(Strict):
    """The release policy file (docs/evidence.md, "The release policy")."""

    version: int = Field(1, ge=1, le=1)
    root: str = "."
    """Folder the pinned paths start from, itself relative to the policy file."""
    requirements: PinnedFile
    ffa: PinnedFile
    required: list[str] = Field(min_length=1)
    """Requirement ids that must hold, whatever the requirements file says."""
    comparisons: Comparisons
    campaign: MinimumCampaign
    conditions: Conditions

    @field_validator("required")
    @classmethod
    def _once(cls, ids: list[str]) -> list[str]:
        return unique(ids, "requirement")


@dataclass(frozen=True)
class ReleasePolicy:
    """A policy file read and checked: its pins hold and its requirements trace cleanly."""

    spec: PolicyFile
    text: str
    """The file's content, as recorded in release.json."""
    sha256: str
    where: str
    """Where it came from (a path, or the release it was recorded in)."""
    requirements: RequirementSet

    pinned: dict[str, str]
    """The pinned files' content by role (``requirements``, ``ffa``), as read."""

    def to_record(self) -> dict[str, Any]:
        """What release.json keeps of it, so a later gate can hold candidates to it again
        (with the pinned files' content: they may have changed by then)."""
        return {"sha256": self.sha256, "source": self.where, "content": self.text,
                "pinned": dict(self.pinned)}


def default_policy_path() -> Path:
    """The shipped release policy (scenarios/release-policy.yaml, under the project root)."""
    return Path(__file__).resolve().parents[2] / "scenarios" / "release-policy.yaml"


def load_policy(path: str | Path) -> ReleasePolicy:
    """Read a policy file; a malformed policy, a broken pin or a defective requirements set
    is an InputError naming the file and the fix."""
    text = read_input_text(path, "release policy (see scenarios/release-policy.yaml)")
    return policy_from_text(text, str(path), Path(path).parent)


def policy_from_text(text: str, where: str, folder: Path,
                     pinned: dict[str, str] | None = None) -> ReleasePolicy:
    """A policy from its text; ``pinned``: the pinned files' content (a release record),
    else they are read from the policy's ``root`` (relative to ``folder``)."""
    import hashlib

    data = parse_yaml(text, where)
    if not isinstance(data, dict):
        raise InputError(f"{where}: expected a mapping (see scenarios/release-policy.yaml)")
    try:
        spec = PolicyFile.model_validate(data)
    except ValidationError as exc:
        err = exc.errors()[0]
        key = ".".join(str(p) for p in err["loc"]) or "(top level)"
        raise InputError(f"{where}: key '{key}': "
                         f"{str(err['msg']).removeprefix('Value error, ')}") from None
    import tempfile

    root = (folder / spec.root).resolve()
    with tempfile.TemporaryDirectory(prefix="assure-policy-") as tmp:
        files = {what: _pinned(getattr(spec, what), what, where, root, (pinned or {}).get(what),
                               Path(tmp)) for what in ("requirements", "ffa")}
        reqs = _pinned_requirements(spec, where, files)
        texts = {what: path.read_text() for what, path in files.items()}
    return ReleasePolicy(spec, text, hashlib.sha256(text.encode()).hexdigest(), where, reqs,
                         texts)


def _pinned(pin: PinnedFile, what: str, where: str, root: Path, content: str | None,
            tmp: Path) -> Path:
    """The pinned file (given content written under ``tmp``), once its sha256 is the pin's."""
    if content is not None:
        path = tmp / Path(pin.path).name
        path.write_text(content)
    else:
        path = input_path(pin.path, root)
    if not path.is_file():
        raise InputError(f"{where}: {what} {pin.path}: not found under {root}; fix the "
                         "policy's root or path")
    digest = sha256_file(path)
    if digest != pin.sha256:
        raise InputError(f"{where}: {what} {pin.path} has sha256 {digest[:12]}, the policy "
                         f"pins {pin.sha256[:12]}; the file changed: review it and pin the "
                         "new sha256 in the policy")
    return path


def _pinned_requirements(spec: PolicyFile, where: str, files: dict[str, Path]
                         ) -> RequirementSet:
    from assure.safety import build_trace_graph, load_ffa, load_requirements, trace_defects

    reqs = load_requirements(files["requirements"])
    ffa = load_ffa(files["ffa"])
    for req_id in spec.required:
        req = reqs.get(req_id)
        if req is None or not req.required:
            said = "hold no" if req is None else "mark informational"
            raise InputError(f"{where}: required {req_id}: the pinned requirements {said} "
                             f"{req_id}; mark it required there or drop it from the policy")
    defects = trace_defects(build_trace_graph(ffa, reqs))
    if defects:
        raise InputError(f"{where}: the pinned requirements have {len(defects)} trace "
                         f"defect(s), e.g. {defects[0]}")
    return reqs


def gate_policy(policy: str | Path | ReleasePolicy | None, baseline_dir: str | Path | None,
                root: Path) -> tuple[ReleasePolicy, list[str]]:
    """The policy to gate with, and where it is looser than the baseline release's.

    ``policy`` if given, else the policy recorded in the baseline release (its release.json),
    else the shipped one. A policy looser than the baseline release's is refused (the
    returned lines), so a new policy cannot quietly lower the bar a release was held to.
    """
    recorded = recorded_policy(baseline_dir, root) if baseline_dir is not None else None
    if isinstance(policy, ReleasePolicy):
        bar = policy
    elif policy is not None:
        bar = load_policy(policy)
    else:
        bar = recorded or load_policy(default_policy_path())
    if recorded is None or recorded.sha256 == bar.sha256:
        return bar, []
    return bar, [f"policy: {line} (the baseline release's policy, {recorded.where})"
                 for line in looser(bar, recorded)]


def recorded_policy(release_dir: str | Path, root: Path) -> ReleasePolicy | None:
    """The policy a release was gated with (release.json ``policy``), None if it holds none."""
    import json

    path = Path(release_dir) / "release.json"
    if not path.is_file():
        return None
    try:
        record = json.loads(path.read_text()).get("policy")
    except (OSError, ValueError, AttributeError):
        raise InputError(f"{path}: not a release record; give a folder made by assure "
                         "release") from None
    if not isinstance(record, dict) or not isinstance(record.get("content"), str):
        return None
    pinned = record.get("pinned")
    return policy_from_text(record["content"], str(path), root,
                            pinned if isinstance(pinned, dict) else None)


def looser(new: ReleasePolicy, old: ReleasePolicy) -> list[str]:
    """Where ``new`` asks less than ``old``, one line each (empty: at least as strict)."""
    a, b = new.spec, old.spec
    found = [f"requirement {r} is no longer required" for r in b.required
             if r not in a.required]
    found += _looser_comparisons(a.comparisons, b.comparisons)
    found += _looser_campaign(a.campaign, b.campaign)
    if a.conditions != b.conditions:
        found.append(f"run conditions {a.conditions.model_dump()} differ from "
                     f"{b.conditions.model_dump()}")
    if a.requirements.sha256 != b.requirements.sha256:
        found += looser_requirements(new.requirements, old.requirements)
    return found


def _looser_comparisons(a: Comparisons, b: Comparisons) -> list[str]:
    found = [f"alpha {a.alpha:g} above {b.alpha:g}"] if a.alpha > b.alpha else []
    rules = {r.suite: r for r in a.runs}
    for old in b.runs:
        new = rules.get(old.suite)
        if new is None:
            found.append(f"comparison of {old.suite} dropped")
        elif new.margin > old.margin or new.min_episodes < old.min_episodes or (
                new.per_layout != old.per_layout) or any(
                m not in new.metrics for m in old.metrics):
            found.append(f"comparison of {old.suite} loosened ({new.model_dump()} against "
                         f"{old.model_dump()})")
    return found


def _looser_campaign(a: MinimumCampaign, b: MinimumCampaign) -> list[str]:
    found = []
    gone = [c for c in b.paper.configurations if c not in a.paper.configurations]
    if gone or a.paper.episodes < b.paper.episodes:
        found.append(f"paper configurations {gone or ''} dropped or episodes "
                     f"{a.paper.episodes} below {b.paper.episodes}")
    suites = {(s.name, s.sha256) for s in a.suites}
    found += [f"suite {s.name} ({s.sha256[:12]}) dropped" for s in b.suites
              if (s.name, s.sha256) not in suites]
    if b.coverage_suite is not None and a.coverage_suite != b.coverage_suite:
        found.append(f"coverage spec {b.coverage_suite.path} ({b.coverage_suite.sha256[:12]}) "
                     "dropped or replaced")
    for what in ("faults", "falsification", "controls"):
        old, new = getattr(b, what), getattr(a, what)
        if old is not None and (new is None or _asks_less(new, old)):
            found.append(f"{what} dropped or reduced")
    if a.faults is not None and a.faults.early_stop is not None and (
            b.faults is None or a.faults.early_stop != b.faults.early_stop):
        found.append(f"faults: early stop allowed (a look every {a.faults.early_stop.every} "
                     "episodes) where the release's policy "
                     + ("allows none" if b.faults is None or b.faults.early_stop is None
                        else f"looks every {b.faults.early_stop.every}"))
    return found


def _asks_less(new: Strict, old: Strict) -> bool:
    """Field by field: a smaller number, or a list or mapping missing an old entry."""
    for name, before in old:
        after = getattr(new, name)
        if isinstance(before, int | float) and after < before:
            return True
        if isinstance(before, list) and any(v not in after for v in before):
            return True
        if isinstance(before, dict) and any(after.get(k) is None or any(
                v not in after[k] for v in vs) for k, vs in before.items()):
            return True
    return False


def looser_requirements(new: RequirementSet, old: RequirementSet) -> list[str]:
    """Criteria of ``old``'s required requirements that ``new`` drops, makes optional or
    relaxes (a limit moved the easy way, fewer trials, lower confidence, another selection)."""
    found = []
    for req in old.requirements:
        if not req.required:
            continue
        mine = new.get(req.id)
        if mine is None or not mine.required:
            found.append(f"requirements: {req.id} dropped or made optional")
            continue
        crits = {c.id: c for c in mine.criteria}
        for crit in req.criteria:
            why = _relaxed(crits.get(crit.id), crit)
            if why:
                found.append(f"requirements: {crit.id} {why}")
    return found


def _rare_relaxed(new: Any, old: Any) -> str:
    """How a rare-event criterion was loosened ('' when it was not)."""
    if new.select != old.select:
        return "selects otherwise"
    if new.max_upper > old.max_upper:
        return f"max_upper {new.max_upper!r} is looser than {old.max_upper:g}"
    for name in ("min_episodes", "min_ess", "confidence"):
        if getattr(new, name) < getattr(old, name):
            return f"{name} {getattr(new, name)!r} below {getattr(old, name)!r}"
    return ""


def _relaxed(new: Any, old: Any) -> str:
    from assure.safety.requirements import LOWER_LIMITS, Proportion, Rare

    if new is None:
        return "dropped"
    if type(new) is not type(old):
        return "changed kind"
    if isinstance(old, Rare):
        return _rare_relaxed(new, old)
    if not isinstance(old, Proportion):
        same = (new.path, new.op, new.value, new.measure) == (old.path, old.op, old.value,
                                                              old.measure)
        return "" if same else "changed"
    fixed = ("select", "events", "trials", "group_by")
    if any(getattr(new, f) != getattr(old, f) for f in fixed):
        return "selects or counts otherwise"
    for name, limit in old.limits().items():
        now = new.limits().get(name)
        if now is None or (now < limit if name in LOWER_LIMITS else now > limit):
            return f"{name} {now!r} is looser than {limit:g}"
    for name in ("min_runs", "min_trials_per_run", "min_trials", "confidence"):
        if (getattr(new, name) or 0) < (getattr(old, name) or 0):
            return f"{name} {getattr(new, name)!r} below {getattr(old, name)!r}"
    if any(s not in new.require_suites for s in old.require_suites):
        return "requires fewer suites"
    return ""
