"""From a campaign config to the list of work units (what to evaluate)."""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

from assure.campaign.config import CampaignConfig, CandidateEntry, NavigatorEntry
from assure.campaign.early_stop import monitored_claims
from assure.campaign.risk_models import ShieldSpec, missing_message, shield_specs
from assure.campaign.units import Unit, split
from assure.environment import environment_fingerprint
from assure.errors import InputError
from assure.fileio import sha256_file
from assure.fingerprint import code_fingerprint
from assure.navigators.manifest import MANIFEST, manifest_path
from assure.navigators.registry import navigator_source
from assure.results.candidate import Candidate
from assure.results.layout_source import LayoutSource, RandomLayouts, SuiteFile
from assure.safety import default_requirements_path
from assure.shield.faults import parse_faults
from assure.shield.modes import ShieldMode
from assure.shield.risk_declaration import risk_record

FAULT_PREFIX = "fault-"
"""Suite names of the fault study's runs (reported under results["faults"])."""


@dataclass(frozen=True)
class PreparedSuite:
    """A test suite as the campaign evaluates it."""

    name: str
    path: Path
    sha256: str
    n_layouts: int


def paper_seed(base: int, size: int, k: int) -> int:
    """Layout seed of one paper configuration: the same layouts for every navigator."""
    return base * 1_000_003 + size * 1_000 + k


def paper_configs(cfg: CampaignConfig, quick: bool) -> tuple[list[tuple[int, int]], int]:
    if cfg.paper is None:
        return [], 0
    configs = cfg.paper.configurations
    if quick and cfg.quick.configurations is not None:
        configs = cfg.quick.configurations
    return [tuple(c) for c in configs], cfg.quick.episodes if quick else cfg.paper.episodes


def available_navigators(
    cfg: CampaignConfig, root: Path
) -> tuple[list[tuple[str, list[str]]], list[str]]:
    """(name as given, shields) for each navigator to run, and notes on the skipped ones."""
    chosen, notes = [], []
    for entry in cfg.navigators:
        name = entry.name
        if navigator_source(name, root) is None:
            if entry.optional:
                notes.append(f"navigator {name}: no policy folder at {root / name}; skipped")
                continue
            raise InputError(f"navigator {name!r}: no baseline or plugin of that name and no "
                             f"{manifest_path(root / name)} nor .onnx file; train it or mark "
                             "it optional")
        chosen.append((name, list(entry.modes)))
    return chosen, notes


def declared_candidates(cfg: CampaignConfig, override: list[str] | None) -> list[Candidate]:
    """The config's candidates, or ``--candidate`` values instead; duplicates refused."""
    found = ([_declared_risk(cfg, Candidate.parse(t)) for t in override] if override else
             [Candidate(c.policy.rstrip("/"), c.shield, c.deployment, c.risk)
              for c in cfg.candidates])
    names = [c.name for c in found]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise InputError(f"candidate {twice[0]}: named twice; list each candidate once")
    return found


def _declared_risk(cfg: CampaignConfig, cand: Candidate) -> Candidate:
    """A candidate with the risk part takes the model the config declares for it."""
    if not cand.shield.has("risk"):
        return cand
    risk = cfg.risk_models().get(str(cand.shield))
    if risk is None:
        raise InputError(f"candidate {cand.name}: {missing_message(cand.shield)} under "
                         "candidates: in the campaign config")
    return replace(cand, risk=risk)


def with_candidates(cfg: CampaignConfig, root: Path, candidates: list[Candidate]
                    ) -> CampaignConfig:
    """The config with every candidate evaluated behind its shield and on its own."""
    navigators = list(cfg.navigators)
    for cand in candidates:
        if navigator_source(cand.policy, root) is None:
            raise InputError(f"candidate {cand.name}: no policy folder at {root / cand.policy} "
                             f"(no {MANIFEST}), .onnx file nor plugin; train it or fix the "
                             "path")
        if cand.deployment and not (root / cand.deployment).is_file():
            raise InputError(f"candidate {cand.name}: deployment {root / cand.deployment} "
                             "not found; export it (assure export POLICY --onnx OUT.onnx)")
        want = [ShieldMode(), cand.shield]
        i = next((i for i, e in enumerate(navigators) if e.name.rstrip("/") == cand.policy),
                 None)
        if i is None:
            navigators.append(NavigatorEntry(name=cand.policy, shields=_specs(want, cand)))
            continue
        have = list(navigators[i].modes)
        navigators[i] = NavigatorEntry(name=cand.policy, optional=False, shields=[
            *navigators[i].shields, *_specs([s for s in want if s not in have], cand)])
    entries = [CandidateEntry(policy=c.policy, shield=c.shield, deployment=c.deployment,
                              **_declaration(c.risk)) for c in candidates]
    update: dict = {"navigators": navigators, "candidates": entries}
    if cfg.falsification is not None:  # every candidate gets its falsification search
        names = list(dict.fromkeys([*cfg.falsification.navigators,
                                    *(c.policy for c in candidates)]))
        update["falsification"] = cfg.falsification.model_copy(update={"navigators": names})
    return cfg.model_copy(update=update)


def _specs(modes: list[ShieldMode], cand: Candidate) -> list[ShieldSpec]:
    """The modes as a navigator's shield list; the candidate's own shield carries its risk
    declaration (a risk mode without one is refused by the config's validation)."""
    return [ShieldSpec(shield=m, **_declaration(cand.risk)) if m == cand.shield and cand.risk
            else shield_specs([m])[0] for m in modes]


def _declaration(risk: str) -> dict[str, object]:
    record = risk_record(risk)
    if record is None:
        return {}
    return {"assume": record["assume"], "risk_delta": record["delta"],
            "risk_fallback": record["fallback"]}


def navigator_fields(name: str, root: Path) -> dict[str, str]:
    """The unit fields that say which navigator it runs and where it is loaded from."""
    source = navigator_source(name, root)
    if source is None:
        raise InputError(f"navigator {name!r}: not found under {root}; fix the path")
    return {"navigator": name, "navigator_path": source[0], "navigator_sha256": source[1]}


def plan_units(
    cfg: CampaignConfig, root: Path, suites: list[PreparedSuite], quick: bool
) -> tuple[list[Unit], list[str]]:
    """Every unit of the evaluation phases, in a fixed order."""
    navigators, notes = available_navigators(cfg, root)
    configs, episodes = paper_configs(cfg, quick)
    seeds = {e.name for e in cfg.navigators if e.seed_of is not None}
    units: list[Unit] = []
    for name, shields in navigators:
        for shield in shields:
            base = {**navigator_fields(name, root), **shield_fields(cfg, shield),
                    "fault": "none", "deterministic": cfg.deterministic,
                    "max_steps": cfg.max_steps, "campaign_seed": cfg.seed,
                    "code": code_fingerprint(), "environment": environment_fingerprint()}
            for size, k in configs:
                src = RandomLayouts(size, k, paper_seed(cfg.seed, size, k), episodes)
                run = {**base, "suite": f"paper-{size}-{k}", "source": src, "kind": "paper"}
                units += split(run, episodes, cfg.chunk)
            for suite in [] if name in seeds else suites:  # a seed: paper configurations only
                src = SuiteFile(str(suite.path), suite.sha256)
                units += split({**base, "suite": suite.name, "source": src},
                               suite.n_layouts, cfg.chunk)
    units += _control_units(cfg, root, quick, {u.run_key for u in units})
    units += _fault_units(cfg, navigators, quick, root, suites)
    return _cut_at_looks(cfg, root, units), notes


def _control_units(cfg: CampaignConfig, root: Path, quick: bool, planned: set[tuple]
                   ) -> list[Unit]:
    """Each control behind each candidate's shield on the paper configurations (a run the
    plan holds already, a control listed as a navigator, is not flown twice)."""
    if cfg.controls is None:
        return []
    configs, episodes = paper_configs(cfg, quick)
    n = min(episodes, cfg.controls.episodes)
    units: list[Unit] = []
    shields = list(dict.fromkeys(str(c.shield) for c in cfg.candidates))
    for name in cfg.controls.navigators:
        for shield in shields:
            base = {**navigator_fields(name, root), **shield_fields(cfg, shield),
                    "fault": "none", "deterministic": cfg.deterministic,
                    "max_steps": cfg.max_steps, "code": code_fingerprint(), "kind": "paper",
                    "environment": environment_fingerprint()}
            for size, k in configs:
                run = {**base, "suite": f"paper-{size}-{k}",
                       "source": RandomLayouts(size, k, paper_seed(cfg.seed, size, k), n)}
                if (name, run["suite"], run["shield"], "none", cfg.deterministic) in planned:
                    continue
                units += split(run, n, cfg.chunk)
    return units


def shield_fields(cfg: CampaignConfig, shield: ShieldMode | str) -> dict[str, str]:
    """The unit fields of a shield: its mode and, with the risk part, its declared model."""
    mode = ShieldMode.parse(shield)
    if not mode.has("risk"):
        return {"shield": str(mode), "risk": ""}
    risk = cfg.risk_models().get(str(mode))
    if risk is None:
        raise InputError(f"shield {mode}: {missing_message(mode)}")
    return {"shield": str(mode), "risk": risk}


@dataclass(frozen=True)
class FaultLayouts:
    """Where one part of the fault study flies: a random configuration or a suite."""

    suite: str
    """The runs' suite name: ``fault-32-128`` or ``fault-edge-cases``."""
    configuration: str
    """``32/128`` or the suite's name (run records carry it)."""
    source: LayoutSource
    n: int
    settings: list[str]


def fault_layouts(cfg: CampaignConfig, quick: bool,
                  suites: list[PreparedSuite] | None = None) -> list[FaultLayouts]:
    """The study's configurations, then its suites (when prepared), in config order."""
    study = cfg.faults
    if study is None:
        return []
    out = []
    for conf in study.configurations:
        n = cfg.quick.fault_episodes if quick else study.episodes_of(conf)
        src = RandomLayouts(conf.size, conf.obstacles,
                            paper_seed(cfg.seed + 1, conf.size, conf.obstacles), n)
        out.append(FaultLayouts(f"{FAULT_PREFIX}{conf.size}-{conf.obstacles}", conf.name,
                                src, n, list(study.settings)))
    by_name = {s.name: s for s in suites or []}
    for name in study.suites if suites is not None else []:
        suite = by_name[name]
        out.append(FaultLayouts(f"{FAULT_PREFIX}{name}", name,
                                SuiteFile(str(suite.path), suite.sha256), suite.n_layouts,
                                list(study.settings_on_suites)))
    return out


def _fault_units(
    cfg: CampaignConfig, navigators: list[tuple[str, list[str]]], quick: bool, root: Path,
    suites: list[PreparedSuite],
) -> list[Unit]:
    present = {name for name, _ in navigators}
    units: list[Unit] = []
    parts = fault_layouts(cfg, quick, suites)
    # Each spec parsed once (the config checked them): its units carry the models.
    specs = dict.fromkeys(spec for part in parts for spec in part.settings)
    models = {spec: parse_faults(spec) for spec in specs}
    for part in parts:
        for name, shields in _fault_runs(cfg, present):
            for shield in shields:
                for fault in ["none", *part.settings]:
                    template = {**navigator_fields(name, root), **shield_fields(cfg, shield),
                                "fault": fault, "faults": models.get(fault),
                                "suite": part.suite, "source": part.source,
                                "kind": "fault", "code": code_fingerprint(),
                                "environment": environment_fingerprint(),
                                "campaign_seed": cfg.seed, "deterministic": cfg.deterministic,
                                "max_steps": cfg.max_steps}
                    units += split(template, part.n, cfg.chunk)
    return units


def _cut_at_looks(cfg: CampaignConfig, root: Path, units: list[Unit]) -> list[Unit]:
    """Each run the campaign monitors for early stop cut into units at its looks (it flies
    them in order: assure.campaign.early_stop); the other runs as they were."""
    if cfg.early_stop is None:
        return units
    reqs = root / cfg.requirements if cfg.requirements else default_requirements_path()
    candidates = [Candidate(c.policy.rstrip("/"), c.shield, c.deployment, c.risk)
                  for c in cfg.candidates]
    monitored, _ = monitored_claims(cfg, reqs, candidates, units)
    every, out, seen = cfg.early_stop.every, [], set()
    for unit in units:
        if unit.run_key not in monitored:
            out.append(unit)
        elif unit.run_key not in seen:  # the run's units replaced, where its first stood
            seen.add(unit.run_key)
            n = max(u.stop for u in units if u.run_key == unit.run_key)
            out += [replace(unit, start=i, stop=min(i + every, n)) for i in range(0, n, every)]
    return out


def prepared_from_file(name: str, path: Path, n_layouts: int) -> PreparedSuite:
    return PreparedSuite(name, path, sha256_file(path), n_layouts)


def _fault_runs(cfg: CampaignConfig, present: set[str]) -> list[tuple[str, list]]:
    """(navigator, shields) of the fault study: its own list, then each candidate's."""
    study = cfg.faults
    runs = [(n, list(study.modes)) for n in study.navigators if n in present]
    for cand in cfg.candidates:
        want = [ShieldMode(), cand.shield]
        i = next((i for i, (n, _) in enumerate(runs) if n == cand.policy), None)
        if i is None:
            runs.append((cand.policy, want))
        else:
            runs[i] = (cand.policy, runs[i][1] + [s for s in want if s not in runs[i][1]])
    return runs
