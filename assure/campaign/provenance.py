"""What the evidence rests on: the sha256 of every input file, and the code's version."""

from __future__ import annotations

import subprocess
from pathlib import Path

import assure
from assure.campaign.context import CampaignContext
from assure.campaign.plan import PreparedSuite
from assure.fileio import input_name, sha256_file
from assure.navigators import plugins
from assure.navigators.manifest import is_policy_folder
from assure.navigators.onnx_format import sidecar_path
from assure.navigators.registry import BASELINES, ONNX_SUFFIX

SUITE_PREFIX = "suite:"
"""Input keys of the evaluated suite copies, ``suite:<name>`` = ``<out>/suites/<name>.json``."""
PLUGIN_PREFIX = "plugin:"
"""Input keys of plugin navigators' module trees, ``plugin:<name>`` = the tree's sha256
(assure.navigators.plugins.plugin_sha256); the gate re-imports and re-hashes the tree."""


def input_hashes(ctx: CampaignContext, suites: list[PreparedSuite]) -> dict[str, str]:
    """sha256 of every file the evidence rests on, keyed by path (relative to the root
    where it lies under it): config, requirements, FFA, policy files, ONNX navigators and
    their sidecars, candidates' deployment artifacts, suite sources (files, generating
    YAMLs, counterexamples), the coverage spec, training-set specs, the evaluated suite
    copies, and each plugin navigator's module tree (``plugin:<name>``)."""
    hashes = {_rel(p, ctx.root): sha256_file(p) for p in input_files(ctx) if p.is_file()}
    hashes.update({f"{SUITE_PREFIX}{s.name}": s.sha256 for s in suites})
    hashes.update({f"{PLUGIN_PREFIX}{name}": plugins.plugin_sha256(name)
                   for name in plugin_navigators(ctx)})
    return dict(sorted(hashes.items()))


def input_files(ctx: CampaignContext) -> list[Path]:
    cfg, root = ctx.cfg, ctx.root
    files = [ctx.config_path.resolve(), ctx.ffa_path, ctx.requirements_path]
    for entry in cfg.navigators:
        folder = root / entry.name
        if is_policy_folder(folder):
            files += sorted(p for p in folder.iterdir() if p.is_file())
        elif folder.suffix == ONNX_SUFFIX:  # an ONNX navigator and its sidecar manifest
            files += [folder, sidecar_path(folder)]
    files += [root / c.deployment for c in cfg.candidates if c.deployment]
    files += [root / (s.file or s.generate) for s in cfg.suites]
    files += [root / p for p in cfg.distinctness_train]
    if cfg.coverage_suite:
        files.append(root / cfg.coverage_suite)
    return list(dict.fromkeys(files))


def plugin_navigators(ctx: CampaignContext) -> list[str]:
    """The config's plugin navigators (``module:Class`` or entry-point names)."""
    return [e.name for e in ctx.cfg.navigators
            if e.name not in BASELINES and plugins.resolve(e.name) is not None]


def sources(ctx: CampaignContext) -> dict[str, str]:
    """Where the gate finds the config, requirements and FFA again (keys of the inputs)."""
    return {"config": _rel(ctx.config_path, ctx.root),
            "requirements": _rel(ctx.requirements_path, ctx.root),
            "ffa": _rel(ctx.ffa_path, ctx.root)}


def _rel(path: Path, root: Path) -> str:
    return input_name(path, root)


def code_version() -> str:
    """The package version and, in a git checkout, the commit."""
    here = Path(assure.__file__).parent
    try:
        commit = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"], cwd=here, capture_output=True,
            text=True, timeout=5, check=True,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        commit = "unknown"
    return f"{assure.__version__}+{commit}"

