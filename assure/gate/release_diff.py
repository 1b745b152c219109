"""What changed since the released model: the release diff the report and summary.md open with
(laid out by assure.report.release_diff).

The comparison of runs is the gate's own (:func:`assure.gate.decision.run_gate`, which calls
:func:`assure.gate.baseline.compare_with_baseline`): the diff shows the gate's decision and
the non-inferiority results it rests on, never a second computation of them. What the gate
does not judge (verdicts then and now, counterexamples, coverage bins, input hashes) is read
side by side from the two evidence folders.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from assure.errors import InputError
from assure.gate.baseline import BaselineVerdict, compare_with_baseline, deployed_runs
from assure.gate.baseline_release import EVIDENCE, RECORD
from assure.gate.decision import EvidenceFolder, run_gate
from assure.gate.noninferiority import Comparison
from assure.gate.recheck import RecheckOptions
from assure.inputs import read_json
from assure.results.candidate import Candidate
from assure.results.comparisons import ComparisonsSection
from assure.results.records import RunRecord


@dataclass(frozen=True)
class Rates:
    """One run's successes and collisions in its episodes."""

    successes: int
    collisions: int
    episodes: int

    @classmethod
    def of(cls, run: RunRecord | None) -> Rates | None:
        if run is None:
            return None
        return cls(run.counts.successes, run.counts.collisions, run.counts.episodes)

    @property
    def success(self) -> float:
        return self.successes / self.episodes if self.episodes else 0.0

    @property
    def collision(self) -> float:
        return self.collisions / self.episodes if self.episodes else 0.0


@dataclass(frozen=True)
class RunChange:
    """One deployed, fault-free run (suite, shield, fault), then and now."""

    key: tuple[str, str, str]
    then: Rates | None
    now: Rates | None
    comparison: Comparison | None
    """The gate's non-inferiority result (None: the run is not compared by rate)."""
    per_layout: bool = False
    """The config compares this suite layout by layout (regressions are listed apart)."""

    @property
    def success_change(self) -> float | None:
        """Success rate now minus then (None when either side lacks the run)."""
        if self.then is None or self.now is None:
            return None
        return self.now.success - self.then.success


@dataclass(frozen=True)
class CandidateDiff:
    """One candidate against the released candidate it replaces."""

    candidate: str
    baseline_candidate: str | None
    """None: the baseline holds no candidate to compare with."""
    gate: str
    """``pass``, ``fail``, or ``not run`` (with the reason in ``notes``)."""
    gate_reasons: list[str] = field(default_factory=list)
    """Why the gate fails: failing and unevidenced requirements, forged, stale, regressions."""
    requirements: list[tuple[str, str, str]] = field(default_factory=list)
    """(requirement id, verdict then, verdict now); ``absent`` where a side lacks it."""
    runs: list[RunChange] = field(default_factory=list)
    regressions: list[str] = field(default_factory=list)
    """Layouts of regression suites the baseline solved and the candidate did not."""
    notes: list[str] = field(default_factory=list)

    def largest_regressions(self, n: int = 5) -> list[RunChange]:
        """The runs whose success rate fell most, worst first."""
        fell = [r for r in self.runs if (r.success_change or 0.0) < 0.0]
        return sorted(fell, key=lambda r: r.success_change or 0.0)[:n]


@dataclass(frozen=True)
class ReleaseDiff:
    """The whole campaign against the released model's evidence."""

    baseline: str
    """The baseline folder as the reader should know it (relative to the root, or its name)."""
    candidates: list[CandidateDiff]
    new_counterexamples: list[str]
    fixed_counterexamples: list[str]
    bins_gained: list[str]
    bins_lost: list[str]
    inputs_changed: list[tuple[str, str | None, str | None]]
    """(input name, sha256 then, sha256 now); None where a side lacks the input."""


def release_diff(evidence_dir: str | Path, baseline_dir: str | Path,
                 root: str | Path = ".", policy: str | Path | None = None) -> ReleaseDiff:
    """The diff of the campaign in ``evidence_dir`` against the release in ``baseline_dir``.

    Raises InputError when either folder is not campaign evidence.
    """
    now = EvidenceFolder.read(evidence_dir)
    then = EvidenceFolder.read(evidence_of(Path(baseline_dir)), "--baseline")
    cands = [Candidate.from_dict(c) for c in now.results.candidates]
    return ReleaseDiff(
        baseline=display_path(baseline_dir, root),
        candidates=[_candidate_diff(now, then, c, root, policy) for c in cands],
        new_counterexamples=sorted(_counterexamples(now) - _counterexamples(then)),
        fixed_counterexamples=sorted(_counterexamples(then) - _counterexamples(now)),
        bins_gained=sorted(_covered(now) - _covered(then)),
        bins_lost=sorted(_covered(then) - _covered(now)),
        inputs_changed=_inputs_changed(then.results.inputs, now.results.inputs),
    )


def evidence_of(baseline: Path) -> Path:
    """A release folder's evidence copy (assure.gate.baseline_release), else the folder."""
    return baseline / EVIDENCE if (baseline / RECORD).is_file() else baseline


def _release_of(then: EvidenceFolder) -> Path | None:
    """The release folder whose evidence copy ``then`` is, or None (an evidence folder)."""
    return then.path.parent if (then.path.parent / RECORD).is_file() else None


def display_path(path: str | Path, root: str | Path) -> str:
    """``path`` relative to ``root`` when inside it, else its last part: never absolute."""
    resolved, base = Path(path).resolve(), Path(root).resolve()
    try:
        return resolved.relative_to(base).as_posix()
    except ValueError:
        return Path(*resolved.parts[-2:]).as_posix()


def _candidate_diff(now: EvidenceFolder, then: EvidenceFolder, cand: Candidate,
                    root: str | Path, policy: str | Path | None = None) -> CandidateDiff:
    base_name = _released_candidate(then, cand)
    if base_name is None:
        return CandidateDiff(cand.name, None, "not run", notes=[
            f"the baseline holds no candidate to compare {cand.name} with"])
    verdict, gate, reasons, notes = _gate(now, then, cand, base_name, root, policy)
    base = Candidate.parse(base_name)
    mine, theirs = deployed_runs(now.results, cand), deployed_runs(then.results, base)
    by_key = {c.key: c for c in verdict.comparisons}
    rules = now.results.comparisons_section()
    runs = [RunChange(k, Rates.of(theirs.get(k)), Rates.of(mine.get(k)), by_key.get(k),
                      _per_layout(rules, k[0]))
            for k in sorted(set(mine) | set(theirs))]
    regressions = (verdict.unmatched + [r.sentence() for r in verdict.regressions]
                   + verdict.missing_layout_runs)
    return CandidateDiff(cand.name, base_name, gate, reasons,
                         _requirements(now, then, cand.name, base_name), runs, regressions,
                         notes)


def _per_layout(rules: ComparisonsSection | None, suite: str) -> bool:
    """Whether the first rule matching ``suite`` compares it layout by layout (as the gate
    picks its rule), only to label the row: the gate's own verdicts are shown as they are."""
    rule = rules.rule(suite) if rules else None
    return bool(rule and rule.per_layout)


def _released_candidate(then: EvidenceFolder, cand: Candidate) -> str | None:
    """The released candidate to compare with: the same name, the only one, or the same
    policy; None when the baseline has none that fits. A release's is the one it released."""
    release = _release_of(then)
    if release is not None:
        released = read_json(release / RECORD, "release record").get("candidate") or {}
        return str(released["name"]) if released.get("name") else None
    names = [c["name"] for c in then.results.candidates]
    if cand.name in names:
        return cand.name
    if len(names) == 1:
        return names[0]
    same = [n for n in names if Candidate.parse(n).policy == cand.policy]
    return same[0] if len(same) == 1 else None


def _gate(now: EvidenceFolder, then: EvidenceFolder, cand: Candidate, base_name: str,
          root: str | Path, policy: str | Path | None = None,
          ) -> tuple[BaselineVerdict, str, list[str], list[str]]:
    """The gate's decision with this baseline; where the gate cannot run here (say, the
    inputs are not under ``root``), the comparison alone, which is the gate's own step."""
    try:
        # The gate takes a release as its baseline (an evidence folder gets the comparison
        # alone); a preview, so without re-execution (the gate's own run re-executes).
        result = run_gate(now.path, cand.name, _release_of(then) or then.path, root=root,
                          recheck=RecheckOptions(enabled=False), policy=policy)
    except InputError as exc:
        verdict = compare_with_baseline(now.results, cand, then.results,
                                        Candidate.parse(base_name))
        return verdict, "not run", [], [f"the gate could not run here: {exc}"]
    verdict = result.baseline or BaselineVerdict()
    # Layout regressions are listed on their own (there may be many): counted here.
    n_layouts = len(verdict.regressions) + len(verdict.missing_layout_runs)
    reasons = ([f"{r} fails" for r in result.failed]
               + [f"{r} lacks evidence" for r in result.missing]
               + result.forged + result.stale + result.shortfalls
               + result.non_discriminating
               + [c.sentence() for c in verdict.comparisons if not c.passes]
               + ([f"{n_layouts} regression(s) on regression suites, layout by layout"]
                  if n_layouts else []))
    return verdict, "pass" if result.passed else "fail", reasons, []


def _requirements(now: EvidenceFolder, then: EvidenceFolder, name: str,
                  base_name: str) -> list[tuple[str, str, str]]:
    mine, theirs = now.evidence.case(name), then.evidence.case(base_name)
    new = {r.id: r.verdict for r in mine.requirements} if mine else {}
    old = {r.id: r.verdict for r in theirs.requirements} if theirs else {}
    ids = list(new) + [i for i in old if i not in new]
    return [(i, old.get(i, "absent"), new.get(i, "absent")) for i in ids]


def _counterexamples(folder: EvidenceFolder) -> set[str]:
    """Counterexample labels (id and navigator), so one found again is the same one."""
    fals = folder.results.falsification_section()
    out = set()
    for lay in fals.counterexamples if fals else ():
        nav = next((t.split("=", 1)[1] for t in lay.get("tags") or []
                    if str(t).startswith("navigator=")), "?")
        out.add(f"{lay.get('id', '?')} ({nav})")
    return out


def _covered(folder: EvidenceFolder) -> set[str]:
    cov = folder.results.coverage_section()
    if cov is None:
        return set()
    return {f"{f}: {b}" for f, bins in cov.bins().items() for b, n in bins.items() if n}


def _inputs_changed(then: dict[str, str], now: dict[str, str]
                    ) -> list[tuple[str, str | None, str | None]]:
    names = sorted(set(then) | set(now))
    return [(n, then.get(n), now.get(n)) for n in names if then.get(n) != now.get(n)]
