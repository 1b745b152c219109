"""Everything a campaign can check before it creates a file: a refusal leaves nothing behind.

The config's own fields are checked on load (assure.campaign.config); here are the checks
that need the disk or other loaders: the output folder, the backend and workers, every
navigator (policies verified), the requirements and FFA files, the suite files and specs.
"""

from __future__ import annotations

from pathlib import Path

from assure import limits
from assure.backends import get_backend
from assure.campaign.config import CampaignConfig
from assure.campaign.plan import available_navigators
from assure.errors import InputError
from assure.navigators.manifest import is_policy_folder
from assure.navigators.registry import BASELINES
from assure.outputs import check_dir_target, check_not_inputs


def preflight(cfg: CampaignConfig, root: Path, out_dir: Path, backend: str | None,
              workers: int | None, config_path: Path | None = None) -> None:
    """InputError naming the first problem; nothing is written."""
    check_dir_target(out_dir, "--out")
    check_outputs(cfg, root, out_dir, config_path)
    get_backend(backend or cfg.backend)
    if workers is not None:
        limits.check_workers(workers)
    navigators, _ = available_navigators(cfg, root)
    for name, _ in navigators:
        _check_navigator(name, root)
    _check_rare_navigators(cfg, root)
    _check_suites(cfg, root)
    _check_safety_files(cfg, root)
    from assure.campaign.training_logs import check_training_records

    check_training_records([root / e.name for e in cfg.navigators if e.name not in BASELINES])


def campaign_inputs(cfg: CampaignConfig, root: Path) -> list[Path]:
    """Every file and folder a campaign reads (none of its outputs may be one)."""
    named = [*(e.file or e.generate for e in cfg.suites), cfg.coverage_suite, cfg.ffa,
             cfg.requirements, *cfg.distinctness_train,
             *(e.name for e in cfg.navigators if e.name not in BASELINES),
             *(c.deployment for c in cfg.candidates),
             *(e.navigator for e in cfg.rare_events
               if not e.for_candidates and e.navigator not in BASELINES)]
    return [root / n for n in named if n]


OUTPUTS = ("campaign.sqlite", "campaign.sqlite-wal", "campaign.sqlite-shm",
           "campaign.sqlite-journal", "campaign.sqlite.lock", "results.json", "evidence.json",
           "junit.xml", "report.html", "summary.md", "argument.gsn.yaml", "suites")
"""What a campaign writes into --out (a folder the user already had may hold other files)."""


def check_outputs(cfg: CampaignConfig, root: Path, out_dir: Path,
                  config_path: Path | None) -> None:
    """No file the campaign writes is one it reads (``--out .`` beside suites/NAME.json)."""
    inputs = [config_path, *campaign_inputs(cfg, root)]
    written = [out_dir / n for n in OUTPUTS if n != "suites"]
    written += [out_dir / "suites" / f"{e.name}.json" for e in cfg.suites]
    for path in written:
        check_not_inputs(path, "--out", inputs)


def _check_navigator(name: str, root: Path) -> None:
    if name in BASELINES:
        return
    from assure.navigators.registry import make_navigator, navigator_source

    source = navigator_source(name, root)
    if source is None or not is_policy_folder(root / name):
        # ONNX files and plugins: loaded (and contract-checked) now, not in unit one.
        make_navigator(source[0] if source else name)
        return
    from assure.training.manifest import read_manifest, verify_files

    folder = root / name
    verify_files(folder, read_manifest(folder))  # a tampered policy: refused before any unit


def _check_rare_navigators(cfg: CampaignConfig, root: Path) -> None:
    """Every navigator a ``rare_events`` entry names exists (and loads), before any unit."""
    from assure.navigators.registry import navigator_source

    for i, entry in enumerate(cfg.rare_events):
        if entry.for_candidates:
            continue
        if navigator_source(entry.navigator, root) is None:
            raise InputError(f"rare_events.{i}: navigator {entry.navigator!r}: no baseline of "
                             f"that name and no {root / entry.navigator}/manifest.json nor "
                             ".onnx file; fix the name, or train it")
        _check_navigator(entry.navigator, root)


def _check_suites(cfg: CampaignConfig, root: Path) -> None:
    from assure.scenarios.suite_spec import load_suite_spec
    from assure.world.suite import load_suite

    for entry in cfg.suites:
        if entry.generate is not None:
            load_suite_spec(root / entry.generate)
        elif not load_suite(root / str(entry.file)):
            raise InputError(f"suites: {entry.name!r}: {root / str(entry.file)} holds no "
                             "layouts; give a suite with at least one or remove the entry")
    if cfg.coverage_suite is not None:
        load_suite_spec(root / cfg.coverage_suite)


def _check_safety_files(cfg: CampaignConfig, root: Path) -> None:
    from assure.safety import (
        default_ffa_path,
        default_requirements_path,
        load_ffa,
        load_requirements,
    )

    load_ffa(root / cfg.ffa if cfg.ffa else default_ffa_path())
    load_requirements(root / cfg.requirements if cfg.requirements else
                      default_requirements_path())
