"""The gate's decision on one candidate of an evidence folder (evidence.json + results.json).

The gate trusts nothing it can re-derive: it re-computes every verdict from results.json,
the requirements and the code, refuses evidence that disagrees, checks that no input
changed since, and, given a released baseline, that the candidate is not inferior to it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from assure.errors import InputError
from assure.fileio import input_path, sha256_file
from assure.gate import ledger as ledgers
from assure.gate.baseline import BaselineVerdict, compare_with_baseline
from assure.gate.baseline_release import BaselineRelease, check_not_own
from assure.gate.integrity import disagreements, forged_results, stale_inputs
from assure.gate.policy import ReleasePolicy, gate_policy
from assure.gate.proof import prove
from assure.gate.recheck import RecheckOptions, RecheckReport
from assure.gate.shortfalls import shortfalls
from assure.results.campaign_results import CampaignResults
from assure.results.candidate import Candidate
from assure.safety import load_evidence, load_requirements, signing
from assure.safety.case import judge_candidates
from assure.safety.controls import ControlVerdict, judge_controls
from assure.safety.evidence import CampaignEvidence, EvidenceSet


@dataclass(frozen=True)
class GateResult:
    """The gate's verdict on one candidate and every reason behind it."""

    candidate: str
    """The candidate judged (``policy@shield``)."""
    case: EvidenceSet
    """Its evidence, as re-derived by the gate."""
    evidence: CampaignEvidence
    """The whole evidence file judged (every candidate)."""
    failed: list[str] = field(default_factory=list)
    """Required requirements that fail."""
    missing: list[str] = field(default_factory=list)
    """Required requirements without evidence."""
    forged: list[str] = field(default_factory=list)
    """Evidence that disagrees with what results.json gives, or results that were edited."""
    stale: list[str] = field(default_factory=list)
    """Inputs (or code) that changed since the evidence was made."""
    baseline: BaselineVerdict | None = None
    """The comparison with the released baseline, when one was given."""
    attempt: int = 1
    """Which attempt of its release line this is (the ledger's count; 1 without a ledger):
    every level was divided by it (assure.gate.ledger)."""
    recheck: RecheckReport | None = None
    """What the gate re-executed (None: skipped, see ``notes``)."""
    notes: list[str] = field(default_factory=list)
    """What the gate did besides judging: signature checked, re-execution skipped and why."""
    policy: ReleasePolicy | None = None
    """The release policy the candidate was held to."""
    shortfalls: list[str] = field(default_factory=list)
    """Where the evidence falls short of the release policy (assure.gate.shortfalls)."""
    controls: list[ControlVerdict] = field(default_factory=list)
    """The null-policy controls behind the candidate's shield, judged as it was."""

    @property
    def regressions(self) -> list[str]:
        return self.baseline.failures if self.baseline else []

    @property
    def non_discriminating(self) -> list[str]:
        """Controls no required requirement refuses (each a reason the gate fails)."""
        return [c.sentence() for c in self.controls if not c.discriminated]

    @property
    def passed(self) -> bool:
        return not (self.failed or self.missing or self.forged or self.stale
                    or self.regressions or self.shortfalls or self.non_discriminating)

    @property
    def verdict(self) -> str:
        """``pass``, ``non-discriminating`` (a control passes what the candidate passes) or
        ``fail``."""
        if self.passed:
            return "pass"
        only_controls = not (self.failed or self.missing or self.forged or self.stale
                             or self.regressions or self.shortfalls)
        return "non-discriminating" if only_controls else "fail"

    @property
    def exit_code(self) -> int:
        return 0 if self.passed else 1


@dataclass(frozen=True)
class EvidenceFolder:
    """An evidence folder read and checked for format: evidence.json and results.json."""

    path: Path
    evidence: CampaignEvidence
    results: CampaignResults

    @classmethod
    def read(cls, folder: str | Path, flag: str = "--evidence") -> EvidenceFolder:
        path = Path(folder)
        if not path.is_dir():
            raise InputError(f"{flag} {path}: not a folder; give a campaign output folder")
        for name in ("evidence.json", "results.json"):
            if not (path / name).is_file():
                raise InputError(f"{flag} {path}: no {name}; point it at a campaign output "
                                 "folder (assure run-campaign --out)")
        return cls(path, load_evidence(path / "evidence.json"),
                   CampaignResults.load(path / "results.json"))

    def candidate(self, name: str | None, flag: str = "--candidate") -> Candidate:
        """The named candidate, or the only one; an unknown or ambiguous name: InputError."""
        names = [c["name"] for c in self.results.candidates]
        if not names:
            raise InputError(f"{self.path}: the campaign declared no candidate; add "
                             "'candidates:' to its config or run it with --candidate DIR")
        if name is None:
            if len(names) > 1:
                raise InputError(f"{flag}: {self.path} holds {len(names)} candidates; name one "
                                 f"of {', '.join(names)}")
            name = names[0]
        if "@" in name:
            match = [n for n in names if n == Candidate.parse(name).name]
        else:  # a policy alone names its candidate when it has one deployment only
            match = [n for n in names if n.split("@")[0] == name.rstrip("/")]
        if len(match) > 1:
            raise InputError(f"{flag} {name}: {len(match)} candidates deploy that policy; "
                             f"name one of {', '.join(match)}")
        if not match:
            raise InputError(f"{flag} {name}: not a candidate of {self.path}; its candidates: "
                             f"{', '.join(names)}")
        return Candidate.parse(match[0])


def run_gate(
    evidence_dir: str | Path, candidate: str | None = None,
    baseline_dir: str | Path | None = None, root: str | Path = ".",
    recheck: RecheckOptions | None = None, trusted_key: str | None = None,
    ledger: str | Path | None = None, policy: str | Path | None = None,
) -> GateResult:
    """Judge one candidate of a campaign's evidence against the release policy (``policy``,
    else the one recorded in the baseline release, else the shipped one); with a baseline
    release (the folder ``assure release`` made, assure.gate.baseline_release), also
    against it.

    ``recheck``: how much to re-execute (assure.gate.recheck); ``trusted_key``: the runner's
    public key file (else ``ASSURE_EVIDENCE_PUBLIC_KEY_FILE``): with one, the evidence must
    carry its valid signature (assure.safety.signing). ``ledger``: the releases folder whose
    ledger counts the release line's attempts; the m-th attempt is judged at every level
    divided by m and recorded (assure.gate.ledger).
    """
    folder = EvidenceFolder.read(evidence_dir)
    _check_release_stream(folder)
    cand = folder.candidate(candidate)
    base = BaselineRelease.read(baseline_dir, signing.trusted_key(trusted_key)) \
        if baseline_dir else None
    if base is not None:
        check_not_own(base, folder.evidence)
    root = Path(root)
    bar, looser = gate_policy(policy, baseline_dir, root)
    forged = forged_results(folder.path, folder.evidence, folder.results)
    rederived = _rederive(folder, root)
    forged += disagreements(folder.evidence, rederived) + _unsigned(root / cand.policy)
    stale = stale_inputs(folder.path, root, folder.results.inputs,
                         folder.evidence.code_fingerprint, folder.results.environment,
                         named_folders(candidate, root))
    short = looser + shortfalls(bar, folder.results, cand, root)
    attempt = _attempt(folder, cand, base)
    m = 1 if ledger is None else ledgers.attempt_number(Path(ledger), attempt)
    # Judged with the policy's requirements, whatever the campaign's config named.
    results = folder.results.to_dict()
    case = judge_candidates(ledgers.corrected(bar.requirements, m), results, [cand],
                            folder.evidence.results_sha256, folder.evidence.code_fingerprint,
                            created=folder.evidence.primary.created).case(cand.name)
    if case is None:  # judge_candidates makes a case for every candidate it is given
        raise InputError(f"{folder.path}: no case for candidate {cand.name} could be derived; "
                         "re-run the campaign")
    proof = prove(folder.path, root, folder.results, case, recheck or RecheckOptions(),
                  trusted_key, skip=bool(forged or stale))
    forged += proof.forged
    versus = None
    if base is not None:
        forged += base.problems
        if base.results is not None and base.candidate is not None and not base.problems:
            versus = compare_with_baseline(folder.results, cand, base.results, base.candidate,
                                           spec=bar.spec.comparisons.model_dump(mode="json"),
                                           alpha_divisor=m)
    required = set(bar.spec.required)
    failed = [r.id for r in case.requirements if (r.required or r.id in required)
              and r.verdict == "fails"]
    missing = [r.id for r in case.requirements if (r.required or r.id in required)
               and r.verdict == "no-evidence"]
    result = GateResult(cand.name, case, folder.evidence, failed, missing, forged, stale, versus,
                        m, proof.recheck, proof.notes, bar, short,
                        _controls(bar, results, cand, m))
    if ledger is not None:
        ledgers.record(Path(ledger), attempt, passed=result.passed,
                       level=bar.spec.comparisons.alpha / m)
    return result


def named_folders(candidate: str | None, root: Path) -> tuple[Path, ...]:
    """The candidate's policy folder when the gate's caller named one outside the root (a
    model downloaded beside the checkout): the caller vouches for it, so the gate may read
    it. A path results.json alone names never widens what the gate reads."""
    if not candidate:
        return ()
    policy = Path(Candidate.parse(candidate).policy)
    folder = policy if policy.is_absolute() else root / policy
    return () if folder.resolve().is_relative_to(root.resolve()) else (folder,)


def _attempt(folder: EvidenceFolder, cand: Candidate, base: BaselineRelease | None
             ) -> ledgers.Attempt:
    """This gating as a ledger entry: its line is the baseline release's results (or
    ``first``)."""
    line = str(base.record.get("results_sha256", base.path.name)) if base is not None \
        else "first"
    return ledgers.Attempt(line, cand.name, folder.evidence.results_sha256,
                           sha256_file(folder.path / "evidence.json"))


def _check_release_stream(folder: EvidenceFolder) -> None:
    """Results of the development stream chose the candidate: they are never its evidence."""
    from assure.errors import CheckFailed

    stream = folder.results.stream or {}
    if stream.get("name", "release") != "release":
        raise CheckFailed(f"{folder.path}: results of the {stream.get('name')} stream (seed "
                          f"{stream.get('seed')}) are for choosing, not release evidence; "
                          "gate a campaign of the release stream")


def _controls(bar: ReleasePolicy, results: dict, cand: Candidate, attempt: int = 1
              ) -> list[ControlVerdict]:
    """The policy's controls behind the candidate's shield, those that flew there (judged
    at the same levels as the candidate)."""
    want = bar.spec.campaign.controls
    if want is None:
        return []
    flown = [n for n in want.navigators if any(
        r.get("navigator") == n and r.get("shield") == str(cand.shield)
        for r in results.get("runs") or [])]
    required = sorted(set(bar.spec.required) | {r.id for r in bar.requirements.requirements
                                                if r.required})
    return judge_controls(ledgers.corrected(bar.requirements, attempt), results,
                          str(cand.shield), flown, required)


def _unsigned(policy: Path) -> list[str]:
    """With a signing key configured, the candidate's policy must carry its valid signature."""
    from assure.errors import IntegrityError
    from assure.training import trust

    try:
        trust.verify_if_keyed(policy)
    except IntegrityError as exc:
        return [f"policy signature: {exc}"]
    return []


def _rederive(folder: EvidenceFolder, root: Path, attempt: int = 1) -> CampaignEvidence:
    """The evidence the results give with the recorded requirements, as the campaign did
    (``attempt`` > 1: every bound's 1 - confidence divided by it, for the ledger)."""
    sources = folder.results.sources or {}
    name = sources.get("requirements")
    if not name:
        raise InputError(f"{folder.path / 'results.json'}: names no requirements file (an older "
                         "format); re-run the campaign")
    path = input_path(name, root)
    if not path.is_file():
        raise InputError(f"{path}: the requirements the evidence was judged on are missing; "
                         "run the gate from the campaign's root (--root)")
    cands = [Candidate.from_dict(c) for c in folder.results.candidates]
    old = folder.evidence
    reqs = ledgers.corrected(load_requirements(path), attempt)
    return judge_candidates(reqs, folder.results.to_dict(), cands,
                            old.results_sha256, old.code_fingerprint, created=old.primary.created)
